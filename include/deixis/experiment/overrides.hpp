#pragma once
// Dotted parameter paths shared by --param, experiment files and sweeps:
//   robot.<path>                     a robot profile parameter (robot::params())
//   primitives.<primitive>.<key>     a primitive catalog parameter
#include <string>
#include <vector>

#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"

namespace deixis::experiment {

// Throws std::invalid_argument with a clear message for an unknown path or a bad value.
void apply_override(robot::RobotProfile& r, primitives::Catalog& c, const std::string& path, double value);
// Empty when the path is known; otherwise why not.
std::string check_override_path(const primitives::Catalog& c, const std::string& path);
// "KEY=VALUE" -> (KEY, VALUE); throws std::invalid_argument.
std::pair<std::string, double> parse_assignment(const std::string& text);
// Every known path (for help and suggestions).
std::vector<std::string> known_paths(const primitives::Catalog& c);

}  // namespace deixis::experiment
