#include "app/map_options.hpp"

#include <cstdio>
#include <set>

#include <fmt/format.h>

#include "app/usage_error.hpp"
#include "app/output.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"

namespace deixis::app {

void add_map_options(CLI::App* cmd, MapOptions& o, bool pairs_option) {
  cmd->add_option("--out,-o", o.out, "Environment YAML file to write")->required();
  cmd->add_option("--landmarks", o.landmarks, "auto: place corners, door jambs and wall signs; none: no landmarks")
      ->check(CLI::IsMember({"auto", "none"}))
      ->capture_default_str();
  cmd->add_option("--door-min-width", o.lm.door_min_m, "Narrowest gap taken for a door, m")->capture_default_str();
  cmd->add_option("--door-max-width", o.lm.door_max_m, "Widest gap taken for a door, m")->capture_default_str();
  cmd->add_option("--sign-spacing", o.lm.sign_spacing_m, "One wall sign per this much straight wall, m (0: none)")
      ->capture_default_str();
  cmd->add_option("--landmark-separation", o.lm.min_separation_m, "Skip a landmark this close to another, m")
      ->capture_default_str();
  const auto count = CLI::Range(0, 100000);
  cmd->add_option("--starts", o.starts, "Sample this many starts in free space (when the source has none)")->check(count);
  cmd->add_option("--goals", o.goals, "Sample this many goals in free space (when the source has none)")->check(count);
  if (pairs_option)
    cmd->add_option("--pairs", o.pairs, "Sample this many starts and goals (a .scen: keep this many scenarios)")
        ->check(count);
  cmd->add_option("--seed", o.seed, "Seed of the sampling")->capture_default_str();
  cmd->add_option("--clearance", o.clearance_m, "Sampled starts and goals keep this far from walls, m")
      ->capture_default_str();
  cmd->add_option("--goal-radius", o.goal_radius_m, "Radius of generated goals, m")->capture_default_str();
  cmd->add_option("--robot-radius", o.robot_radius_m,
                  "Starts and goals without room for a robot of this radius are dropped, m (crisman1993: 0.25)")
      ->capture_default_str();
}

void finish_and_write(world::Environment env, std::vector<std::string> header, const MapOptions& o, bool sample,
                      int default_pairs) {
  if (!(o.robot_radius_m > 0) || !(o.clearance_m >= 0) || !(o.goal_radius_m > 0) || !(o.lm.door_min_m >= 0) ||
      !(o.lm.door_max_m >= o.lm.door_min_m) || !(o.lm.sign_spacing_m >= 0) || !(o.lm.min_separation_m >= 0))
    throw UsageError("lengths must be >= 0 (radii > 0, --door-max-width >= --door-min-width)");
  if (o.landmarks == "auto") {
    std::set<std::string> ids;
    for (const auto& l : env.landmarks) ids.insert(l.id);
    const auto added = mapimport::auto_landmarks(env, o.lm);
    int jambs = 0, signs = 0, corners = 0;
    for (auto l : added) {
      (l.id.rfind("jamb_", 0) == 0 ? jambs : l.id.rfind("sign_", 0) == 0 ? signs : corners)++;
      while (ids.count(l.id)) l.id = "auto_" + l.id;  // keep the environment's own ids
      ids.insert(l.id);
      env.landmarks.push_back(std::move(l));
    }
    header.push_back(fmt::format(
        "Landmarks (--landmarks auto): {} door jambs (corners {}-{} m apart facing each other across free space), {} "
        "signs (one per {} m of straight wall, on the wall, facing the room), {} convex corners (facing out of the "
        "corner); none closer than {} m to another.",
        jambs, o.lm.door_min_m, o.lm.door_max_m, signs, o.lm.sign_spacing_m, corners, o.lm.min_separation_m));
  }
  if (sample) {
    mapimport::SampleOptions so;
    const int n = o.pairs >= 0 ? o.pairs : default_pairs;
    so.starts = o.starts >= 0 ? o.starts : n;
    so.goals = o.goals >= 0 ? o.goals : n;
    so.seed = o.seed;
    so.clearance_m = std::max(o.clearance_m, o.robot_radius_m);
    so.goal_radius_m = o.goal_radius_m;
    for (auto& s : mapimport::sample_starts_goals(env, so)) header.push_back(std::move(s));
  }
  for (auto& s : mapimport::drop_unfit(env, o.robot_radius_m)) header.push_back(std::move(s));

  const std::string text = load::environment_yaml(env, header);
  // What `deixis validate` will say, before anything is written.
  world::ValidationOptions vo;
  vo.robot_radius = o.robot_radius_m;
  auto check = load::check_environment_text(text, o.out, vo);
  if (!check.env) {
    Diagnostics d = check.problems;
    d.insert(d.begin(), Diagnostic{o.out, 0, 0, "", "the converted environment is not valid (nothing written):"});
    throw InputError(std::move(d));
  }
  write_file_atomic(o.out, text);
  std::printf("%s: %zu obstacles, %zu landmarks, %zu starts, %zu goals\n", o.out.c_str(), env.obstacles.size(),
              env.landmarks.size(), env.starts.size(), env.goals.size());
}

}  // namespace deixis::app
