#pragma once
// Joint dynamics: a piecewise-constant desired angle tracked with the paper's
// first-order response theta_d + (theta_0 - theta_d) exp(-rate t), or a
// critically damped second-order response; velocity and range limited.
#include "robot/profile.hpp"

namespace deixis::robot {

struct JointState {
  double angle = 0;     // rad
  double velocity = 0;  // rad/s
};

// Advances one joint by dt toward `desired` (clipped to the joint's range).
// First order is integrated in closed form: linear at the velocity limit
// while rate*|error| exceeds it, exponential after, so the step size does not
// change the answer.
void step_joint(JointState& s, const Joint& j, JointModel model, double desired, double dt);

}  // namespace deixis::robot
