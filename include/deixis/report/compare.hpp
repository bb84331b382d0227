#pragma once
// deixis compare: a regression check of two result sets. Episodes are matched
// by scenario identity (environment, start, goal, primitive set, sweep point,
// repetition); only scenarios present in both are compared. Per environment x
// primitive set x sweep point (and over everything) the change in success rate
// (episodes) and coverage (pairs) is tested with the exact McNemar test on the
// flipped outcomes. Rules: docs/reports.md.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "deixis/report/stats.hpp"

namespace deixis::report {

// A result set that cannot be read (missing, foreign, malformed): exit status 2.
class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The two result sets come from different experiments (name, seed,
// repetitions or configuration), and an unpaired comparison was not asked for.
class DifferentExperiments : public CompareError {
 public:
  using CompareError::CompareError;
};

struct ScenarioEpisode {
  std::string environment, env_hash, start, goal, primitive_set, sweep_point;
  int repetition = 0;
  bool success = false;
  std::string outcome, detail;
  std::string task_status, plan_status, commands;  // commands as "P:L;P:L"
};

struct ResultSet {
  std::string source;  // as given
  std::string kind;    // "database" | "episodes.csv"
  std::string experiment;
  std::string config_hash;  // "" when unknown (a CSV without meta.json)
  std::string config_json;  // canonical, "" when unknown
  std::vector<ScenarioEpisode> episodes;
};

// PATH: a deixis database, an episodes.csv (with meta.json beside it, when
// present, for the experiment config) or a folder holding episodes.csv (a
// `deixis report` folder). Throws CompareError.
ResultSet load_result_set(const std::string& path);

struct CompareOptions {
  // Absolute drop in a rate (0..1) that counts as a regression; unset: a drop
  // that is significant at `alpha` (one-sided exact McNemar) counts.
  std::optional<double> tolerance;
  double alpha = 0.05;
  // Scenarios of BASE missing from CURRENT (a run killed partway, a smaller
  // experiment) are a regression unless allowed: a gate must not pass on
  // what it did not see.
  bool allow_missing = false;
  // Different experiments are refused (DifferentExperiments) unless asked for.
  bool unpaired = false;
};

struct Side {
  std::int64_t episodes = 0, successes = 0;
  std::int64_t reachable_pairs = 0, covered_pairs = 0;
  std::int64_t budget_exhausted_pairs = 0;  // unknown pairs: counted as not covered in `coverage`
  double success_rate = 0, coverage = 0;  // NaN over nothing; coverage = covered / reachable
  Interval success_ci, coverage_ci;       // 95% Wilson
};

struct GroupChange {
  std::string environment, primitive_set, sweep_point;  // "(all)" for the overall row
  Side base, current;
  McNemar episodes;  // flips of single executions
  McNemar pairs;     // flips of pair coverage (reachable and successful in more than half)
  Interval success_change, coverage_change;  // 95% interval of current - base
  bool regressed = false;
  std::string why;  // when regressed
};

struct FlippedPair {
  std::string environment, start, goal, primitive_set, sweep_point;
  std::string base_outcomes, current_outcomes;  // "reached x2", "collision x1, timeout x1"
  std::string base_commands, current_commands;
  std::string base_plan_status, current_plan_status;
  std::string failure_reason;  // the failing side's first failed execution: outcome and detail
};

struct CompareResult {
  std::string base_source, current_source;
  std::vector<std::string> warnings;
  std::int64_t common_episodes = 0, only_base = 0, only_current = 0;
  std::vector<GroupChange> groups;  // sorted; the overall row last
  std::vector<FlippedPair> lost;    // pairs that went from covered to not covered
  std::vector<FlippedPair> gained;  // and back
  // Pairs whose plan status went between no_plan (proved: none) and
  // budget_exhausted (unknown): what is known changed, not the coverage; never
  // a regression or an improvement.
  std::vector<FlippedPair> knowledge;
  std::string missing;  // BASE scenarios missing from CURRENT, as a regression's reason ("" none, or allowed)
  std::optional<double> tolerance;
  double alpha = 0.05;
  bool regressed = false;
};

// Throws CompareError when no scenario is common to both.
CompareResult compare(const ResultSet& base, const ResultSet& current, const CompareOptions& opt = {});

std::string compare_text(const CompareResult& r);  // for the terminal
std::string compare_html(const CompareResult& r);  // self-contained page, every name escaped

}  // namespace deixis::report
