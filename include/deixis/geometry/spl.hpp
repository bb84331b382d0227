#pragma once
// Success weighted by (normalized inverse) path length, Anderson et al. 2018,
// "On Evaluation of Embodied Navigation Agents": SPL_i = S_i * l_i / max(p_i, l_i).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "deixis/common/error.hpp"

namespace deixis::geo {

// success: the episode reached its goal. reference_len (l, m): the shortest
// collision-free path length (geo::shortest_path). path_len (p, m): the length
// the robot actually drove.
//
// Contract:
// - not success: 0, whatever the lengths (an unreachable goal has l = +inf).
// - success: l and p must be finite and >= 0, else std::invalid_argument (a
//   success towards a goal the reference calls unreachable is a bug upstream).
// - p < l is fine (the robot may stop inside the goal radius, short of the
//   goal point): SPL = 1.
// - l == 0 (start at the goal): 1 if p == 0, else 0 (the formula's value;
//   0/0 is read as "nothing to do, nothing done").
inline double spl(bool success, double reference_len, double path_len) {
  if (!success) return 0.0;
  if (!std::isfinite(reference_len) || reference_len < 0 || !std::isfinite(path_len) || path_len < 0)
    throw contract_violation("spl: a successful episode needs finite lengths >= 0, got reference " +
                                std::to_string(reference_len) + " m, path " + std::to_string(path_len) + " m");
  if (reference_len == 0) return path_len == 0 ? 1.0 : 0.0;
  return reference_len / std::max(path_len, reference_len);
}

}  // namespace deixis::geo
