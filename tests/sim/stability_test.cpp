// The paper's stability finding (section 4.6): "all the joint motions will
// oscillate if the response times of the camera pans, head pan, and robot
// turning are the same"; smooth only with cameras > head > base. Measured on
// the paper's scenarios with noise off; the numbers are in docs/stability.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

struct Rates {
  double cameras, head, base;
  std::string name() const {
    char b[64];
    std::snprintf(b, sizeof b, "cameras %g, head %g, base %g", cameras, head, base);
    return b;
  }
};

Overrides overrides(const Rates& r) {
  return {{"robot.joints.camera_left.rate", r.cameras},
          {"robot.joints.camera_right.rate", r.cameras},
          {"robot.joints.head_pan.rate", r.head},
          {"robot.joints.base.rate", r.base}};
}

struct Case {
  std::string env, start, command;
};

struct Measured {
  sim::EpisodeResult result;
  Smoothness s;
};

Measured measure(const Case& c, const Rates& r) {
  const Scenario sc(c.env, overrides(r));
  Measured m{sc.run(c.start, "", c.command, false), {}};
  m.s = smoothness(m.result.trace);
  const std::string where = c.env.substr(c.env.rfind('/') + 1) + " " + c.start + " " + c.command;
  std::printf("| %s | %g, %g, %g | %s | %d | %.1f | %d | %.1f | %.1f | %.2f |\n", where.c_str(), r.cameras, r.head,
              r.base, std::string(sim::to_string(m.result.outcome)).c_str(), m.s.head_reversals, m.s.head_tv_deg,
              m.s.heading_reversals, m.s.heading_tv_deg, m.result.sim_time_s, m.result.path_length_m);
  return m;
}

TEST(MotionMeasures, ReversalsWithHysteresis) {
  EXPECT_EQ(reversals({}, 0.5), 0);
  EXPECT_EQ(reversals({0, 1, 2, 3, 4}, 0.5), 0);
  EXPECT_EQ(reversals({0, 1, 2, 1, 0}, 0.5), 1);
  EXPECT_EQ(reversals({0, 2, -2, 2, -2, 2}, 0.5), 4);
  EXPECT_EQ(reversals({0, -2, 0}, 0.5), 1);                   // first move downward
  EXPECT_EQ(reversals({0, 0.2, 0, 0.2, 0, 0.2, 3}, 0.5), 0);  // dither inside the band
  EXPECT_EQ(reversals({0, 3, 2.6, 3.5, 0}, 0.5), 1);          // a dip inside the band is not a reversal
  EXPECT_DOUBLE_EQ(total_variation({0, 2, -1, -1, 3}), 9.0);
}

const Rates kPaper{50, 10, 5};
const std::vector<Rates> kEqual{{5, 5, 5}, {10, 10, 10}, {20, 20, 20}, {50, 50, 50}};
// With the coupled servos (tracker.servo_coupling) every equal triple
// oscillates, 5/5/5 included (docs/stability.md).
const std::vector<Rates> kOscillating{{5, 5, 5}, {10, 10, 10}, {20, 20, 20}, {50, 50, 50}};

void header() {
  std::printf("| scenario | rates: cameras, head, base (1/s) | outcome | head-pan reversals | head-pan TV (deg) | "
              "heading reversals | heading TV (deg) | time (s) | path (m) |\n|---|---|---|---|---|---|---|---|---|\n");
}

// The paper's ordering against equal rates on one scenario, noise off.
void check_ordering(const Case& c) {
  header();
  const auto paper = measure(c, kPaper);
  ASSERT_EQ(paper.result.outcome, sim::Outcome::reached) << paper.result.detail;
  for (const auto& r : kOscillating) {
    SCOPED_TRACE(r.name());
    const auto eq = measure(c, r);
    // No collision, no loss; an oscillating head never holds the converged
    // range a stop needs, so most equal-rate runs end stuck at the target.
    EXPECT_NE(eq.result.outcome, sim::Outcome::collision) << eq.result.detail;
    EXPECT_NE(eq.result.outcome, sim::Outcome::target_lost) << eq.result.detail;
    // Oscillation: the head pan and the heading swing back and forth (each
    // reversal a swing of more than 0.5 deg), and they travel further.
    EXPECT_GE(eq.s.head_reversals, paper.s.head_reversals + 5);
    EXPECT_GE(eq.s.heading_reversals, paper.s.heading_reversals + 5);
    EXPECT_GT(eq.s.head_tv_deg, 1.05 * paper.s.head_tv_deg);
    EXPECT_GT(eq.s.heading_tv_deg, 1.03 * paper.s.heading_tv_deg);
  }
}

TEST(Stability, EqualRatesOscillateApproachingTheStationaryTargetUnobstructed) {
  // The paper's first experiment without its two obstacles (a fixture).
  check_ordering({"tests/data/sim/empty_field.yaml", "origin", "approach:target"});
}

TEST(Stability, EqualRatesOscillatePursuingTheMovingTarget) {
  check_ordering({"environments/crisman1993_moving_target.yaml", "origin", "approach:target"});
}

TEST(Stability, EqualRatesOscillateOnAnUnobstructedApproachInTheOpenField) {
  check_ordering({"environments/crisman1993_open_field.yaml", "origin", "approach:red_flag"});
}

TEST(Stability, PaperOrderingIsSmooth) {
  // With cameras > head > base the motion settles without swinging back: on
  // the unobstructed approach the head turns toward the target and back
  // (one reversal), the base turns one way.
  const auto m = measure({"tests/data/sim/empty_field.yaml", "origin", "approach:target"}, kPaper);
  ASSERT_EQ(m.result.outcome, sim::Outcome::reached) << m.result.detail;
  EXPECT_LE(m.s.head_reversals, 1);
  EXPECT_LE(m.s.heading_reversals, 1);
}

TEST(Stability, TheFigure6Run) {
  // Figure 6's own run: its low crates stand beside the line, so the joints
  // alone shape the motion here too. The grid of rate triples on this run,
  // with its verdicts, is tests/paper (docs/paper-reproduction.md); here only
  // the outcome and the table rows.
  header();
  const Case c{"environments/crisman1993_open_field.yaml", "origin", "approach:target"};
  EXPECT_EQ(measure(c, kPaper).result.outcome, sim::Outcome::reached);
  for (const auto& r : kEqual) measure(c, r);
}

}  // namespace
}  // namespace deixis::simtest
