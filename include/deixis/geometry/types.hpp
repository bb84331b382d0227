#pragma once
// 2-D value types. Units: metres, radians. World frame: x right, y up, angles CCW from +x.
#include <Eigen/Core>
#include <vector>

namespace deixis::geo {

using Vec2 = Eigen::Vector2d;

// A wall segment as four plain doubles: the hot loops read these directly.
struct Segment {
  double ax = 0, ay = 0, bx = 0, by = 0;  // m
  Vec2 a() const { return {ax, ay}; }
  Vec2 b() const { return {bx, by}; }
};

// Simple polygon, vertices in order (either orientation), not closed (last != first).
using Ring = std::vector<Vec2>;

struct Box {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;  // m
  bool contains(double x, double y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace deixis::geo
