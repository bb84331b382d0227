#include "deixis/report/csv_report.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/csv.hpp"
#include "deixis/format/commands_json.hpp"

namespace deixis::report {

namespace {

// Undefined values are empty fields (spreadsheets and pandas read them as missing).
std::string value(double v) { return std::isnan(v) ? std::string() : num(v); }

double ratio(double num_, double den) {
  return den > 0 ? num_ / den : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::string commands_text(const std::string& commands_json) {
  const auto cmds = format::parse_commands_json(commands_json);
  return cmds ? sim::to_string(*cmds, sim::kCsvCommandSeparator) : commands_json;
}

namespace {

PairSummary summarize(const store::TaskRecord& t) {
  PairSummary p;
  p.task_id = t.task_id;
  p.key = t.key;
  p.task_status = std::string(store::to_string(t.status));
  p.error = t.error;
  p.plan_status = t.plan.status;
  p.commands = commands_text(t.plan.commands);
  p.words = t.plan.words;
  p.plan_detail = t.plan.detail;
  p.n_commands = t.plan.n_commands;
  p.reference_length_m = t.plan.reference_length_m;
  p.plan = t.plan;
  std::map<std::string, int> outcomes;
  for (const auto& e : t.episodes) {
    ++p.repetitions;
    if (e.success) ++p.successes;
    if (!std::isnan(e.spl)) p.spl_sum += e.spl;
    ++outcomes[e.outcome];
  }
  p.outcomes.assign(outcomes.begin(), outcomes.end());
  return p;
}

std::string episodes_header() {
  return csv_row({"experiment", "task_id", "environment", "env_hash", "start", "goal", "primitive_set",
                  "sweep_point", "repetition", "seed", "success", "outcome", "detail", "task_status", "plan_status",
                  "commands", "n_commands", "commands_issued", "commands_completed", "path_length_m",
                  "reference_length_m", "spl", "sim_time_s", "min_clearance_m", "steps", "final_x", "final_y"});
}

void episode_rows(const store::TaskRecord& t, std::ostream& out) {
  const auto& k = t.key;
  const std::string commands = commands_text(t.plan.commands);
  for (const auto& e : t.episodes)
    out << csv_row({k.experiment, t.task_id, k.environment, k.env_hash, k.start, k.goal, k.primitive_set,
                    k.sweep_point, std::to_string(e.repetition), std::to_string(e.seed), e.success ? "1" : "0",
                    e.outcome, e.detail, std::string(store::to_string(t.status)), t.plan.status, commands,
                    std::to_string(t.plan.n_commands), std::to_string(e.commands_issued),
                    std::to_string(e.commands_completed), value(e.path_length_m), value(e.reference_length_m),
                    value(e.spl), value(e.sim_time_s), value(e.min_clearance_m), std::to_string(e.steps),
                    value(e.final_x), value(e.final_y)});
}

}  // namespace

PairSummary pair_summary(const store::TaskRecord& t) { return summarize(t); }

std::vector<PairSummary> pair_summaries(const store::ResultStore& s) {
  std::vector<PairSummary> out;
  s.for_each_task([&out](const store::TaskRecord& t) { out.push_back(summarize(t)); });
  return out;
}

std::vector<CoverageRow> coverage_rows(const std::vector<PairSummary>& pairs) {
  using Group = std::tuple<std::string, std::string, std::string, std::string>;
  std::map<Group, CoverageRow> groups;
  std::map<Group, double> spl;
  std::map<Group, std::vector<std::pair<std::int64_t, std::int64_t>>> found_runs;  // per found pair: (successes, runs)
  for (const auto& p : pairs) {
    const Group g{p.key.experiment, p.key.environment, p.key.primitive_set, p.key.sweep_point};
    auto& r = groups[g];
    r.experiment = p.key.experiment;
    r.environment = p.key.environment;
    r.primitive_set = p.key.primitive_set;
    r.sweep_point = p.key.sweep_point;
    ++r.pairs;
    if (p.reachable()) ++r.reachable_pairs;
    if (p.planned()) {
      ++r.planned_pairs;
      r.found_episodes += p.repetitions;
      r.found_successes += p.successes;
      found_runs[g].emplace_back(p.successes, p.repetitions);
    }
    if (p.covered()) ++r.successful_pairs;
    if (p.plan_status == "no_plan") ++r.no_plan_pairs;
    if (p.budget_exhausted()) ++r.budget_exhausted_pairs;
    if (p.plan_status == "unreachable") ++r.unreachable_pairs;
    if (p.plan_status == "no_visible_landmark") ++r.no_visible_landmark_pairs;
    if (p.plan_status == "error" || p.plan_status == "crashed" || p.task_status != "done") ++r.failed_pairs;
    r.episodes += p.repetitions;
    r.successes += p.successes;
    spl[g] += p.spl_sum;
  }
  std::vector<CoverageRow> out;
  for (auto& [g, r] : groups) {
    r.success_rate = ratio(static_cast<double>(r.successes), static_cast<double>(r.episodes));
    r.coverage = ratio(r.successful_pairs, r.reachable_pairs);
    r.mean_spl = ratio(spl[g], static_cast<double>(r.episodes));
    r.existence = ratio(r.planned_pairs, r.reachable_pairs);
    r.coverage_low = r.coverage;
    r.coverage_high = ratio(r.successful_pairs + r.budget_exhausted_pairs, r.reachable_pairs);
    r.coverage_low_ci = wilson(r.successful_pairs, r.reachable_pairs);
    r.plan_success_rate = ratio(static_cast<double>(r.found_successes), static_cast<double>(r.found_episodes));
    r.plan_success_ci = cluster_bootstrap(found_runs[g]);
    out.push_back(r);
  }
  return out;
}

std::string percent(double v, int decimals, std::string_view undefined) {
  return std::isfinite(v) ? fmt::format("{:.{}f}%", 100 * v, decimals) : std::string(undefined);
}

std::string percent_range(double lo, double hi, int decimals, std::string_view dash) {
  return fmt::format("{:.{}f}{}{:.{}f}%", 100 * lo, decimals, dash, 100 * hi, decimals);
}

std::string coverage_text(const CoverageRow& r, int decimals, std::string_view dash) {
  if (!std::isfinite(r.coverage_low)) return std::string(dash);
  if (r.coverage_high == r.coverage_low) return percent(r.coverage_low, decimals);
  return percent_range(r.coverage_low, r.coverage_high, decimals, dash);
}

std::vector<CoverageRow> coverage_rows(const store::ResultStore& s) { return coverage_rows(pair_summaries(s)); }

void write_episodes_csv(const store::ResultStore& s, std::ostream& out) {
  out << episodes_header();
  s.for_each_task([&out](const store::TaskRecord& t) { episode_rows(t, out); });
}

std::string episodes_csv(const store::ResultStore& s) {
  std::ostringstream o;
  write_episodes_csv(s, o);
  return o.str();
}

std::string tasks_csv(const std::vector<PairSummary>& pairs) {
  // The first 19 columns are the original contract; planning figures follow.
  std::string out = csv_row({"experiment", "task_id", "environment", "env_hash", "start", "goal", "primitive_set",
                             "sweep_point", "task_status", "error", "plan_status", "plan_detail", "commands",
                             "n_commands", "words", "reference_length_m", "episodes", "successes", "successful",
                             "success_lo", "success_hi", "nominal_path_length_m", "plan_budget",
                             "plan_best_distance_m", "plan_max_commands", "plan_candidates", "plan_rollouts",
                             "plan_rollout_steps", "plan_validation_runs", "plan_validation_successes",
                             "plan_success_lb", "plan_accepted", "expansions", "sim_steps", "cache_hits",
                             "cache_misses", "plan_wall_s"});
  for (const auto& p : pairs) {
    const auto& k = p.key;
    const auto& q = p.plan;
    const Interval ci = p.success_ci();
    out += csv_row({k.experiment, p.task_id, k.environment, k.env_hash, k.start, k.goal, k.primitive_set,
                    k.sweep_point, p.task_status, p.error, p.plan_status, p.plan_detail, p.commands,
                    std::to_string(p.n_commands), p.words, value(p.reference_length_m), std::to_string(p.repetitions),
                    std::to_string(p.successes), p.successful() ? "1" : "0", value(ci.lo), value(ci.hi),
                    value(q.nominal_path_length_m), q.budget, value(q.best_distance_m), std::to_string(q.max_commands),
                    std::to_string(q.candidates), std::to_string(q.rollouts), std::to_string(q.rollout_steps),
                    std::to_string(q.validation_runs), std::to_string(q.validation_successes), value(q.success_lb),
                    q.accepted ? "1" : "0", std::to_string(q.expansions), std::to_string(q.sim_steps),
                    std::to_string(q.cache_hits), std::to_string(q.cache_misses), value(q.plan_wall_s)});
  }
  return out;
}

std::string coverage_csv(const std::vector<CoverageRow>& rows) {
  // The first 13 columns are the original contract; the three measures follow.
  std::string out = csv_row({"experiment", "environment", "primitive_set", "sweep_point", "pairs", "reachable_pairs",
                             "planned_pairs", "successful_pairs", "episodes", "successes", "success_rate", "coverage",
                             "mean_spl", "found_pairs", "no_plan_pairs", "budget_exhausted_pairs", "unreachable_pairs",
                             "no_visible_landmark_pairs", "failed_pairs", "covered_pairs", "existence",
                             "coverage_low", "coverage_high", "found_episodes", "found_successes",
                             "plan_success_rate", "plan_success_lo", "plan_success_hi"});
  for (const auto& r : rows)
    out += csv_row({r.experiment, r.environment, r.primitive_set, r.sweep_point, std::to_string(r.pairs),
                    std::to_string(r.reachable_pairs), std::to_string(r.planned_pairs),
                    std::to_string(r.successful_pairs), std::to_string(r.episodes), std::to_string(r.successes),
                    value(r.success_rate), value(r.coverage), value(r.mean_spl), std::to_string(r.planned_pairs),
                    std::to_string(r.no_plan_pairs), std::to_string(r.budget_exhausted_pairs),
                    std::to_string(r.unreachable_pairs), std::to_string(r.no_visible_landmark_pairs),
                    std::to_string(r.failed_pairs), std::to_string(r.successful_pairs), value(r.existence),
                    value(r.coverage_low), value(r.coverage_high), std::to_string(r.found_episodes),
                    std::to_string(r.found_successes), value(r.plan_success_rate), value(r.plan_success_ci.lo),
                    value(r.plan_success_ci.hi)});
  return out;
}

std::vector<std::pair<std::string, std::string>> csv_files(const store::ResultStore& s) {
  // One pass, one read transaction: the three files describe the same snapshot
  // even while a sweep is still writing.
  std::ostringstream episodes;
  episodes << episodes_header();
  std::vector<PairSummary> pairs;
  s.for_each_task([&](const store::TaskRecord& t) {
    episode_rows(t, episodes);
    pairs.push_back(summarize(t));
  });
  return {{"episodes.csv", episodes.str()},
          {"tasks.csv", tasks_csv(pairs)},
          {"coverage.csv", coverage_csv(coverage_rows(pairs))}};
}

}  // namespace deixis::report
