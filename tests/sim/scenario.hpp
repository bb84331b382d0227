#pragma once
// Shared by the sim tests: a bundled (or fixture) environment with the bundled
// robot profile and primitive catalog, loaded from their files, and the motion
// measures of docs/stability.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "deixis/common/angles.hpp"
#include "deixis/common/series.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/sim/episode.hpp"
#include "support/test_paths.hpp"

namespace deixis::simtest {

using Overrides = std::vector<std::pair<std::string, double>>;

struct Scenario {
  std::unique_ptr<world::World> world;
  robot::RobotProfile robot;
  primitives::Catalog catalog;
  std::unique_ptr<sim::Simulator> sim;

  // env: a path relative to the checkout, e.g. "environments/crisman1993_open_field.yaml".
  explicit Scenario(const std::string& env, const Overrides& overrides = {})
      : world(std::make_unique<world::World>(load::load_environment(test::source_path(env)))),
        robot(load::load_robot(test::source_path("catalog/robots/crisman1993.yaml"))),
        catalog(load::load_primitive_catalog(test::source_path("catalog/primitives.yaml"))) {
    for (const auto& [k, v] : overrides) experiment::apply_override(robot, catalog, k, v);
    sim = std::make_unique<sim::Simulator>(*world, robot, catalog);
  }

  // One episode from `start` through `commands` ("approach:target,..."); goal "" = none.
  sim::EpisodeResult run(const std::string& start, const std::string& goal, const std::string& commands, bool noise,
                         std::uint64_t seed = 1, bool trace = true) const {
    const auto* s = world->env().find_start(start);
    EXPECT_NE(s, nullptr) << start;
    const world::Goal* g = goal.empty() ? nullptr : world->env().find_goal(goal);
    if (!goal.empty()) {
      EXPECT_NE(g, nullptr) << goal;
    }
    std::string err;
    const auto cmds = sim::parse_commands(commands, &err);
    EXPECT_TRUE(cmds) << err;
    sim::Options o;
    o.noise = noise;
    o.seed = seed;
    o.trace = trace;
    return sim->run(sim::start_state(*s), *cmds, o, g);
  }
};

using deixis::reversals;  // common/series.hpp
using deixis::total_variation;

// Degrees, one value per control step.
inline std::vector<double> head_pan_deg(const std::vector<sim::TraceRow>& t) {
  std::vector<double> v;
  for (const auto& r : t) v.push_back(rad2deg(r.head_pan));
  return v;
}
inline std::vector<double> heading_deg(const std::vector<sim::TraceRow>& t) {
  std::vector<double> v;
  for (const auto& r : t) v.push_back(rad2deg(r.heading));
  return v;
}

struct Smoothness {
  int head_reversals = 0, heading_reversals = 0;
  double head_tv_deg = 0, heading_tv_deg = 0;
};
inline Smoothness smoothness(const std::vector<sim::TraceRow>& t, double band_deg = 0.5) {
  const auto h = head_pan_deg(t), b = heading_deg(t);
  return {reversals(h, band_deg), reversals(b, band_deg), total_variation(h), total_variation(b)};
}

}  // namespace deixis::simtest
