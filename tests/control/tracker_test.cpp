// The tracker (paper section 4.1): cameras centre the target, the head faces
// it (camera pans equal and opposite), range from vergence.
#include <gtest/gtest.h>

#include <cmath>

#include "deixis/common/angles.hpp"
#include "deixis/control/tracker.hpp"
#include "deixis/robot/joint.hpp"

namespace deixis::control {
namespace {

// Exact (unquantized) image offset of a target at (tx, ty) in the base frame
// for a camera on the head at lateral offset `side` * b/2.
sensors::ImageObservation exact_view(const robot::RobotProfile& p, const HeadAngles& h, double side, double cam,
                                     double tx, double ty) {
  const double cx = -std::sin(h.head) * side * p.stereo_baseline / 2, cy = std::cos(h.head) * side * p.stereo_baseline / 2;
  return {true, wrap_pi(std::atan2(ty - cy, tx - cx) - h.head - cam)};
}

TEST(Tracker, StraightAheadRangeAndEqualOppositePans) {
  const auto p = robot::crisman1993();
  for (double d : {0.8, 2.0, 5.0, 10.0}) {
    Tracker t;
    t.cue(0, p.tracking_range);
    const HeadAngles now{0, 0, 0};
    const auto l = exact_view(p, now, +1, 0, d, 0), r = exact_view(p, now, -1, 0, d, 0);
    const auto out = t.update(p, now, l, r, 0, p.control_period);
    EXPECT_NEAR(out.estimate.range, d, 1e-9 * d) << d;
    EXPECT_NEAR(out.estimate.bearing, 0, 1e-12);
    // The left camera (on the left) turns right, the right one left, by atan(b / 2d).
    const double v = std::atan(p.stereo_baseline / (2 * d));
    EXPECT_NEAR(out.desired.cam_left, -v, 1e-12) << d;
    EXPECT_NEAR(out.desired.cam_right, v, 1e-12) << d;
    EXPECT_NEAR(out.desired.head, 0, 1e-12);  // already facing it
    EXPECT_TRUE(out.estimate.valid);
    EXPECT_EQ(out.estimate.unseen_for, 0);
  }
}

TEST(Tracker, RangeFromVergenceOffAxis) {
  // Head turned 25 deg, cameras verged on a target at 4 m, 25 deg to the left.
  const auto p = robot::crisman1993();
  const double a = deg2rad(25), d = 4;
  const double v = std::atan(p.stereo_baseline / (2 * d));
  const HeadAngles now{-v, v, a};
  Tracker t;
  t.cue(a, p.tracking_range);
  const double tx = d * std::cos(a), ty = d * std::sin(a);
  const auto out = t.update(p, now, exact_view(p, now, +1, now.cam_left, tx, ty),
                            exact_view(p, now, -1, now.cam_right, tx, ty), 0, 0.1);
  EXPECT_NEAR(out.estimate.range, d, 1e-9);
  EXPECT_NEAR(out.estimate.bearing, a, 1e-12);
  EXPECT_NEAR(out.desired.head, a, 1e-12);
}

TEST(Tracker, BearingIsTheGazeOfTheJointsNotTheImage) {
  // The paper measures the target's direction from the head's pan (and the
  // camera pans): before the cameras have turned, the reported bearing is
  // where they look, although the images already show the target at 20 deg.
  const auto p = robot::crisman1993();
  const double a = deg2rad(20);
  Tracker t;
  t.cue(a, p.tracking_range);
  const HeadAngles now{0, 0, 0};
  const auto out = t.update(p, now, exact_view(p, now, +1, 0, 6 * std::cos(a), 6 * std::sin(a)),
                            exact_view(p, now, -1, 0, 6 * std::cos(a), 6 * std::sin(a)), 0, 0.1);
  EXPECT_NEAR(out.estimate.bearing, 0, 1e-12);
  // ... while the loops are driven by the images: cameras and head turn toward 20 deg.
  EXPECT_NEAR(out.desired.cam_left, a, deg2rad(2));
  EXPECT_NEAR(out.desired.cam_right, a, deg2rad(2));
  EXPECT_NEAR(out.desired.head, a, deg2rad(1));
}

TEST(Tracker, UnseenTargetIsCarriedByProprioception) {
  const auto p = robot::crisman1993();
  Tracker t;
  t.cue(deg2rad(30), p.tracking_range);
  const sensors::ImageObservation none;
  auto out = t.update(p, {0, 0, 0}, none, none, 0, 0.1);
  EXPECT_NEAR(out.estimate.bearing, deg2rad(30), 1e-12);
  EXPECT_NEAR(out.estimate.unseen_for, 0.1, 1e-12);
  // The base turned 10 deg toward it: the target is now 20 deg off.
  out = t.update(p, {0, 0, 0}, none, none, deg2rad(10), 0.1);
  EXPECT_NEAR(out.estimate.bearing, deg2rad(20), 1e-12);
  EXPECT_NEAR(out.estimate.unseen_for, 0.2, 1e-12);
  // Unseen, the cameras gaze at the estimate (relative to the head) and the head turns there.
  EXPECT_NEAR(out.desired.cam_left, deg2rad(20), 1e-12);
  EXPECT_NEAR(out.desired.head, deg2rad(20), 1e-12);
}

// Closed loop on a static base: images from the camera model, joints from the
// joint model, until the head settles. A target at `deg`, `d` metres away.
struct Settled {
  HeadAngles joints;
  TargetEstimate est;
};
Settled settle(double deg, double d, int frames = 40) {
  const auto p = robot::crisman1993();
  const double a = deg2rad(deg), tx = d * std::cos(a), ty = d * std::sin(a);
  robot::JointState cl, cr, hd;
  Tracker t;
  t.cue(a, p.tracking_range);
  TargetEstimate est;
  for (int f = 0; f < frames; ++f) {
    const HeadAngles now{cl.angle, cr.angle, hd.angle};
    auto pose = [&](double side, double cam) {
      const double ox = -std::sin(now.head) * side * p.stereo_baseline / 2;
      const double oy = std::cos(now.head) * side * p.stereo_baseline / 2;
      return sensors::CameraPose{ox, oy, now.head + cam};
    };
    const auto l = sensors::observe(p.camera, pose(+1, now.cam_left), {tx, ty}, nullptr);
    const auto r = sensors::observe(p.camera, pose(-1, now.cam_right), {tx, ty}, nullptr);
    const auto out = t.update(p, now, l, r, 0, p.control_period);
    est = out.estimate;
    for (int k = 0; k < p.substeps; ++k) {
      const double h = p.control_period / p.substeps;
      robot::step_joint(cl, p.camera_left, p.joint_model, out.desired.cam_left, h);
      robot::step_joint(cr, p.camera_right, p.joint_model, out.desired.cam_right, h);
      robot::step_joint(hd, p.head_pan, p.joint_model, out.desired.head, h);
    }
  }
  return {{cl.angle, cr.angle, hd.angle}, est};
}

TEST(Tracker, ClosedLoopFacesTargetWithEqualOppositePans) {
  const double px = rad2deg(std::atan(std::tan(deg2rad(40)) / 256.0));  // 0.19 deg: one pixel at the centre
  for (double deg : {0.0, 30.0, -35.0, 70.0})
    for (double d : {2.0, 5.0, 10.0}) {
      SCOPED_TRACE(testing::Message() << deg << " deg, " << d << " m");
      const auto s = settle(deg, d);
      const double v = rad2deg(std::atan(0.30 / (2 * d)));  // each camera's vergence
      EXPECT_NEAR(rad2deg(s.joints.head), deg, 2 * px);
      EXPECT_NEAR(rad2deg(s.joints.cam_left + s.joints.cam_right), 0, 2 * px);  // equal and opposite
      EXPECT_NEAR(rad2deg(s.joints.cam_left), -v, 2 * px);
      EXPECT_NEAR(rad2deg(s.joints.cam_right), v, 2 * px);
      EXPECT_NEAR(rad2deg(s.est.bearing), deg, 2 * px);
      // Vergence resolution: a pixel of disparity is a large range step far away.
      EXPECT_NEAR(s.est.range, d, d < 3 ? 0.1 * d : 0.25 * d);
    }
  // Verging: the nearer the target, the larger the pan magnitudes.
  EXPECT_GT(std::abs(settle(0, 2).joints.cam_left), std::abs(settle(0, 5).joints.cam_left));
  EXPECT_GT(std::abs(settle(0, 5).joints.cam_left), std::abs(settle(0, 10).joints.cam_left));
}

}  // namespace
}  // namespace deixis::control
