#pragma once
// The mediator of the paper's section 4.3: steer at the goal direction when
// the sonar says it is clear, otherwise at the clear direction closest to it
// in steering-step (30 degree) increments; speed falls as the nearest
// obstacle gets closer, is clipped to the maximum, and falls to zero at the
// primitive's stop distance.
#include "deixis/robot/profile.hpp"
#include "deixis/sensors/sonar.hpp"

namespace deixis::control {

struct MediatorInput {
  double goal_bearing = 0;   // rad, relative to the base heading: where the primitive wants to go
  double target_range = 1e9; // m: obstacles beyond the target do not block (a sign on a wall)
  double stop_range = 0;     // m, remaining distance the primitive may still drive (speed -> 0 there)
  double speed_cap = 1e9;    // m/s, the primitive's own limit
  int prefer_side = 0;       // +1 / -1: which way to try first on a tie (hysteresis), 0 none
  double speed = 0;          // m/s, current forward speed (faster: look further ahead)
};

struct MediatorOutput {
  double steer = 0;     // rad, relative to the base heading
  double speed = 0;     // m/s, desired forward speed
  int step = 0;         // chosen k in goal_bearing + k * steering_step
  bool blocked = false; // no clear direction at all
};

MediatorOutput mediate(const robot::RobotProfile& p, const sensors::SonarRing& ring, const sensors::SonarScan& scan,
                       const MediatorInput& in);

// m: a range beyond which no reading changes mediate()'s output, for inputs
// with in.speed <= speed_limit (m/s), unless that output is `blocked` (the
// boxed-in turn takes the most open direction, which reads every range).
// Two scans that agree on every reading nearer than it (and read at least it
// elsewhere) give the same output. Infinity when the profile admits no such
// range.
double sonar_range_needed(const robot::RobotProfile& p, double speed_limit);

}  // namespace deixis::control
