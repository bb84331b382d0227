#include "deixis/robot/joint.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::robot {

namespace {
// decay = exp(-rate dt) and knee = max_velocity / rate (below this error the
// first-order response is unclipped), passed in so a fixed-step caller
// computes them once.
void advance(JointState& s, const Joint& j, JointModel model, double desired, double dt, double decay, double knee) {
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
}  // namespace

void step_joint(JointState& s, const Joint& j, JointModel model, double desired, double dt) {
  advance(s, j, model, desired, dt, std::exp(-j.rate * dt), j.max_velocity / j.rate);
}

JointStepper::JointStepper(const Joint& j, JointModel model, double dt)
    : j_(&j), model_(model), dt_(dt), decay_(std::exp(-j.rate * dt)), knee_(j.max_velocity / j.rate) {}

void JointStepper::step(JointState& s, double desired) const { advance(s, *j_, model_, desired, dt_, decay_, knee_); }

}  // namespace deixis::robot
