#pragma once
// The operator model: a search from a start over (primitive, landmark)
// commands, each simulated nominally (noise off) with the real simulator,
// until the robot stops inside the goal. Candidates are the landmarks the
// cameras could see from the current state (sight line, tracking range,
// facing side) within reach of the head. Fewer commands first, then shorter
// paths. States are deduplicated on a quantized pose, and edge simulations
// are cached per environment and shared across start-goal pairs.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/angles.hpp"
#include "geometry/free_space.hpp"
#include "sim/episode.hpp"

namespace deixis::plan {

enum class Status {
  found,                // a command sequence that ends inside the goal
  unreachable,          // no collision-free path exists for the robot's disc: not even tried
  no_visible_landmark,  // nothing to point at from the start
  no_plan,              // reachable, but no sequence within the bounds
};
const char* to_string(Status s);

struct Bounds {
  int max_commands = 6;         // longest plan
  int max_expansions = 400;     // search states expanded per pair
  int max_candidates = 40;      // commands tried per state (nearest landmarks first)
  double quantum_xy = 0.25;     // m, pose quantization of the edge cache (where edge simulations start)
  double quantum_heading = deg2rad(15);  // rad
  double dedup_xy = 0.5;        // m: search states this close (and dedup_heading) count as one place
  double dedup_heading = deg2rad(30);  // rad
};

struct Plan {
  Status status = Status::no_plan;
  std::string detail;                  // why, in words
  std::vector<sim::Command> commands;  // the plan when found
  double reference_length_m = -1;      // geometric shortest path for the disc (-1: unreachable)
  double nominal_path_length_m = 0;    // the plan's path, noise off
  double nominal_time_s = 0;
  std::uint64_t expansions = 0;
  std::string stopped_by;              // no_plan: the bound that ended a search early ("": searched everything)
  std::uint64_t sim_steps = 0;         // control steps simulated by this search (cache misses)
  std::uint64_t cache_hits = 0, cache_misses = 0;
};

// Results of nominal command simulations from quantized states, shared by all
// pairs of one (environment, robot, catalog) and safe to use from many threads.
class EdgeCache {
 public:
  struct Edge {
    sim::Outcome outcome;
    sim::RobotState end;
    double path_length, duration, min_clearance;
    std::uint64_t steps;
  };
  // The edge for `key`: found, or computed once by compute() (outside the
  // lock). A thread asking for an edge another thread is computing waits for
  // it rather than simulating it again, so threads do no duplicate work.
  // Returns true when this call did not compute it.
  bool get_or_compute(const std::string& key, Edge& out, const std::function<Edge()>& compute);
  std::size_t size() const;

 private:
  struct Slot {
    Edge edge{};
    bool ready = false;  // false: a thread is computing it
  };
  mutable std::mutex mu_;
  std::condition_variable done_;
  std::unordered_map<std::string, Slot> map_;
};

class Planner {
 public:
  // `sim` and `fs` (built for the robot's radius) must outlive the planner.
  Planner(const sim::Simulator& sim, const geo::FreeSpace& fs, Bounds b, EdgeCache* cache = nullptr);

  Plan plan(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& primitive_set) const;
  // Landmarks an operator could point at from a state (ids, nearest first).
  std::vector<std::string> visible_landmarks(const sim::RobotState& s) const;

 private:
  Plan search(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set,
              int max_commands) const;

  const sim::Simulator& sim_;
  const geo::FreeSpace& fs_;
  Bounds bounds_;
  EdgeCache* cache_;
};

// The reference free space of an environment for a disc of `radius` (m).
geo::FreeSpace build_free_space(const world::Environment& env, double radius);

// "approach the Television screen, then pass left of the Fire alarm".
std::string plan_in_words(const std::vector<sim::Command>& commands, const world::Environment& env);

}  // namespace deixis::plan
