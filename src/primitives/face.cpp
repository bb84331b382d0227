// face(L): turn in place toward the landmark (an orientation constraint, the
// paper's future work).
#include <cmath>

#include "builtin.hpp"

namespace deixis::primitives {

std::string_view Face::name() const { return "face"; }
std::string_view Face::description() const { return "turn to face the landmark"; }
std::vector<std::string> Face::keys() const { return {"tolerance_deg", "timeout_s"}; }

Guidance Face::guide(const Params& p, const Percept& in, Memory&) const {
  Guidance g;
  g.goal_bearing = in.target.bearing;
  g.turn_in_place = true;
  g.stop_range = 0;
  g.done = std::abs(in.target.bearing) <= p.tolerance;
  return g;
}

}  // namespace deixis::primitives
