#pragma once
// Joint dynamics: a piecewise-constant desired angle tracked with the paper's
// first-order response theta_d + (theta_0 - theta_d) exp(-rate t), or a
// critically damped second-order response; velocity and range limited.
#include <algorithm>
#include <cmath>

#include "deixis/robot/profile.hpp"

namespace deixis::robot {

struct JointState {
  double angle = 0;     // rad
  double velocity = 0;  // rad/s
};

namespace detail {
// decay = exp(-rate dt) and knee = max_velocity / rate (below this error the
// first-order response is unclipped), passed in so a fixed-step caller
// computes them once.
inline void advance(JointState& s, const Joint& j, JointModel model, double desired, double dt, double decay, double knee) {
  desired = std::clamp(desired, j.min, j.max);
  const double vmax = j.max_velocity;
  if (model == JointModel::first_order) {
    double e = s.angle - desired;  // error, decays toward 0
    const double sign = e > 0 ? 1.0 : -1.0;
    double ae = std::abs(e);
    double t = dt;
    if (ae > knee) {
      const double t_lin = (ae - knee) / vmax;
      if (t <= t_lin) {
        ae -= vmax * t;
        t = 0;
      } else {
        ae = knee;
        t -= t_lin;
      }
    }
    if (t == dt) ae *= decay;
    else if (t > 0) ae *= std::exp(-j.rate * t);
    const double old = s.angle;
    s.angle = std::clamp(desired + sign * ae, j.min, j.max);
    s.velocity = dt > 0 ? (s.angle - old) / dt : 0;
    return;
  }
  // Critically damped: x'' = -2w x' - w^2 (x - xd), integrated exactly over dt
  // for the unclipped case, then the velocity limit applied.
  const double w = j.rate;
  const double x0 = s.angle - desired, v0 = s.velocity;
  const double ex = decay;
  const double c = v0 + w * x0;
  double x = (x0 + c * dt) * ex;
  double v = (v0 - w * c * dt) * ex;
  if (std::abs(v) > vmax) {
    v = std::copysign(vmax, v);
    // Limit the displacement to what the clipped velocity allows.
    const double dx = x - x0;
    if (std::abs(dx) > vmax * dt) x = x0 + std::copysign(vmax * dt, dx);
  }
  s.angle = desired + x;
  if (s.angle < j.min || s.angle > j.max) {
    s.angle = std::clamp(s.angle, j.min, j.max);
    v = 0;
  }
  s.velocity = v;
}
}  // namespace detail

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
  // Inline: the simulator calls it four times per sub-step.
  void step(JointState& s, double desired) const { detail::advance(s, *j_, model_, desired, dt_, decay_, knee_); }

 private:
  const Joint* j_;
  JointModel model_;
  double dt_, decay_, knee_;  // s; exp(-rate dt); max_velocity / rate (rad)
};

}  // namespace deixis::robot
