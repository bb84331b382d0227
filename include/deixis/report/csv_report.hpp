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
#include "deixis/world/environment.hpp"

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
  // Habitat's measures (report/run_measures.hpp); rows that never executed count 0 in the SoftSPL sum.
  int executions = 0;           // episodes in which the plan ran
  double soft_spl_sum = 0;      // over its episodes with a SoftSPL
  int soft_spl_n = 0;
  double goal_distance_sum = 0; // m, d_T over its executions with a known goal
  int goal_distance_n = 0;
  std::vector<std::pair<std::string, int>> outcomes;  // outcome -> episodes, sorted by outcome
  store::PlanInfo plan;     // every planning figure as stored (costs, budget, validation)
  int attempts = 1;         // runs that started the task
  double wall_s = 0;        // s, the whole task (machine-dependent)

  bool reachable() const { return plan_status != "unreachable"; }
  bool planned() const { return plan_status == "found"; }
  // Unknown: the planner's budget ran out before it found a plan or proved there is none.
  bool budget_exhausted() const { return plan_status == "budget_exhausted"; }
  // Found, but no candidate was accepted before the candidate cap or a budget
  // stopped the search: a robust plan may exist (databases before this field
  // was kept for found plans read as not cut).
  bool search_cut() const { return planned() && !plan.accepted && !plan.budget.empty(); }
  // Whether the pair could be covered is unknown: no plan within the budget,
  // or an uncovered plan from a cut search.
  bool coverage_unknown() const { return budget_exhausted() || (search_cut() && !covered()); }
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
  int search_cut_pairs = 0;        // unknown: found, not covered, and no plan accepted before the search was cut
  int greedy_pairs = 0;            // found by the greedy fallback after a cut search: not known to have the fewest commands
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
  double coverage_high = std::numeric_limits<double>::quiet_NaN(); // (covered + budget_exhausted + search_cut) / reachable
  // The chosen plans' success over found pairs, found_successes / found_episodes,
  // with a 95% interval that treats each pair's runs as one cluster (cluster_bootstrap).
  double plan_success_rate = std::numeric_limits<double>::quiet_NaN();
  Interval plan_success_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Interval coverage_low_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};  // Wilson over pairs
  // The success rate over all executions with a 95% interval over pairs as
  // clusters (a pair's runs share one plan: not independent).
  Interval success_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Interval mean_spl_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::int64_t executions = 0;  // episodes in which a plan ran (pairs without a plan never execute)
  double mean_soft_spl = std::numeric_limits<double>::quiet_NaN();  // over episodes, 0 where nothing ran
  Interval mean_soft_spl_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double mean_goal_distance_m = std::numeric_limits<double>::quiet_NaN();  // d_T over executions, m
  Interval goal_distance_ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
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

// One task (its episodes must be loaded); `env` (may be null) gives SoftSPL and the distance to the goal.
PairSummary pair_summary(const store::TaskRecord& t, const world::Environment* env = nullptr);
std::vector<PairSummary> pair_summaries(const store::ResultStore& s);  // task-identity order
std::vector<CoverageRow> coverage_rows(const std::vector<PairSummary>& pairs);  // sorted by group
std::vector<CoverageRow> coverage_rows(const store::ResultStore& s);

// Whether the episode was executed (its outcome is a simulator outcome); the
// others are a pair's plan status or a task error, with no path or clearance.
bool executed(const store::EpisodeRow& e);

// Every dotted parameter path a sweep point of the store sets, sorted: the
// tidy tables' one numeric column per swept parameter.
std::vector<std::string> sweep_paths(const store::ResultStore& s);

void write_episodes_csv(const store::ResultStore& s, std::ostream& out);  // streams, one row per episode
std::string episodes_csv(const store::ResultStore& s);
std::string tasks_csv(const std::vector<PairSummary>& pairs);  // one row per task, errors included
std::string coverage_csv(const std::vector<CoverageRow>& rows);

// The CSV files of `deixis report`: (file name, content), in writing order.
std::vector<std::pair<std::string, std::string>> csv_files(const store::ResultStore& s);

}  // namespace deixis::report
