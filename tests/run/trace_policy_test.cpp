// traces: failures / all / a number keeps traces chosen by repetition order
// alone and never changes a result; executed failures carry where and in
// which command they failed, and every execution its distance to the goal.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "deixis/experiment/tasks.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/store/merge.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

// A small sweep that fails in several ways: noisy cameras and sonar, plans barely validated.
experiment::Spec failing(int repetitions) {
  load::ExperimentOptions opt;
  opt.catalog_dir = test::source_path("catalog");
  opt.environments_dir = test::source_path("environments");
  const std::string text =
      "name: fail_probe\nenvironments: [living_room]\nprimitive_sets: [approach_only]\nrobot: crisman1993\n"
      "repetitions: 6\nseed: 3\nparams:\n  robot.camera.pixel_noise: 6\n  robot.sonar.noise_m: 0.3\n"
      "planner:\n  max_commands: 3\n  max_expansions: 100\n  validation_runs: 2\n  min_success: 0.01\n";
  auto c = load::check_experiment_text(text, "fail_probe.yaml", opt);
  EXPECT_TRUE(c.spec);
  auto spec = *c.spec;
  spec.repetitions = repetitions;
  return spec;
}

std::vector<store::TaskRecord> run_all(const experiment::Spec& spec) {
  const auto points = experiment::sweep_points(spec);
  run::Executor ex(spec, points);
  std::vector<store::TaskRecord> out;
  for (const auto& t : experiment::expand(spec, points)) out.push_back(ex.run(t));
  return out;
}

std::set<int> traced(const store::TaskRecord& r) {
  std::set<int> reps;
  for (const auto& [rep, pts] : r.traces) {
    EXPECT_FALSE(pts.empty());
    reps.insert(rep);
  }
  return reps;
}

TEST(TracePolicy, FailuresKeepsTheFirstOfEachOutcomeAndOneSuccessWithoutChangingResults) {
  auto spec = failing(6);
  spec.traces = 0;
  const auto none = run_all(spec);
  spec.trace_mode = experiment::TraceMode::failures;
  const auto failures = run_all(spec);
  spec.trace_mode = experiment::TraceMode::all;
  const auto all = run_all(spec);
  ASSERT_EQ(none.size(), failures.size());
  int failed = 0;
  for (std::size_t i = 0; i < none.size(); ++i) {
    EXPECT_EQ(store::result_difference(none[i], failures[i]), std::nullopt) << none[i].task_id;
    EXPECT_EQ(store::result_difference(none[i], all[i]), std::nullopt) << none[i].task_id;
    EXPECT_TRUE(none[i].traces.empty());
    // Expected: by repetition order, the first success and the first of each failing outcome.
    std::set<int> want, every;
    std::set<std::string> seen;
    for (const auto& e : none[i].episodes) {
      if (!(none[i].plan.status == "found")) continue;
      every.insert(e.repetition);
      if (seen.insert(e.success ? "(success)" : e.outcome).second) want.insert(e.repetition);
    }
    EXPECT_EQ(traced(failures[i]), want) << none[i].task_id;
    EXPECT_EQ(traced(all[i]), every) << none[i].task_id;
    // The same samples whichever policy kept them.
    for (const auto& [rep, pts] : failures[i].traces)
      for (const auto& [rep2, pts2] : all[i].traces)
        if (rep == rep2) {
          EXPECT_EQ(pts.size(), pts2.size());
        }
    for (const auto& e : none[i].episodes) {
      const bool ran = none[i].plan.status == "found";
      if (ran && !e.success) {
        ++failed;
        EXPECT_GE(e.failed_command, 0);
        EXPECT_LT(e.failed_command, none[i].plan.n_commands);
        EXPECT_FALSE(e.failed_primitive.empty());
        EXPECT_EQ(e.failure_x, e.final_x);
        EXPECT_EQ(e.failure_y, e.final_y);
      } else {
        EXPECT_EQ(e.failed_command, -1);
        EXPECT_TRUE(std::isnan(e.failure_x));
      }
      if (ran) {
        EXPECT_TRUE(std::isfinite(e.goal_distance_m)) << e.outcome;
      }
      if (e.success) {
        EXPECT_LE(e.goal_distance_m, 1.5);  // stopped inside (or at) the goal disc
      }
    }
  }
  EXPECT_GT(failed, 0) << "the sweep has no failed execution to check";
}

TEST(TracePolicy, ACountKeepsTheFirstRepetitions) {
  auto spec = failing(3);
  spec.traces = 2;
  for (const auto& r : run_all(spec))
    if (r.plan.status == "found") {
      EXPECT_EQ(traced(r), (std::set<int>{0, 1})) << r.task_id;
    }
}

TEST(TracePolicy, TheExperimentFileNamesThePolicy) {
  const auto dir = test::temp_dir("trace_policy");
  load::ExperimentOptions opt;
  opt.catalog_dir = test::source_path("catalog");
  opt.environments_dir = test::source_path("environments");
  auto text = [](const std::string& traces) {
    return "name: t\nenvironments: [crisman1993_open_field]\nprimitive_sets: [paper]\nrepetitions: 4\ntraces: " +
           traces + "\n";
  };
  for (const auto& [word, mode] : std::map<std::string, experiment::TraceMode>{
           {"failures", experiment::TraceMode::failures}, {"all", experiment::TraceMode::all}}) {
    auto c = load::check_experiment_text(text(word), dir + "/exp.yaml", opt);
    ASSERT_TRUE(c.spec) << word;
    EXPECT_EQ(c.spec->trace_mode, mode);
    EXPECT_NE(experiment::config_json(*c.spec).find("\"traces\":\"" + word + "\""), std::string::npos);
  }
  auto none = load::check_experiment_text(text("none"), dir + "/exp.yaml", opt);
  ASSERT_TRUE(none.spec);
  EXPECT_EQ(none.spec->traces, 0);
  EXPECT_NE(experiment::config_json(*none.spec).find("\"traces\":0"), std::string::npos);  // as `traces: 0`
  auto bad = load::check_experiment_text(text("failure"), dir + "/exp.yaml", opt);
  ASSERT_FALSE(bad.spec);
  ASSERT_FALSE(bad.problems.empty());
  EXPECT_NE(bad.problems[0].message.find("did you mean 'failures'"), std::string::npos) << bad.problems[0].message;
}

}  // namespace
}  // namespace deixis
