// Noise-free runs read the sonar only out to the range the mediator can tell
// apart (control::sonar_range_needed). That is a speed-up, not a model: every
// command must end exactly as with the whole scan (Sensing::indexed_full), in
// the bundled rooms and in generated and imported maps, for the primitives
// the planner issues, chained the way its searches chain them, and with the
// cone rule as well as the corridor.
#include <gtest/gtest.h>

#include <bit>
#include <string>
#include <tuple>
#include <vector>

#include "deixis/sensors/camera.hpp"
#include "sim/scenario.hpp"

namespace deixis::simtest {
namespace {

std::vector<double> fields(const sim::RobotState& s) {
  return {s.x,         s.y,         s.heading,          s.heading_rate,        s.speed,       s.cam_left.angle,
          s.cam_left.velocity, s.cam_right.angle, s.cam_right.velocity, s.head.angle, s.head.velocity, s.time};
}

struct Counts {
  int commands = 0, steps = 0, reached = 0;
};

// Up to `per_start` commands from each start, and one more from where each reached one ends.
Counts compare_runs(const Scenario& sc, int per_start) {
  const sim::Simulator full(*sc.world, sc.robot, sc.catalog, sim::Sensing::indexed_full);
  const auto& env = sc.world->env();
  Counts n;
  auto one = [&](const sim::RobotState& from, const sim::Command& c, sim::RobotState& end) {
    sim::RobotState a = from, b = from;
    const auto ra = sc.sim->run_command(a, c, nullptr, nullptr, 0);
    const auto rb = full.run_command(b, c, nullptr, nullptr, 0);
    ++n.commands;
    n.steps += static_cast<int>(rb.steps);
    EXPECT_EQ(ra.outcome, rb.outcome) << sim::to_string(c);
    EXPECT_EQ(ra.detail, rb.detail);
    EXPECT_EQ(ra.steps, rb.steps) << sim::to_string(c);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ra.path_length), std::bit_cast<std::uint64_t>(rb.path_length));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(ra.min_clearance), std::bit_cast<std::uint64_t>(rb.min_clearance));
    const auto fa = fields(a), fb = fields(b);
    for (size_t i = 0; i < fa.size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fa[i]), std::bit_cast<std::uint64_t>(fb[i])) << sim::to_string(c) << " field " << i;
    end = b;
    return rb.outcome == sim::Outcome::reached;
  };
  for (const auto& st : env.starts) {
    const auto s0 = sim::start_state(st);
    int issued = 0;
    for (const auto& l : env.landmarks) {
      if (issued >= per_start) break;
      if (!sensors::landmark_in_sight(*sc.world, l, l.at, {s0.x, s0.y}, sc.robot.tracking_range)) continue;
      for (const char* p : {"approach", "pass_left", "pass_right"}) {
        sim::RobotState end;
        ++issued;
        if (!one(s0, {p, {l.id}}, end)) continue;
        ++n.reached;
        // A second command from there, on the next landmark it sees.
        for (const auto& m : env.landmarks)
          if (m.id != l.id && sensors::landmark_in_sight(*sc.world, m, m.at, {end.x, end.y}, sc.robot.tracking_range)) {
            sim::RobotState end2;
            one(end, {"approach", {m.id}}, end2);
            break;
          }
      }
    }
  }
  return n;
}

TEST(ShortScan, SameRunsAsTheWholeScanInTheBundledRooms) {
  for (const char* env : {"environments/office_suite.yaml", "environments/living_room.yaml",
                          "environments/warehouse_hall.yaml", "environments/planetary_rock_field.yaml",
                          "environments/u_trap.yaml", "environments/snell_third_floor.yaml"}) {
    SCOPED_TRACE(env);
    const Scenario sc(env);
    const auto n = compare_runs(sc, 20);
    EXPECT_GT(n.commands, 10);
    EXPECT_GT(n.reached, 0);
  }
}

// Rooms nobody drew: one of each generated family, and two maps through the
// importers (Moving AI and ROS), written and read by the real binary.
TEST(ShortScan, SameRunsInGeneratedAndImportedMaps) {
  const auto dir = test::temp_dir("short-scan");
  std::vector<std::string> files;
  for (const char* family : {"office", "home", "maze", "warehouse", "rocks"}) {
    const auto r = test::run_deixis({"generate", family, "--seed", "41", "-o", dir + "/" + family});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files.push_back(dir + "/" + family + "/" + family + "_41.yaml");
  }
  for (const auto& [format, family, map] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"movingai", "maze", "maze_42.map"}, {"ros", "home", "home_42.yaml"}}) {
    const auto out = dir + "/" + format;
    auto r = test::run_deixis({"generate", family, "--seed", "42", "--format", format, "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> args{"import", format, out + "/" + map, "-o", out + "/imported.yaml"};
    if (format == "ros") args.insert(args.end(), {"--starts", "4"});
    r = test::run_deixis(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files.push_back(out + "/imported.yaml");
  }
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const Scenario sc(f);
    const auto n = compare_runs(sc, 20);
    EXPECT_GT(n.steps, 500);
  }
}

TEST(ShortScan, SameRunsWithTheConeRuleAndOtherSpeedLaws) {
  for (const Overrides& o : {Overrides{{"robot.mediator.corridor", 0}},
                             Overrides{{"robot.max_speed", 1.0}, {"robot.mediator.speed_gain", 2.0}},
                             Overrides{{"robot.mediator.lookahead_s", 1.0}, {"robot.mediator.safety_distance_m", 1.5}}}) {
    SCOPED_TRACE(o.front().first);
    const Scenario sc("environments/office_suite.yaml", o);
    const auto n = compare_runs(sc, 8);
    EXPECT_GT(n.reached, 0);
  }
}

}  // namespace
}  // namespace deixis::simtest
