#pragma once
// Closed-form segment and point queries on plain doubles (no allocation, inlinable).
#include <algorithm>
#include <cmath>

#include "deixis/geometry/types.hpp"

namespace deixis::geo {

// Squared distance from point (px,py) to segment s.
inline double dist2_point_segment(double px, double py, const Segment& s) {
  const double dx = s.bx - s.ax, dy = s.by - s.ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - s.ax) * dx + (py - s.ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = s.ax + t * dx - px, qy = s.ay + t * dy - py;
  return qx * qx + qy * qy;
}

// True when segments p0p1 and q0q1 cross properly: each strictly separates the
// other's endpoints. Touching, grazing and collinear overlap do not count, so a
// sight line that grazes a corner or runs along a face stays clear.
inline bool segments_cross(double p0x, double p0y, double p1x, double p1y, const Segment& q) {
  const double rx = p1x - p0x, ry = p1y - p0y;
  const double d1 = cross(rx, ry, q.ax - p0x, q.ay - p0y);
  const double d2 = cross(rx, ry, q.bx - p0x, q.by - p0y);
  if ((d1 > 0) == (d2 > 0) || d1 == 0 || d2 == 0) return false;
  const double sx = q.bx - q.ax, sy = q.by - q.ay;
  const double d3 = cross(sx, sy, p0x - q.ax, p0y - q.ay);
  const double d4 = cross(sx, sy, p1x - q.ax, p1y - q.ay);
  return (d3 > 0) != (d4 > 0) && d3 != 0 && d4 != 0;
}

// Which sides a wall blocks a sight line p0p1 on: bit 1 when it crosses the
// line moved infinitesimally to its left, bit 2 to its right (symbolic
// perturbation; 3 = a proper crossing). A line is blocked when both sides are
// (by one wall or by two): grazing a corner or running along a face blocks
// one side only, while passing through a solid corner to corner, or through
// a zero-width gap between two walls, blocks both.
inline int sight_blocked_sides(double p0x, double p0y, double p1x, double p1y, const Segment& q) {
  const double rx = p1x - p0x, ry = p1y - p0y;
  const double d1 = cross(rx, ry, q.ax - p0x, q.ay - p0y);
  const double d2 = cross(rx, ry, q.bx - p0x, q.by - p0y);
  if ((d1 > 0 && d2 > 0) || (d1 < 0 && d2 < 0)) return 0;  // the wall is wholly on one side
  // Moving the line left turns a 0 into < 0, moving it right into > 0.
  const bool left = (d1 > 0) != (d2 > 0);
  const bool right = (d1 >= 0) != (d2 >= 0);
  if (!left && !right) return 0;  // collinear
  const double sx = q.bx - q.ax, sy = q.by - q.ay;
  const double d3 = cross(sx, sy, p0x - q.ax, p0y - q.ay);
  const double d4 = cross(sx, sy, p1x - q.ax, p1y - q.ay);
  // Moving the line left moves an end lying on the wall's line to this side of it.
  const double e = sx * rx + sy * ry;
  const int el = (e > 0) - (e < 0);
  const int s3 = (d3 > 0) - (d3 < 0), s4 = (d4 > 0) - (d4 < 0);
  int out = 0;
  if (left && (s3 ? s3 : el) * (s4 ? s4 : el) < 0) out |= 1;
  if (right && (s3 ? s3 : -el) * (s4 ? s4 : -el) < 0) out |= 2;
  return out;
}

// True when the closed segments touch or cross (any common point).
bool segments_intersect(const Segment& p, const Segment& q);

// Squared distance between two segments (0 when they intersect).
double dist2_segment_segment(const Segment& p, const Segment& q);

}  // namespace deixis::geo
