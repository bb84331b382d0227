// go_between(L1, L2): drive through the midpoint of two landmarks (a doorway's
// jambs) and stop `overshoot` past it. The head tracks the midpoint.
#include <algorithm>
#include <cmath>

#include "deixis/common/angles.hpp"
#include "builtin.hpp"

namespace deixis::primitives {

std::string_view GoBetween::name() const { return "go_between"; }
std::string_view GoBetween::description() const { return "go between the two landmarks"; }
std::vector<std::string> GoBetween::keys() const { return {"overshoot_m", "timeout_s"}; }

Guidance GoBetween::guide(const Params& p, const Percept& in, Memory& mem) const {
  Guidance g;
  g.goal_bearing = in.target.bearing;
  g.target_range = 1e9;  // the jambs are obstacles-adjacent: keep the full blocking rule
  g.stop_range = in.target.range + p.overshoot;
  // Through the gap once the midpoint is close or behind; then straight on.
  // "Close" needs a confirmed range, as approach's stop does.
  const bool close = in.target.range_confirmed && in.target.confirmed_range < 0.4;
  if (mem.phase == 0 && (close || std::abs(in.target.bearing) > kPi / 2)) {
    mem.phase = 1;
    mem.mark = in.travelled;
  }
  if (mem.phase == 1) {
    g.goal_bearing = 0;
    g.stop_range = std::max(0.0, p.overshoot - (in.travelled - mem.mark));
    g.done = g.stop_range <= 0.05;
  }
  return g;
}

}  // namespace deixis::primitives
