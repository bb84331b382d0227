#include "deixis/world/environment.hpp"

#include <algorithm>
#include <cmath>

#include "deixis/common/angles.hpp"

namespace deixis::world {

namespace {
template <class T>
const T* find_by_id(const std::vector<T>& v, const std::string& id) {
  for (const auto& x : v)
    if (x.id == id) return &x;
  return nullptr;
}
}  // namespace

const Landmark* Environment::find_landmark(const std::string& id) const { return find_by_id(landmarks, id); }
const Start* Environment::find_start(const std::string& id) const { return find_by_id(starts, id); }
const Goal* Environment::find_goal(const std::string& id) const { return find_by_id(goals, id); }

size_t Environment::wall_count() const {
  size_t n = boundary.size();
  for (const auto& o : obstacles) n += o.polygon.size();
  return n;
}

Vec2 landmark_position(const Landmark& l, double t) {
  const auto& m = l.motion;
  switch (m.kind) {
    case LandmarkMotion::Kind::none:
      return l.at;
    case LandmarkMotion::Kind::polyline: {
      double s = std::max(0.0, t) * m.speed;
      Vec2 p = l.at;
      for (const auto& q : m.path) {
        const double d = (q - p).norm();
        if (s <= d && d > 0) return p + (q - p) * (s / d);
        s -= d;
        p = q;
      }
      return p;
    }
    case LandmarkMotion::Kind::spiral: {
      const double u = m.duration > 0 ? std::clamp(t / m.duration, 0.0, 1.0) : 1.0;
      const Vec2 r0 = l.at - m.center, r1 = m.end - m.center;
      const double a0 = std::atan2(r0.y(), r0.x());
      double sweep = wrap_pi(std::atan2(r1.y(), r1.x()) - a0);
      if (m.clockwise && sweep > 0) sweep -= 2 * kPi;
      if (!m.clockwise && sweep < 0) sweep += 2 * kPi;
      const double a = a0 + u * sweep;
      const double r = r0.norm() + u * (r1.norm() - r0.norm());
      return m.center + r * Vec2(std::cos(a), std::sin(a));
    }
  }
  return l.at;
}

}  // namespace deixis::world
