#pragma once
// The YAML half of a ROS map_server map (http://wiki.ros.org/map_server):
// image, resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh, mode.
#include <string>

#include "deixis/mapimport/import.hpp"

namespace deixis::load {

// Throws InputError with every problem, located (FILE:LINE:COL: $.key: message).
// The image path is resolved against the YAML's folder.
mapimport::RosMapSpec read_ros_map_yaml(const std::string& path);

}  // namespace deixis::load
