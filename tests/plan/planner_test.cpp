// The operator model on purpose-built environments (tests/data/plan/).
#include <gtest/gtest.h>

#include "geometry/free_space.hpp"
#include "load/environment_file.hpp"
#include "plan/planner.hpp"
#include "primitives/catalog.hpp"
#include "robot/profile.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

struct Fixture {
  world::Environment env;
  world::World world;
  robot::RobotProfile robot = robot::crisman1993();
  primitives::Catalog catalog = primitives::default_catalog();
  sim::Simulator sim;
  geo::FreeSpace fs;
  plan::EdgeCache cache;

  explicit Fixture(const std::string& file)
      : env(load::load_environment(test::source_path("tests/data/plan/" + file))),
        world(env),
        sim(world, robot, catalog),
        fs(plan::build_free_space(env, robot.radius)) {}
  plan::Plan plan(const std::string& start, const std::string& goal, const std::string& set) {
    return plan::Planner(sim, fs, plan::Bounds{}, &cache).plan(*env.find_start(start), *env.find_goal(goal),
                                                                 *catalog.find_set(set));
  }
};

TEST(Planner, HiddenGoalNeedsAnIntermediateLandmark) {
  Fixture f("l_corridor.yaml");
  const auto p = f.plan("west", "north_end", "approach_only");
  ASSERT_EQ(p.status, plan::Status::found) << p.detail;
  ASSERT_GE(p.commands.size(), 2u);
  EXPECT_EQ(p.commands.front(), (sim::Command{"approach", {"corner_sign"}}));
  EXPECT_EQ(p.commands.back(), (sim::Command{"approach", {"end_sign"}}));
  // The end sign cannot be seen from the start: that is why the plan needs two commands.
  const auto vis = plan::Planner(f.sim, f.fs, {}, nullptr).visible_landmarks(sim::start_state(*f.env.find_start("west")));
  EXPECT_EQ(std::count(vis.begin(), vis.end(), "end_sign"), 0);
  EXPECT_GT(p.reference_length_m, 0);
  EXPECT_GE(p.nominal_path_length_m, p.reference_length_m * 0.95);
}

TEST(Planner, GapNarrowerThanTheRobotIsUnreachableThoughTheLandmarkIsVisible) {
  Fixture f("slit.yaml");
  const auto vis = plan::Planner(f.sim, f.fs, {}, nullptr).visible_landmarks(sim::start_state(*f.env.find_start("west")));
  ASSERT_EQ(vis, std::vector<std::string>{"beacon"});  // seen through the slit
  const auto p = f.plan("west", "east", "full");
  EXPECT_EQ(p.status, plan::Status::unreachable) << p.detail;
  EXPECT_EQ(p.expansions, 0u);  // the planner did not even try
  EXPECT_LT(p.reference_length_m, 0);
}

TEST(Planner, PassingABarrierNeedsPassPrimitives) {
  Fixture f("barrier.yaml");
  const auto only = f.plan("west", "behind", "approach_only");
  EXPECT_EQ(only.status, plan::Status::no_plan) << only.detail;
  const auto paper = f.plan("west", "behind", "paper");
  ASSERT_EQ(paper.status, plan::Status::found) << paper.detail;
  bool uses_pass = false;
  for (const auto& c : paper.commands) uses_pass = uses_pass || c.primitive == "pass_left" || c.primitive == "pass_right";
  EXPECT_TRUE(uses_pass) << plan::plan_in_words(paper.commands, f.env);
}

TEST(Planner, StartWithNothingInSight) {
  Fixture f("closet.yaml");
  const auto p = f.plan("closet", "room", "full");
  EXPECT_EQ(p.status, plan::Status::no_visible_landmark) << p.detail;
}

TEST(Planner, EdgeCacheIsSharedAndDoesNotChangeResults) {
  Fixture f("barrier.yaml");
  const auto first = f.plan("west", "behind", "paper");
  const auto misses = first.cache_misses;
  EXPECT_GT(misses, 0u);
  const auto again = f.plan("west", "behind", "paper");
  EXPECT_EQ(again.commands, first.commands);
  EXPECT_EQ(again.nominal_path_length_m, first.nominal_path_length_m);
  EXPECT_EQ(again.cache_misses, 0u);
  EXPECT_GT(again.cache_hits, 0u);
  // Without a cache the same plan comes out.
  const auto cold = plan::Planner(f.sim, f.fs, {}, nullptr)
                        .plan(*f.env.find_start("west"), *f.env.find_goal("behind"), *f.catalog.find_set("paper"));
  EXPECT_EQ(cold.commands, first.commands);
}

TEST(Planner, BoundsLimitTheSearch) {
  Fixture f("l_corridor.yaml");
  plan::Bounds b;
  b.max_commands = 1;
  const auto p = plan::Planner(f.sim, f.fs, b, nullptr)
                     .plan(*f.env.find_start("west"), *f.env.find_goal("north_end"), *f.catalog.find_set("full"));
  EXPECT_EQ(p.status, plan::Status::no_plan);
  EXPECT_NE(p.detail.find("at most 1 command"), std::string::npos) << p.detail;
}

TEST(Planner, PlanInWords) {
  world::Environment env;
  env.landmarks.push_back({"tv", "Television screen", {0, 0}, std::nullopt, {}});
  env.landmarks.push_back({"a", "Left jamb", {0, 0}, std::nullopt, {}});
  env.landmarks.push_back({"b", "", {0, 0}, std::nullopt, {}});
  const std::vector<sim::Command> cmds{{"approach", {"tv"}}, {"pass_left", {"tv"}}, {"go_between", {"a", "b"}}};
  EXPECT_EQ(plan::plan_in_words(cmds, env),
            "approach the Television screen, then pass left of the Television screen, then go between the Left jamb and b");
}

}  // namespace
}  // namespace deixis
