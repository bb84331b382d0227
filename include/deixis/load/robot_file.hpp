#pragma once
// catalog/robots/NAME.yaml -> robot::RobotProfile (format: docs/robot-format.md).
// Keys a file omits keep the crisman1993 values.
#include <optional>
#include <string>

#include "deixis/common/diagnostic.hpp"
#include "deixis/robot/profile.hpp"

namespace deixis::load {

struct RobotCheck {
  std::optional<robot::RobotProfile> robot;
  Diagnostics problems;
};

RobotCheck check_robot_file(const std::string& path);
RobotCheck check_robot_text(const std::string& text, const std::string& display_name);
robot::RobotProfile load_robot(const std::string& path);  // throws InputError

// A bare name means <catalog_dir>/robots/NAME.yaml; anything with a '/' or
// ending in .yaml is a path.
std::string robot_path(const std::string& name_or_path, const std::string& catalog_dir = "catalog");

}  // namespace deixis::load
