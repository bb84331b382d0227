#pragma once
// Hand-built result records for the store, merge and report tests.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "deixis/common/hash.hpp"
#include "deixis/store/records.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::test {

inline store::ExperimentMeta sample_meta(const std::string& name = "unit", const std::string& config = "") {
  store::ExperimentMeta m;
  m.name = name;
  m.config_json = config.empty() ? R"({"repetitions": 3, "seed": 7, "primitive_sets": ["paper"]})" : config;
  return m;
}

struct TaskSpec {
  std::string environment = "room";
  std::string start = "door";
  std::string goal = "chair";
  std::string set = "paper";
  std::string sweep = "{}";
  std::string plan_status = "found";
  int repetitions = 3;
  int successes = 2;  // the first `successes` repetitions succeed
  std::string experiment = "unit";
};

inline store::TaskRecord sample_task(const TaskSpec& s) {
  store::TaskRecord t;
  t.key = {s.experiment, s.environment, "00000000000000e1", s.start, s.goal, s.set, s.sweep};
  StableHasher h;
  h.add(s.experiment).add(s.environment).add(s.start).add(s.goal).add(s.set).add(s.sweep);
  t.task_id = hex64(h.digest());
  t.status = store::TaskStatus::done;
  t.attempts = 1;
  t.plan.status = s.plan_status;
  t.plan.detail = s.plan_status == "found" ? "2 commands" : "no collision-free path";
  t.plan.commands = s.plan_status == "found"
                        ? R"([{"primitive":"approach","landmark":"tv"},{"primitive":"go_between","landmarks":["a","b"]}])"
                        : "[]";
  t.plan.words = s.plan_status == "found" ? "approach the TV, then go between a and b" : "";
  t.plan.n_commands = s.plan_status == "found" ? 2 : 0;
  t.plan.reference_length_m = s.plan_status == "unreachable" ? -1 : 5.25;
  t.plan.nominal_path_length_m = 6.5;
  t.plan.expansions = 17;
  t.plan.sim_steps = 1234;
  t.plan.cache_hits = 3;
  t.plan.cache_misses = 4;
  t.plan.plan_wall_s = 0.125;
  // Distinct values, none a default, so a swapped or dropped column shows.
  t.plan.budget = s.plan_status == "budget_exhausted" ? "max_expansions" : "";
  t.plan.best_distance_m = s.plan_status == "found" ? 0.0 : 1.75;
  t.plan.max_commands = 4;
  t.plan.candidates = s.plan_status == "found" ? 5 : 0;
  t.plan.rollouts = 41;
  t.plan.rollout_steps = 9876;
  t.plan.validation_runs = s.plan_status == "found" ? 20 : 0;
  t.plan.validation_successes = s.plan_status == "found" ? 19 : 0;
  t.plan.success_lb = s.plan_status == "found" ? 0.763 : -1;
  t.plan.accepted = s.plan_status == "found";
  t.wall_s = 0.5;
  for (int r = 0; r < s.repetitions; ++r) {
    store::EpisodeRow e;
    e.repetition = r;
    e.seed = stable_hash(t.task_id, static_cast<std::uint64_t>(r));
    e.success = r < s.successes;
    e.outcome = e.success ? "reached" : "collision";
    e.detail = e.success ? "stopped 0.3 m from the goal" : "hit obstacle sofa";
    e.commands_issued = 2;
    e.commands_completed = e.success ? 2 : 1;
    e.path_length_m = 6.0 + 0.1 * r;
    e.reference_length_m = t.plan.reference_length_m;
    e.spl = e.success ? 5.25 / 6.0 : 0.0;
    e.sim_time_s = 12.3 + r;
    e.min_clearance_m = 0.05 * (r + 1);
    e.steps = 123 + static_cast<std::uint64_t>(r);
    e.final_x = 1.5 + r;
    e.final_y = -2.25;
    e.goal_distance_m = e.success ? 0.3 : 2.5 + r;
    if (!e.success) {  // schema 3: where it failed
      e.failed_command = 1;
      e.failed_primitive = "go_between";
      e.failure_x = e.final_x;
      e.failure_y = e.final_y;
    }
    t.episodes.push_back(e);
  }
  return t;
}

inline store::TaskRecord sample_task() { return sample_task(TaskSpec{}); }

// DIR/r.db holding `tasks` (sample_meta), open.
inline store::ResultStore store_with(const std::string& dir, const std::vector<store::TaskRecord>& tasks) {
  auto s = store::ResultStore::open(dir + "/r.db", sample_meta());
  s.write_tasks(tasks);
  return s;
}

}  // namespace deixis::test
