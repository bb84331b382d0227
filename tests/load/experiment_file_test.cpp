// Experiment files, task expansion, stable ids and seeds, sweep grids and
// located errors for every class of bad experiment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "deixis/common/error.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/experiment_file.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

using ::testing::HasSubstr;
using test::source_path;

// Two small rooms in a private folder (bare names resolve there).
const char* kRoomA = R"(name: room_a
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: box
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
landmarks:
  - {id: exit_sign, at: [5, 8], facing: 270}
  - {id: box_corner, at: [6, 5]}
starts:
  - {id: door, at: [1, 1], heading: 90}
  - {id: window, at: [9, 1], heading: 90}
goals:
  - {id: corner, at: [9, 7], radius: 0.5}
  - {id: desk, at: [1, 7], radius: 0.5}
)";
const char* kRoomB = R"(name: room_b
boundary: [[0, 0], [6, 0], [6, 6], [0, 6]]
landmarks:
  - {id: lamp, at: [3, 6], facing: 270}
starts:
  - {id: door, at: [0.6, 0.6], heading: 45}
goals:
  - {id: sofa, at: [5, 5], radius: 0.5}
)";

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("experiment");
    std::filesystem::create_directories(dir_ + "/envs");
    test::write_temp_file(dir_ + "/envs", "room_a.yaml", kRoomA);
    test::write_temp_file(dir_ + "/envs", "room_b.yaml", kRoomB);
    opt_.catalog_dir = source_path("catalog");
    opt_.environments_dir = dir_ + "/envs";
  }
  load::ExperimentCheck check(const std::string& text) {
    const std::string f = test::write_temp_file(dir_, "exp.yaml", text);
    return load::check_experiment_file(f, opt_);
  }
  experiment::Spec load(const std::string& text) {
    auto c = check(text);
    EXPECT_TRUE(c.spec) << join_lines(c.problems);
    return c.spec ? *c.spec : experiment::Spec{};
  }
  // The single problem expected of a bad experiment: in exp.yaml, at `line`, under `path`.
  void expect_error(const std::string& text, int line, const std::string& path, const std::string& words) {
    auto c = check(text);
    EXPECT_FALSE(c.spec);
    bool found = false;
    for (const auto& d : c.problems)
      found = found || (d.file == dir_ + "/exp.yaml" && d.line == line && d.column > 0 && d.path == path &&
                        d.message.find(words) != std::string::npos);
    EXPECT_TRUE(found) << "wanted exp.yaml:" << line << ": " << path << ": ..." << words << "...\ngot:\n"
                       << join_lines(c.problems);
  }
  std::string dir_;
  load::ExperimentOptions opt_;
};

const char* kBase = "name: t\nenvironments: [room_a, room_b]\nprimitive_sets: [approach_only, paper]\nrepetitions: 3\nseed: 5\n";

TEST_F(ExperimentTest, LoadsWithDefaults) {
  const auto s = load(kBase);
  EXPECT_EQ(s.name, "t");
  ASSERT_EQ(s.environments.size(), 2u);
  EXPECT_EQ(s.environments[0].name, "room_a");
  EXPECT_FALSE(s.environments[0].file_hash.empty());
  EXPECT_EQ(s.primitive_sets, (std::vector<std::string>{"approach_only", "paper"}));
  EXPECT_EQ(s.repetitions, 3);
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.traces, 1);
  EXPECT_EQ(s.planner.max_commands, 6);
  EXPECT_EQ(s.robot_profile.name, "crisman1993");
  EXPECT_TRUE(s.sweep.empty());
}

TEST_F(ExperimentTest, PathsAndGlobsAreTakenAsTheyAre) {
  const auto s = load("environments:\n  - " + dir_ + "/envs/room_a.yaml\n  - " + dir_ +
                      "/envs/room_*.yaml\nprimitive_sets: [paper]\n");
  ASSERT_EQ(s.environments.size(), 2u);  // the glob and the explicit path name room_a once
  EXPECT_EQ(s.environments[0].name, "room_a");
  EXPECT_EQ(s.environments[1].name, "room_b");
}

TEST_F(ExperimentTest, ExpansionOrderIsEnvironmentPointStartGoalSet) {
  const auto s = load(std::string(kBase) + "sweep:\n  robot.max_speed: [1, 2]\n");
  const auto pts = experiment::sweep_points(s);
  const auto tasks = experiment::expand(s, pts);
  // room_a: 2 points x 2 starts x 2 goals x 2 sets; room_b: 2 x 1 x 1 x 2
  ASSERT_EQ(tasks.size(), 16u + 4u);
  std::vector<std::string> got;
  for (size_t i = 0; i < 9; ++i)
    got.push_back(s.environments[tasks[i].env].name + "/" + pts[tasks[i].point].json + "/" + tasks[i].start + "/" +
                  tasks[i].goal + "/" + tasks[i].primitive_set);
  EXPECT_EQ(got, (std::vector<std::string>{
                     R"(room_a/{"robot.max_speed":1.0}/door/corner/approach_only)",
                     R"(room_a/{"robot.max_speed":1.0}/door/corner/paper)",
                     R"(room_a/{"robot.max_speed":1.0}/door/desk/approach_only)",
                     R"(room_a/{"robot.max_speed":1.0}/door/desk/paper)",
                     R"(room_a/{"robot.max_speed":1.0}/window/corner/approach_only)",
                     R"(room_a/{"robot.max_speed":1.0}/window/corner/paper)",
                     R"(room_a/{"robot.max_speed":1.0}/window/desk/approach_only)",
                     R"(room_a/{"robot.max_speed":1.0}/window/desk/paper)",
                     R"(room_a/{"robot.max_speed":2.0}/door/corner/approach_only)",
                 }));
  EXPECT_EQ(s.environments[tasks.back().env].name, "room_b");
}

TEST_F(ExperimentTest, TaskIdIsAStableHashOfTheTaskIdentity) {
  const auto s = load(kBase);
  const auto tasks = experiment::expand(s, experiment::sweep_points(s));
  const auto& t = tasks.front();
  const auto& env = s.environments[t.env];
  // The documented recipe, spelled out: any change to it changes every stored id.
  StableHasher h;
  h.add(std::string_view("deixis.task.v1")).add(std::uint64_t{5}).add(env.name).add(env.file_hash).add(t.start)
      .add(t.goal).add(t.primitive_set).add(std::string("{}"));
  EXPECT_EQ(t.hash, h.digest());
  EXPECT_EQ(t.id, hex64(h.digest()));
  EXPECT_EQ(t.hash, experiment::task_hash(5, env.name, env.file_hash, t.start, t.goal, t.primitive_set, "{}"));
  // A fixed value: XXH3 is the same on every platform and build.
  EXPECT_EQ(experiment::task_hash(1, "room", "0123456789abcdef", "door", "sofa", "paper", "{}"),
            0x3487b59765fbfd36ULL);
  EXPECT_EQ(experiment::repetition_seed("0011223344556677", 3), 0x4f5c23c146621818ULL);
}

TEST_F(ExperimentTest, IdsDoNotDependOnListingOrder) {
  const auto a = load(std::string(kBase) + "sweep:\n  robot.max_speed: [1, 2]\n  primitives.approach.stop_distance_m: [0.5, 1]\n");
  const auto b = load(
      "name: t\nenvironments: [room_b, room_a]\nprimitive_sets: [paper, approach_only]\nrepetitions: 3\nseed: 5\n"
      "sweep:\n  primitives.approach.stop_distance_m: [1, 0.5]\n  robot.max_speed: [2, 1]\n");
  auto ids = [](const experiment::Spec& s) {
    std::vector<std::string> out;
    for (const auto& t : experiment::expand(s, experiment::sweep_points(s))) out.push_back(t.id);
    return out;
  };
  auto ia = ids(a), ib = ids(b);
  EXPECT_NE(ia, ib);  // another order...
  std::sort(ia.begin(), ia.end());
  std::sort(ib.begin(), ib.end());
  EXPECT_EQ(ia, ib);  // ... of the same tasks
  EXPECT_EQ(std::set<std::string>(ia.begin(), ia.end()).size(), ia.size());
  EXPECT_EQ(experiment::config_hash(experiment::config_json(a)), experiment::config_hash(experiment::config_json(b)));
}

TEST_F(ExperimentTest, IdsChangeWithWhatDecidesTheResult) {
  auto first_id = [&](const std::string& text) {
    const auto s = load(text);
    return experiment::expand(s, experiment::sweep_points(s)).front().id;
  };
  const std::string base = first_id(kBase);
  EXPECT_EQ(base, first_id(kBase));
  EXPECT_NE(base, first_id("name: t\nenvironments: [room_a]\nprimitive_sets: [approach_only]\nseed: 6\n"));
  // The environment file's bytes are part of the identity.
  test::write_temp_file(dir_ + "/envs", "room_a.yaml", std::string(kRoomA) + "# edited\n");
  EXPECT_NE(base, first_id(kBase));
}

TEST_F(ExperimentTest, RepetitionSeedsAreDistinctAndStable) {
  std::set<std::uint64_t> seeds;
  for (int r = 0; r < 100; ++r) seeds.insert(experiment::repetition_seed("5d195fa84c1737ed", r));
  EXPECT_EQ(seeds.size(), 100u);
  EXPECT_EQ(experiment::repetition_seed("5d195fa84c1737ed", 7), experiment::repetition_seed("5d195fa84c1737ed", 7));
  EXPECT_NE(experiment::repetition_seed("5d195fa84c1737ed", 0), experiment::repetition_seed("5d195fa84c1737ee", 0));
}

TEST_F(ExperimentTest, SweepIsACartesianProductWithCanonicalPoints) {
  const auto s = load(std::string(kBase) +
                      "sweep:\n  robot.joints.head_pan.rate: [5, 10, 50]\n  primitives.approach.stop_distance_m: [0.5, 1.5]\n");
  const auto pts = experiment::sweep_points(s);
  ASSERT_EQ(pts.size(), 6u);
  std::set<std::string> js;
  for (const auto& p : pts) {
    js.insert(p.json);
    ASSERT_EQ(p.values.size(), 2u);
    // Keys sorted, whatever the file's order.
    EXPECT_EQ(p.json.find("primitives."), 2u) << p.json;
    EXPECT_EQ(nlohmann::json::parse(p.json).size(), 2u);
  }
  EXPECT_EQ(js.size(), 6u);
  EXPECT_EQ(pts[0].json, R"({"primitives.approach.stop_distance_m":0.5,"robot.joints.head_pan.rate":5.0})");
  EXPECT_EQ(pts[1].json, R"({"primitives.approach.stop_distance_m":1.5,"robot.joints.head_pan.rate":5.0})");
  EXPECT_EQ(pts[5].json, R"({"primitives.approach.stop_distance_m":1.5,"robot.joints.head_pan.rate":50.0})");
  // A point applied to the experiment's robot and catalog.
  auto r = s.robot_profile;
  auto c = s.catalog;
  experiment::apply_point(pts[5], r, c);
  EXPECT_DOUBLE_EQ(r.head_pan.rate, 50.0);
  EXPECT_DOUBLE_EQ(c.find("approach")->params.stop_distance, 1.5);
  EXPECT_EQ(experiment::expand(s, pts).size(), 6u * 10u);
}

TEST_F(ExperimentTest, VariantsAreExplicitPointsTimesTheGrid) {
  const auto s = load(std::string(kBase) +
                      "variants:\n"
                      "  - {robot.joints.head_pan.rate: 10, robot.joints.base.rate: 10}\n"
                      "  - {robot.joints.head_pan.rate: 10, robot.joints.base.rate: 5}\n"
                      "sweep:\n  robot.max_speed: [1, 2]\n");
  const auto pts = experiment::sweep_points(s);
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0].json, R"({"robot.joints.base.rate":10.0,"robot.joints.head_pan.rate":10.0,"robot.max_speed":1.0})");
  EXPECT_EQ(pts[3].json, R"({"robot.joints.base.rate":5.0,"robot.joints.head_pan.rate":10.0,"robot.max_speed":2.0})");
}

TEST_F(ExperimentTest, FixedParamsAreAppliedAndRecorded) {
  opt_.params = {{"robot.joints.base.rate", 4}};
  const auto s = load(std::string(kBase) + "params:\n  robot.max_speed: 2.5\n");
  EXPECT_DOUBLE_EQ(s.robot_profile.max_speed, 2.5);
  EXPECT_DOUBLE_EQ(s.robot_profile.base.rate, 4);
  const auto j = nlohmann::json::parse(experiment::config_json(s));
  EXPECT_EQ(j["params"]["robot.max_speed"], 2.5);
  EXPECT_EQ(j["params"]["robot.joints.base.rate"], 4.0);
  EXPECT_EQ(j["robot"]["params"]["max_speed"], 2.5);
  // A fixed override changes the definition (the store refuses to mix them).
  opt_.params.clear();
  EXPECT_NE(experiment::config_json(s), experiment::config_json(load(kBase)));
}

TEST_F(ExperimentTest, PlannerFallbackIsReadCheckedAndPartOfTheDefinition) {
  const auto d = load(kBase);
  EXPECT_EQ(d.planner.fallback, plan::Fallback::greedy);
  const auto n = load(std::string(kBase) + "planner:\n  fallback: none\n");
  EXPECT_EQ(n.planner.fallback, plan::Fallback::none);
  EXPECT_EQ(nlohmann::json::parse(experiment::config_json(d))["planner"]["fallback"], "greedy");
  EXPECT_NE(experiment::config_json(d), experiment::config_json(n));
  expect_error(std::string(kBase) + "planner:\n  fallback: astar\n", 7, "$.planner.fallback", "greedy or none");
}

TEST_F(ExperimentTest, PairsCanBeRestricted) {
  const auto s = load(std::string(kBase) + "starts: [door]\ngoals: [corner, sofa]\n");
  const auto tasks = experiment::expand(s, experiment::sweep_points(s));
  ASSERT_EQ(tasks.size(), 4u);  // room_a door->corner, room_b door->sofa, x 2 sets
  for (const auto& t : tasks) EXPECT_EQ(t.start, "door");
}

TEST_F(ExperimentTest, ShardsPartitionTheTasks) {
  const auto s = load(std::string(kBase) + "sweep:\n  robot.max_speed: [1, 2, 3]\n");
  const auto tasks = experiment::expand(s, experiment::sweep_points(s));
  for (int n : {1, 2, 3, 7}) {
    std::multiset<std::string> all;
    for (int k = 0; k < n; ++k)
      for (const auto& t : tasks)
        if (experiment::in_shard(t, k, n)) all.insert(t.id);
    EXPECT_EQ(all.size(), tasks.size()) << n;
    EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), tasks.size()) << n;
  }
  EXPECT_THROW(experiment::in_shard(tasks[0], 2, 2), deixis::Error);
}

TEST_F(ExperimentTest, BundledExperimentsLoad) {
  load::ExperimentOptions bundled;
  bundled.catalog_dir = source_path("catalog");
  bundled.environments_dir = source_path("environments");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(test::source_dir());  // globs are relative to the working directory
  for (const char* f : {"experiments/catalog.yaml", "experiments/smoke.yaml", "experiments/stability.yaml"}) {
    auto c = load::check_experiment_file(f, bundled);
    EXPECT_TRUE(c.spec) << f << "\n" << join_lines(c.problems);
  }
  auto cat = load::check_experiment_file("experiments/catalog.yaml", bundled);
  std::filesystem::current_path(cwd);
  ASSERT_TRUE(cat.spec);
  EXPECT_EQ(cat.spec->repetitions, 10);
  EXPECT_EQ(cat.spec->seed, 1u);
  EXPECT_EQ(cat.spec->primitive_sets, (std::vector<std::string>{"approach_only", "paper", "full"}));
  EXPECT_EQ(cat.spec->environments.size(), std::distance(std::filesystem::directory_iterator(source_path("environments")),
                                                         std::filesystem::directory_iterator{}));
}

// ---- bad experiments: each names the file, line, key path and what is wrong

TEST_F(ExperimentTest, UnknownKey) {
  expect_error(std::string(kBase) + "repetition: 4\n", 6, "$.repetition", "did you mean 'repetitions'");
  expect_error(std::string(kBase) + "planner:\n  max_comands: 4\n", 7, "$.planner.max_comands", "unknown key");
}

TEST_F(ExperimentTest, UnknownPrimitiveSet) {
  expect_error("environments: [room_a]\nprimitive_sets: [approach_only, papr]\n", 2, "$.primitive_sets[1]",
               "no primitive set named 'papr'");
  expect_error("environments: [room_a]\nprimitive_sets: [paper, paper]\n", 2, "$.primitive_sets[1]", "listed twice");
}

TEST_F(ExperimentTest, UnknownRobot) {
  expect_error(std::string(kBase) + "robot: crisman1994\n", 6, "$.robot", "no robot named 'crisman1994'");
}

TEST_F(ExperimentTest, UnknownEnvironmentAndEmptyGlob) {
  expect_error("environments:\n  - room_a\n  - room_c\nprimitive_sets: [paper]\n", 3, "$.environments[1]",
               "no environment named 'room_c'");
  expect_error("environments: [" + dir_ + "/envs/*.yml]\nprimitive_sets: [paper]\n", 1, "$.environments[0]",
               "matches no file");
  expect_error("environments: [" + dir_ + "/envs/nothere.yaml]\nprimitive_sets: [paper]\n", 1, "$.environments[0]",
               "does not exist");
  expect_error("environments: []\nprimitive_sets: [paper]\n", 1, "$.environments", "at least one");
}

TEST_F(ExperimentTest, UnknownParameterPath) {
  expect_error(std::string(kBase) + "sweep:\n  robot.joints.head.rate: [1, 2]\n", 7, "$.sweep.robot.joints.head.rate",
               "unknown robot parameter");
  expect_error(std::string(kBase) + "params:\n  primitives.approach.stop: 1\n", 7, "$.params.primitives.approach.stop",
               "unknown primitive parameter");
  expect_error(std::string(kBase) + "sweep:\n  speed: [1]\n", 7, "$.sweep.speed", "paths start with robot.");
}

TEST_F(ExperimentTest, UnknownStartOrGoal) {
  expect_error(std::string(kBase) + "starts: [door, porch]\n", 6, "$.starts[1]", "start 'porch'");
  expect_error(std::string(kBase) + "goals: [sofa, corne]\n", 6, "$.goals[1]", "did you mean 'corner'");
}

TEST_F(ExperimentTest, WrongTypes) {
  expect_error(std::string(kBase) + "traces: many\n", 6, "$.traces", "expected a number");
  expect_error("environments: room_a\nprimitive_sets: [paper]\n", 1, "$.environments", "expected a list");
  expect_error(std::string(kBase) + "sweep:\n  robot.max_speed: 2\n", 7, "$.sweep.robot.max_speed", "expected a list");
  expect_error(std::string(kBase) + "sweep:\n  robot.max_speed: [1, \"fast\"]\n", 7, "$.sweep.robot.max_speed[1]",
               "quoted string");
  expect_error("environments: [room_a]\nprimitive_sets: [paper]\nrepetitions: 2.5\n", 3, "$.repetitions",
               "whole number");
}

TEST_F(ExperimentTest, NaNAndOutOfRangeValues) {
  expect_error(std::string(kBase) + "sweep:\n  robot.max_speed: [1, .nan]\n", 7, "$.sweep.robot.max_speed[1]",
               "not a finite number");
  expect_error(std::string(kBase) + "sweep:\n  robot.radius: [0.2, -1]\n", 7, "$.sweep.robot.radius[1]", "radius");
  expect_error(std::string(kBase) + "params:\n  robot.max_speed: -3\n", 7, "$.params.robot.max_speed", "max_speed");
  expect_error("environments: [room_a]\nprimitive_sets: [paper]\nrepetitions: 0\n", 3, "$.repetitions",
               "between 1 and");
  expect_error("environments: [room_a]\nprimitive_sets: [paper]\nrepetitions: 2\ntraces: 3\n", 4, "$.traces",
               "cannot exceed repetitions");
  expect_error(std::string(kBase) + "planner:\n  max_commands: 0\n", 7, "$.planner.max_commands", "between 1 and 40");
}

TEST_F(ExperimentTest, EmptyOrRepeatedSweeps) {
  expect_error(std::string(kBase) + "sweep:\n  robot.max_speed: []\n", 7, "$.sweep.robot.max_speed", "at least one value");
  expect_error(std::string(kBase) + "sweep: {}\n", 6, "$.sweep", "the sweep is empty");
  expect_error(std::string(kBase) + "sweep:\n  robot.max_speed: [1, 2, 1]\n", 7, "$.sweep.robot.max_speed[2]",
               "listed twice");
  expect_error(std::string(kBase) + "params:\n  robot.max_speed: 1\nsweep:\n  robot.max_speed: [1, 2]\n", 9,
               "$.sweep.robot.max_speed", "both swept and fixed");
  expect_error(std::string(kBase) + "variants:\n  - {robot.max_speed: 1}\n  - {robot.radius: 0.2}\n", 8,
               "$.variants[1]", "same parameters");
}

TEST_F(ExperimentTest, EnvironmentsAreCheckedForTheRobotsRadius) {
  // room_b's door at (0.6, 0.6) has 0.6 m of room: fine for 0.25, not for a 0.7 m robot.
  auto c = check(std::string(kBase) + "sweep:\n  robot.radius: [0.25, 0.7]\n");
  EXPECT_FALSE(c.spec);
  const std::string all = join_lines(c.problems);
  EXPECT_THAT(all, HasSubstr("room_b.yaml:6:"));  // located in the environment file
  EXPECT_THAT(all, HasSubstr("no room for the robot"));
  EXPECT_THAT(all, HasSubstr("exp.yaml:2:"));     // and at the experiment's entry
  EXPECT_THAT(all, HasSubstr("radius 0.7 m"));
}

TEST_F(ExperimentTest, BadCommandLineParams) {
  opt_.params = {{"robot.nope", 1}};
  opt_.params_origin = "--param";  // what the CLI names them
  auto c = check(kBase);
  EXPECT_FALSE(c.spec);
  ASSERT_FALSE(c.problems.empty());
  EXPECT_EQ(c.problems[0].file, "--param");
  EXPECT_THAT(c.problems[0].str(), HasSubstr("unknown robot parameter 'robot.nope'"));
}

TEST_F(ExperimentTest, BadNameAndMissingKeys) {
  expect_error("name: ../evil\nenvironments: [room_a]\nprimitive_sets: [paper]\n", 1, "$.name", "not a valid experiment name");
  expect_error("environments: [room_a]\n", 1, "$.primitive_sets", "missing required key");
}

}  // namespace
}  // namespace deixis
