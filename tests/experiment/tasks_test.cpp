// Task expansion on specs built in code (the experiment file's path to a Spec
// is load's, tested in tests/load/experiment_file_test.cpp).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "deixis/experiment/tasks.hpp"
#include "support/fixtures.hpp"

namespace deixis::experiment {
namespace {

Spec two_room_spec() {
  Spec s;
  s.name = "tasks_test";
  world::Environment env = test::environment("environments/living_room.yaml");
  env.file_hash = "h1";
  s.environments.push_back(env);
  s.primitive_sets = {"approach_only", "paper"};
  s.robot_profile = test::robot_profile();
  s.catalog = test::primitive_catalog();
  s.seed = 7;
  return s;
}

TEST(Tasks, OrderIsEnvironmentPointStartGoalSet) {
  Spec s = two_room_spec();
  s.sweep = {{"robot.max_speed", {0.5, 1.0}}};
  const auto points = sweep_points(s);
  ASSERT_EQ(points.size(), 2u);
  const auto tasks = expand(s, points);
  const auto& e = s.environments[0];
  ASSERT_EQ(tasks.size(), 2 * e.starts.size() * e.goals.size() * 2);
  EXPECT_EQ(tasks[0].point, 0u);
  EXPECT_EQ(tasks[0].primitive_set, "approach_only");
  EXPECT_EQ(tasks[1].primitive_set, "paper");
  EXPECT_EQ(tasks[1].goal, tasks[0].goal);
  EXPECT_EQ(tasks[2].goal, e.goals.size() > 1 ? e.goals[1].id : e.goals[0].id);
  EXPECT_EQ(tasks.back().point, 1u);
  EXPECT_EQ(tasks.back().start, e.starts.back().id);
  EXPECT_EQ(tasks.back().goal, e.goals.back().id);
}

TEST(Tasks, IdsAreStableAndDependOnlyOnIdentity) {
  Spec s = two_room_spec();
  const auto a = expand(s, sweep_points(s));
  const auto b = expand(s, sweep_points(s));
  std::set<std::string> ids;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    ids.insert(a[i].id);
  }
  EXPECT_EQ(ids.size(), a.size());  // unique

  Spec reordered = s;
  reordered.primitive_sets = {"paper", "approach_only"};
  std::set<std::string> ids2;
  for (const auto& t : expand(reordered, sweep_points(reordered))) ids2.insert(t.id);
  EXPECT_EQ(ids, ids2);  // listing order does not matter

  Spec reseeded = s;
  reseeded.seed = 8;
  EXPECT_NE(expand(reseeded, sweep_points(reseeded))[0].id, a[0].id);
  Spec rehashed = s;
  rehashed.environments[0].file_hash = "h2";
  EXPECT_NE(expand(rehashed, sweep_points(rehashed))[0].id, a[0].id);
}

TEST(Tasks, PairIdIsSharedBySetsAndRepetitionSeedsAreDistinct) {
  Spec s = two_room_spec();
  const auto t = expand(s, sweep_points(s));
  ASSERT_EQ(t[0].start, t[1].start);
  ASSERT_EQ(t[0].goal, t[1].goal);
  EXPECT_NE(t[0].id, t[1].id);
  EXPECT_EQ(t[0].pair_id, t[1].pair_id);
  EXPECT_NE(t[0].pair_id, t[2].pair_id);
  std::set<std::uint64_t> seeds;
  for (const auto& task : t)
    for (int r = 0; r < 10; ++r) seeds.insert(repetition_seed(task.pair_id, r));
  EXPECT_EQ(seeds.size(), 10 * t.size() / 2);  // one stream per pair and repetition
  EXPECT_EQ(repetition_seed(t[0].pair_id, 3), repetition_seed(t[0].pair_id, 3));
}

TEST(Tasks, SweepIsACartesianProductWithCanonicalPoints) {
  Spec s = two_room_spec();
  s.sweep = {{"robot.max_speed", {0.5, 1.0, 2.0}}, {"robot.sonar.noise_m", {0.0, 0.05}}};
  const auto p = sweep_points(s);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].values[0].second, 0.5);
  EXPECT_EQ(p[1].values[1].second, 0.05);  // the last axis varies fastest
  EXPECT_EQ(p[2].values[0].second, 1.0);
  std::set<std::string> json;
  for (const auto& q : p) json.insert(q.json);
  EXPECT_EQ(json.size(), 6u);
  EXPECT_EQ(sweep_points(two_room_spec())[0].json, "{}");
}

TEST(Tasks, ShardsPartitionTheTasks) {
  Spec s = two_room_spec();
  const auto t = expand(s, sweep_points(s));
  for (int n : {1, 3, 7}) {
    size_t total = 0;
    for (const auto& task : t) {
      int in = 0;
      for (int k = 0; k < n; ++k) in += in_shard(task, k, n) ? 1 : 0;
      EXPECT_EQ(in, 1);
      total += static_cast<size_t>(in);
    }
    EXPECT_EQ(total, t.size());
  }
  EXPECT_FALSE(is_shard(3, 3));
  EXPECT_FALSE(is_shard(0, 0));
}

TEST(Tasks, ConfigJsonChangesWithWhatDecidesTheResult) {
  Spec s = two_room_spec();
  const std::string base = config_json(s);
  EXPECT_EQ(config_json(two_room_spec()), base);
  Spec faster = s;
  faster.robot_profile.max_speed *= 2;
  EXPECT_NE(config_json(faster), base);
  Spec described = s;
  described.description = "words only";
  EXPECT_EQ(config_json(described), base);
  EXPECT_EQ(config_hash(base).size(), 16u);
}

}  // namespace
}  // namespace deixis::experiment
