#pragma once
// The YAML half of a ROS map_server map (http://wiki.ros.org/map_server):
// image, resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh, mode.
#include <string>

#include "deixis/mapimport/import.hpp"

namespace deixis::load {

// Throws InputError with every problem, located (FILE:LINE:COL: $.key: message).
// The image path is resolved against the YAML's folder.
mapimport::RosMapSpec read_ros_map_yaml(const std::string& path);

// The YAML map_server reads for an image written with free 254 and blocked 0
// (trinary, negate 0, thresholds 0.65 and 0.196); `image` relative to the YAML's folder.
std::string ros_map_yaml_text(const std::string& image, double resolution_m, geo::Vec2 origin_m);

}  // namespace deixis::load
