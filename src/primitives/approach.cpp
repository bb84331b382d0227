// approach(L): pursue the landmark until within the stop distance (the paper's primitive).
#include "builtin.hpp"

namespace deixis::primitives {

std::string_view Approach::name() const { return "approach"; }
std::string_view Approach::description() const { return "approach the landmark"; }
std::vector<std::string> Approach::keys() const { return {"stop_distance_m", "timeout_s"}; }

Guidance Approach::guide(const Params& p, const Percept& in, Memory&) const {
  Guidance g;
  g.goal_bearing = in.target.bearing;
  g.target_range = in.target.range;
  g.stop_range = in.target.range - p.stop_distance;
  // Stop only on a range the cameras agree on over several converged frames
  // (one frame of a still-turning pair can triangulate to 0.02 m).
  g.done = in.target.range_confirmed && in.target.confirmed_range <= p.stop_distance + 0.05;
  return g;
}

}  // namespace deixis::primitives
