#pragma once
// Landmarks, starts and goals for environments that have none (docs/import.md):
// where a person would put or find a trackable target.
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/world/environment.hpp"

namespace deixis::mapimport {

struct LandmarkOptions {
  bool corners = true, doors = true, signs = true;
  double door_min_m = 0.8, door_max_m = 1.3;  // a gap of door width between two wall corners
  double sign_spacing_m = 5.0;                // one sign per this much straight wall (walls shorter get none)
  double min_separation_m = 0.5;              // a sign or corner this close to a landmark already placed is skipped
};

// Door jambs first (both corners of each door-width gap, `jamb_<n>a` / `jamb_<n>b`),
// then signs along long walls (`sign_<n>`), then the other convex corners of the walls
// (`corner_<n>`); each faces away from the wall into free space. Deterministic.
std::vector<world::Landmark> auto_landmarks(const world::Environment& env, const LandmarkOptions& opt = {});

struct SampleOptions {
  int starts = 0, goals = 0;    // how many to sample (only when the environment has none)
  std::uint64_t seed = 1;
  double clearance_m = 0.4;     // from every wall
  double goal_radius_m = 0.75;
  int max_tries = 20000;        // per point
};
// Appends sampled starts `s<n>` (heading 0) and goals `g<n>`, uniform over the
// free space, from the project's RNG. Returns notes for the header comment.
std::vector<std::string> sample_starts_goals(world::Environment& env, const SampleOptions& opt);

// Drops starts and goals without room for a robot of this radius (m); a note for each.
std::vector<std::string> drop_unfit(world::Environment& env, double robot_radius_m);

}  // namespace deixis::mapimport
