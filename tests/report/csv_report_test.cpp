// CSV tables from hand-built stores: quoting, determinism, coverage arithmetic.
#include <cmath>
#include <algorithm>

#include <gtest/gtest.h>

#include "deixis/common/csv.hpp"
#include "deixis/report/csv_report.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::report {
namespace {

using test::sample_meta;
using test::sample_task;
using test::TaskSpec;
using test::store_with;

TEST(CommandsText, PlanJsonBecomesPrimitiveColonLandmark) {
  EXPECT_EQ(commands_text(R"([{"primitive":"approach","landmark":"tv"},{"primitive":"pass_left","landmark":"sofa"}])"),
            "approach:tv;pass_left:sofa");
  EXPECT_EQ(commands_text(R"([{"primitive":"go_between","landmarks":["jamb_l","jamb_r"]}])"),
            "go_between:jamb_l+jamb_r");
  EXPECT_EQ(commands_text("[]"), "");
  EXPECT_EQ(commands_text("approach:tv"), "approach:tv");  // not JSON: as it is
}

TEST(EpisodesCsv, QuotesNamesWithCommasQuotesAndNewlines) {
  const auto dir = test::temp_dir("csv");
  TaskSpec spec;
  spec.environment = "living room, \"west\"";
  spec.start = "door\nnorth";
  spec.goal = "plain";
  auto t = sample_task(spec);
  t.episodes[2].detail = "hit \"sofa\", then stopped";
  auto s = store_with(dir, {t});
  const std::string csv = episodes_csv(s);
  EXPECT_NE(csv.find("\"living room, \"\"west\"\"\""), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"door\nnorth\""), std::string::npos) << csv;
  const auto rows = test::parse_csv(csv);
  ASSERT_EQ(rows.size(), 4u);  // header + 3 repetitions
  const auto& head = rows[0];
  auto col = [&head](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return static_cast<std::size_t>(it - head.begin());
  };
  for (const auto& r : rows) EXPECT_EQ(r.size(), head.size());
  EXPECT_EQ(rows[1][col("environment")], spec.environment);
  EXPECT_EQ(rows[1][col("start")], spec.start);
  EXPECT_EQ(rows[3][col("detail")], "hit \"sofa\", then stopped");
  EXPECT_EQ(rows[1][col("commands")], "approach:tv;go_between:a+b");
  EXPECT_EQ(rows[1][col("seed")], std::to_string(t.episodes[0].seed));
  EXPECT_EQ(rows[2][col("repetition")], "1");
  EXPECT_EQ(rows[3][col("success")], "0");
  EXPECT_EQ(rows[1][col("spl")], "0.875");
  // No wall-clock columns.
  for (const auto& h : head) EXPECT_EQ(h.find("wall"), std::string::npos) << h;
  for (const char* required : {"experiment", "task_id", "env_hash", "primitive_set", "sweep_point", "outcome",
                               "plan_status", "commands_issued", "path_length_m", "reference_length_m",
                               "sim_time_s", "min_clearance_m", "steps"})
    col(required);
}

TEST(EpisodesCsv, EqualResultSetsGiveIdenticalBytesWhateverTheWriteOrder) {
  std::vector<store::TaskRecord> tasks;
  for (const char* env : {"b", "a", "c"})
    for (const char* start : {"s2", "s1"})
      for (const char* sweep : {R"({"k":2})", R"({"k":1})"})
        tasks.push_back(sample_task({.environment = env, .start = start, .sweep = sweep}));
  const auto d1 = test::temp_dir("csv"), d2 = test::temp_dir("csv");
  auto s1 = store_with(d1, tasks);
  // The other order, in small batches, with other wall times and attempts.
  auto s2 = store::ResultStore::open(d2 + "/r.db", sample_meta());
  for (auto it = tasks.rbegin(); it != tasks.rend(); ++it) {
    auto t = *it;
    t.wall_s *= 3;
    t.plan.plan_wall_s = 9;
    t.attempts = 2;
    std::reverse(t.episodes.begin(), t.episodes.end());
    s2.write_tasks({t});
  }
  const auto f1 = csv_files(s1), f2 = csv_files(s2);
  ASSERT_EQ(f1.size(), f2.size());
  // tasks.csv's planning-cost, attempts and wall-time columns report the machine and the schedule
  // (plan_wall_s differs here); every other field must match byte for byte.
  auto without_costs = [](const std::string& name, const std::string& text) {
    if (name != "tasks.csv") return text;
    auto rows = test::parse_csv(text);
    std::string out;
    std::vector<std::size_t> drop;
    for (std::size_t i = 0; i < rows[0].size(); ++i)
      for (const char* c : {"expansions", "sim_steps", "cache_hits", "cache_misses", "plan_wall_s", "attempts", "wall_s"})
        if (rows[0][i] == c) drop.push_back(i);
    EXPECT_EQ(drop.size(), 7u);
    for (auto& r : rows) {
      for (auto it = drop.rbegin(); it != drop.rend(); ++it) r.erase(r.begin() + static_cast<long>(*it));
      out += csv_row(r);
    }
    return out;
  };
  for (std::size_t i = 0; i < f1.size(); ++i) {
    EXPECT_EQ(f1[i].first, f2[i].first);
    EXPECT_EQ(without_costs(f1[i].first, f1[i].second), without_costs(f2[i].first, f2[i].second)) << f1[i].first;
  }
  EXPECT_NE(f1[1].second, f2[1].second) << "tasks.csv shows plan_wall_s";
  const auto rows = test::parse_csv(f1[0].second);
  ASSERT_EQ(rows.size(), 1 + tasks.size() * 3);
  EXPECT_EQ(rows[1][2], "a");  // environment a first
  EXPECT_EQ(rows[1][4], "s1");
  EXPECT_EQ(rows[1][7], R"({"k":1})");
  EXPECT_EQ(rows[1][8], "0");
  EXPECT_EQ(rows[3][8], "2");
}

TEST(Coverage, ArithmeticOnAHandBuiltStore) {
  const auto dir = test::temp_dir("csv");
  std::vector<store::TaskRecord> t;
  t.push_back(sample_task({.start = "p1", .repetitions = 3, .successes = 2}));  // successful: 2 of 3
  t.push_back(sample_task({.start = "p2", .repetitions = 3, .successes = 1}));  // not: 1 of 3
  t.push_back(sample_task({.start = "p3", .plan_status = "unreachable", .repetitions = 3, .successes = 0}));
  t.push_back(sample_task({.start = "p4", .plan_status = "no_plan", .repetitions = 3, .successes = 0}));
  t.push_back(sample_task({.start = "p5", .repetitions = 4, .successes = 2}));  // exactly half: not a majority
  auto err = sample_task({.start = "p6"});
  err.status = store::TaskStatus::error;
  err.error = "exception: bad landmark";
  err.plan.status = "error";
  err.episodes.clear();
  t.push_back(err);  // reachable as far as we know, no episodes: counts against coverage
  t.push_back(sample_task({.set = "approach_only", .plan_status = "unreachable", .successes = 0}));
  t.push_back(sample_task({.environment = "hall", .repetitions = 2, .successes = 2}));
  auto s = store_with(dir, t);

  const auto rows = coverage_rows(s);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].environment, "hall");
  const auto& r = rows[1];
  EXPECT_EQ(r.environment, "room");
  EXPECT_EQ(r.primitive_set, "approach_only");
  EXPECT_EQ(r.reachable_pairs, 0);
  EXPECT_TRUE(std::isnan(r.coverage));
  const auto& p = rows[2];
  EXPECT_EQ(p.primitive_set, "paper");
  EXPECT_EQ(p.pairs, 6);
  EXPECT_EQ(p.reachable_pairs, 5);
  EXPECT_EQ(p.planned_pairs, 3);
  EXPECT_EQ(p.successful_pairs, 1);
  EXPECT_EQ(p.episodes, 16);
  EXPECT_EQ(p.successes, 5);
  EXPECT_DOUBLE_EQ(p.success_rate, 5.0 / 16);
  EXPECT_DOUBLE_EQ(p.coverage, 1.0 / 5);
  EXPECT_DOUBLE_EQ(p.mean_spl, 5 * 0.875 / 16);

  const std::string csv = coverage_csv(rows);
  // The first 13 columns are the original contract; the measures follow
  // (found, no_plan, budget_exhausted, unreachable, no_visible_landmark,
  // failed, covered, existence, coverage low/high, found episodes/successes,
  // plan success with its cluster interval; one found pair: its Wilson interval),
  // then the honest-metrics columns checked below.
  const auto table = test::parse_csv(csv);
  ASSERT_EQ(table.size(), 4u);
  auto first28 = [](std::vector<std::string> row) {
    row.resize(28);
    std::string out;
    for (const auto& f : row) out += (out.empty() ? "" : ",") + f;
    return out;
  };
  EXPECT_EQ(first28(table[0]),
            "experiment,environment,primitive_set,sweep_point,pairs,reachable_pairs,planned_pairs,successful_pairs,"
            "episodes,successes,success_rate,coverage,mean_spl,found_pairs,no_plan_pairs,budget_exhausted_pairs,"
            "unreachable_pairs,no_visible_landmark_pairs,failed_pairs,covered_pairs,existence,coverage_low,"
            "coverage_high,found_episodes,found_successes,plan_success_rate,plan_success_lo,plan_success_hi");
  EXPECT_EQ(first28(table[1]), "unit,hall,paper,{},1,1,1,1,2,2,1,1,0.875,1,0,0,0,0,0,1,1,1,1,2,2,1," + num(wilson(2, 2).lo) + ",1");
  EXPECT_EQ(first28(table[2]), "unit,room,approach_only,{},1,0,0,0,3,0,0,,0,0,0,0,1,0,0,0,,,,0,0,,,");
  EXPECT_EQ(first28(table[3]), "unit,room,paper,{},6,5,3,1,16,5,0.3125,0.2,0.2734375,3,1,0,1,0,1,1,0.6,0.2,0.2,10,5,0.5," +
                                   num(1.0 / 3) + "," + num(2.0 / 3));
  auto col = [&](const std::string& name) {
    const auto it = std::find(table[0].begin(), table[0].end(), name);
    EXPECT_NE(it, table[0].end()) << name;
    return static_cast<std::size_t>(it - table[0].begin());
  };
  // Executions: only the found plans ran (10 runs); the unreachable and no_plan pairs' rows did not.
  EXPECT_EQ(table[3][col("executions")], "10");
  EXPECT_EQ(table[2][col("executions")], "0");
  // The success rate over all runs with an interval over pairs (clusters), around 5/16.
  const double lo = std::stod(table[3][col("success_rate_lo")]), hi = std::stod(table[3][col("success_rate_hi")]);
  EXPECT_LE(lo, 5.0 / 16);
  EXPECT_GE(hi, 5.0 / 16);
  EXPECT_LT(hi - lo, 1.0);
  // One pair: its Wilson interval; the distance to the goal is the stored one (0.3 m for the
  // sample's successes), which needs no environment file.
  EXPECT_EQ(table[1][col("success_rate_lo")], num(wilson(2, 2).lo));
  EXPECT_EQ(table[1][col("mean_goal_distance_m")], "0.3");
  for (const auto* c : {"mean_spl_lo", "mean_spl_hi", "mean_soft_spl", "mean_soft_spl_lo", "mean_soft_spl_hi",
                        "goal_distance_lo_m", "goal_distance_hi_m"})
    EXPECT_LT(col(c), table[0].size());

  // The error task shows in tasks.csv (it has no episode rows).
  const auto tasks = test::parse_csv(tasks_csv(pair_summaries(s)));
  ASSERT_EQ(tasks.size(), 1 + t.size());
  bool seen = false;
  for (const auto& row : tasks)
    if (row[1] == err.task_id) {
      seen = true;
      EXPECT_EQ(row[8], "error");
      EXPECT_EQ(row[9], "exception: bad landmark");
      EXPECT_EQ(row[16], "0");
    }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace deixis::report
