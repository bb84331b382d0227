#pragma once
// world::Environment -> environments/NAME.yaml text (docs/environment-format.md),
// which check_environment_text reads back to the same environment.
#include <string>
#include <vector>

#include "deixis/world/environment.hpp"

namespace deixis::load {

// `header` lines become the file's leading `# ` comment (its first line should
// say what generated the file). Coordinates are written rounded to 1e-9 m, so
// equal coordinates stay equal; angles in degrees.
std::string environment_yaml(const world::Environment& env, const std::vector<std::string>& header = {});

}  // namespace deixis::load
