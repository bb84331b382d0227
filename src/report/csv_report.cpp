#include "deixis/report/csv_report.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/csv.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/load/environment_file.hpp"
#include "run_measures.hpp"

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

PairSummary summarize(const store::TaskRecord& t, const world::Environment* env) {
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
  p.attempts = t.attempts;
  p.wall_s = t.wall_s;
  std::map<std::string, int> outcomes;
  for (const auto& e : t.episodes) {
    ++p.repetitions;
    if (e.success) ++p.successes;
    if (!std::isnan(e.spl)) p.spl_sum += e.spl;
    ++outcomes[e.outcome];
    const RunMeasures rm = run_measures(e, t.key, t.plan.reference_length_m, env);
    if (rm.executed && p.planned()) ++p.executions;
    if (std::isfinite(rm.soft_spl)) {
      p.soft_spl_sum += rm.soft_spl;
      ++p.soft_spl_n;
    }
    if (std::isfinite(rm.goal_distance_m)) {
      p.goal_distance_sum += rm.goal_distance_m;
      ++p.goal_distance_n;
    }
  }
  p.outcomes.assign(outcomes.begin(), outcomes.end());
  return p;
}

// A length that is -1 (unreachable, not searched) or NaN is undefined: empty.
std::string length(double v) { return v < 0 ? std::string() : value(v); }
std::string count_or_none(int v) { return v < 0 ? std::string() : std::to_string(v); }

// Always quoted: a text column of digits (seeds use all 64 bits; read them as text).
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string join_fields(const std::vector<std::string>& encoded) {
  std::string out;
  for (std::size_t i = 0; i < encoded.size(); ++i) out += (i ? "," : "") + encoded[i];
  return out + "\n";
}

// The sweep point's values as numbers, one field per swept path ("" where a
// point does not set it, and for text that is not such an object).
std::vector<std::string> sweep_fields(const std::string& point_json, const std::vector<std::string>& paths) {
  std::vector<std::string> out(paths.size());
  const auto j = nlohmann::json::parse(point_json, nullptr, false);
  if (!j.is_object()) return out;
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (auto it = j.find(paths[i]); it != j.end() && it->is_number()) out[i] = value(it->get<double>());
  return out;
}

std::vector<std::string> episodes_columns(const std::vector<std::string>& sweep) {
  // The first 27 columns are the original contract; schema-3 failures, then one per swept path.
  std::vector<std::string> c{"experiment", "task_id", "environment", "env_hash", "start", "goal", "primitive_set",
                             "sweep_point", "repetition", "seed", "success", "outcome", "detail", "task_status",
                             "plan_status", "commands", "n_commands", "commands_issued", "commands_completed",
                             "path_length_m", "reference_length_m", "spl", "sim_time_s", "min_clearance_m", "steps",
                             "final_x", "final_y", "failed_command", "failed_primitive", "failure_x", "failure_y",
                             "goal_distance_m", "traced"};
  c.insert(c.end(), sweep.begin(), sweep.end());
  return c;
}

std::string episodes_header(const std::vector<std::string>& sweep) { return csv_row(episodes_columns(sweep)); }

// (task_id, repetition) of the stored traces: the `traced` column (deixis trace exports them).
using TraceSet = std::set<std::pair<std::string, int>>;
TraceSet trace_set(const store::ResultStore& s) {
  const auto index = s.trace_index();
  return {index.begin(), index.end()};
}

void episode_rows(const store::TaskRecord& t, const std::vector<std::string>& sweep, const TraceSet& traces,
                  std::ostream& out) {
  const auto& k = t.key;
  const std::string commands = commands_text(t.plan.commands);
  const auto params = sweep_fields(k.sweep_point, sweep);
  for (const auto& e : t.episodes) {
    const bool ran = executed(e);
    std::vector<std::string> f;
    for (const auto& v : {k.experiment, t.task_id, k.environment, k.env_hash, k.start, k.goal, k.primitive_set,
                          k.sweep_point, std::to_string(e.repetition)})
      f.push_back(csv_field(v));
    f.push_back(quoted(std::to_string(e.seed)));
    for (const auto& v :
         {std::string(e.success ? "1" : "0"), e.outcome, e.detail, std::string(store::to_string(t.status)),
          t.plan.status, commands, std::to_string(t.plan.n_commands), std::to_string(e.commands_issued),
          std::to_string(e.commands_completed), ran ? value(e.path_length_m) : "", length(e.reference_length_m),
          value(e.spl), value(e.sim_time_s), ran ? value(e.min_clearance_m) : "", std::to_string(e.steps),
          value(e.final_x), value(e.final_y), count_or_none(e.failed_command), e.failed_primitive,
          value(e.failure_x), value(e.failure_y), value(e.goal_distance_m),
          std::string(traces.count({t.task_id, e.repetition}) ? "1" : "0")})
      f.push_back(csv_field(v));
    for (const auto& v : params) f.push_back(v);
    out << join_fields(f);
  }
}

}  // namespace

PairSummary pair_summary(const store::TaskRecord& t, const world::Environment* env) { return summarize(t, env); }

namespace {
// The stored environment files, loaded (those that do not load are left out).
std::map<std::string, world::Environment> stored_environments(const store::ResultStore& s) {
  std::map<std::string, world::Environment> out;
  for (const auto& f : s.environments()) {
    auto check = load::check_environment_text(f.yaml, f.name + ".yaml");
    if (check.env) out.emplace(f.name, std::move(*check.env));
  }
  return out;
}
const world::Environment* env_of(const std::map<std::string, world::Environment>& envs, const std::string& name) {
  auto it = envs.find(name);
  return it == envs.end() ? nullptr : &it->second;
}
}  // namespace

bool executed(const store::EpisodeRow& e) {
  for (const char* o : {"reached", "missed_goal", "collision", "target_lost", "stuck", "timeout"})
    if (e.outcome == o) return true;
  return false;
}

std::vector<std::string> sweep_paths(const store::ResultStore& s) {
  std::set<std::string> paths;
  // The experiment's sweep: every path any point sets (the config lists the axes and variants).
  s.for_each_task(
      [&paths](const store::TaskRecord& t) {
        const auto j = nlohmann::json::parse(t.key.sweep_point, nullptr, false);
        if (j.is_object())
          for (const auto& [k, v] : j.items())
            if (v.is_number()) paths.insert(k);
      },
      {.episodes = false, .traces = false});
  return {paths.begin(), paths.end()};
}

std::vector<PairSummary> pair_summaries(const store::ResultStore& s) {
  std::vector<PairSummary> out;
  const auto envs = stored_environments(s);
  s.for_each_task([&](const store::TaskRecord& t) { out.push_back(summarize(t, env_of(envs, t.key.environment))); });
  return out;
}

std::vector<CoverageRow> coverage_rows(const std::vector<PairSummary>& pairs) {
  using Group = std::tuple<std::string, std::string, std::string, std::string>;
  std::map<Group, CoverageRow> groups;
  std::map<Group, double> spl;
  std::map<Group, std::vector<std::pair<std::int64_t, std::int64_t>>> found_runs;  // per found pair: (successes, runs)
  std::map<Group, std::vector<std::pair<std::int64_t, std::int64_t>>> all_runs;    // per pair: (successes, runs)
  std::map<Group, std::vector<std::pair<double, std::int64_t>>> spl_runs, soft_runs, dist_runs;  // per pair: (sum, n)
  std::map<Group, std::pair<double, std::int64_t>> soft, dist;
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
    if (p.search_cut() && !p.covered()) ++r.search_cut_pairs;
    if (p.planned() && p.plan.search == "greedy") ++r.greedy_pairs;
    if (p.plan_status == "unreachable") ++r.unreachable_pairs;
    if (p.plan_status == "no_visible_landmark") ++r.no_visible_landmark_pairs;
    if (p.plan_status == "error" || p.plan_status == "crashed" || p.task_status != "done") ++r.failed_pairs;
    r.episodes += p.repetitions;
    r.successes += p.successes;
    r.executions += p.executions;
    spl[g] += p.spl_sum;
    all_runs[g].emplace_back(p.successes, p.repetitions);
    spl_runs[g].emplace_back(p.spl_sum, p.repetitions);
    soft_runs[g].emplace_back(p.soft_spl_sum, p.soft_spl_n);
    dist_runs[g].emplace_back(p.goal_distance_sum, p.goal_distance_n);
    soft[g].first += p.soft_spl_sum;
    soft[g].second += p.soft_spl_n;
    dist[g].first += p.goal_distance_sum;
    dist[g].second += p.goal_distance_n;
  }
  std::vector<CoverageRow> out;
  for (auto& [g, r] : groups) {
    r.success_rate = ratio(static_cast<double>(r.successes), static_cast<double>(r.episodes));
    r.coverage = ratio(r.successful_pairs, r.reachable_pairs);
    r.mean_spl = ratio(spl[g], static_cast<double>(r.episodes));
    r.existence = ratio(r.planned_pairs, r.reachable_pairs);
    r.coverage_low = r.coverage;
    r.coverage_high = ratio(r.successful_pairs + r.budget_exhausted_pairs + r.search_cut_pairs, r.reachable_pairs);
    r.coverage_low_ci = wilson(r.successful_pairs, r.reachable_pairs);
    r.plan_success_rate = ratio(static_cast<double>(r.found_successes), static_cast<double>(r.found_episodes));
    r.plan_success_ci = cluster_bootstrap(found_runs[g]);
    r.success_ci = cluster_bootstrap(all_runs[g]);
    r.mean_spl_ci = cluster_bootstrap_mean(spl_runs[g]);
    r.mean_soft_spl = ratio(soft[g].first, static_cast<double>(soft[g].second));
    r.mean_soft_spl_ci = cluster_bootstrap_mean(soft_runs[g]);
    r.mean_goal_distance_m = ratio(dist[g].first, static_cast<double>(dist[g].second));
    r.goal_distance_ci = cluster_bootstrap_mean(dist_runs[g]);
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
  const auto sweep = sweep_paths(s);
  out << episodes_header(sweep);
  std::optional<TraceSet> traces;  // read inside the pass's transaction: the same snapshot
  s.for_each_task([&](const store::TaskRecord& t) {
    if (!traces) traces = trace_set(s);
    episode_rows(t, sweep, *traces, out);
  });
}

std::string episodes_csv(const store::ResultStore& s) {
  std::ostringstream o;
  write_episodes_csv(s, o);
  return o.str();
}

std::string tasks_csv(const std::vector<PairSummary>& pairs) {
  std::set<std::string> paths;
  for (const auto& p : pairs) {
    const auto j = nlohmann::json::parse(p.key.sweep_point, nullptr, false);
    if (j.is_object())
      for (const auto& [k, v] : j.items())
        if (v.is_number()) paths.insert(k);
  }
  const std::vector<std::string> sweep(paths.begin(), paths.end());
  // The first 19 columns are the original contract; planning figures follow,
  // then the task's attempts and wall time, then one column per swept path.
  std::vector<std::string> head{"experiment", "task_id", "environment", "env_hash", "start", "goal", "primitive_set",
                                "sweep_point", "task_status", "error", "plan_status", "plan_detail", "commands",
                                "n_commands", "words", "reference_length_m", "episodes", "successes", "successful",
                                "success_lo", "success_hi", "nominal_path_length_m", "plan_budget",
                                "plan_best_distance_m", "plan_max_commands", "plan_candidates", "plan_rollouts",
                                "plan_rollout_steps", "plan_validation_runs", "plan_validation_successes",
                                "plan_success_lb", "plan_accepted", "expansions", "sim_steps", "cache_hits",
                                "cache_misses", "plan_wall_s", "attempts", "wall_s", "plan_search"};
  head.insert(head.end(), sweep.begin(), sweep.end());
  std::string out = csv_row(head);
  for (const auto& p : pairs) {
    const auto& k = p.key;
    const auto& q = p.plan;
    const Interval ci = p.success_ci();
    std::vector<std::string> row{
        k.experiment, p.task_id, k.environment, k.env_hash, k.start, k.goal, k.primitive_set, k.sweep_point,
        p.task_status, p.error, p.plan_status, p.plan_detail, p.commands, std::to_string(p.n_commands), p.words,
        length(p.reference_length_m), std::to_string(p.repetitions), std::to_string(p.successes),
        p.successful() ? "1" : "0", value(ci.lo), value(ci.hi),
        p.planned() ? value(q.nominal_path_length_m) : "", q.budget, length(q.best_distance_m),
        std::to_string(q.max_commands), std::to_string(q.candidates), std::to_string(q.rollouts),
        std::to_string(q.rollout_steps), std::to_string(q.validation_runs), std::to_string(q.validation_successes),
        q.success_lb < 0 ? "" : value(q.success_lb), q.accepted ? "1" : "0", std::to_string(q.expansions),
        std::to_string(q.sim_steps), std::to_string(q.cache_hits), std::to_string(q.cache_misses),
        value(q.plan_wall_s), std::to_string(p.attempts), value(p.wall_s), q.search};
    for (auto& v : sweep_fields(k.sweep_point, sweep)) row.push_back(std::move(v));
    out += csv_row(row);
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
                             "plan_success_rate", "plan_success_lo", "plan_success_hi", "success_rate_lo",
                             "success_rate_hi", "executions", "mean_spl_lo", "mean_spl_hi", "mean_soft_spl",
                             "mean_soft_spl_lo", "mean_soft_spl_hi", "mean_goal_distance_m", "goal_distance_lo_m",
                             "goal_distance_hi_m", "search_cut_pairs", "greedy_pairs"});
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
                    value(r.plan_success_ci.hi), value(r.success_ci.lo), value(r.success_ci.hi),
                    std::to_string(r.executions), value(r.mean_spl_ci.lo), value(r.mean_spl_ci.hi),
                    value(r.mean_soft_spl), value(r.mean_soft_spl_ci.lo), value(r.mean_soft_spl_ci.hi),
                    value(r.mean_goal_distance_m), value(r.goal_distance_ci.lo), value(r.goal_distance_ci.hi),
                    std::to_string(r.search_cut_pairs), std::to_string(r.greedy_pairs)});
  return out;
}

std::vector<std::pair<std::string, std::string>> csv_files(const store::ResultStore& s) {
  // One read transaction per pass; the sweep's paths first (a sweep writes
  // every point's tasks, so a concurrent writer adds no new path in between).
  const auto sweep = sweep_paths(s);
  std::optional<TraceSet> traces;  // read inside the pass's transaction: the same snapshot
  std::ostringstream episodes;
  episodes << episodes_header(sweep);
  std::vector<PairSummary> pairs;
  const auto envs = stored_environments(s);
  s.for_each_task([&](const store::TaskRecord& t) {
    if (!traces) traces = trace_set(s);
    episode_rows(t, sweep, *traces, episodes);
    pairs.push_back(summarize(t, env_of(envs, t.key.environment)));
  });
  return {{"episodes.csv", episodes.str()},
          {"tasks.csv", tasks_csv(pairs)},
          {"coverage.csv", coverage_csv(coverage_rows(pairs))}};
}

}  // namespace deixis::report
