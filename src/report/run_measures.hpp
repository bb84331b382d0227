#pragma once
// The measures of one run beyond success, as Habitat defines them (Anderson
// et al. 2018; Datta et al. 2020): SPL = S * l / max(p, l) and SoftSPL =
// (1 - d_T / d_0) * l / max(p, l), clipped to [0, 1], where l is the reference
// (shortest) path, p the path driven, d_T the distance to the goal at the end
// and d_0 at the start. d_T and d_0 are straight-line distances to the goal
// centre here: the store keeps where a run ended, not a geodesic distance.
#include <limits>
#include <string_view>

#include "deixis/store/records.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::report {

struct RunMeasures {
  bool executed = false;  // the plan ran (not a stand-in row of a pair without a plan, an error or a crash)
  double spl = std::numeric_limits<double>::quiet_NaN();
  double soft_spl = std::numeric_limits<double>::quiet_NaN();
  double goal_distance_m = std::numeric_limits<double>::quiet_NaN();  // d_T; NaN when not executed
};

// An outcome of the simulator (the plan ran), not a plan status, error or crash.
bool executed_outcome(std::string_view outcome);

// `env` may be null (no stored environment file: no SoftSPL, no distance).
// Rows that never executed: SPL and SoftSPL 0 (they count as failures in
// the means over all episodes), no distance.
RunMeasures run_measures(const store::EpisodeRow& e, const store::TaskKey& key, double reference_m,
                         const world::Environment* env);

}  // namespace deixis::report
