#include "run_measures.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::report {

bool executed_outcome(std::string_view o) {
  return o == "reached" || o == "missed_goal" || o == "collision" || o == "target_lost" || o == "stuck" ||
         o == "timeout";
}

RunMeasures run_measures(const store::EpisodeRow& e, const store::TaskKey& key, double reference_m,
                         const world::Environment* env) {
  RunMeasures m;
  m.executed = executed_outcome(e.outcome);
  if (!m.executed) {
    m.spl = 0;
    if (env) m.soft_spl = 0;  // without the environment SoftSPL is undefined for every row
    return m;
  }
  const double l = e.reference_length_m >= 0 ? e.reference_length_m : reference_m;
  const double p = e.path_length_m;
  const double eff = l > 0 && std::isfinite(p) ? l / std::max(p, l) : std::numeric_limits<double>::quiet_NaN();
  m.spl = std::isfinite(e.spl) ? e.spl : (std::isfinite(eff) ? (e.success ? eff : 0.0) : m.spl);
  // d_T and d_0 as Habitat has them, geodesic: the store's distance to the goal
  // at the end (shortest path for the robot's disc) and the reference length.
  // Straight lines stand in where those are missing (older files, no environment).
  const auto* g = env ? env->find_goal(key.goal) : nullptr;
  const auto* s = env ? env->find_start(key.start) : nullptr;
  if (std::isfinite(e.goal_distance_m)) m.goal_distance_m = e.goal_distance_m;
  else if (g) m.goal_distance_m = std::hypot(e.final_x - g->at.x(), e.final_y - g->at.y());
  else return m;
  double d0 = l;
  if (!(d0 > 0) && g && s) d0 = std::hypot(s->at.x() - g->at.x(), s->at.y() - g->at.y());
  if (d0 > 0 && std::isfinite(eff)) m.soft_spl = std::clamp((1.0 - m.goal_distance_m / d0) * eff, 0.0, 1.0);
  return m;
}

}  // namespace deixis::report
