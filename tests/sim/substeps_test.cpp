// robot.substeps up to its bound: every sub-step is integrated. The episode
// kept sub-step positions in a fixed 64-entry buffer and clamped the count
// to 63, so from 64 sub-steps on the robot silently drove only part of each
// period (63: reached after 12.13 m; 64: target_lost after 6.83 m).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "deixis/common/error.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/sensors/sonar.hpp"
#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

TEST(Substeps, ThePathDoesNotDependOnTheSubstepCountUpToTheBound) {
  const char* env = "tests/data/sim/empty_field.yaml";
  const auto ref = Scenario(env, {{"robot.substeps", 10}}).run("origin", "", "approach:target", false);
  ASSERT_EQ(ref.outcome, sim::Outcome::reached) << ref.detail;
  for (int n : {63, 64, 65, 200, robot::kMaxSubsteps}) {
    SCOPED_TRACE(n);
    const auto r = Scenario(env, {{"robot.substeps", n}}).run("origin", "", "approach:target", false);
    ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
    // Finer integration of the same motion: within a few centimetres and a period.
    EXPECT_NEAR(r.path_length_m, ref.path_length_m, 0.05);
    EXPECT_NEAR(r.sim_time_s, ref.sim_time_s, 0.1 + 1e-9);
    EXPECT_NEAR(r.final_state.x, ref.final_state.x, 0.05);
    EXPECT_NEAR(r.final_state.y, ref.final_state.y, 0.05);
  }
}

TEST(Substeps, TheProfileBoundIsEnforced) {
  auto p = robot::crisman1993();
  robot::set_param(p, "substeps", robot::kMaxSubsteps);
  EXPECT_EQ(p.substeps, robot::kMaxSubsteps);
  EXPECT_THROW(robot::set_param(p, "substeps", robot::kMaxSubsteps + 1), Error);
  // The tracker's agreeing-frames count has its bound too.
  robot::set_param(p, "tracker.range_frames", robot::kMaxRangeFrames);
  EXPECT_THROW(robot::set_param(p, "tracker.range_frames", robot::kMaxRangeFrames + 1), Error);
  // The other parameter-sized buffers: the sonar scan (and the mediator's
  // echo sectors) hold kMaxSonars readings, the profile's bound of sonar.count.
  robot::set_param(p, "sonar.count", sensors::kMaxSonars);
  EXPECT_THROW(robot::set_param(p, "sonar.count", sensors::kMaxSonars + 1), Error);
}

}  // namespace
}  // namespace deixis::simtest
