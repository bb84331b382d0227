#pragma once
// The results of a sweep as plain rows (what the store keeps and the reports
// read). Every episode row carries enough to reproduce it alone.
// Units: m, s; angles never appear here.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace deixis::store {

// Identity of one task: environment x start x goal x primitive set x sweep point.
struct TaskKey {
  std::string experiment;     // experiment name
  std::string environment;    // environment name
  std::string env_hash;       // hash of the environment file's bytes (hex)
  std::string start, goal;    // ids
  std::string primitive_set;  // set name
  std::string sweep_point;    // canonical JSON object of swept values, "{}" without a sweep
  bool operator==(const TaskKey&) const = default;
};

enum class TaskStatus { done, error, crashed };

// Outcome of planning a pair (the operator model).
struct PlanInfo {
  // found | no_plan (proved: no sequence within the bounds) | budget_exhausted
  // (unknown: a budget ran out first) | unreachable | no_visible_landmark | error | crashed
  std::string status;
  std::string detail;          // why, in words
  std::string commands;        // JSON list of {"primitive","landmark"[,"landmarks"]}; "[]" when none
  std::string words;           // the plan in words ("approach the TV screen, then ...")
  int n_commands = 0;
  double reference_length_m = -1;  // geometric shortest path for the robot disc; -1 if unreachable
  double nominal_path_length_m = 0;
  std::uint64_t expansions = 0;    // search nodes expanded
  std::uint64_t sim_steps = 0;     // control steps simulated while planning (search and validation)
  std::uint64_t cache_hits = 0, cache_misses = 0;
  double plan_wall_s = 0;          // wall-clock seconds spent planning (not part of results identity)
  // The trusted-catalog fields (store schema 2).
  std::string budget;              // what cut the search (max_expansions | max_plan_steps | max_validated): with
                                   // budget_exhausted, and with found when no plan was accepted (unknown whether a
                                   // robust one exists); else ""
  double best_distance_m = -1;     // m, closest any searched state came to the goal disc (0 inside); -1 not searched
  int max_commands = 0;            // the command bound this search used (after max_commands: auto)
  int candidates = 0;              // complete candidate plans validated
  std::uint64_t rollouts = 0;      // noisy validation rollouts run (all candidates)
  std::uint64_t rollout_steps = 0; // control steps of those rollouts (part of sim_steps)
  int validation_runs = 0;         // rollouts of the chosen plan
  int validation_successes = 0;    // of those, reached the goal
  double success_lb = -1;          // Wilson 95% lower bound of the chosen plan's validation; -1 without a plan
  bool accepted = false;           // the chosen plan's lower bound met planner.min_success
  // Store schema 4: the search whose result this is (plan::Plan::search):
  // fewest_commands, or greedy (the fallback after a cut fewest-commands
  // search; its plan is not known to have the fewest commands); "" where no
  // search ran, and in files of older schemas.
  std::string search;
};

// One noisy execution of the plan.
struct EpisodeRow {
  int repetition = 0;
  std::uint64_t seed = 0;     // derived from the pair (not the set) and repetition: sets are compared on identical noise
  bool success = false;
  std::string outcome;        // reached | missed_goal | collision | target_lost | stuck | timeout |
                              // unreachable | no_visible_landmark | no_plan | budget_exhausted | error | crashed
  std::string detail;         // human-readable reason
  int commands_issued = 0;    // commands started before the episode ended
  int commands_completed = 0;
  double path_length_m = 0;
  double reference_length_m = -1;
  double spl = 0;             // success weighted by path length (Anderson et al. 2018)
  double sim_time_s = 0;
  double min_clearance_m = 0; // smallest gap between the robot disc and any wall
  std::uint64_t steps = 0;    // control periods simulated
  double final_x = 0, final_y = 0;  // m, world frame
  // Schema 3: where an execution failed, and how far from the goal it ended.
  // NaN is stored as NULL (an empty CSV cell).
  int failed_command = -1;        // 0-based index of the command that failed (missed_goal: the last); -1 none
  std::string failed_primitive;   // that command's primitive; "" none
  double failure_x = std::numeric_limits<double>::quiet_NaN();  // m, where the robot was when it failed
  double failure_y = std::numeric_limits<double>::quiet_NaN();
  double goal_distance_m = std::numeric_limits<double>::quiet_NaN();  // m, final position to goal point (see docs)
};

// One stored trace sample (a bounded sample of episodes keep traces for the report).
struct TracePoint {
  double t, x, y, heading_deg, head_pan_deg, cam_left_deg, cam_right_deg, speed;
  int command_index;
};

struct TaskRecord {
  std::string task_id;        // hex of the stable task hash
  TaskKey key;
  TaskStatus status = TaskStatus::done;
  std::string error;          // message when status != done
  int attempts = 1;           // runs that started this task (crash detection)
  PlanInfo plan;
  std::vector<EpisodeRow> episodes;
  // Traces of some repetitions: (repetition, samples).
  std::vector<std::pair<int, std::vector<TracePoint>>> traces;
  double wall_s = 0;          // wall-clock seconds for the whole task (not part of results identity)
};

}  // namespace deixis::store
