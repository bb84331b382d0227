// The operator model on purpose-built environments (tests/data/plan/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/rng.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/sensors/camera.hpp"
#include "support/fixtures.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

struct Fixture {
  world::Environment env;
  robot::RobotProfile robot;
  primitives::Catalog catalog;
  world::World world;
  sim::Simulator sim;
  geo::FreeSpace fs;
  plan::EdgeCache cache;

  // bundled_profile: the robot and catalog files (catalog/), else the built-in defaults.
  explicit Fixture(const std::string& file, bool bundled_profile = false)
      : env(test::environment((file.find('/') == std::string::npos ? "tests/data/plan/" + file : file))),
        robot(bundled_profile ? test::robot_profile() : robot::crisman1993()),
        catalog(bundled_profile ? test::primitive_catalog()
                                : primitives::default_catalog()),
        world(env),
        sim(world, robot, catalog),
        fs(plan::build_free_space(env, robot.radius)) {}
  // An environment built in code, with the built-in robot and catalog.
  explicit Fixture(world::Environment e)
      : env(std::move(e)),
        robot(robot::crisman1993()),
        catalog(primitives::default_catalog()),
        world(env),
        sim(world, robot, catalog),
        fs(plan::build_free_space(env, robot.radius)) {}
  plan::Plan plan(const std::string& start, const std::string& goal, const std::string& set, plan::Bounds b = {}) {
    return plan::Planner(sim, fs, b, &cache).plan(*env.find_start(start), *env.find_goal(goal), *catalog.find_set(set));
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

TEST(Planner, SimulatedStepsCountOnlyTheWorkDone) {
  // plan::simulated_steps() is the work (bench's plan_steps_per_task_catalog):
  // edges taken from the cache and memoized plans add nothing to it.
  Fixture f("barrier.yaml");
  plan::PlanMemo memo;
  const plan::Planner p(f.sim, f.fs, {}, &f.cache, &memo);
  const auto& start = *f.env.find_start("west");
  const auto& goal = *f.env.find_goal("behind");
  const auto s0 = plan::simulated_steps();
  const auto first = p.plan(start, goal, *f.catalog.find_set("paper"));
  const auto s1 = plan::simulated_steps();
  EXPECT_GT(s1, s0);
  p.plan(start, goal, *f.catalog.find_set("paper"));  // memoized
  EXPECT_EQ(plan::simulated_steps(), s1);
  // A fresh memo with the same edge cache: only the validation runs again.
  plan::PlanMemo fresh;
  const auto again = plan::Planner(f.sim, f.fs, {}, &f.cache, &fresh).plan(start, goal, *f.catalog.find_set("paper"));
  EXPECT_EQ(again.commands, first.commands);
  EXPECT_EQ(again.cache_misses, 0u);
  EXPECT_LT(plan::simulated_steps() - s1, s1 - s0);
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

// The staircase needs exactly three approaches: with a bound of two the
// search proves there is no plan; with three it finds one.
TEST(Planner, ChainOfKCommandsIsNoPlanAtKMinusOneAndFoundAtK) {
  Fixture f("staircase.yaml");
  for (bool noise : {false, true}) {
    plan::Bounds b;
    b.validate_noise = noise;
    b.max_commands = 2;
    const auto two = f.plan("foot", "top", "approach_only", b);
    EXPECT_EQ(two.status, plan::Status::no_plan) << two.detail;
    EXPECT_TRUE(two.budget.empty());
    EXPECT_EQ(two.max_commands, 2);
    EXPECT_GT(two.best_distance_m, 0);
    b.max_commands = 3;
    const auto three = f.plan("foot", "top", "approach_only", b);
    ASSERT_EQ(three.status, plan::Status::found) << three.detail;
    EXPECT_EQ(three.commands.size(), 3u) << plan::plan_in_words(three.commands, f.env);
    EXPECT_EQ(three.best_distance_m, 0);
    // The plan is what the search simulated: the noise-free run from the true start reaches the goal.
    sim::Options nominal;
    nominal.noise = false;
    EXPECT_EQ(f.sim.run(sim::start_state(*f.env.find_start("foot")), three.commands, nominal, f.env.find_goal("top")).outcome,
              sim::Outcome::reached);
  }
  // A larger set proves the same (passing a sign does not shorten the stairs).
  plan::Bounds b;
  b.max_commands = 2;
  EXPECT_EQ(f.plan("foot", "top", "full", b).status, plan::Status::no_plan);
}

// A proof checked by brute force: every sequence of at most k commands
// (each on a landmark in sight where it starts, from the actual end state,
// without the search's merging of nearby states) misses the goal, wherever
// the planner says no_plan; and where it finds a plan, brute force finds one
// no shorter.
TEST(Planner, NoPlanAgreesWithEnumeratingEverySequence) {
  struct Case {
    const char* file;
    const char* start;
    const char* goal;
    const char* set;
    int k;
  };
  for (const Case& c : {Case{"staircase.yaml", "foot", "top", "approach_only", 2},
                        Case{"staircase.yaml", "foot", "top", "approach_only", 3},
                        Case{"barrier.yaml", "west", "behind", "approach_only", 3},
                        Case{"barrier.yaml", "west", "behind", "paper", 2}}) {
    Fixture f(c.file);
    plan::Bounds b;
    b.max_commands = c.k;
    b.validate_noise = false;
    const auto p = f.plan(c.start, c.goal, c.set, b);
    ASSERT_TRUE(p.status == plan::Status::found || p.status == plan::Status::no_plan) << p.detail;
    const plan::Planner planner(f.sim, f.fs, b);
    const auto* goal = f.env.find_goal(c.goal);
    int shortest = 0;  // 0: none within k
    std::function<void(const sim::RobotState&, int)> walk = [&](const sim::RobotState& s, int depth) {
      if (depth == c.k) return;
      for (const auto& prim : *f.catalog.find_set(c.set)) {
        if (!f.catalog.find(prim)->impl->moves() || f.catalog.find(prim)->impl->landmark_count() != 1) continue;
        for (const auto& l : planner.visible_landmarks(s)) {
          sim::RobotState t = s;
          if (f.sim.run_command(t, {prim, {l}}, nullptr, nullptr, 0).outcome != sim::Outcome::reached) continue;
          if (std::hypot(t.x - goal->at.x(), t.y - goal->at.y()) <= goal->radius &&
              (shortest == 0 || depth + 1 < shortest))
            shortest = depth + 1;
          walk(t, depth + 1);
        }
      }
    };
    walk(sim::start_state(*f.env.find_start(c.start)), 0);
    if (p.status == plan::Status::no_plan) {
      EXPECT_EQ(shortest, 0) << c.file << " " << c.set << " k=" << c.k << ": a sequence of " << shortest
                             << " reaches the goal, but the planner claims a proof";
    } else {
      ASSERT_GT(shortest, 0);
      EXPECT_EQ(static_cast<int>(p.commands.size()), shortest) << c.file << " " << c.set << " k=" << c.k;
    }
  }
}

// "found" without an accepted plan says whether the search was cut: stopped
// at the candidate cap, the plan keeps "max_validated" as its budget (a
// robust plan may exist); with every candidate validated and none accepted
// the budget is empty (none exists within the bounds).
TEST(Planner, UnacceptedPlanSaysWhetherTheSearchWasCut) {
  Fixture f("staircase.yaml");
  plan::Bounds b;
  b.max_commands = 3;
  b.min_success = 1.0;  // no run count can reach a lower bound of 1: nothing is ever accepted
  b.validation_runs = 3;
  b.max_validated = 1;
  b.fallback = plan::Fallback::none;
  const auto cut = f.plan("foot", "top", "approach_only", b);
  ASSERT_EQ(cut.status, plan::Status::found) << cut.detail;
  EXPECT_FALSE(cut.validation.accepted);
  EXPECT_EQ(cut.candidates, 1);
  EXPECT_EQ(cut.budget, "max_validated");
  EXPECT_NE(cut.detail.find("unknown whether a robust plan exists"), std::string::npos) << cut.detail;
  b.max_validated = 10000;
  Fixture g("staircase.yaml");
  const auto all = g.plan("foot", "top", "approach_only", b);
  ASSERT_EQ(all.status, plan::Status::found) << all.detail;
  EXPECT_FALSE(all.validation.accepted);
  EXPECT_GE(all.candidates, 1);
  EXPECT_EQ(all.budget, "") << all.detail;
  // The greedy fallback after the cut one validates every candidate too: the
  // same definite answer, said to be the fallback's.
  b.max_validated = 1;
  b.fallback = plan::Fallback::greedy;
  Fixture k("staircase.yaml");
  const auto fb = k.plan("foot", "top", "approach_only", b);
  ASSERT_EQ(fb.status, plan::Status::found) << fb.detail;
  EXPECT_FALSE(fb.validation.accepted);
  EXPECT_EQ(fb.budget, "") << fb.detail;
  EXPECT_EQ(fb.search, "greedy");
  EXPECT_NE(fb.detail.find("stopped at planner.max_validated candidates"), std::string::npos) << fb.detail;
  EXPECT_GE(fb.candidates, all.candidates);
  EXPECT_NE(fb.detail.find("greedy fallback"), std::string::npos) << fb.detail;
  b.fallback = plan::Fallback::none;
  // Accepted: nothing is unknown, whatever stopped the search.
  b.min_success = 0.0;
  b.max_validated = 1;
  Fixture h("staircase.yaml");
  const auto ok = h.plan("foot", "top", "approach_only", b);
  ASSERT_EQ(ok.status, plan::Status::found) << ok.detail;
  EXPECT_TRUE(ok.validation.accepted);
  EXPECT_EQ(ok.budget, "");
}

// With hundreds of landmarks, tens in sight (as in an imported map), the landmarks
// and commands a state offers are what the planner used to build whole: every
// landmark in the head's reach and in sight, nearest first (ties by id); then
// every command and pair, stably sorted by the farther landmark's rank, and
// the first max_candidates kept. The planner now makes them rank by rank.
TEST(Planner, CandidatesAreTheFirstOfEveryCommandAndPairNearestFirst) {
  world::Environment env = test::environment("environments/office_suite.yaml");
  const world::World probe(env);
  const geo::Box box = geo::bounding_box(env.boundary);
  Rng rng(5);
  auto uniform_point = [&] {
    return world::Vec2(box.xmin + rng.uniform() * box.width(), box.ymin + rng.uniform() * box.height());
  };
  for (int k = 0; env.landmarks.size() < 400; ++k) {
    const world::Vec2 p = uniform_point();
    if (!probe.inside_or_on_walls(p)) continue;
    std::optional<double> facing;
    if (k % 3 == 0) facing = (rng.uniform() * 2 - 1) * kPi;
    env.landmarks.push_back({fmt::format("extra_{:03d}", k), "", p, facing, {}});
  }
  Fixture f(env);
  const auto& P = f.robot;
  const double reach = P.head_pan.max + P.camera_left.max + P.camera.fov / 2;
  int crowded = 0, pairs_cut = 0;
  for (int n = 0; n < 40;) {
    const world::Vec2 p = uniform_point();
    if (!f.world.in_free_space(p, P.radius)) continue;
    ++n;
    sim::RobotState s;
    s.x = p.x();
    s.y = p.y();
    s.heading = (rng.uniform() * 2 - 1) * kPi;
    std::vector<std::pair<double, std::string>> seen;
    for (const auto& l : f.env.landmarks) {
      const double bearing = wrap_pi(std::atan2(l.at.y() - s.y, l.at.x() - s.x) - s.heading);
      if (std::abs(bearing) > reach || !sensors::landmark_in_sight(f.world, l, l.at, p, P.tracking_range)) continue;
      seen.emplace_back((l.at - p).norm(), l.id);
    }
    std::sort(seen.begin(), seen.end());
    std::vector<std::string> vis;
    for (const auto& [d, id] : seen) vis.push_back(id);
    ASSERT_EQ(plan::Planner(f.sim, f.fs, {}).visible_landmarks(s), vis);
    crowded += vis.size() >= 20;
    for (const char* set_name : {"paper", "full"}) {
      const auto& set = *f.catalog.find_set(set_name);
      std::vector<std::pair<size_t, sim::Command>> ranked;
      for (const auto& pname : set) {
        const auto* e = f.catalog.find(pname);
        if (!e->impl->moves()) continue;
        if (e->impl->landmark_count() == 1)
          for (size_t j = 0; j < vis.size(); ++j) ranked.push_back({j, {pname, {vis[j]}}});
        if (e->impl->landmark_count() == 2)
          for (size_t i = 0; i < vis.size(); ++i)
            for (size_t j = i + 1; j < vis.size(); ++j) {
              const double w = (f.env.find_landmark(vis[i])->at - f.env.find_landmark(vis[j])->at).norm();
              if (w > 2 * P.radius && w < plan::Bounds{}.max_gap) ranked.push_back({j, {pname, {vis[i], vis[j]}}});
            }
      }
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (int cap : {0, 1, 7, 40, 100000}) {
        plan::Bounds b;
        b.max_candidates = cap;
        std::vector<sim::Command> want;
        for (const auto& [r, c] : ranked)
          if (static_cast<int>(want.size()) < cap) want.push_back(c);
        bool cut = false;
        const auto got = plan::Planner(f.sim, f.fs, b).candidates(s, set, &cut);
        ASSERT_EQ(got, want) << set_name << " cap " << cap << " at (" << s.x << ", " << s.y << ")";
        EXPECT_EQ(cut, ranked.size() > static_cast<size_t>(cap)) << set_name << " cap " << cap;
        if (cap == 40 && ranked.size() > 40 && want.back().landmarks.size() == 2) ++pairs_cut;
      }
    }
  }
  // The sample reached what the rank-by-rank order must get right.
  EXPECT_GE(crowded, 10);
  EXPECT_GE(pairs_cut, 5);
}

// A proof is about the nearest max_candidates commands of each state: where
// the cap left commands out, the no_plan detail says at how many states.
TEST(Planner, NoPlanSaysWhereTheCandidateCapLeftCommandsOut) {
  Fixture f("barrier.yaml");
  const auto all = f.plan("west", "behind", "approach_only");
  ASSERT_EQ(all.status, plan::Status::no_plan) << all.detail;
  EXPECT_EQ(all.capped, 0u);
  EXPECT_EQ(all.detail.find("max_candidates"), std::string::npos) << all.detail;
  plan::Bounds b;
  b.max_candidates = 1;
  Fixture g("barrier.yaml");
  const auto one = g.plan("west", "behind", "approach_only", b);
  ASSERT_EQ(one.status, plan::Status::no_plan) << one.detail;  // fewer commands: still none
  EXPECT_GE(one.capped, 1u);
  EXPECT_LE(one.capped, one.expansions);
  EXPECT_NE(one.detail.find(fmt::format("at {} of the {} states expanded more commands were in sight than "
                                        "planner.max_candidates (1): only the nearest were tried",
                                        one.capped, one.expansions)),
            std::string::npos)
      << one.detail;
}

// The model's bounds (Primitive::reach and end_radius) hold for the commands
// the planner simulates in the bundled environments: none was left uncounted.
TEST(Planner, CommandsStayWithinTheModelsBoundsInBundledRooms) {
  for (const char* file : {"environments/living_room.yaml", "environments/u_trap.yaml"}) {
    Fixture f(file);
    for (const auto& s : f.env.starts)
      for (const auto& g : f.env.goals) {
        const auto p = f.plan(s.id, g.id, "paper");
        EXPECT_EQ(p.excluded, 0) << file << " " << s.id << "->" << g.id << ": " << p.excluded_example;
      }
  }
}

TEST(Planner, TinyBudgetIsUnknownNeverNoPlan) {
  Fixture f("staircase.yaml");
  plan::Bounds b;
  b.max_expansions = 1;
  b.fallback = plan::Fallback::none;
  const auto e = f.plan("foot", "top", "approach_only", b);
  EXPECT_EQ(e.status, plan::Status::budget_exhausted) << e.detail;
  EXPECT_EQ(e.budget, "max_expansions");
  EXPECT_EQ(e.expansions, 1u);
  EXPECT_EQ(e.search, "fewest_commands");
  // The greedy fallback has a budget of its own, and says so when it too runs out.
  b.fallback = plan::Fallback::greedy;
  Fixture g("staircase.yaml");
  const auto eg = g.plan("foot", "top", "approach_only", b);
  EXPECT_EQ(eg.status, plan::Status::budget_exhausted) << eg.detail;
  EXPECT_EQ(eg.budget, "max_expansions");
  EXPECT_EQ(eg.expansions, 2u);
  EXPECT_EQ(eg.search, "greedy");
  EXPECT_NE(eg.detail.find("then the greedy fallback"), std::string::npos) << eg.detail;
  EXPECT_GT(e.best_distance_m, 0);
  EXPECT_LT(e.best_distance_m, 15);  // progress: the first sign is closer to the goal than the start
  b = {};
  b.max_plan_steps = 10;
  const auto s = f.plan("foot", "top", "paper", b);
  EXPECT_EQ(s.status, plan::Status::budget_exhausted) << s.detail;
  EXPECT_EQ(s.budget, "max_plan_steps");
  EXPECT_NE(s.detail.find("unknown"), std::string::npos) << s.detail;
}

// The greedy fallback: where the fewest-commands search ran out of its
// budget before a plan was accepted, a second search, best first toward the
// goal with budgets of its own, finds a robust plan (at least as long as the
// fewest-commands one). Where the first search was not cut, the fallback
// does not run and changes nothing.
TEST(Planner, GreedyFallbackAnswersWhereTheCutSearchLeftUnknown) {
  const std::string file = "environments/office_suite.yaml";
  Fixture full(file);
  const auto best = full.plan("reception_desk", "meeting_room", "paper");
  ASSERT_EQ(best.status, plan::Status::found) << best.detail;
  ASSERT_TRUE(best.validation.accepted) << best.detail;
  EXPECT_EQ(best.search, "fewest_commands");
  int rescued = 0;
  for (std::uint64_t budget : {4u, 16u, 64u, 256u}) {
    plan::Bounds b;
    b.max_expansions = budget;
    b.fallback = plan::Fallback::none;
    Fixture f(file), g(file);
    const auto cut = f.plan("reception_desk", "meeting_room", "paper", b);
    b.fallback = plan::Fallback::greedy;
    const auto fb = g.plan("reception_desk", "meeting_room", "paper", b);
    if (cut.budget.empty()) {  // not cut: the fallback never ran
      EXPECT_EQ(fb.search, "fewest_commands");
      EXPECT_EQ(fb.detail, cut.detail);
      EXPECT_EQ(fb.commands, cut.commands);
      continue;
    }
    EXPECT_EQ(cut.search, "fewest_commands");
    EXPECT_EQ(fb.search, "greedy") << budget;
    EXPECT_NE(fb.detail.find("search stopped at the budget " + cut.budget), std::string::npos) << fb.detail;
    EXPECT_LE(fb.expansions, cut.expansions + budget);  // its own budget, no more
    if (fb.status == plan::Status::found && fb.validation.accepted) {
      ++rescued;
      EXPECT_EQ(fb.budget, "") << fb.detail;
      EXPECT_GE(fb.commands.size(), best.commands.size()) << budget << ": shorter than the fewest commands";
      EXPECT_NE(fb.detail.find("not known to have the fewest commands"), std::string::npos) << fb.detail;
    } else {
      EXPECT_TRUE(fb.status == plan::Status::budget_exhausted || fb.status == plan::Status::found) << fb.detail;
    }
  }
  EXPECT_GT(rescued, 0) << "no budget at which the cut search left unknown what the fallback found";
}

TEST(Planner, AutoCommandBoundFollowsTheReferenceLength) {
  Fixture f("staircase.yaml");
  plan::Bounds b;
  b.max_commands = 2;
  b.max_commands_auto = true;
  const plan::Planner p(f.sim, f.fs, b);
  // Two commands per tracking range of the shortest path, two more, at least max_commands.
  EXPECT_EQ(p.command_bound(0.0), 2);
  EXPECT_EQ(p.command_bound(15.0), 4);
  EXPECT_EQ(p.command_bound(84.0), 14);
  EXPECT_EQ(p.command_bound(1e6), 24);
  const auto found = f.plan("foot", "top", "approach_only", b);  // 15.2 m: bound 5
  EXPECT_EQ(found.max_commands, 5);
  EXPECT_EQ(found.status, plan::Status::found) << found.detail;
}

// Without noise the first plan found is taken: fewest commands.
TEST(Planner, WithoutNoiseOneNominalRunJudgesAPlan) {
  Fixture f("staircase.yaml");
  plan::Bounds b;
  b.validate_noise = false;
  const auto p = f.plan("foot", "top", "approach_only", b);
  ASSERT_EQ(p.status, plan::Status::found);
  EXPECT_EQ(p.validation.runs, 1);
  EXPECT_TRUE(p.validation.accepted);
  EXPECT_EQ(p.rollouts, 0u);
  EXPECT_EQ(p.candidates, 1);
}

// Robust over short: wherever the fewest-commands plan (chosen without noise)
// fails its validation, the validated choice is at least as robust, and on
// some pairs of the bundled living room it is another plan, accepted.
TEST(Planner, RobustPlanIsChosenOverAFragileShorterOne) {
  int replaced = 0;
  for (const char* file : {"environments/living_room.yaml"}) {
    Fixture f(file, true);
    for (const auto& s : f.env.starts)
      for (const auto& g : f.env.goals) {
        plan::Bounds off;
        off.validate_noise = false;
        const auto nominal = f.plan(s.id, g.id, "paper", off);
        if (nominal.status != plan::Status::found) continue;
        const auto robust = f.plan(s.id, g.id, "paper");
        ASSERT_EQ(robust.status, plan::Status::found) << s.id << "->" << g.id;
        const auto fragile = plan::Planner(f.sim, f.fs, plan::Bounds{}).validate(s, g, nominal.commands, 0);
        EXPECT_GE(robust.validation.lower, fragile.lower) << file << " " << s.id << "->" << g.id;
        if (!fragile.accepted && robust.validation.accepted) {
          EXPECT_NE(robust.commands, nominal.commands) << s.id << "->" << g.id;
          EXPECT_GE(robust.commands.size(), nominal.commands.size()) << s.id << "->" << g.id;  // it came first
          ++replaced;
        }
      }
  }
  EXPECT_GT(replaced, 0) << "no pair with a fragile shortest plan and a robust longer one: nothing was tested";
}

// On every pair, a superset chooses a plan validated at least as well as its
// subset's (same pair, same validation seeds), and existence never shrinks.
TEST(Planner, SupersetNeverChoosesALessRobustPlan) {
  for (const char* file : {"environments/living_room.yaml", "barrier.yaml", "l_corridor.yaml"}) {
    Fixture f(file);
    for (const auto& s : f.env.starts)
      for (const auto& g : f.env.goals) {
        const auto only = f.plan(s.id, g.id, "approach_only");
        const auto paper = f.plan(s.id, g.id, "paper");
        const auto full = f.plan(s.id, g.id, "full");
        if (only.status == plan::Status::found) {
          ASSERT_EQ(paper.status, plan::Status::found) << file << " " << s.id << "->" << g.id;
          EXPECT_GE(paper.validation.lower, only.validation.lower) << file << " " << s.id << "->" << g.id;
        }
        if (paper.status == plan::Status::found) {
          ASSERT_EQ(full.status, plan::Status::found) << file << " " << s.id << "->" << g.id;
          EXPECT_GE(full.validation.lower, paper.validation.lower) << file << " " << s.id << "->" << g.id;
        }
      }
  }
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
