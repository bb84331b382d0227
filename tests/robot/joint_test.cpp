// Joint dynamics against the closed forms of the paper's response (section 4.4.3).
#include <gtest/gtest.h>

#include <cmath>

#include "deixis/common/error.hpp"
#include "deixis/common/angles.hpp"
#include "deixis/robot/joint.hpp"
#include "deixis/robot/profile.hpp"

namespace deixis::robot {
namespace {

Joint joint(double rate, double vmax_deg, double min_deg = -1e6, double max_deg = 1e6) {
  return {rate, deg2rad(vmax_deg), deg2rad(min_deg), deg2rad(max_deg)};
}

// Steps a joint from theta0 toward desired for total time T in n equal steps.
double run(const Joint& j, JointModel m, double theta0, double desired, double T, int n, JointState* out = nullptr) {
  JointState s{theta0, 0};
  for (int i = 0; i < n; ++i) step_joint(s, j, m, desired, T / n);
  if (out) *out = s;
  return s.angle;
}

TEST(JointFirstOrder, StepResponseMatchesClosedForm) {
  // Velocity limit far away: the pure exponential theta_d + (theta_0 - theta_d) exp(-rate t).
  const Joint j = joint(10.0, 1e6);
  const double th0 = deg2rad(-40), thd = deg2rad(25);
  for (double t : {0.01, 0.05, 0.1, 0.23, 0.5, 1.0}) {
    const double expect = thd + (th0 - thd) * std::exp(-10.0 * t);
    EXPECT_NEAR(run(j, JointModel::first_order, th0, thd, t, 1), expect, 1e-12) << "t=" << t;
  }
}

TEST(JointFirstOrder, SubstepInvariant) {
  // Several dt: one control period of 0.1 s in 1, 2, 10, 100 and 1000 sub-steps.
  for (const Joint& j : {joint(50, 1e6), joint(10, 60), joint(5, 30), joint(50, 90)}) {
    for (double target_deg : {1.0, 20.0, -90.0}) {
      const double one = run(j, JointModel::first_order, 0, deg2rad(target_deg), 0.1, 1);
      for (int n : {2, 10, 100, 1000})
        EXPECT_NEAR(run(j, JointModel::first_order, 0, deg2rad(target_deg), 0.1, n), one, 1e-12)
            << "rate " << j.rate << " target " << target_deg << " n " << n;
    }
  }
}

TEST(JointFirstOrder, VelocityClippedIsLinearThenExponential) {
  // Cameras: rate 50, 90 deg/s. The unclipped velocity rate*|error| exceeds
  // the limit while |error| > 90/50 = 1.8 deg: a ramp at 90 deg/s, then the
  // exponential from the knee.
  const Joint j = joint(50, 90);
  const double target = deg2rad(60), knee = deg2rad(1.8), vmax = deg2rad(90);
  const double t_lin = (target - knee) / vmax;  // 0.6467 s
  for (double t : {0.05, 0.1, 0.3, 0.6}) {
    JointState s;
    const double a = run(j, JointModel::first_order, 0, target, t, 7, &s);
    EXPECT_NEAR(a, vmax * t, 1e-12) << "t=" << t;
    EXPECT_NEAR(s.velocity, vmax, 1e-9);  // at the limit throughout
  }
  for (double dt_after : {0.0, 0.01, 0.02, 0.1}) {
    const double t = t_lin + dt_after;
    const double expect = target - knee * std::exp(-50.0 * dt_after);
    for (int n : {1, 3, 50}) EXPECT_NEAR(run(j, JointModel::first_order, 0, target, t, n), expect, 1e-12);
  }
  // Never faster than the limit, whatever the step.
  JointState s;
  for (int i = 0; i < 100; ++i) {
    const double before = s.angle;
    step_joint(s, j, JointModel::first_order, target, 0.013);
    EXPECT_LE(std::abs(s.angle - before), vmax * 0.013 + 1e-15);
  }
}

TEST(JointFirstOrder, RangeClipped) {
  // Head pan: range +-150 deg. A desired angle beyond it ends at the limit, and the joint never passes it.
  const Joint j = joint(10, 60, -150, 150);
  JointState s{deg2rad(140), 0};
  for (int i = 0; i < 100; ++i) {
    step_joint(s, j, JointModel::first_order, deg2rad(400), 0.1);
    EXPECT_LE(s.angle, deg2rad(150) + 1e-15);
  }
  EXPECT_NEAR(s.angle, deg2rad(150), 1e-9);
  // Started outside the range (a profile edited mid-run): pulled back inside at once.
  JointState out{deg2rad(-170), 0};
  step_joint(out, j, JointModel::first_order, 0, 0.01);
  EXPECT_GE(out.angle, deg2rad(-150) - 1e-15);
}

TEST(JointFirstOrder, ReachesTargetExactlyAndStays) {
  const Joint j = joint(5, 30);
  JointState s{0, 0};
  for (int i = 0; i < 200; ++i) step_joint(s, j, JointModel::first_order, 0.3, 0.1);
  EXPECT_NEAR(s.angle, 0.3, 1e-12);
  step_joint(s, j, JointModel::first_order, 0.3, 0.1);
  EXPECT_NEAR(s.velocity, 0, 1e-9);
}

TEST(JointCriticallyDamped, UnclippedMatchesClosedForm) {
  // x'' = -2w x' - w^2 x from rest: x(t) = x0 (1 + w t) exp(-w t).
  const Joint j = joint(10, 1e6);
  const double x0 = deg2rad(-30);
  for (double t : {0.05, 0.1, 0.3, 1.0})
    for (int n : {1, 4, 100}) {
      const double expect = x0 * (1 + 10 * t) * std::exp(-10 * t);
      EXPECT_NEAR(run(j, JointModel::critically_damped, x0, 0, t, n), expect, 1e-12) << "t=" << t << " n=" << n;
    }
}

TEST(JointCriticallyDamped, NoOvershootMonotone) {
  // From rest, with and without the velocity limit, and for several step sizes:
  // the angle approaches the target monotonically and never passes it.
  for (const Joint& j : {joint(10, 1e6), joint(50, 90), joint(5, 30), joint(10, 60)})
    for (double dt : {0.001, 0.0037, 0.01, 0.0137, 0.1})
      for (double target_deg : {0.5, 1.9, 3.0, 7.0, 45.0, 120.0}) {
      JointState s{0, 0};
      const double target = deg2rad(target_deg);
      double prev = 0;
      for (int i = 0; i < static_cast<int>(5.0 / dt); ++i) {
        step_joint(s, j, JointModel::critically_damped, target, dt);
        ASSERT_LE(s.angle, target + 1e-12) << "rate " << j.rate << " dt " << dt << " target " << target_deg << " i " << i;
        ASSERT_GE(s.angle, prev - 1e-12) << "rate " << j.rate << " dt " << dt << " target " << target_deg << " i " << i;
        EXPECT_LE(std::abs(s.velocity), j.max_velocity + 1e-12);
        prev = s.angle;
      }
      EXPECT_NEAR(s.angle, target, deg2rad(0.5)) << "rate " << j.rate << " dt " << dt;
      }
}

TEST(JointCriticallyDamped, VelocityClippedRampAtLimit) {
  // A large step: the response ramps at the velocity limit, independent of the step size.
  const Joint j = joint(50, 90);
  const double vmax = deg2rad(90);
  for (int n : {10, 100, 1000}) {
    JointState s;
    const double a = run(j, JointModel::critically_damped, 0, deg2rad(90), 0.5, n, &s);
    EXPECT_NEAR(a, vmax * 0.5, deg2rad(0.5)) << n;
    EXPECT_NEAR(s.velocity, vmax, 1e-9) << n;
  }
}

TEST(JointProfile, PaperValues) {
  const RobotProfile p = crisman1993();
  EXPECT_DOUBLE_EQ(p.camera_left.rate, 50);
  EXPECT_DOUBLE_EQ(p.camera_right.rate, 50);
  EXPECT_DOUBLE_EQ(p.head_pan.rate, 10);
  EXPECT_DOUBLE_EQ(p.base.rate, 5);
  EXPECT_NEAR(rad2deg(p.camera_left.max_velocity), 90, 1e-12);
  EXPECT_NEAR(rad2deg(p.head_pan.max_velocity), 60, 1e-12);
  EXPECT_NEAR(rad2deg(p.base.max_velocity), 30, 1e-12);
  EXPECT_DOUBLE_EQ(p.control_period, 0.1);
  EXPECT_DOUBLE_EQ(p.max_speed, 3.0);
}

TEST(JointProfile, SetParamByPath) {
  RobotProfile p = crisman1993();
  set_param(p, "joints.head_pan.rate", 5);
  EXPECT_DOUBLE_EQ(p.head_pan.rate, 5);
  set_param(p, "joints.base.max_velocity_deg", 45);
  EXPECT_NEAR(p.base.max_velocity, deg2rad(45), 1e-15);
  EXPECT_NEAR(get_param(p, "joints.base.max_velocity_deg"), 45, 1e-12);
  EXPECT_THROW(set_param(p, "joints.neck.rate", 1), deixis::Error);
  EXPECT_THROW(set_param(p, "joints.head_pan.rate", -1), deixis::Error);
  EXPECT_THROW(set_param(p, "sonar.count", 2.5), deixis::Error);
}

}  // namespace
}  // namespace deixis::robot
