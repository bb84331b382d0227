// deixis episode: one episode from a start through given commands (or a plan).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/catalog_paths.hpp"
#include "app/commands.hpp"
#include "app/output.hpp"
#include "deixis/common/angles.hpp"
#include "deixis/common/csv.hpp"
#include "app/names.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/spl.hpp"
#include "deixis/plan/planner.hpp"
#include "app/planner_options.hpp"
#include "app/usage_error.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/render/svg_legend.hpp"
#include "deixis/render/svg_map.hpp"
#include "deixis/sim/episode.hpp"

namespace deixis::app {

namespace {

struct EpisodeArgs {
  std::string env, start, goal, commands, set, robot = "crisman1993", catalog_dir = "catalog", trace, svg, noise = "on";
  std::vector<std::string> params;
  std::uint64_t seed = 1;
  PlannerArgs planner;
  bool json = false;
};

std::string trace_csv(const std::vector<sim::TraceRow>& rows) {
  std::string out = "t,x,y,heading_deg,head_pan_deg,cam_left_deg,cam_right_deg,speed,command_index,target_seen,"
                    "target_x,target_y,est_bearing_deg,est_range_m,steer_deg,nearest_sonar_m\n";
  for (const auto& r : rows)
    out += fmt::format("{:.3f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{},{},{:.4f},{:.4f},{:.3f},{:.4f},{:.3f},{:.4f}\n",
                       r.t, r.x, r.y, rad2deg(r.heading), rad2deg(r.head_pan), rad2deg(r.cam_left),
                       rad2deg(r.cam_right), r.speed, r.command_index, r.target_seen ? 1 : 0, r.target_x, r.target_y,
                       rad2deg(r.est_bearing), r.est_range, rad2deg(r.steer), r.nearest_sonar);
  return out;
}

// The episode drawn on the map: its path, a robot outline every second, and
// a marker where each command began.
render::SvgPath episode_path(const sim::EpisodeResult& r, const std::vector<sim::Command>& cmds, double robot_radius) {
  render::SvgPath path;
  for (const auto& row : r.trace) path.points.emplace_back(row.x, row.y);
  path.points.emplace_back(r.final_state.x, r.final_state.y);
  const double every = 1.0;  // s between robot outlines
  double next = 0;
  for (const auto& row : r.trace)
    if (row.t >= next) {
      path.poses_xy.emplace_back(row.x, row.y);
      path.poses_heading.push_back(row.heading);
      next = row.t + every;
    }
  path.robot_radius = robot_radius;
  path.markers = r.command_starts;
  for (const auto& c : cmds) path.marker_titles.push_back(sim::to_string(c));
  return path;
}

// episode --json: what the planner found (with --set).
void add_plan_fields(nlohmann::json& j, const plan::Plan& p, const std::vector<sim::Command>& cmds,
                     const world::Environment& env, bool success, double path_length_m) {
  j["plan_found"] = p.status == plan::Status::found;
  j["plan_status"] = plan::to_string(p.status);
  j["plan_detail"] = p.detail;
  j["plan_words"] = plan::plan_in_words(cmds, env);
  j["reference_length_m"] = p.reference_length_m;
  j["spl"] = geo::spl(success, p.reference_length_m, path_length_m);
  j["plan_expansions"] = p.expansions;
  j["plan_budget"] = p.budget;
  j["plan_best_distance_m"] = p.best_distance_m;
  j["plan_max_commands"] = p.max_commands;
  j["plan_candidates"] = p.candidates;
  j["plan_rollouts"] = p.rollouts;
  j["plan_sim_steps"] = p.sim_steps;
  j["plan_validation_runs"] = p.validation.runs;
  j["plan_validation_successes"] = p.validation.successes;
  j["plan_success_lb"] = p.validation.lower;
  j["plan_accepted"] = p.validation.accepted;
  j["plan_capped_states"] = p.capped;
  j["plan_search"] = p.search;
}

// Long (about 105 lines): load, choose commands (given or planned), run, write the
// outputs asked for; the output builders are apart above.
int run_episode(const EpisodeArgs& a) {
  const auto env = load::load_environment(a.env);  // a.env, a.catalog_dir: resolved by the caller
  auto robot = load::load_robot(load::robot_path(a.robot, a.catalog_dir));
  auto catalog = load::load_primitive_catalog(a.catalog_dir + "/primitives.yaml");
  for (const auto& p : a.params) {
    const auto [key, value] = experiment::parse_assignment(p);
    experiment::apply_override(robot, catalog, key, value);
  }
  const world::Start* start = env.find_start(a.start);
  if (!start) throw UsageError(fmt::format("{}: no start named '{}'{}", a.env, a.start, name_hint(a.start, start_ids(env))));
  const world::Goal* goal = nullptr;
  if (!a.goal.empty()) {
    goal = env.find_goal(a.goal);
    if (!goal) throw UsageError(fmt::format("{}: no goal named '{}'{}", a.env, a.goal, name_hint(a.goal, goal_ids(env))));
  }
  const world::World world(env);
  const sim::Simulator sim(world, robot, catalog);
  std::vector<sim::Command> cmds;
  std::optional<plan::Plan> planned;
  if (!a.set.empty()) {
    const auto* set = catalog.find_set(a.set);
    if (!set)
      throw UsageError(fmt::format("no primitive set named '{}' in {}/primitives.yaml{}", a.set, a.catalog_dir,
                                   name_hint(a.set, set_names(catalog))));
    if (!goal) throw UsageError("--set plans to a goal: give --goal");
    const auto fs = plan::build_free_space(env, robot.radius);
    plan::EdgeCache cache;
    planned = plan::Planner(sim, fs, to_bounds(a.planner, a.noise == "on"), &cache)
                  .plan(*start, *goal, *set, pair_seed(a.planner, env, start->id, goal->id));
    cmds = planned->commands;
  } else {
    std::string err;
    auto parsed = sim::parse_commands(a.commands, &err);
    if (!parsed) throw UsageError(fmt::format("--commands: {}", err));
    cmds = *parsed;
    // Names the simulator does not know are the user's (the planner's commands are known).
    for (const auto& c : cmds) {
      for (const auto& l : c.landmarks)
        if (!env.find_landmark(l))
          throw UsageError(fmt::format("--commands: unknown landmark '{}' in {}{}", l, a.env, name_hint(l, landmark_ids(env))));
      if (!catalog.primitives.count(c.primitive)) {
        std::vector<std::string> known;
        for (const auto& [name, e] : catalog.primitives) known.push_back(name);
        throw UsageError(fmt::format("--commands: unknown primitive '{}'{}", c.primitive, name_hint(c.primitive, known)));
      }
      try {
        sim.check(c);
      } catch (const std::invalid_argument& e) {
        throw UsageError(fmt::format("--commands: {}", e.what()));
      }
    }
  }
  sim::Options opt;
  opt.noise = a.noise == "on";
  opt.seed = a.seed;
  opt.trace = !a.trace.empty() || !a.svg.empty();
  sim::EpisodeResult r;
  if (!planned || planned->status == plan::Status::found) r = sim.run(sim::start_state(*start), cmds, opt, goal);

  if (!a.trace.empty()) write_file_atomic(a.trace, trace_csv(r.trace));
  const bool plan_ok = !planned || planned->status == plan::Status::found;
  const bool success = plan_ok && r.outcome == sim::Outcome::reached;
  const std::string reason = plan_ok ? std::string(sim::to_string(r.outcome)) : plan::to_string(planned->status);
  const std::string detail = plan_ok ? r.detail : planned->detail;
  if (!a.svg.empty()) {
    const render::SvgMapOptions mo;
    render::Legend lg;
    lg.success = success;
    lg.outcome = fmt::format("{}: {}{}", success ? "success" : "failure", reason, detail.empty() ? "" : " (" + detail + ")");
    if (plan_ok && !success) {  // an execution stops where it fails
      lg.failure = world::Vec2(r.final_state.x, r.final_state.y);
      lg.failure_title = fmt::format("{} at ({:.2f}, {:.2f})", reason, r.final_state.x, r.final_state.y);
    }
    write_file_atomic(a.svg, render::with_legend(render::svg_map(env, mo, {episode_path(r, cmds, robot.radius)}), env,
                                                 mo, lg));
  }
  if (a.json) {
    nlohmann::json j;
    j["success"] = success;
    j["reason"] = reason;
    j["detail"] = detail;
    j["environment"] = env.name;
    j["start"] = a.start;
    j["goal"] = a.goal;
    j["seed"] = a.seed;
    j["noise"] = opt.noise;
    j["commands"] = format::to_json(cmds);
    if (planned) {
      j["set"] = a.set;
      add_plan_fields(j, *planned, cmds, env, success, r.path_length_m);
    }
    j["commands_completed"] = r.commands_completed;
    j["sim_time_s"] = r.sim_time_s;
    j["path_length_m"] = r.path_length_m;
    j["min_clearance_m"] = r.min_clearance_m;
    j["steps"] = r.steps;
    j["final_pose"] = {{"x", r.final_state.x}, {"y", r.final_state.y}, {"heading_deg", rad2deg(r.final_state.heading)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    if (planned) std::printf("plan (%s): %s\n", plan::to_string(planned->status),
                             planned->commands.empty() ? planned->detail.c_str() : plan::plan_in_words(cmds, env).c_str());
    std::printf("%s: %s%s\n  %d/%zu commands, %.1f s simulated, %.2f m driven, min clearance %.2f m\n",
                success ? "success" : "failure", reason.c_str(), detail.empty() ? "" : (" (" + detail + ")").c_str(),
                r.commands_completed, cmds.size(), r.sim_time_s, r.path_length_m, r.min_clearance_m);
  }
  return success ? 0 : 1;
}

}  // namespace

void add_episode(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<EpisodeArgs>();
  auto* cmd = app.add_subcommand("episode", "Run one episode from a start through a list of commands");
  cmd->add_option("--env", a->env, "Environment YAML file or bundled name (living_room)")->required();
  cmd->add_option("--start", a->start, "Start id")->required();
  cmd->add_option("--goal", a->goal, "Goal id (decides reached vs missed_goal)");
  auto* commands = cmd->add_option("--commands", a->commands, "Commands P:L[,P:L...], e.g. approach:tv (go_between:L1+L2)");
  auto* set = cmd->add_option("--set", a->set, "Plan with this primitive set, then execute the plan");
  commands->excludes(set);
  add_planner_options(cmd, a->planner);
  cmd->add_option("--robot", a->robot, "Robot profile name or file")->capture_default_str();
  auto* cat = cmd->add_option("--catalog", a->catalog_dir, "Catalog folder (primitives.yaml, robots/; default: found, docs/catalog.md)");
  cmd->add_option("--param", a->params, "Override KEY=VALUE, e.g. robot.joints.head_pan.rate=5 (repeatable)");
  cmd->add_option("--seed", a->seed, "Noise seed")->capture_default_str();
  cmd->add_option("--noise", a->noise, "Sensor noise")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--trace", a->trace, "Write the per-step trace CSV here");
  cmd->add_option("--svg", a->svg, "Write the map with the path here");
  cmd->add_flag("--json", a->json, "Print the result as JSON");
  cmd->callback([a, commands, set, cat, &exit_code] {
    if (commands->count() + set->count() != 1) throw CLI::ValidationError("give --commands or --set");
    EpisodeArgs r = *a;
    r.catalog_dir = catalog_dir(cat, a->catalog_dir, {a->env});
    r.env = environment_file(a->env, r.catalog_dir);
    exit_code = run_episode(r);
  });
}

}  // namespace deixis::app
