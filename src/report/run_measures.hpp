#pragma once
// The measures of one run beyond success, as Habitat defines them (Anderson
// et al. 2018; Datta et al. 2020): SPL = S * l / max(p, l) and SoftSPL =
// (1 - d_T / d_0) * l / max(p, l), clipped to [0, 1], where l is the reference
// (shortest) path, p the path driven, d_T the distance to the goal at the end
// and d_0 at the start, both geodesic: the store's goal_distance_m (shortest
// path for the robot's disc from where the run ended) and the reference
// length; straight lines to the goal centre only where those are missing.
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

// `env` may be null: then only the stored distances are used.
// Rows that never executed: SPL and SoftSPL 0 (they count as failures in
// the means over all episodes), no distance.
RunMeasures run_measures(const store::EpisodeRow& e, const store::TaskKey& key, double reference_m,
                         const world::Environment* env);

}  // namespace deixis::report
