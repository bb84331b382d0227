#pragma once
// Joint dynamics: a piecewise-constant desired angle tracked with the paper's
// first-order response theta_d + (theta_0 - theta_d) exp(-rate t), or a
// critically damped second-order response; velocity and range limited.
#include "deixis/robot/profile.hpp"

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

// The same at a fixed dt, with exp(-rate dt) computed once (the simulator's
// sub-steps): identical results, no exp and one division fewer per call.
class JointStepper {
 public:
  JointStepper(const Joint& j, JointModel model, double dt);
  void step(JointState& s, double desired) const;

 private:
  const Joint* j_;
  JointModel model_;
  double dt_, decay_, knee_;  // s; exp(-rate dt); max_velocity / rate (rad)
};

}  // namespace deixis::robot
