#pragma once
// CSV tables of a result set and the aggregates behind them, shared with the
// HTML report. Rows are in task-identity order and carry no wall-clock values,
// so equal result sets give byte-identical files. Undefined values (a rate
// over nothing, NaN) are empty fields. Rules: docs/results-store.md.
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "store/records.hpp"
#include "store/result_store.hpp"

namespace deixis::report {

// One task: a start-goal pair under one primitive set and sweep point.
struct PairSummary {
  std::string task_id;
  store::TaskKey key;
  std::string task_status;  // done | error | crashed
  std::string error;        // message when task_status != done
  std::string plan_status;  // found | unreachable | no_visible_landmark | no_plan | error
  std::string commands;     // the plan as text, "approach:tv;pass_left:sofa" (commands_text)
  std::string words;        // the plan in words
  std::string plan_detail;  // why the plan status, in words
  int n_commands = 0;
  double reference_length_m = -1;  // m; -1 when unreachable
  int repetitions = 0;      // episodes stored
  int successes = 0;
  double spl_sum = 0;       // sum of SPL over its episodes
  std::vector<std::pair<std::string, int>> outcomes;  // outcome -> episodes, sorted by outcome

  bool reachable() const { return plan_status != "unreachable"; }
  bool planned() const { return plan_status == "found"; }
  // A pair succeeds when more than half of its repetitions reached the goal.
  bool successful() const { return 2 * successes > repetitions; }
};

// Per experiment, environment, primitive set and sweep point.
struct CoverageRow {
  std::string experiment, environment, primitive_set, sweep_point;
  int pairs = 0;             // tasks
  int reachable_pairs = 0;   // plan status != unreachable
  int planned_pairs = 0;     // plan status == found
  int successful_pairs = 0;  // PairSummary::successful
  std::int64_t episodes = 0, successes = 0;
  double success_rate = std::numeric_limits<double>::quiet_NaN();  // successes / episodes
  double coverage = std::numeric_limits<double>::quiet_NaN();      // successful_pairs / reachable_pairs
  double mean_spl = std::numeric_limits<double>::quiet_NaN();      // mean SPL over episodes (failures count 0)
};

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
