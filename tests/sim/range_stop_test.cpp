// Issue 13, item 6: approach stops only on a stereo range that agrees over
// several frames with the cameras converged. While the cameras still turn,
// triangulation can give a few centimetres for one frame; from lander_ramp
// the lander's ramp flag stands behind the robot's left shoulder, and with
// the one-frame stop test approach ended 0.9 s in, 0.04 m from the start.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

constexpr const char* kRocks = "environments/planetary_rock_field.yaml";
// The model of the early stop: per-period servos, the earlier mediator gains.
const Overrides kEarlier = {{"robot.tracker.servo_coupling", 0}, {"robot.max_accel", 2},
                            {"robot.mediator.target_gain", 2},   {"robot.mediator.lookahead_s", 1},
                            {"robot.mediator.side_distance_m", 0.45}, {"robot.mediator.corridor", 0},
                            {"robot.mediator.vergence_fraction", 0}, {"robot.mediator.turn_slowdown_goal", 0}};

double to_flag(const Scenario& sc, const sim::EpisodeResult& r) {
  const auto* l = sc.world->env().find_landmark("lander_ramp_flag");
  return std::hypot(r.final_state.x - l->at.x(), r.final_state.y - l->at.y());
}

TEST(RangeStop, OneFrameStopTestEndedApproachAtTheStart) {
  // The old test: any range, one frame, cameras converged or not.
  Overrides o = kEarlier;
  o.insert(o.end(), {{"robot.tracker.range_frames", 1}, {"robot.tracker.converged_deg", 90}});
  const Scenario sc(kRocks, o);
  const auto r = sc.run("lander_ramp", "", "approach:lander_ramp_flag", true, 1);
  ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
  EXPECT_LT(r.sim_time_s, 1.5);
  EXPECT_LT(r.path_length_m, 0.2);
  EXPECT_GT(to_flag(sc, r), 1.5);  // nowhere near its stop distance
}

TEST(RangeStop, ConfirmedRangeStopsAtTheStopDistance) {
  for (const Overrides& o : {kEarlier, Overrides{}}) {  // the earlier model, and the bundled profile
    const Scenario sc(kRocks, o);
    const double stop = sc.catalog.find("approach")->params.stop_distance;
    for (std::uint64_t seed : {1, 2, 3}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << ", overrides " << o.size());
      const auto r = sc.run("lander_ramp", "", "approach:lander_ramp_flag", true, seed);
      ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
      EXPECT_NEAR(to_flag(sc, r), stop, 0.15);
      EXPECT_GT(r.path_length_m, 1.0);
    }
  }
}

TEST(RangeStop, TheTrackerConfirmsOnlyAgreeingConvergedRanges) {
  robot::RobotProfile p = robot::crisman1993();
  control::Tracker t;
  t.cue(0, p.tracking_range);
  // A target 2 m straight ahead, centred in both images: cameras verged at
  // atan(0.15 / 2) each, image offsets zero.
  const double v = std::atan(p.stereo_baseline / 2 / 2.0);
  const control::HeadAngles verged{-v, v, 0};
  const sensors::ImageObservation centred{true, 0.0}, off{true, deg2rad(3)};
  for (int k = 0; k < p.tracker.range_frames - 1; ++k)
    EXPECT_FALSE(t.update(p, verged, centred, centred, 0, 0.1).estimate.range_confirmed) << k;
  auto e = t.update(p, verged, centred, centred, 0, 0.1).estimate;
  EXPECT_TRUE(e.range_confirmed);
  EXPECT_NEAR(e.confirmed_range, 2.0, 1e-9);
  // An image off centre (the cameras still turning) resets the count.
  EXPECT_FALSE(t.update(p, verged, centred, off, 0, 0.1).estimate.range_confirmed);
  EXPECT_FALSE(t.update(p, verged, centred, centred, 0, 0.1).estimate.range_confirmed);
  // Driving 0.3 m closer between frames: the next range agrees only with the motion accounted for.
  control::Tracker u;
  u.cue(0, p.tracking_range);
  double d = 3.0;
  bool confirmed = false;
  for (int k = 0; k < p.tracker.range_frames; ++k, d -= 0.3) {
    const double a = std::atan(p.stereo_baseline / 2 / d);
    confirmed = u.update(p, {-a, a, 0}, centred, centred, 0, 0.1, k ? 0.3 : 0).estimate.range_confirmed;
  }
  EXPECT_TRUE(confirmed);
}

}  // namespace
}  // namespace deixis::simtest
