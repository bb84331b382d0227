// Issue 8, item 3: runaway work. Every episode and every plan has a budget
// (control steps, simulated time, planner expansions, the primitives'
// time-outs); an experiment whose budgets are tiny still finishes, every task
// is stored with the reason it stopped, and the report's failures show it.
// (Crashes and throwing tasks: tests/app/run_test.cpp.)
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

const std::string kOpen = source_path("environments/crisman1993_open_field.yaml");
const std::string kUTrap = source_path("environments/u_trap.yaml");

struct Ran {
  RunResult run;
  std::string db, dir;
};

Ran run_with(const std::string& tag, const std::string& budget_lines) {
  Ran out;
  out.dir = temp_dir("budget-" + tag);
  const std::string exp = write_temp_file(out.dir, tag + ".yaml",
                                          "name: " + tag + "\nenvironments: [" + kOpen + ", " + kUTrap +
                                              "]\nprimitive_sets: [approach_only, paper]\nstarts: [origin, west]\n"
                                              "goals: [at_target, red_flag, behind_u, shed_door]\nrepetitions: 2\n"
                                              "seed: 7\n" + budget_lines);
  out.db = out.dir + "/" + tag + ".db";
  out.run = run_deixis_with({"run", exp, "--db", out.db, "--threads", "2", "--progress", "none", "--catalog",
                             source_path("catalog")},
                            in_dir(out.dir));
  return out;
}

constexpr int kTasks = 8;  // 2 environments x 1 start x 2 goals x 2 sets, as experiments/smoke.yaml

TEST(Budgets, TinyStepBudgetEndsEveryExecutionAsTimeoutAndTheSweepFinishes) {
  const auto r = run_with("steps", "episode:\n  max_steps: 5\n");
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  const auto db = store::ResultStore::open_read_only(r.db);
  EXPECT_EQ(db.summary().tasks, kTasks);
  EXPECT_EQ(db.summary().done, kTasks);  // budgets end episodes, not tasks
  int executed = 0;
  for (const auto& t : db.tasks({.episodes = true})) {
    ASSERT_EQ(t.episodes.size(), 2u) << t.task_id;
    for (const auto& e : t.episodes) {
      if (t.plan.status != "found") {
        EXPECT_EQ(e.outcome, t.plan.status);
        continue;
      }
      ++executed;
      EXPECT_FALSE(e.success);
      EXPECT_EQ(e.outcome, "timeout") << e.detail;
      EXPECT_NE(e.detail.find("step budget exhausted"), std::string::npos) << e.detail;
      EXPECT_LE(e.steps, 5u);
    }
  }
  EXPECT_GT(executed, 0) << "no plan was found, so no execution met the step budget";
  // The report's failures table and episodes.csv give the reason.
  const auto rep = run_deixis({"report", r.db, "--out", r.dir + "/report"});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const auto html = read_file(r.dir + "/report/index.html");
  const auto failures = html.substr(html.find("<section id=\"failures\">"));
  EXPECT_NE(failures.find("<tr class=\"\" data-class=\"timeout\"><td><code>timeout</code></td><td>run failed</td>"),
            std::string::npos);
  EXPECT_NE(failures.find("step budget exhausted"), std::string::npos);
  EXPECT_NE(read_file(r.dir + "/report/episodes.csv").find(",timeout,"), std::string::npos);
}

TEST(Budgets, TinyTimeBudgetEndsExecutionsAsTimeout) {
  // The time left bounds every command, so no execution runs past it.
  const auto r = run_with("time", "episode:\n  max_time_s: 2\n");
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  const auto db = store::ResultStore::open_read_only(r.db);
  EXPECT_EQ(db.summary().done, kTasks);
  int executed = 0;
  for (const auto& t : db.tasks({.episodes = true}))
    for (const auto& e : t.episodes)
      if (t.plan.status == "found") {
        ++executed;
        EXPECT_EQ(e.outcome, "timeout") << e.detail;
        EXPECT_NE(e.detail.find("episode exceeded its 2 s of simulated time"), std::string::npos) << e.detail;
        EXPECT_LE(e.sim_time_s, 2.0 + 1e-9) << e.detail;
      }
  EXPECT_GT(executed, 0);
}

// A budget that runs out is "unknown" (budget_exhausted), never a proof
// (no_plan): every no_plan of the tiny budget must still be no_plan with the
// default budget, and the pairs it could not decide are said to be unknown.
TEST(Budgets, ExpansionBudgetOfOneGivesUnknownNeverAFalseProof) {
  const auto tiny = run_with("expansions", "planner:\n  max_expansions: 1\n");
  ASSERT_EQ(tiny.run.exit_code, 0) << tiny.run.err;
  const auto wide = run_with("expansions-wide", "");
  ASSERT_EQ(wide.run.exit_code, 0) << wide.run.err;
  std::map<std::string, std::string> wide_status;  // environment/start/goal/set -> plan status
  const auto wdb = store::ResultStore::open_read_only(wide.db);
  for (const auto& t : wdb.tasks({}))
    wide_status[t.key.environment + "/" + t.key.start + "/" + t.key.goal + "/" + t.key.primitive_set] = t.plan.status;
  const auto db = store::ResultStore::open_read_only(tiny.db);
  EXPECT_EQ(db.summary().done, kTasks);
  int unknown = 0;
  for (const auto& t : db.tasks({.episodes = true})) {
    const std::string key = t.key.environment + "/" + t.key.start + "/" + t.key.goal + "/" + t.key.primitive_set;
    if (t.plan.status == "no_plan") {
      EXPECT_EQ(wide_status[key], "no_plan") << key << ": a budget's end taken as proof";
    }
    if (t.plan.status != "budget_exhausted") continue;
    ++unknown;
    EXPECT_EQ(t.plan.budget, "max_expansions");
    EXPECT_NE(t.plan.detail.find("max_expansions"), std::string::npos) << t.plan.detail;
    EXPECT_LE(t.plan.expansions, 2u);  // one for each search: the fewest-commands one and the greedy fallback
    EXPECT_GE(t.plan.best_distance_m, 0);
    for (const auto& e : t.episodes) {
      EXPECT_EQ(e.outcome, "budget_exhausted");
      EXPECT_EQ(e.detail, t.plan.detail);
    }
  }
  EXPECT_GT(unknown, 0) << "every pair was decided within one expansion";
  const auto rep = run_deixis({"report", tiny.db, "--out", tiny.dir + "/report"});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const auto html = read_file(tiny.dir + "/report/index.html");
  EXPECT_NE(html.substr(html.find("<section id=\"failures\">")).find("max_expansions"), std::string::npos);
}

TEST(Budgets, PrimitiveTimeoutBoundsEveryCommandOfPlanningAndExecution) {
  // Half a second per command: no edge of the search finishes, so no plan, and nothing hangs.
  const auto r = run_with("cmdtime",
                          "params:\n  primitives.approach.timeout_s: 0.5\n  primitives.pass_left.timeout_s: 0.5\n"
                          "  primitives.pass_right.timeout_s: 0.5\n");
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  const auto db = store::ResultStore::open_read_only(r.db);
  EXPECT_EQ(db.summary().done, kTasks);
  std::set<std::string> statuses;
  for (const auto& t : db.tasks()) statuses.insert(t.plan.status);
  EXPECT_EQ(statuses.count("found"), 0u);
  EXPECT_EQ(statuses.count("no_plan"), 1u);
}

}  // namespace
}  // namespace deixis::test
