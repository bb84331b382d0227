// The paper's results (Crisman 1993, section 4.5) on the bundled scenarios,
// with the bundled robot profile and primitive catalog. Measured numbers are
// printed; the claims with the paper's tolerances are tests/paper (and
// docs/paper-reproduction.md); the bounds here are explained where asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

constexpr const char* kOpenField = "environments/crisman1993_open_field.yaml";
constexpr const char* kMoving = "environments/crisman1993_moving_target.yaml";

double to_target(const sim::TraceRow& r) { return std::hypot(r.x - r.target_x, r.y - r.target_y); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::floor(q * (v.size() - 1)))];
}

struct Run {
  bool noise;
  std::uint64_t seed;
};
const Run kRuns[] = {{false, 1}, {true, 1}, {true, 2}, {true, 3}, {true, 4}, {true, 5}};

TEST(PaperStationaryTarget, ReachedWithoutCollisionAtAboutThreeMetresPerSecond) {
  const Scenario sc(kOpenField);
  const double stop = sc.catalog.find("approach")->params.stop_distance;
  for (const auto& run : kRuns) {
    SCOPED_TRACE(testing::Message() << "noise " << run.noise << " seed " << run.seed);
    const auto r = sc.run("origin", "", "approach:target", run.noise, run.seed);
    ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
    EXPECT_EQ(r.commands_completed, 1);
    EXPECT_GT(r.min_clearance_m, 0.0);  // no collision: the disc never touched a wall
    // It stopped at the approach's stop distance from (10, 7); stereo range
    // at 1 m is good to a few centimetres (a pixel of disparity is 2%), and
    // the three frames a stopping range must agree over cost about 0.1 m.
    const double d = std::hypot(r.final_state.x - 10, r.final_state.y - 7);
    EXPECT_NEAR(d, stop, 0.15);
    // Time: the straight line is 12.21 m, so 11.21 m to the stop distance,
    // 3.7 s at 3 m/s; the paper arrives in about 4.5 s (measured: 4.5-4.6 s).
    // The robot also accelerates at 6 m/s^2, turns at 30 deg/s from heading
    // 0 to the target's 35 deg and slows into the stop distance: the
    // reproduction's 5.4 s bounds it.
    EXPECT_LT(r.sim_time_s, 5.4 + 1e-9);
    EXPECT_GE(r.sim_time_s, (std::hypot(10.0, 7.0) - stop - 0.15) / 3.0);
    // Never faster than 3 m/s, and the time is consistent with the path driven.
    for (const auto& row : r.trace) EXPECT_LE(row.speed, 3.0 + 1e-12);
    EXPECT_GE(r.sim_time_s, r.path_length_m / 3.0);
    EXPECT_LT(r.path_length_m, 1.25 * (std::hypot(10.0, 7.0) - stop));
    std::printf("[stationary] noise %d seed %llu: %.1f s, %.2f m, min clearance %.2f m, stopped %.2f m from the target\n",
                run.noise, static_cast<unsigned long long>(run.seed), r.sim_time_s, r.path_length_m,
                r.min_clearance_m, d);
  }
}

TEST(PaperStationaryTarget, CameraPansEqualAndOppositeAndVergeOnApproach) {
  const Scenario sc(kOpenField);
  const double half_b = sc.robot.stereo_baseline / 2;
  for (const auto& run : kRuns) {
    SCOPED_TRACE(testing::Message() << "noise " << run.noise << " seed " << run.seed);
    const auto r = sc.run("origin", "", "approach:target", run.noise, run.seed);
    ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
    // Once the head faces the target (the paper: about 1 s; we allow 1.5 s),
    // whenever both cameras see it: |cam_left + cam_right| is the head's
    // facing error (twice it). The crates stand beside the path, so the base
    // turns only at the start: small typically, bounded always.
    std::vector<double> sum, verge_err, verge_far, verge_near;
    double d_near = 1e9;
    for (const auto& row : r.trace) {
      if (row.t < 1.5 || !row.target_seen) continue;
      const double cl = rad2deg(row.cam_left), cr = rad2deg(row.cam_right);
      sum.push_back(std::abs(cl + cr));
      // Vergence: each camera turns in by atan(b/2 / distance) for a target straight ahead of the head.
      const double v = (cr - cl) / 2, d = to_target(row);
      verge_err.push_back(std::abs(v - rad2deg(std::atan(half_b / d))));
      if (d > 7) verge_far.push_back(v);
      if (d < 1.5) verge_near.push_back(v);
      d_near = std::min(d_near, d);
    }
    ASSERT_GT(sum.size(), 20u);
    ASSERT_GT(verge_far.size(), 3u);
    ASSERT_GT(verge_near.size(), 3u);
    const double med = quantile(sum, 0.5), q90 = quantile(sum, 0.9);
    const double vfar = quantile(verge_far, 0.5), vnear = quantile(verge_near, 0.5);
    std::printf("[pans] noise %d seed %llu: |cl+cr| median %.2f deg, 90%% %.2f deg, max %.2f deg; vergence %.2f deg "
                "beyond 8 m -> %.2f deg within 1.5 m; |vergence - atan(b/2d)| median %.2f deg\n",
                run.noise, static_cast<unsigned long long>(run.seed), med, q90, quantile(sum, 1.0), vfar, vnear,
                quantile(verge_err, 0.5));
    // The head servo lags a turning base by (its turn rate) / (head rate),
    // 3 deg at 30 deg/s, so |cl + cr| reaches about 4 deg while the base
    // still turns after 1.5 s (measured: median 0.07 to 0.13 deg, 90% 0.31 to
    // 0.52 deg, max 3.4 to 3.8 deg).
    EXPECT_LT(med, 1.0);
    EXPECT_LT(q90, 2.0);
    EXPECT_LT(quantile(sum, 1.0), 6.0);
    // They verge as the robot closes in: about 1 deg each beyond 8 m
    // (atan(0.15 / 8) = 1.07 deg), over 5.7 deg within 1.5 m.
    EXPECT_LT(vfar, 1.5);
    EXPECT_GT(vnear, 5.7);
    EXPECT_GT(vnear, 4 * vfar);
    EXPECT_LT(d_near, 1.2);
    // ... and the vergence is the geometric one, to about a pixel (0.19 deg).
    EXPECT_LT(quantile(verge_err, 0.5), 0.5);
  }
}

TEST(PaperStationaryTarget, HeadTurnsTowardTargetThenReturnsAsBaseFaces) {
  // Figure 5: the head pans toward the target (never all the way, since the
  // base turns too) and returns to about zero once the base faces the target.
  const Scenario sc(kOpenField);
  const auto r = sc.run("origin", "", "approach:target", false);
  ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
  double peak = 0;
  for (const auto& row : r.trace)
    if (row.t < 1.0) peak = std::max(peak, rad2deg(row.head_pan));
  EXPECT_GT(peak, 15.0);
  EXPECT_LT(peak, 35.0);  // the target starts 35 deg off; the base turns meanwhile
}

TEST(PaperStationaryTarget, PansSettleEqualAndOppositeWithoutObstacles) {
  // The same start and target with nothing to swerve round (a fixture): once
  // the base faces the target the head has no lag to carry.
  const Scenario sc("tests/data/sim/empty_field.yaml");
  const auto r = sc.run("origin", "at_target", "approach:target", false);
  ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
  for (const auto& row : r.trace) {
    if (row.t < 2.0) continue;
    EXPECT_LT(std::abs(rad2deg(row.cam_left + row.cam_right)), 1.0) << row.t;
    EXPECT_LT(std::abs(rad2deg(row.head_pan)), 1.0) << row.t;  // Figure 5: head pan back to zero
  }
  const double stop = sc.catalog.find("approach")->params.stop_distance;
  const double d = std::hypot(r.final_state.x - 10, r.final_state.y - 7);
  std::printf("[empty field] %.1f s, %.2f m, stopped %.2f m from the target\n", r.sim_time_s, r.path_length_m, d);
  EXPECT_NEAR(d, stop, 0.15);  // it brakes in time: it does not coast past the stop distance
  EXPECT_LT(r.sim_time_s, 5.4 + 1e-9);
}

TEST(PaperMovingTarget, Intercepted) {
  // Figure 7: the target runs a clockwise spiral from (10, 7) to (10.4, -4.75)
  // in 18 s (about 1 m/s); the robot pursues it and reaches the intercept goal.
  const Scenario sc(kMoving);
  const auto* target = sc.world->env().find_landmark("target");
  ASSERT_NE(target, nullptr);
  const double t_stop = target->motion.duration;
  const double stop = sc.catalog.find("approach")->params.stop_distance;
  for (const auto& run : kRuns) {
    SCOPED_TRACE(testing::Message() << "noise " << run.noise << " seed " << run.seed);
    const auto r = sc.run("origin", "intercept", "approach:target", run.noise, run.seed);
    EXPECT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
    EXPECT_GT(r.min_clearance_m, 0.0);
    // Caught up while the target still moves, long before it comes to rest.
    // Approach slows into its stop distance (speed <= target_gain * (range -
    // stop)), so behind a target doing about 1 m/s it trails at about
    // stop + 1 / target_gain (1.17 m); "caught" allows a quarter metre more.
    const double caught = stop + 1.0 / sc.robot.mediator.target_gain + 0.25;
    double closest = 1e9, t_caught = -1;
    for (const auto& row : r.trace) {
      if (row.t >= t_stop) break;
      const double d = to_target(row);
      closest = std::min(closest, d);
      if (t_caught < 0 && d <= caught) t_caught = row.t;
    }
    std::printf("[moving] noise %d seed %llu: %s, %.1f s, %.2f m; closest %.2f m while moving, caught at %.1f s\n",
                run.noise, static_cast<unsigned long long>(run.seed), std::string(sim::to_string(r.outcome)).c_str(),
                r.sim_time_s, r.path_length_m, closest, t_caught);
    EXPECT_LE(closest, caught);
    EXPECT_GT(t_caught, 0);
    EXPECT_LT(t_caught, 0.75 * t_stop);
  }
}

}  // namespace
}  // namespace deixis::simtest
