#pragma once
// The operator model: a search from a start over (primitive, landmark)
// commands, each simulated nominally (noise off) with the real simulator from
// the actual end state of the previous command, until the robot stops inside
// the goal. Candidates are the landmarks the cameras could see from the
// current state (sight line, tracking range, facing side) within reach of the
// head.
//
// The search is lazy A* on the number of commands (a command is simulated
// when it reaches the top of the open list) with an admissible bound
// (docs/planner.md): the straight-line distance to the goal disc over the
// farthest one command can move the robot, and its end radius around its
// target; commands beyond either bound are not counted (the model). It is
// complete within its bounds: it ends
// with a plan, with a proof that no command sequence of at most max_commands
// reaches the goal (no_plan), or, when a budget ran out first, with "unknown"
// (budget_exhausted). Complete candidate plans are validated with noisy
// rollouts and chosen for robustness; a set that contains a named catalog set
// also considers the plan that set chooses, so a superset never chooses a less
// robust plan.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "deixis/common/angles.hpp"
#include "deixis/common/once_map.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/sim/episode.hpp"

namespace deixis::plan {

enum class Status {
  found,                // a command sequence that ends inside the goal
  unreachable,          // no collision-free path exists for the robot's disc: not even tried
  no_visible_landmark,  // nothing to point at from the start
  no_plan,              // proved: no sequence within the bounds (the search exhausted them all)
  budget_exhausted,     // unknown: a budget ran out before a plan or a proof
};
const char* to_string(Status s);

// What the planner does when its fewest-commands search is cut (a budget or
// the candidate cap) before a plan was accepted (docs/planner.md).
enum class Fallback {
  none,    // report what the cut search had: unknown
  greedy,  // search again, best first toward the goal, with budgets of its own: the first robust plan it finds
};
const char* to_string(Fallback f);

struct Bounds {
  Fallback fallback = Fallback::greedy;  // after a cut fewest-commands search
  int max_commands = 6;            // longest plan
  bool max_commands_auto = false;  // per pair: max(max_commands, from the reference length and tracking range)
  std::uint64_t max_expansions = 6000;       // search states expanded per pair and set
  std::uint64_t max_plan_steps = 3'000'000;  // control steps per pair and set: search edges (cached ones too) and rollouts
  int max_candidates = 40;         // commands tried per state (nearest landmarks first)
  double dedup_xy = 0.5;           // m: search states this close (and dedup_heading) count as one place
  double dedup_heading = deg2rad(30);  // rad
  double dedup_time = 0.5;         // s: and this close in time, in environments with moving landmarks
  double max_gap = 4.0;            // m: widest pair of landmarks offered to a two-landmark primitive (a doorway, not a hall)
  // Validation of candidate plans (noisy rollouts from the true start).
  bool validate_noise = true;      // false: one nominal rollout per candidate (the noise-free operator)
  int validation_runs = 20;        // rollouts per candidate at most (sequential: stops once the decision is known)
  double min_success = 0.8;        // accepted when the Wilson 95% lower bound of its success is at least this
  int max_validated = 12;          // candidates validated per fewest-commands search before the best is chosen
                                   // (the greedy fallback validates until one is accepted, within its budgets)
  // Budgets of each rollout: the evaluation's episode budget (experiment `episode`).
  std::uint64_t rollout_max_steps = 200000;  // control periods
  double rollout_max_time_s = 900.0;         // s of simulated time
};

// Validation of one candidate plan.
struct Validation {
  int runs = 0, successes = 0;
  double lower = 0;                // Wilson 95% lower bound of successes / runs
  bool accepted = false;           // lower >= min_success
  std::uint64_t steps = 0;         // control steps of the rollouts
  double nominal_path_length_m = 0, nominal_time_s = 0;
  bool nominal_reached = false;    // the noise-free run from the true start reaches the goal
};

struct Plan {
  Status status = Status::no_plan;
  std::string detail;                  // why, in words
  std::vector<sim::Command> commands;  // the chosen plan when found
  double reference_length_m = -1;      // geometric shortest path for the disc (-1: unreachable)
  double nominal_path_length_m = 0;    // the plan's path, noise off
  double nominal_time_s = 0;
  int max_commands = 0;                // the command bound used (after max_commands: auto)
  std::string budget;                  // what cut the search: max_expansions | max_plan_steps, or max_validated
                                       // (the candidate cap); set with budget_exhausted, and with found when no
                                       // candidate was accepted (a robust plan may exist: unknown); else ""
  int excluded = 0;                    // simulated commands beyond the model's bounds (reach, end radius), not counted
  std::string excluded_example;        // the first of them, in words
  std::uint64_t capped = 0;            // states expanded that offered more commands than Bounds::max_candidates
                                       // (the farther ones were not tried: a no_plan is about the nearest only)
  double best_distance_m = -1;         // m, closest a searched state came to the goal disc (0: inside)
  Validation validation;               // of the chosen plan
  int candidates = 0;                  // candidate plans validated by this search
  std::uint64_t rollouts = 0;          // validation rollouts run by this search
  std::uint64_t rollout_steps = 0;     // their control steps
  std::uint64_t expansions = 0;
  std::uint64_t sim_steps = 0;         // control steps of the edges this search used (cached or not) and its rollouts
  std::uint64_t cache_hits = 0, cache_misses = 0;
  std::string chosen_from;             // "": this set's own search; else the subset whose plan was chosen
  // The search whose result this is: "fewest_commands" (the plan has the
  // fewest commands among the robust ones, or the proof or the cut is that
  // search's), "greedy" (the fallback after a cut one: the first robust plan
  // it found, not known to be the shortest); "" when none ran. A plan chosen
  // from a subset carries the subset's.
  std::string search;
};

// Results of nominal command simulations from exact states, shared by all
// pairs of one (environment, robot, catalog) and safe to use from many threads.
class EdgeCache {
 public:
  struct Edge {
    sim::Outcome outcome;
    sim::RobotState end;
    double path_length, duration, min_clearance;
    std::uint64_t steps;
  };
  // The edge for `key`, computed once by compute() (outside the lock).
  // Returns true when this call did not compute it.
  template <class F>
  bool get_or_compute(const std::string& key, Edge& out, F&& compute) {
    return map_.get_or_compute(key, out, std::forward<F>(compute));
  }
  std::size_t size() const { return map_.size(); }

 private:
  OnceMap<std::string, Edge> map_;
};

// Plans per (pair, set) and validations per (pair, plan), shared by the tasks
// of one (environment, sweep point): a superset's task reuses the subset's
// plan, and one plan is validated once whichever set proposes it.
class PlanMemo {
 public:
  OnceMap<std::string, Plan> plans;
  OnceMap<std::string, Validation> validations;
};

class Planner {
 public:
  // `sim` and `fs` (built for the robot's radius) must outlive the planner;
  // so must the caches when given.
  Planner(const sim::Simulator& sim, const geo::FreeSpace& fs, Bounds b, EdgeCache* cache = nullptr,
          PlanMemo* memo = nullptr);

  // `pair_seed` seeds the validation rollouts (with the plan's commands); it
  // should identify the pair, not the set (experiment::pair_hash), so that a
  // plan is judged the same whichever set proposes it.
  Plan plan(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& primitive_set,
            std::uint64_t pair_seed = 0) const;
  // Landmarks an operator could point at from a state (ids, nearest first).
  std::vector<std::string> visible_landmarks(const sim::RobotState& s) const;
  // The same landmarks (nearest first, ties by id), as the World's own.
  std::vector<const world::Landmark*> visible(const sim::RobotState& s) const;
  // The commands the search tries from a state, in its order: each primitive
  // of `set` that moves the robot on each visible landmark, and on pairs of
  // them (width over the robot's diameter, under Bounds::max_gap) for a
  // two-landmark primitive; ordered by the farther landmark's rank, then the
  // set's order, then the nearer landmark's rank; the first
  // Bounds::max_candidates. *cut (when given): whether the state offered more.
  std::vector<sim::Command> candidates(const sim::RobotState& s, const std::vector<std::string>& set,
                                       bool* cut = nullptr) const;
  // The farthest (m) one command of `set` can move the robot (the admissible bound's unit).
  double reach(const std::vector<std::string>& set) const;
  // The command bound for a pair whose disc-geodesic shortest path is `reference_length_m`.
  int command_bound(double reference_length_m) const;
  // How a plan validates for a pair: its noise-free run and the sequential
  // noisy rollouts (memoized per pair and plan, as the search uses them).
  Validation validate(const world::Start& start, const world::Goal& goal, const std::vector<sim::Command>& cmds,
                      std::uint64_t pair_seed) const;

 private:
  struct Search;  // one lazy A* (planner.cpp)
  // length_limit: no plan longer than this is wanted (a subset already has a perfect one that long).
  // may_fall_back: the greedy fallback may run when this search is cut (no subset has an accepted plan).
  Plan search(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set,
              std::uint64_t pair_seed, int length_limit, bool may_fall_back) const;

  const sim::Simulator& sim_;
  const geo::FreeSpace& fs_;
  Bounds bounds_;
  EdgeCache* cache_;
  PlanMemo* memo_;
  std::unique_ptr<PlanMemo> own_memo_;  // when none is given: subsets and validations memoized per planner
};

// Control steps the planners of this process actually simulated (edges
// computed, not taken from a cache, and validation runs computed, not
// memoized): the planning work, for benchmarks. The plans' own sim_steps
// count cached edges too, so that a budget does not depend on other tasks.
std::uint64_t simulated_steps();

// The reference free space of an environment for a disc of `radius` (m).
geo::FreeSpace build_free_space(const world::Environment& env, double radius);

// "approach the Television screen, then pass left of the Fire alarm".
std::string plan_in_words(const std::vector<sim::Command>& commands, const world::Environment& env);

}  // namespace deixis::plan
