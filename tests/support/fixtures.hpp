#pragma once
// YAML fixtures (bundled catalog files and tests/data/) as engine values, for
// the suites of modules below load, which do not link it: the loader runs
// behind this face, so such a suite still sees only its own module's headers.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::test {

// path: relative to the checkout, or absolute. Invalid files throw as the loader does.
world::Environment environment(const std::string& path);
robot::RobotProfile robot_profile(const std::string& path = "catalog/robots/crisman1993.yaml");
primitives::Catalog primitive_catalog(const std::string& path = "catalog/primitives.yaml");

// Dotted-path overrides (robot.max_speed, primitives.approach.stop_distance, ...)
// applied as an experiment's `params` are (docs/experiments.md).
using Overrides = std::vector<std::pair<std::string, double>>;
void apply_overrides(robot::RobotProfile& robot, primitives::Catalog& catalog, const Overrides& overrides);

// `env` as the environment file the writer makes (header: its comment lines).
std::string environment_text(const world::Environment& env, const std::vector<std::string>& header = {});
// That text read back as `deixis validate` reads a file named `name`: the
// environment, or nullopt with every problem, one per line, in *problems.
std::optional<world::Environment> read_environment_text(const std::string& text, const std::string& name,
                                                        std::string* problems);

}  // namespace deixis::test
