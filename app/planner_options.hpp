#pragma once
// The planner options shared by `deixis plan` and `deixis episode --set`, and
// the pair seed that makes their plans the ones a sweep with that seed chooses.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "deixis/plan/planner.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::app {

struct PlannerArgs {
  std::string max_commands = "6";   // N or auto
  std::uint64_t max_expansions = plan::Bounds{}.max_expansions;
  std::uint64_t max_plan_steps = plan::Bounds{}.max_plan_steps;
  double min_success = plan::Bounds{}.min_success;
  int validation_runs = plan::Bounds{}.validation_runs;
  std::string fallback = plan::to_string(plan::Bounds{}.fallback);  // greedy or none
  std::uint64_t experiment_seed = 1;  // the experiment's `seed`: validation rollouts are seeded from the pair under it
};

void add_planner_options(CLI::App* cmd, PlannerArgs& a);
// `validate_noise` false: candidates are judged by one noise-free run (--noise off).
plan::Bounds to_bounds(const PlannerArgs& a, bool validate_noise);
// The pair's seed as a sweep with `experiment_seed` and no sweep point derives it.
std::uint64_t pair_seed(const PlannerArgs& a, const world::Environment& env, const std::string& start,
                        const std::string& goal);

}  // namespace deixis::app
