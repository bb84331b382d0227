#pragma once
// CSV tables of a result set and the aggregates behind them, shared with the
// HTML report. Rows are in task-identity order and carry no wall-clock values,
// so equal result sets give byte-identical files. Undefined values (a rate
// over nothing, NaN) are empty fields. Rules: docs/results-store.md.
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "deixis/report/stats.hpp"
#include "deixis/store/records.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::report {

// One task: a start-goal pair under one primitive set and sweep point.
struct PairSummary {
  std::string task_id;
  store::TaskKey key;
  std::string task_status;  // done | error | crashed
  std::string error;        // message when task_status != done
  std::string plan_status;  // found | no_plan | budget_exhausted | unreachable | no_visible_landmark | error | crashed
  std::string commands;     // the plan as text, "approach:tv;pass_left:sofa" (commands_text)
  std::string words;        // the plan in words
  std::string plan_detail;  // why the plan status, in words
  int n_commands = 0;
  double reference_length_m = -1;  // m; -1 when unreachable
  int repetitions = 0;      // episodes stored
  int successes = 0;
  double spl_sum = 0;       // sum of SPL over its episodes
  std::vector<std::pair<std::string, int>> outcomes;  // outcome -> episodes, sorted by outcome
  store::PlanInfo plan;     // every planning figure as stored (costs, budget, validation)

  bool reachable() const { return plan_status != "unreachable"; }
  bool planned() const { return plan_status == "found"; }
  // Unknown: the planner's budget ran out before it found a plan or proved there is none.
  bool budget_exhausted() const { return plan_status == "budget_exhausted"; }
  // A pair succeeds when more than half of its repetitions reached the goal.
  bool successful() const { return 2 * successes > repetitions; }
  bool covered() const { return reachable() && successful(); }
  Interval success_ci() const { return wilson(successes, repetitions); }  // 95% Wilson over this pair's runs
};

// Per experiment, environment, primitive set and sweep point. Three measures
// (docs/reports.md): existence (a plan was found), coverage (the plan works,
// a range while some pairs are unknown) and success (how well found plans work).
// Counts are pairs (tasks) or executions (episodes); rates are fractions 0..1.
struct CoverageRow {
  std::string experiment, environment, primitive_set, sweep_point;
  int pairs = 0;             // tasks
  int reachable_pairs = 0;   // plan status != unreachable (errors count as reachable)
  int planned_pairs = 0;     // plan status == found
  int successful_pairs = 0;  // covered: reachable and PairSummary::successful
  int no_plan_pairs = 0;           // proved: no command sequence within the bounds
  int budget_exhausted_pairs = 0;  // unknown: a budget ran out first
  int unreachable_pairs = 0;
  int no_visible_landmark_pairs = 0;
  int failed_pairs = 0;            // task error or crash (plan status error | crashed)
  std::int64_t episodes = 0, successes = 0;
  std::int64_t found_episodes = 0, found_successes = 0;  // of the pairs with a found plan
  double success_rate = std::numeric_limits<double>::quiet_NaN();  // successes / episodes
  double coverage = std::numeric_limits<double>::quiet_NaN();      // successful_pairs / reachable_pairs (= coverage_low)
  double mean_spl = std::numeric_limits<double>::quiet_NaN();      // mean SPL over episodes (failures count 0)
  double existence = std::numeric_limits<double>::quiet_NaN();     // planned_pairs / reachable_pairs
  double coverage_low = std::numeric_limits<double>::quiet_NaN();  // unknown pairs counted as failures
  double coverage_high = std::numeric_limits<double>::quiet_NaN(); // (covered + budget_exhausted) / reachable
  // The chosen plans' success over found pairs, found_successes / found_episodes,
  // with a 95% interval that treats each pair's runs as one cluster (cluster_bootstrap).
  double plan_success_rate = std::numeric_limits<double>::quiet_NaN();
  Interval plan_success_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Interval coverage_low_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};  // Wilson over pairs
};

// A rate as "40.0%" (`decimals` after the point); `undefined` when it is not finite.
// The one percent format of the reports, compare and `run`'s summary.
std::string percent(double v, int decimals = 1, std::string_view undefined = "-");
// "40.0-60.0%", `dash` between the ends.
std::string percent_range(double lo, double hi, int decimals = 1, std::string_view dash = "-");
// "40.0%" or, while unknown pairs make coverage a range, "40.0-60.0%"
// (`decimals` after the point; `dash` between the ends and when undefined).
std::string coverage_text(const CoverageRow& r, int decimals = 1, std::string_view dash = "-");

// The plan's commands JSON ([{"primitive","landmark"|"landmarks"}...]) as
// "P:L;P:L1+L2"; text that is not such JSON is returned unchanged.
std::string commands_text(const std::string& commands_json);

PairSummary pair_summary(const store::TaskRecord& t);  // one task (its episodes must be loaded)
std::vector<PairSummary> pair_summaries(const store::ResultStore& s);  // task-identity order
std::vector<CoverageRow> coverage_rows(const std::vector<PairSummary>& pairs);  // sorted by group
std::vector<CoverageRow> coverage_rows(const store::ResultStore& s);

void write_episodes_csv(const store::ResultStore& s, std::ostream& out);  // streams, one row per episode
std::string episodes_csv(const store::ResultStore& s);
std::string tasks_csv(const std::vector<PairSummary>& pairs);  // one row per task, errors included
std::string coverage_csv(const std::vector<CoverageRow>& rows);

// The CSV files of `deixis report`: (file name, content), in writing order.
std::vector<std::pair<std::string, std::string>> csv_files(const store::ResultStore& s);

}  // namespace deixis::report
