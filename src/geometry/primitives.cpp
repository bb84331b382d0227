#include "deixis/geometry/primitives.hpp"

namespace deixis::geo {
namespace {
int orient_sign(double ax, double ay, double bx, double by, double cx, double cy) {
  const double v = cross(bx - ax, by - ay, cx - ax, cy - ay);
  return (v > 0) - (v < 0);
}
bool on_segment(double ax, double ay, double bx, double by, double px, double py) {
  return std::min(ax, bx) <= px && px <= std::max(ax, bx) && std::min(ay, by) <= py && py <= std::max(ay, by);
}
}  // namespace

bool segments_intersect(const Segment& p, const Segment& q) {
  const int o1 = orient_sign(p.ax, p.ay, p.bx, p.by, q.ax, q.ay);
  const int o2 = orient_sign(p.ax, p.ay, p.bx, p.by, q.bx, q.by);
  const int o3 = orient_sign(q.ax, q.ay, q.bx, q.by, p.ax, p.ay);
  const int o4 = orient_sign(q.ax, q.ay, q.bx, q.by, p.bx, p.by);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(p.ax, p.ay, p.bx, p.by, q.ax, q.ay)) return true;
  if (o2 == 0 && on_segment(p.ax, p.ay, p.bx, p.by, q.bx, q.by)) return true;
  if (o3 == 0 && on_segment(q.ax, q.ay, q.bx, q.by, p.ax, p.ay)) return true;
  if (o4 == 0 && on_segment(q.ax, q.ay, q.bx, q.by, p.bx, p.by)) return true;
  return false;
}

double dist2_segment_segment(const Segment& p, const Segment& q) {
  if (segments_intersect(p, q)) return 0.0;
  return std::min({dist2_point_segment(p.ax, p.ay, q), dist2_point_segment(p.bx, p.by, q),
                   dist2_point_segment(q.ax, q.ay, p), dist2_point_segment(q.bx, q.by, p)});
}

}  // namespace deixis::geo
