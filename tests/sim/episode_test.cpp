// The episode loop: every outcome on purpose-built fixtures, exact swept-disc
// collisions, the trace, and determinism (same seed, same trace bit for bit).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <thread>

#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

constexpr const char* kOutcomes = "tests/data/sim/outcomes.yaml";
constexpr const char* kOpenField = "environments/crisman1993_open_field.yaml";

TEST(Outcomes, ReachedAndMissedGoal) {
  const Scenario sc(kOutcomes);
  const auto r = sc.run("west", "post", "approach:post", false);
  EXPECT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
  EXPECT_EQ(r.commands_completed, 1);
  EXPECT_TRUE(r.detail.empty());
  const auto m = sc.run("west", "far_corner", "approach:post", false);
  EXPECT_EQ(m.outcome, sim::Outcome::missed_goal);
  EXPECT_EQ(m.commands_completed, 1);
  EXPECT_NE(m.detail.find("far_corner"), std::string::npos) << m.detail;
  // Without a goal, finishing every command is success.
  EXPECT_EQ(sc.run("west", "", "approach:post", false).outcome, sim::Outcome::reached);
}

TEST(Outcomes, TargetLostBehindItsOwnWall) {
  // The shed's sign faces north, away from the start: never seen. The head
  // may search for 2 s (acquire grace), then the 1 s time-out runs out.
  const Scenario sc(kOutcomes);
  const auto r = sc.run("west", "", "approach:shed_sign", false);
  EXPECT_EQ(r.outcome, sim::Outcome::target_lost) << r.detail;
  EXPECT_NEAR(r.sim_time_s, 3.0, 0.15);
  EXPECT_EQ(r.commands_completed, 0);
}

TEST(Outcomes, StuckInAPocket) {
  // The mast is seen over a low U-shaped hedge: the robot drives into the
  // pocket and never gets out (the paper's U trap, section 4.6). With the
  // cone rule it sat boxed in (stuck); with the corridor rule it wanders in
  // the pocket until the command's time-out. Either way: trapped, unhurt.
  const Scenario sc(kOutcomes);
  const auto r = sc.run("trap_mouth", "", "approach:mast", false);
  EXPECT_TRUE(r.outcome == sim::Outcome::stuck || r.outcome == sim::Outcome::timeout) << r.detail;
  EXPECT_GT(r.min_clearance_m, 0.0);  // stuck, not crashed
}

TEST(Outcomes, TimeoutOfTheCommand) {
  const Scenario sc(kOutcomes, {{"primitives.approach.timeout_s", 2}});
  const auto r = sc.run("west", "", "approach:post", false);
  EXPECT_EQ(r.outcome, sim::Outcome::timeout) << r.detail;
  EXPECT_NEAR(r.sim_time_s, 2.0, 0.1 + 1e-9);
}

TEST(Outcomes, EpisodeStepBudget) {
  const Scenario sc(kOutcomes);
  const auto* s = sc.world->env().find_start("west");
  sim::Options o;
  o.noise = false;
  o.max_steps = 7;
  const auto r = sc.sim->run(sim::start_state(*s), {{"approach", {"post"}}}, o, nullptr);
  EXPECT_EQ(r.outcome, sim::Outcome::timeout);
  EXPECT_EQ(r.steps, 7u);
}

TEST(Outcomes, EpisodeTimeBudgetBindsInsideACommand) {
  // 1.05 s: the approach is cut after 10 control periods (never past the budget), not when it ends.
  const Scenario sc(kOutcomes);
  const auto* s = sc.world->env().find_start("west");
  sim::Options o;
  o.noise = false;
  o.max_time = 1.05;
  const auto r = sc.sim->run(sim::start_state(*s), {{"approach", {"post"}}}, o, nullptr);
  EXPECT_EQ(r.outcome, sim::Outcome::timeout);
  EXPECT_EQ(r.steps, 10u);
  EXPECT_LE(r.sim_time_s, 1.05);
  EXPECT_NE(r.detail.find("episode exceeded its 1.05 s of simulated time during command 1"), std::string::npos)
      << r.detail;
}

// With the mediator's avoidance switched off the robot drives into the curb.
const Overrides kReckless = {{"robot.mediator.safety_distance_m", 0},
                             {"robot.mediator.side_distance_m", 0},
                             {"robot.mediator.lookahead_s", 0},
                             {"robot.mediator.speed_gain", 100}};

TEST(Outcomes, CollisionWithAnObstacle) {
  const Scenario sc(kOutcomes, kReckless);
  const auto r = sc.run("west", "", "approach:beacon", false);
  EXPECT_EQ(r.outcome, sim::Outcome::collision) << r.detail;
  EXPECT_EQ(r.min_clearance_m, 0.0);
  EXPECT_NEAR(r.final_state.x, 6.0 - sc.robot.radius, 0.4);  // at the curb's west face
}

TEST(Outcomes, CollisionOnTheSweptDiscNotOnlyAtSamples) {
  // 45 m/s and one sub-step: the robot jumps 4.5 m over the 5 cm curb in one
  // period. Neither the pose before nor after that period touches the curb;
  // the swept disc does.
  Overrides o = kReckless;
  o.insert(o.end(), {{"robot.substeps", 1}, {"robot.max_speed", 45}, {"robot.max_accel", 1000}});
  const Scenario sc(kOutcomes, o);
  const auto r = sc.run("west", "", "approach:beacon", false);
  ASSERT_EQ(r.outcome, sim::Outcome::collision) << r.detail;
  ASSERT_FALSE(r.trace.empty());
  const auto& before = r.trace.back();  // pose at the start of the colliding period
  const auto& after = r.final_state;
  auto gap = [&](double x, double y) { return sc.world->walls().nearest_distance(x, y) - sc.robot.radius; };
  EXPECT_GT(gap(before.x, before.y), 0.0);
  EXPECT_GT(gap(after.x, after.y), 0.0);
  EXPECT_LT(before.x, 6.0);
  EXPECT_GT(after.x, 6.05);  // the period's chord crosses the curb
}

TEST(Outcomes, BadCommandsThrow) {
  const Scenario sc(kOutcomes);
  EXPECT_THROW(sc.sim->check({"approach", {"nowhere"}}), std::invalid_argument);
  EXPECT_THROW(sc.sim->check({"fly_to", {"post"}}), std::invalid_argument);
  EXPECT_THROW(sc.sim->check({"go_between", {"post"}}), std::invalid_argument);
  EXPECT_NO_THROW(sc.sim->check({"go_between", {"post", "beacon"}}));
  std::string err;
  EXPECT_FALSE(sim::parse_commands("approach", &err));
  EXPECT_FALSE(sim::parse_commands("approach:post,", &err));
  EXPECT_FALSE(sim::parse_commands("go_between:a+", &err));
  const auto ok = sim::parse_commands("approach:post,go_between:a+b", &err);
  ASSERT_TRUE(ok);
  ASSERT_EQ(ok->size(), 2u);
  EXPECT_EQ((*ok)[1].landmarks, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(sim::to_string((*ok)[1]), "go_between:a+b");
}

TEST(Trace, OneRowPerControlStepConsistentWithTheResult) {
  const Scenario sc(kOpenField);
  const auto r = sc.run("origin", "", "approach:target", true, 11);
  ASSERT_EQ(r.outcome, sim::Outcome::reached) << r.detail;
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace.front().t, 0.0);
  EXPECT_EQ(r.trace.front().x, 0.0);
  for (size_t i = 1; i < r.trace.size(); ++i) EXPECT_NEAR(r.trace[i].t - r.trace[i - 1].t, 0.1, 1e-9);
  // The last row is the stopped robot (the loop ends after logging it).
  EXPECT_LT(r.trace.back().speed, 1e-3);
  EXPECT_NEAR(r.trace.back().t, r.sim_time_s, 1e-9);
  double len = 0;
  for (size_t i = 1; i < r.trace.size(); ++i)
    len += std::hypot(r.trace[i].x - r.trace[i - 1].x, r.trace[i].y - r.trace[i - 1].y);
  EXPECT_NEAR(len, r.path_length_m, 0.02 * r.path_length_m);  // chords vs the integrated arc
  for (const auto& row : r.trace) {
    EXPECT_EQ(row.command_index, 0);
    EXPECT_EQ(row.target_x, 10.0);
    EXPECT_EQ(row.target_y, 7.0);
    EXPECT_GE(row.nearest_sonar, 0.0);
  }
}

TEST(Trace, CommandIndexAndStartsPerCommand) {
  const Scenario sc(kOutcomes);
  const auto r = sc.run("west", "", "approach:post,approach:beacon", false);
  ASSERT_EQ(r.command_starts.size(), 2u);
  EXPECT_EQ(r.command_starts[0], world::Vec2(0, 0));
  bool saw1 = false;
  for (const auto& row : r.trace) {
    EXPECT_TRUE(row.command_index == 0 || row.command_index == 1);
    saw1 = saw1 || row.command_index == 1;
  }
  EXPECT_TRUE(saw1);
}

// Bitwise equality of two traces (NaN-safe, -0 != +0).
bool identical(const std::vector<sim::TraceRow>& a, const std::vector<sim::TraceRow>& b) {
  if (a.size() != b.size()) return false;
  auto bits = [](double d) { return std::bit_cast<std::uint64_t>(d); };
  for (size_t i = 0; i < a.size(); ++i) {
    const auto &p = a[i], &q = b[i];
    for (auto [u, v] : {std::pair{p.t, q.t}, {p.x, q.x}, {p.y, q.y}, {p.heading, q.heading}, {p.head_pan, q.head_pan},
                        {p.cam_left, q.cam_left}, {p.cam_right, q.cam_right}, {p.speed, q.speed},
                        {p.target_x, q.target_x}, {p.target_y, q.target_y}, {p.est_bearing, q.est_bearing},
                        {p.est_range, q.est_range}, {p.steer, q.steer}, {p.nearest_sonar, q.nearest_sonar}})
      if (bits(u) != bits(v)) return false;
    if (p.command_index != q.command_index || p.target_seen != q.target_seen) return false;
  }
  return true;
}

TEST(Determinism, SameSeedBitIdenticalTrace) {
  const Scenario sc(kOpenField);
  const auto a = sc.run("origin", "", "approach:target", true, 42);
  const auto b = sc.run("origin", "", "approach:target", true, 42);
  EXPECT_TRUE(identical(a.trace, b.trace));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.path_length_m), std::bit_cast<std::uint64_t>(b.path_length_m));
  // A second Simulator over a second World from the same files agrees too.
  const Scenario other(kOpenField);
  EXPECT_TRUE(identical(a.trace, other.run("origin", "", "approach:target", true, 42).trace));
}

TEST(Determinism, SharedSimulatorAcrossThreads) {
  const Scenario sc(kOpenField);
  const auto ref = sc.run("origin", "", "approach:target", true, 5);
  std::vector<sim::EpisodeResult> out(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { out[i] = sc.run("origin", "", "approach:target", true, 5); });
  for (auto& t : threads) t.join();
  for (const auto& r : out) EXPECT_TRUE(identical(ref.trace, r.trace));
}

TEST(Determinism, DifferentSeedsDiffer) {
  const Scenario sc(kOpenField);
  const auto a = sc.run("origin", "", "approach:target", true, 1);
  for (std::uint64_t seed : {2, 3, 1000}) {
    const auto b = sc.run("origin", "", "approach:target", true, seed);
    EXPECT_FALSE(identical(a.trace, b.trace)) << seed;
  }
}

TEST(Determinism, NoiseOffIgnoresTheSeed) {
  const Scenario sc(kOpenField);
  const auto a = sc.run("origin", "", "approach:target", false, 1);
  const auto b = sc.run("origin", "", "approach:target", false, 987654321);
  EXPECT_TRUE(identical(a.trace, b.trace));
  // ... and differs from a noisy run.
  EXPECT_FALSE(identical(a.trace, sc.run("origin", "", "approach:target", true, 1).trace));
}

}  // namespace
}  // namespace deixis::simtest
