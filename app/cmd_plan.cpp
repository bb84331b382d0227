// deixis plan: the operator's plan for one start-goal pair, in words.
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/catalog_paths.hpp"
#include "app/commands.hpp"
#include "app/names.hpp"
#include "app/planner_options.hpp"
#include "app/usage_error.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/plan/planner.hpp"

namespace deixis::app {

void add_plan(CLI::App& app, int& exit_code) {
  struct Args {
    std::string env, start, goal, set = "full", robot = "crisman1993", catalog_dir = "catalog";
    std::vector<std::string> params;
    PlannerArgs planner;
    std::string noise = "on";
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("plan", "Plan a start-goal pair with a primitive set and print the plan in words");
  cmd->add_option("--env", a->env, "Environment YAML file or bundled name (living_room)")->required();
  cmd->add_option("--start", a->start, "Start id")->required();
  cmd->add_option("--goal", a->goal, "Goal id")->required();
  cmd->add_option("--set", a->set, "Primitive set")->capture_default_str();
  cmd->add_option("--robot", a->robot, "Robot profile name or file")->capture_default_str();
  auto* cat = cmd->add_option("--catalog", a->catalog_dir, "Catalog folder (default: found, docs/catalog.md)");
  cmd->add_option("--param", a->params, "Override KEY=VALUE (repeatable)");
  add_planner_options(cmd, a->planner);
  cmd->add_option("--noise", a->noise, "Validate candidate plans under noise (off: one noise-free run)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a, cat, &exit_code] {
    a->catalog_dir = catalog_dir(cat, a->catalog_dir, {a->env});
    a->env = environment_file(a->env, a->catalog_dir);
    const auto env = load::load_environment(a->env);
    auto robot = load::load_robot(load::robot_path(a->robot, a->catalog_dir));
    auto catalog = load::load_primitive_catalog(a->catalog_dir + "/primitives.yaml");
    for (const auto& p : a->params) {
      const auto [k, v] = experiment::parse_assignment(p);
      experiment::apply_override(robot, catalog, k, v);
    }
    const auto* start = env.find_start(a->start);
    const auto* goal = env.find_goal(a->goal);
    const auto* set = catalog.find_set(a->set);
    if (!start) throw UsageError(fmt::format("{}: no start named '{}'{}", a->env, a->start, name_hint(a->start, start_ids(env))));
    if (!goal) throw UsageError(fmt::format("{}: no goal named '{}'{}", a->env, a->goal, name_hint(a->goal, goal_ids(env))));
    if (!set)
      throw UsageError(fmt::format("no primitive set named '{}' in {}/primitives.yaml{}", a->set, a->catalog_dir,
                                   name_hint(a->set, set_names(catalog))));
    const world::World world(env);
    const sim::Simulator sim(world, robot, catalog);
    const auto fs = plan::build_free_space(env, robot.radius);
    plan::EdgeCache cache;
    const auto p = plan::Planner(sim, fs, to_bounds(a->planner, a->noise == "on"), &cache)
                       .plan(*start, *goal, *set, pair_seed(a->planner, env, start->id, goal->id));
    if (a->json) {
      nlohmann::json j{{"status", plan::to_string(p.status)}, {"detail", p.detail},
                       {"words", plan::plan_in_words(p.commands, env)}, {"reference_length_m", p.reference_length_m},
                       {"nominal_path_length_m", p.nominal_path_length_m}, {"expansions", p.expansions},
                       {"plan_status", plan::to_string(p.status)}, {"budget", p.budget},
                       {"best_distance_m", p.best_distance_m}, {"max_commands", p.max_commands},
                       {"candidates", p.candidates}, {"rollouts", p.rollouts}, {"sim_steps", p.sim_steps},
                       {"validation_runs", p.validation.runs}, {"validation_successes", p.validation.successes},
                       {"success_lb", p.validation.lower}, {"accepted", p.validation.accepted},
                       {"chosen_from", p.chosen_from}, {"capped_states", p.capped},
                       {"search", p.search}};
      // plan --json has always listed "landmarks", also for one landmark.
      j["commands"] = format::to_json(p.commands);
      for (std::size_t i = 0; i < p.commands.size(); ++i) j["commands"][i]["landmarks"] = p.commands[i].landmarks;
      std::printf("%s\n", j.dump(2).c_str());
    } else if (p.status == plan::Status::found) {
      std::printf("%s\n", plan::plan_in_words(p.commands, env).c_str());
      std::printf("(%s; nominal path %.2f m, reference %.2f m)\n", p.detail.c_str(), p.nominal_path_length_m,
                  p.reference_length_m);
    } else {
      std::printf("%s: %s\n", plan::to_string(p.status), p.detail.c_str());
    }
    exit_code = p.status == plan::Status::found ? 0 : 1;
  });
}

}  // namespace deixis::app
