// The three measures per environment x set: counts by plan status, existence,
// the coverage range over unknown pairs, and the found plans' success with a
// cluster interval (pairs, not runs, are the independent units).
#include <cmath>

#include <gtest/gtest.h>

#include "deixis/common/csv.hpp"
#include "deixis/report/csv_report.hpp"
#include "deixis/report/stats.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::report {
namespace {

using test::sample_meta;
using test::sample_task;

TEST(ClusterBootstrap, DeterministicAndDegenerateCases) {
  const std::vector<std::pair<std::int64_t, std::int64_t>> c = {{3, 3}, {0, 3}, {2, 3}, {3, 3}, {1, 3}};
  const auto a = cluster_bootstrap(c), b = cluster_bootstrap(c);
  EXPECT_EQ(a.lo, b.lo);  // fixed seed: the same clusters, the same interval
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 9.0 / 15);
  EXPECT_GT(a.hi, 9.0 / 15);
  EXPECT_TRUE(std::isnan(cluster_bootstrap({}).lo));
  EXPECT_TRUE(std::isnan(cluster_bootstrap({{0, 0}}).hi));  // clusters without runs are left out
  const auto one = cluster_bootstrap({{4, 5}, {0, 0}});
  EXPECT_DOUBLE_EQ(one.lo, wilson(4, 5).lo);  // one cluster: its own Wilson interval
  EXPECT_DOUBLE_EQ(one.hi, wilson(4, 5).hi);
}

TEST(ClusterBootstrap, IsWiderThanWilsonWhenRunsOfOnePlanAgree) {
  // 20 plans of 10 runs each: 10 always succeed, 10 always fail. As 200
  // independent runs Wilson says about 43-57%; the plans are only 20 units.
  std::vector<std::pair<std::int64_t, std::int64_t>> c;
  for (int i = 0; i < 20; ++i) c.emplace_back(i % 2 ? 10 : 0, 10);
  const auto boot = cluster_bootstrap(c);
  const auto naive = wilson(100, 200);
  EXPECT_LT(boot.lo, naive.lo - 0.1) << boot.lo << " vs " << naive.lo;
  EXPECT_GT(boot.hi, naive.hi + 0.1) << boot.hi << " vs " << naive.hi;
  // Every run a success in independent plans: the interval shrinks to the rate.
  const auto flat = cluster_bootstrap({{5, 5}, {5, 5}, {5, 5}});
  EXPECT_EQ(flat.lo, 1.0);
  EXPECT_EQ(flat.hi, 1.0);
}

TEST(Measures, CountsExistenceCoverageRangeAndPlanSuccess) {
  const auto dir = test::temp_dir("measures");
  std::vector<store::TaskRecord> t;
  t.push_back(sample_task({.start = "p1", .repetitions = 3, .successes = 3}));  // covered
  t.push_back(sample_task({.start = "p2", .repetitions = 3, .successes = 1}));  // found, not covered
  t.push_back(sample_task({.start = "p3", .plan_status = "no_plan", .successes = 0}));
  t.push_back(sample_task({.start = "p4", .plan_status = "budget_exhausted", .successes = 0}));
  t.push_back(sample_task({.start = "p5", .plan_status = "budget_exhausted", .successes = 0}));
  t.push_back(sample_task({.start = "p6", .plan_status = "unreachable", .successes = 0}));
  t.push_back(sample_task({.start = "p7", .plan_status = "no_visible_landmark", .successes = 0}));
  t.push_back(sample_task({.start = "p1", .set = "approach_only", .repetitions = 3, .successes = 2}));
  const auto s = test::store_with(dir, t);
  const auto rows = coverage_rows(s);
  ASSERT_EQ(rows.size(), 2u);
  const auto& a = rows[0];
  EXPECT_EQ(a.primitive_set, "approach_only");
  EXPECT_EQ(a.budget_exhausted_pairs, 0);
  EXPECT_EQ(a.coverage_low, a.coverage_high);  // nothing unknown: one number
  EXPECT_EQ(coverage_text(a), "100.0%");
  const auto& p = rows[1];
  EXPECT_EQ(p.pairs, 7);
  EXPECT_EQ(p.reachable_pairs, 6);
  EXPECT_EQ(p.planned_pairs, 2);
  EXPECT_EQ(p.no_plan_pairs, 1);
  EXPECT_EQ(p.budget_exhausted_pairs, 2);
  EXPECT_EQ(p.unreachable_pairs, 1);
  EXPECT_EQ(p.no_visible_landmark_pairs, 1);
  EXPECT_EQ(p.failed_pairs, 0);
  EXPECT_EQ(p.successful_pairs, 1);
  EXPECT_DOUBLE_EQ(p.existence, 2.0 / 6);
  EXPECT_DOUBLE_EQ(p.coverage_low, 1.0 / 6);
  EXPECT_DOUBLE_EQ(p.coverage, p.coverage_low);  // the old column keeps its meaning
  EXPECT_DOUBLE_EQ(p.coverage_high, 3.0 / 6);
  EXPECT_EQ(coverage_text(p), "16.7-50.0%");
  EXPECT_EQ(p.found_episodes, 6);
  EXPECT_EQ(p.found_successes, 4);
  EXPECT_DOUBLE_EQ(p.plan_success_rate, 4.0 / 6);
  EXPECT_DOUBLE_EQ(p.success_rate, 4.0 / 21);  // all executions, as before
  const auto boot = cluster_bootstrap({{3, 3}, {1, 3}});
  EXPECT_EQ(p.plan_success_ci.lo, boot.lo);
  EXPECT_EQ(p.plan_success_ci.hi, boot.hi);

  // coverage.csv: the original 13 columns first and unchanged, the measures after.
  const auto csv = test::parse_csv(coverage_csv(rows));
  const auto& head = csv[0];
  const std::vector<std::string> original = {"experiment", "environment", "primitive_set", "sweep_point", "pairs",
                                             "reachable_pairs", "planned_pairs", "successful_pairs", "episodes",
                                             "successes", "success_rate", "coverage", "mean_spl"};
  ASSERT_GE(head.size(), original.size());
  EXPECT_EQ(std::vector<std::string>(head.begin(), head.begin() + 13), original);
  auto col = [&head](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return static_cast<std::size_t>(it - head.begin());
  };
  const auto& r = csv[2];
  EXPECT_EQ(r[col("budget_exhausted_pairs")], "2");
  EXPECT_EQ(r[col("no_plan_pairs")], "1");
  EXPECT_EQ(r[col("unreachable_pairs")], "1");
  EXPECT_EQ(r[col("no_visible_landmark_pairs")], "1");
  EXPECT_EQ(r[col("found_pairs")], "2");
  EXPECT_EQ(r[col("covered_pairs")], "1");
  EXPECT_EQ(r[col("coverage_high")], "0.5");
  EXPECT_EQ(r[col("existence")], num(2.0 / 6));
  EXPECT_EQ(r[col("plan_success_rate")], num(4.0 / 6));
  EXPECT_EQ(r[col("plan_success_lo")], num(boot.lo));
  EXPECT_EQ(r[col("plan_success_hi")], num(boot.hi));
  EXPECT_EQ(r[col("coverage")], r[col("coverage_low")]);
}

// A found plan that was never accepted, from a search the candidate cap or a
// budget cut short, leaves open whether a robust plan exists: when its own
// plan fails the pair counts as unknown (in coverage_high), never as proved
// uncovered; an exhausted search's unaccepted plan is a known failure.
TEST(Measures, UnacceptedPlanOfACutSearchIsUnknown) {
  const auto dir = test::temp_dir("measures-cut");
  auto task = [](const char* start, int successes, bool accepted, const char* budget) {
    auto t = sample_task({.start = start, .repetitions = 4, .successes = successes});
    t.plan.accepted = accepted;
    t.plan.budget = budget;
    return t;
  };
  std::vector<store::TaskRecord> t;
  t.push_back(task("p1", 4, true, ""));                // covered, accepted
  t.push_back(task("p2", 1, false, "max_validated"));  // fails; the cap stopped the search: unknown
  t.push_back(task("p3", 0, false, "max_plan_steps")); // fails; the step budget stopped it: unknown
  t.push_back(task("p4", 1, false, ""));               // fails; the search was exhausted: known
  t.push_back(task("p5", 3, false, "max_validated"));  // cut, but its plan works: covered
  const auto s = test::store_with(dir, t);
  const auto rows = coverage_rows(s);
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  EXPECT_EQ(r.reachable_pairs, 5);
  EXPECT_EQ(r.successful_pairs, 2);
  EXPECT_EQ(r.budget_exhausted_pairs, 0);
  EXPECT_EQ(r.search_cut_pairs, 2);
  EXPECT_DOUBLE_EQ(r.coverage_low, 2.0 / 5);
  EXPECT_DOUBLE_EQ(r.coverage_high, 4.0 / 5);
  EXPECT_EQ(coverage_text(r), "40.0-80.0%");
  const auto csv = test::parse_csv(coverage_csv(rows));
  const auto at = std::find(csv[0].begin(), csv[0].end(), "search_cut_pairs");
  ASSERT_NE(at, csv[0].end());
  EXPECT_EQ(csv[1][static_cast<std::size_t>(at - csv[0].begin())], "2");
}

TEST(Measures, TasksCsvCarriesEveryPlanningFigure) {
  const auto dir = test::temp_dir("measures");
  auto t = sample_task({.plan_status = "budget_exhausted", .successes = 0});
  t.plan.budget = "max_expansions";
  t.plan.best_distance_m = 0.75;
  t.plan.rollouts = 12;
  t.plan.rollout_steps = 3456;
  t.plan.validation_runs = 8;
  t.plan.validation_successes = 6;
  t.plan.success_lb = 0.4;
  t.plan.accepted = false;
  t.plan.expansions = 5000;
  t.plan.sim_steps = 777;
  {
    auto s = store::ResultStore::open(dir + "/r.db", sample_meta());
    s.write_tasks({t});
  }
  const auto s = store::ResultStore::open_read_only(dir + "/r.db");
  const auto csv = test::parse_csv(tasks_csv(pair_summaries(s)));
  ASSERT_EQ(csv.size(), 2u);
  const auto& head = csv[0];
  // The original contract: the first 19 names in order.
  const std::vector<std::string> original = {"experiment", "task_id", "environment", "env_hash", "start", "goal",
                                             "primitive_set", "sweep_point", "task_status", "error", "plan_status",
                                             "plan_detail", "commands", "n_commands", "words", "reference_length_m",
                                             "episodes", "successes", "successful"};
  EXPECT_EQ(std::vector<std::string>(head.begin(), head.begin() + 19), original);
  auto at = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return it == head.end() ? std::string("?") : csv[1][static_cast<std::size_t>(it - head.begin())];
  };
  EXPECT_EQ(at("plan_status"), "budget_exhausted");
  EXPECT_EQ(at("plan_budget"), "max_expansions");
  EXPECT_EQ(at("plan_best_distance_m"), "0.75");
  EXPECT_EQ(at("plan_max_commands"), "4");
  EXPECT_EQ(at("plan_candidates"), "0");
  EXPECT_EQ(at("plan_rollouts"), "12");
  EXPECT_EQ(at("plan_rollout_steps"), "3456");
  EXPECT_EQ(at("plan_validation_runs"), "8");
  EXPECT_EQ(at("plan_validation_successes"), "6");
  EXPECT_EQ(at("plan_success_lb"), "0.4");
  EXPECT_EQ(at("plan_accepted"), "0");
  EXPECT_EQ(at("expansions"), "5000");
  EXPECT_EQ(at("sim_steps"), "777");
  EXPECT_EQ(at("plan_wall_s"), "0.125");
  EXPECT_EQ(at("success_lo"), "0");  // Wilson 0 of 3
  EXPECT_EQ(at("success_hi"), num(wilson(0, 3).hi));
}

}  // namespace
}  // namespace deixis::report
