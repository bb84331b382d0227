// The paper's routes in the Snell Engineering third floor (Crisman 1993,
// section 5, Figures 8 and 9), found by the planner with approaches only.
#include <gtest/gtest.h>

#include "deixis/geometry/free_space.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

class SnellRoutes : public ::testing::Test {
 protected:
  world::Environment env = load::load_environment(test::source_path("environments/snell_third_floor.yaml"));
  world::World world{env};
  robot::RobotProfile robot = robot::crisman1993();
  primitives::Catalog catalog = primitives::default_catalog();
  sim::Simulator sim{world, robot, catalog};
  geo::FreeSpace fs = plan::build_free_space(env, robot.radius);
  plan::EdgeCache cache;
  // Noise-free validation: the fewest commands (the paper's routes).
  plan::Plan plan(const std::string& goal) {
    plan::Bounds b;
    b.validate_noise = false;
    return plan::Planner(sim, fs, b, &cache)
        .plan(*env.find_start("elevators"), *env.find_goal(goal), *catalog.find_set("approach_only"));
  }
  void expect_catalog_landmarks(const plan::Plan& p) {
    for (const auto& c : p.commands) {
      EXPECT_EQ(c.primitive, "approach");
      for (const auto& l : c.landmarks) EXPECT_NE(env.find_landmark(l), nullptr) << l;
    }
  }
  sim::Outcome execute(const std::vector<sim::Command>& cmds, const std::string& goal, bool noise, std::uint64_t seed) {
    sim::Options opt;
    opt.noise = noise;
    opt.seed = seed;
    return sim.run(sim::start_state(*env.find_start("elevators")), cmds, opt, env.find_goal(goal)).outcome;
  }
};

TEST_F(SnellRoutes, ToTheSnellDanaDoorwayInThreeApproaches) {
  const auto p = plan("snell_dana_doorway");
  ASSERT_EQ(p.status, plan::Status::found) << p.detail;
  EXPECT_LE(p.commands.size(), 3u) << plan::plan_in_words(p.commands, env);
  expect_catalog_landmarks(p);
  // The paper's own route works too: the vending machine sign, the doorknob, the door sign.
  const std::vector<sim::Command> paper{
      {"approach", {"vending_machine_sign"}}, {"approach", {"doorknob"}}, {"approach", {"door_sign"}}};
  EXPECT_EQ(execute(paper, "snell_dana_doorway", false, 0), sim::Outcome::reached);
  EXPECT_EQ(execute(paper, "snell_dana_doorway", true, 7), sim::Outcome::reached);
}

TEST_F(SnellRoutes, ToTheOfficeInFourApproaches) {
  const auto p = plan("office");
  ASSERT_EQ(p.status, plan::Status::found) << p.detail;
  EXPECT_LE(p.commands.size(), 4u) << plan::plan_in_words(p.commands, env);
  expect_catalog_landmarks(p);
  // The paper's route: a fire alarm, the office door sign, a second fire alarm, the poster.
  const std::vector<sim::Command> paper{{"approach", {"fire_alarm_1"}},
                                        {"approach", {"office_door_sign"}},
                                        {"approach", {"fire_alarm_2"}},
                                        {"approach", {"office_poster"}}};
  EXPECT_EQ(execute(paper, "office", false, 0), sim::Outcome::reached);
}

}  // namespace
}  // namespace deixis
