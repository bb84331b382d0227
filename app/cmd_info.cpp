// deixis info ENV: an environment's starts, goals, landmarks (and what sees what) and walls.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/catalog_paths.hpp"
#include "app/commands.hpp"
#include "deixis/common/angles.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/sim/episode.hpp"

namespace deixis::app {

namespace {

std::string point(world::Vec2 p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }
std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "nothing" : s;
}
std::string plural(std::size_t n, const char* one, const char* many) { return fmt::format("{} {}", n, n == 1 ? one : many); }

}  // namespace

void add_info(CLI::App& app, int& exit_code) {
  struct Args {
    std::string env, robot = "crisman1993", catalog = "catalog";
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("info", "List an environment's starts, goals, landmarks (with what sees what) and walls");
  cmd->add_option("env", a->env, "Environment YAML file or bundled name")->required();
  cmd->add_option("--robot", a->robot, "Robot whose cameras decide what is seen")->capture_default_str();
  auto* cat = cmd->add_option("--catalog", a->catalog, "Catalog folder (default: found, docs/catalog.md)");
  cmd->callback([a, cat, &exit_code] {
    const std::string catalog = catalog_dir(cat, a->catalog, {a->env});
    const std::string file = environment_file(a->env, catalog);
    const auto env = load::load_environment(file);
    const auto robot = load::load_robot(load::robot_path(a->robot, catalog));
    const auto prims = load::load_primitive_catalog(catalog + "/primitives.yaml");
    const world::World world(env);
    const sim::Simulator sim(world, robot, prims);
    // What a camera at `p` sees at t = 0 (sight line, range, the landmark's side).
    auto seen_from = [&](world::Vec2 p) {
      std::vector<std::string> ids;
      for (const auto& l : env.landmarks)
        if (sim.in_sight({&l}, p, 0.0)) ids.push_back(l.id);
      return ids;
    };
    std::printf("%s (%s)%s%s\n", env.name.c_str(), file.c_str(), env.description.empty() ? "" : ": ",
                env.description.c_str());
    std::printf("starts (%zu):\n", env.starts.size());
    for (const auto& s : env.starts)
      std::printf("  %s at %s heading %.0f deg; sees %s\n", s.id.c_str(), point(s.at).c_str(), rad2deg(s.heading),
                  list(seen_from(s.at)).c_str());
    std::printf("goals (%zu):\n", env.goals.size());
    for (const auto& g : env.goals)
      std::printf("  %s at %s radius %.2f m; sees %s\n", g.id.c_str(), point(g.at).c_str(), g.radius,
                  list(seen_from(g.at)).c_str());
    std::printf("landmarks (%zu):\n", env.landmarks.size());
    for (const auto& l : env.landmarks) {
      std::vector<std::string> starts, goals;
      for (const auto& s : env.starts)
        if (sim.in_sight({&l}, s.at, 0.0)) starts.push_back(s.id);
      for (const auto& g : env.goals)
        if (sim.in_sight({&l}, g.at, 0.0)) goals.push_back(g.id);
      std::string facing = l.facing ? fmt::format(" facing {:.0f} deg", rad2deg(*l.facing)) : "";
      std::printf("  %s \"%s\" at %s%s; seen from starts: %s; goals: %s\n", l.id.c_str(), l.label.c_str(),
                  point(l.at).c_str(), facing.c_str(), list(starts).c_str(), list(goals).c_str());
    }
    std::size_t walls = env.boundary.size();
    for (const auto& o : env.obstacles) walls += o.polygon.size();
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const auto& p : env.boundary) x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
    std::printf("walls: %s (boundary %s, %.1f x %.1f m; %s)\n", plural(walls, "segment", "segments").c_str(),
                plural(env.boundary.size(), "segment", "segments").c_str(), x1 - x0, y1 - y0,
                plural(env.obstacles.size(), "obstacle", "obstacles").c_str());
    for (const auto& o : env.obstacles)
      std::printf("  %s: %s\n", o.id.c_str(), plural(o.polygon.size(), "corner", "corners").c_str());
    exit_code = 0;
  });
}

}  // namespace deixis::app
