#include "app/planner_options.hpp"

#include "deixis/experiment/tasks.hpp"

namespace deixis::app {

void add_planner_options(CLI::App* cmd, PlannerArgs& a) {
  cmd->add_option("--max-commands", a.max_commands, "Planner bound: longest plan, or auto (from the reference length)")
      ->check([](const std::string& v) -> std::string {
        if (v == "auto") return "";
        try {
          const int n = std::stoi(v);
          return n >= 1 && n <= 40 ? "" : "must be 1..40 or auto";
        } catch (...) {
          return "must be a number of commands or auto";
        }
      })
      ->capture_default_str();
  cmd->add_option("--max-expansions", a.max_expansions, "Planner budget: states expanded")->capture_default_str();
  cmd->add_option("--max-plan-steps", a.max_plan_steps, "Planner budget: control steps simulated")->capture_default_str();
  cmd->add_option("--min-success", a.min_success, "Accept a plan when its validated success lower bound is this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--validation-runs", a.validation_runs, "Noisy rollouts per candidate plan at most")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--fallback", a.fallback,
                  "After a fewest-commands search cut by a budget: greedy (search again, best first) or none")
      ->check(CLI::IsMember({"greedy", "none"}))
      ->capture_default_str();
  cmd->add_option("--experiment-seed", a.experiment_seed, "Seed the validation as a sweep with this seed would")
      ->capture_default_str();
}

plan::Bounds to_bounds(const PlannerArgs& a, bool validate_noise) {
  plan::Bounds b;
  if (a.max_commands == "auto") b.max_commands_auto = true;
  else b.max_commands = std::stoi(a.max_commands);
  b.max_expansions = a.max_expansions;
  b.max_plan_steps = a.max_plan_steps;
  b.min_success = a.min_success;
  b.validation_runs = a.validation_runs;
  b.fallback = a.fallback == "none" ? plan::Fallback::none : plan::Fallback::greedy;
  b.validate_noise = validate_noise;
  return b;
}

std::uint64_t pair_seed(const PlannerArgs& a, const world::Environment& env, const std::string& start,
                        const std::string& goal) {
  return experiment::pair_hash(a.experiment_seed, env.name, env.file_hash, start, goal, "{}");
}

}  // namespace deixis::app
