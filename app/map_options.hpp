#pragma once
// Options shared by `deixis import` and `deixis landmarks`: automatic
// landmarks, sampled starts and goals, the robot that must fit, and writing
// the result after checking it the way `deixis validate` will.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "deixis/mapimport/landmarks.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::app {

struct MapOptions {
  std::string out;
  std::string landmarks = "auto";  // auto or none
  mapimport::LandmarkOptions lm;
  int starts = -1, goals = -1, pairs = -1;  // -1: not given
  std::uint64_t seed = 1;
  double clearance_m = 0.4;
  double goal_radius_m = 0.75;
  double robot_radius_m = 0.25;  // crisman1993
};

void add_map_options(CLI::App* cmd, MapOptions& o, bool pairs_option);

// Adds landmarks (unless `none`), samples starts and goals where `sample` is
// true, drops those without room for the robot, checks the text by reading it
// back, and writes it (InputError, nothing written, when it would not validate).
void finish_and_write(world::Environment env, std::vector<std::string> header, const MapOptions& o, bool sample,
                      int default_pairs);

}  // namespace deixis::app
