#include "deixis/robot/joint.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::robot {


void step_joint(JointState& s, const Joint& j, JointModel model, double desired, double dt) {
  detail::advance(s, j, model, desired, dt, std::exp(-j.rate * dt), j.max_velocity / j.rate);
}

JointStepper::JointStepper(const Joint& j, JointModel model, double dt)
    : j_(&j), model_(model), dt_(dt), decay_(std::exp(-j.rate * dt)), knee_(j.max_velocity / j.rate) {}


}  // namespace deixis::robot
