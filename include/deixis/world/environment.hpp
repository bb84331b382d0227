#pragma once
// An environment of the catalog as plain data (what environments/NAME.yaml holds).
// Units: metres, radians (files use degrees; the loader converts).
#include <optional>
#include <string>
#include <vector>

#include "deixis/geometry/types.hpp"

namespace deixis::world {

using geo::Ring;
using geo::Vec2;

struct Obstacle {
  std::string id;
  Ring polygon;  // solid, inside the boundary
  bool occludes = true;  // false: lower than the cameras (a coffee table, a rock): blocks the robot, not the view
};

// Scripted landmark motion (the paper's moving target). Time t in seconds from episode start.
struct LandmarkMotion {
  enum class Kind { none, polyline, spiral };
  Kind kind = Kind::none;
  // polyline: from the landmark's `at` through `path` at constant `speed`.
  std::vector<Vec2> path;
  double speed = 0;  // m/s
  // spiral: a circle about `center` whose radius changes linearly, from `at` to
  // `end` over `duration`, turning clockwise or counter-clockwise.
  Vec2 center{0, 0};
  Vec2 end{0, 0};
  double duration = 0;  // s
  bool clockwise = true;
};

struct Landmark {
  std::string id;
  std::string label;              // free text for reports
  Vec2 at{0, 0};                  // m, position at t = 0
  std::optional<double> facing;   // rad, direction it faces; seen only from that half-plane
  LandmarkMotion motion;
};

struct Start {
  std::string id;
  Vec2 at{0, 0};
  double heading = 0;  // rad, CCW from +x
};

struct Goal {
  std::string id;
  Vec2 at{0, 0};
  double radius = 0.5;  // m: reached when the robot stops within this distance
};

struct Environment {
  std::string name;
  std::string description;
  Ring boundary;  // outer walls; free space inside
  std::vector<Obstacle> obstacles;
  std::vector<Landmark> landmarks;
  std::vector<Start> starts;
  std::vector<Goal> goals;
  std::string source_file;  // where it was loaded from ("" if built in code)
  std::string file_hash;    // hex hash of the file's bytes

  const Landmark* find_landmark(const std::string& id) const;
  const Start* find_start(const std::string& id) const;
  const Goal* find_goal(const std::string& id) const;
  size_t wall_count() const;
};

// Landmark position at time t (s), following its scripted motion.
Vec2 landmark_position(const Landmark& l, double t);

}  // namespace deixis::world
