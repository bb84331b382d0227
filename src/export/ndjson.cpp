#include "deixis/export/ndjson.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "deixis/report/csv_report.hpp"

namespace deixis::exports {

namespace {

using nlohmann::json;

// Undefined (NaN, and the store's -1 for "none") is null, as an empty CSV cell.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json length(double v) { return v < 0 ? json(nullptr) : number(v); }

json identity(const store::TaskRecord& t) {
  const auto& k = t.key;
  json point = json::parse(k.sweep_point, nullptr, false);
  if (point.is_discarded()) point = k.sweep_point;
  return {{"experiment", k.experiment}, {"task_id", t.task_id}, {"environment", k.environment},
          {"env_hash", k.env_hash},     {"start", k.start},     {"goal", k.goal},
          {"primitive_set", k.primitive_set}, {"sweep_point", point}};
}

}  // namespace

void write_episodes_ndjson(const store::ResultStore& s, std::ostream& out) {
  std::optional<std::set<std::pair<std::string, int>>> traced;  // read inside the pass: one snapshot
  s.for_each_task([&](const store::TaskRecord& t) {
    if (!traced) {
      const auto index = s.trace_index();
      traced.emplace(index.begin(), index.end());
    }
    const std::string commands = report::commands_text(t.plan.commands);
    for (const auto& e : t.episodes) {
      const bool ran = report::executed(e);
      json j = identity(t);
      j["repetition"] = e.repetition;
      j["seed"] = std::to_string(e.seed);  // all 64 bits: a JSON number would lose them in most readers
      j["success"] = e.success;
      j["outcome"] = e.outcome;
      j["detail"] = e.detail;
      j["task_status"] = store::to_string(t.status);
      j["plan_status"] = t.plan.status;
      j["commands"] = commands;
      j["n_commands"] = t.plan.n_commands;
      j["commands_issued"] = e.commands_issued;
      j["commands_completed"] = e.commands_completed;
      j["path_length_m"] = ran ? number(e.path_length_m) : json(nullptr);
      j["reference_length_m"] = length(e.reference_length_m);
      j["spl"] = number(e.spl);
      j["sim_time_s"] = number(e.sim_time_s);
      j["min_clearance_m"] = ran ? number(e.min_clearance_m) : json(nullptr);
      j["steps"] = e.steps;
      j["final_x"] = number(e.final_x);
      j["final_y"] = number(e.final_y);
      j["failed_command"] = e.failed_command < 0 ? json(nullptr) : json(e.failed_command);
      j["failed_primitive"] = e.failed_primitive.empty() ? json(nullptr) : json(e.failed_primitive);
      j["failure_x"] = number(e.failure_x);
      j["failure_y"] = number(e.failure_y);
      j["goal_distance_m"] = number(e.goal_distance_m);
      j["traced"] = traced->count({t.task_id, e.repetition}) > 0;
      out << j.dump() << '\n';
    }
  });
}

void write_tasks_ndjson(const store::ResultStore& s, std::ostream& out) {
  s.for_each_task([&out](const store::TaskRecord& t) {
    const auto p = report::pair_summary(t);
    const auto& q = t.plan;
    const auto ci = p.success_ci();
    json j = identity(t);
    j["task_status"] = p.task_status;
    j["error"] = p.error;
    j["plan_status"] = p.plan_status;
    j["plan_detail"] = p.plan_detail;
    j["commands"] = p.commands;
    j["n_commands"] = p.n_commands;
    j["words"] = p.words;
    j["reference_length_m"] = length(p.reference_length_m);
    j["episodes"] = p.repetitions;
    j["successes"] = p.successes;
    j["successful"] = p.successful();
    j["success_lo"] = number(ci.lo);
    j["success_hi"] = number(ci.hi);
    j["nominal_path_length_m"] = p.planned() ? number(q.nominal_path_length_m) : json(nullptr);
    j["plan_budget"] = q.budget;
    j["plan_best_distance_m"] = length(q.best_distance_m);
    j["plan_max_commands"] = q.max_commands;
    j["plan_candidates"] = q.candidates;
    j["plan_rollouts"] = q.rollouts;
    j["plan_rollout_steps"] = q.rollout_steps;
    j["plan_validation_runs"] = q.validation_runs;
    j["plan_validation_successes"] = q.validation_successes;
    j["plan_success_lb"] = length(q.success_lb);
    j["plan_accepted"] = q.accepted;
    j["plan_search"] = q.search;
    j["expansions"] = q.expansions;
    j["sim_steps"] = q.sim_steps;
    j["cache_hits"] = q.cache_hits;
    j["cache_misses"] = q.cache_misses;
    j["plan_wall_s"] = number(q.plan_wall_s);
    j["attempts"] = t.attempts;
    j["wall_s"] = number(t.wall_s);
    out << j.dump() << '\n';
  });
}

}  // namespace deixis::exports
