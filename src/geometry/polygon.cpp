#include "deixis/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deixis/geometry/primitives.hpp"

namespace deixis::geo {

double signed_area(const Ring& r) {
  double a = 0;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = r[i];
    const Vec2& q = r[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

Box bounding_box(const Ring& r) {
  Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& p : r) {
    b.xmin = std::min(b.xmin, p.x());
    b.ymin = std::min(b.ymin, p.y());
    b.xmax = std::max(b.xmax, p.x());
    b.ymax = std::max(b.ymax, p.y());
  }
  return b;
}

Box bounding_box(const std::vector<Segment>& segs) {
  Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& s : segs) {
    b.xmin = std::min({b.xmin, s.ax, s.bx});
    b.ymin = std::min({b.ymin, s.ay, s.by});
    b.xmax = std::max({b.xmax, s.ax, s.bx});
    b.ymax = std::max({b.ymax, s.ay, s.by});
  }
  return b;
}

bool point_in_ring(const Ring& r, double x, double y) {
  bool in = false;
  const size_t n = r.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = r[i].x(), yi = r[i].y(), xj = r[j].x(), yj = r[j].y();
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

double distance_to_boundary(const Ring& r, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    const Segment s{r[i].x(), r[i].y(), r[(i + 1) % n].x(), r[(i + 1) % n].y()};
    best = std::min(best, dist2_point_segment(x, y, s));
  }
  return std::sqrt(best);
}

void append_edges(const Ring& r, std::vector<Segment>& out) {
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i)
    out.push_back({r[i].x(), r[i].y(), r[(i + 1) % n].x(), r[(i + 1) % n].y()});
}

}  // namespace deixis::geo
