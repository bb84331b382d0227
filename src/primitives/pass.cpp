// pass_left(L) / pass_right(L): go by the landmark keeping it on the robot's
// left / right at a lateral clearance; end once it is behind the robot.
#include <algorithm>
#include <cmath>

#include "deixis/common/angles.hpp"
#include "builtin.hpp"

namespace deixis::primitives {

std::string_view Pass::name() const { return left_ ? "pass_left" : "pass_right"; }
std::string_view Pass::description() const {
  return left_ ? "pass keeping the landmark on the left" : "pass keeping the landmark on the right";
}
std::vector<std::string> Pass::keys() const { return {"clearance_m", "timeout_s"}; }

Guidance Pass::guide(const Params& p, const Percept& in, Memory& mem) const {
  Guidance g;
  const double side = left_ ? 1.0 : -1.0;  // landmark on the left: its bearing is positive
  const double b = in.target.bearing, r = std::max(in.target.range, 1e-3);
  // Aim at the tangent point of a circle of radius `clearance` about the landmark.
  const double off = r > p.clearance ? std::asin(p.clearance / r) : kPi / 2;
  g.goal_bearing = wrap_pi(b - side * off);
  g.target_range = 1e9;  // the landmark is not a destination: walls near it still block
  // Behind: more than 90 degrees to the chosen side. Then drive on briefly and stop.
  if (mem.phase == 0 && side * b > kPi / 2) {
    mem.phase = 1;
    mem.mark = in.travelled;
  }
  if (mem.phase == 1) {
    g.goal_bearing = 0;
    g.stop_range = std::max(0.0, 0.5 - (in.travelled - mem.mark));
    g.done = g.stop_range <= 0.05;
  }
  return g;
}

}  // namespace deixis::primitives
