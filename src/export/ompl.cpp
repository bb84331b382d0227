#include "deixis/export/ompl.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/csv.hpp"
#include "deixis/common/version.hpp"
#include "deixis/report/csv_report.hpp"

namespace deixis::exports {

namespace {

using nlohmann::json;

// The log's tokens are split on whitespace and its values on "; ": names and
// texts keep neither.
std::string token(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out.push_back(std::isalnum(c) || c == '_' || c == '-' || c == '.' ? static_cast<char>(c) : '_');
  return out.empty() ? "_" : out;
}
std::string text(const std::string& s) {
  std::string out;
  for (char c : s) out.push_back(c == ';' || c == '\n' || c == '\r' ? ',' : c);
  return out;
}
// SQL column names (the script adds a column per property): letters, digits, '_'.
std::string column(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out.push_back(std::isalnum(c) ? static_cast<char>(c) : '_');
  return out;
}

// Undefined values are empty (the script stores NULL for empty, nan and inf).
std::string real(double v) { return std::isfinite(v) ? num(v) : std::string(); }
std::string length(double v) { return v < 0 ? std::string() : real(v); }
std::string boolean(bool b) { return b ? "1" : "0"; }

// Enum values of the outcome and the plan status: the same list in every file
// (the script keeps the first file's list of each enum).
const std::vector<std::string> kOutcomes = {"reached", "missed_goal", "collision", "target_lost", "stuck",
                                           "timeout", "unreachable", "no_visible_landmark", "no_plan",
                                           "budget_exhausted", "error", "crashed"};
const std::vector<std::string> kPlanStatuses = {"found", "no_plan", "budget_exhausted", "unreachable",
                                               "no_visible_landmark", "error", "crashed"};

int enum_index(std::vector<std::string>& values, const std::string& v) {
  auto it = std::find(values.begin(), values.end(), v);
  if (it == values.end()) return -1;
  return static_cast<int>(it - values.begin());
}

struct Group {
  std::string environment, start, goal, sweep_point, env_hash;
  std::vector<store::TaskRecord> tasks;  // one per primitive set, in identity order
};

std::vector<std::string> run_values(const store::TaskRecord& t, const store::EpisodeRow& e,
                                    std::vector<std::string>& outcomes, std::vector<std::string>& statuses) {
  const bool ran = report::executed(e);
  const auto& q = t.plan;
  const bool found = q.status == "found";
  return {boolean(e.success),
          ran ? real(e.sim_time_s) : "",
          ran ? real(e.path_length_m) : "",
          length(e.reference_length_m),
          real(e.spl),
          ran ? real(e.min_clearance_m) : "",
          real(e.goal_distance_m),
          std::to_string(enum_index(outcomes, e.outcome)),
          std::to_string(e.repetition),
          std::to_string(e.seed),
          std::to_string(q.n_commands),
          std::to_string(e.commands_completed),
          std::to_string(e.steps),
          e.failed_command < 0 ? "" : std::to_string(e.failed_command),
          text(e.failed_primitive),
          real(e.failure_x),
          real(e.failure_y),
          boolean(found),
          std::to_string(enum_index(statuses, q.status)),
          real(q.plan_wall_s),
          std::to_string(q.expansions),
          std::to_string(q.sim_steps),
          std::to_string(q.candidates),
          std::to_string(q.rollouts),
          q.success_lb < 0 ? "" : real(q.success_lb),
          boolean(q.accepted),
          found ? real(q.nominal_path_length_m) : ""};
}

std::string log_text(const Group& g, const store::ExperimentMeta& meta, const json& config, const std::string& name,
                     std::vector<std::string>& outcomes, std::vector<std::string>& statuses) {
  std::string o = fmt::format("deixis version {}\n", token(version()));
  o += fmt::format("Experiment {}\n", name);
  // Experiment properties: the pair's identity and the sweep point's values.
  std::vector<std::string> props{fmt::format("deixis_experiment TEXT = {}", text(meta.name)),
                                 fmt::format("environment TEXT = {}", text(g.environment)),
                                 fmt::format("start TEXT = {}", text(g.start)),
                                 fmt::format("goal TEXT = {}", text(g.goal)),
                                 fmt::format("sweep_point TEXT = {}", text(g.sweep_point)),
                                 fmt::format("config_hash TEXT = {}", text(meta.config_hash))};
  const double reference = g.tasks.empty() ? -1 : g.tasks.front().plan.reference_length_m;
  if (reference >= 0 && std::isfinite(reference)) props.push_back(fmt::format("reference_length_m REAL = {}", num(reference)));
  const json point = json::parse(g.sweep_point, nullptr, false);
  if (point.is_object())
    for (const auto& [k, v] : point.items())
      if (v.is_number()) props.push_back(fmt::format("sweep_{} REAL = {}", column(k), num(v.get<double>())));
  o += fmt::format("{} experiment properties\n", props.size());
  for (const auto& p : props) o += p + "\n";
  o += fmt::format("Running on {}\n", token(meta.host));
  o += fmt::format("Starting at {}\n", meta.created_utc);
  o += "<<<|\n";
  o += fmt::format("deixis experiment {} (config {}), code {}\n", meta.name, meta.config_hash, meta.code_version);
  o += fmt::format("environment {} (file {}), start {}, goal {}, sweep point {}\n", g.environment, g.env_hash, g.start,
                   g.goal, g.sweep_point);
  o += "one planner per primitive set; one run per noisy execution of its plan\n|>>>\n";
  const auto seed = config.value("seed", json(0));
  o += fmt::format("{} is the random seed\n", seed.is_number_unsigned() ? seed.get<std::uint64_t>() : 0);
  const double max_time = config.contains("episode") ? config["episode"].value("max_time_s", 0.0) : 0.0;
  o += fmt::format("{} seconds per run\n", num(max_time));
  o += "0 MB per run\n";
  o += fmt::format("{} runs per planner\n", config.value("repetitions", 0));
  double total = 0;
  for (const auto& t : g.tasks) total += std::isfinite(t.wall_s) ? t.wall_s : 0;
  o += fmt::format("{} seconds spent to collect the data\n", num(total));
  o += "2 enum types\n";
  o += "outcome";
  for (const auto& v : outcomes) o += "|" + v;
  o += "\nplan_status";
  for (const auto& v : statuses) o += "|" + v;
  o += fmt::format("\n{} planners\n", g.tasks.size());
  const json sets = config.value("primitive_sets", json::object());
  const json planner = config.value("planner", json::object());
  for (const auto& t : g.tasks) {
    o += token(t.key.primitive_set) + "\n";
    std::string prims;
    if (sets.contains(t.key.primitive_set))
      for (const auto& p : sets[t.key.primitive_set]) prims += (prims.empty() ? "" : ",") + p.get<std::string>();
    std::vector<std::string> common{fmt::format("primitives = {}", text(prims))};
    for (const auto& [k, v] : planner.items()) common.push_back(fmt::format("planner.{} = {}", k, text(v.dump())));
    o += fmt::format("{} common properties\n", common.size());
    for (const auto& c : common) o += c + "\n";
    const auto& names = ompl_run_properties();
    o += fmt::format("{} properties for each run\n", names.size());
    for (const auto& n : names) o += n + "\n";
    o += fmt::format("{} runs\n", t.episodes.size());
    for (const auto& e : t.episodes) {
      for (const auto& v : run_values(t, e, outcomes, statuses)) o += v + "; ";
      o += "\n";
    }
    o += ".\n";
  }
  return o;
}

}  // namespace

const std::vector<std::string>& ompl_run_properties() {
  static const std::vector<std::string> names{
      "solved BOOLEAN",          "time REAL",           "solution length REAL",  "reference length REAL",
      "spl REAL",                "solution clearance REAL", "goal distance REAL", "outcome ENUM",
      "repetition INTEGER",      "seed TEXT",           "commands INTEGER",      "commands completed INTEGER",
      "steps INTEGER",           "failed command INTEGER", "failed primitive TEXT", "failure x REAL",
      "failure y REAL",          "plan found BOOLEAN",  "plan status ENUM",      "plan time REAL",
      "plan expansions INTEGER", "plan sim steps INTEGER", "plan candidates INTEGER", "plan rollouts INTEGER",
      "plan success lb REAL",    "plan accepted BOOLEAN", "nominal path length REAL"};
  return names;
}

std::vector<std::pair<std::string, std::string>> ompl_logs(const store::ResultStore& s) {
  const auto& meta = s.meta();
  const json config = json::parse(meta.config_json, nullptr, false);
  const json cfg = config.is_object() ? config : json::object();
  using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;
  std::map<Key, Group> groups;
  std::vector<std::string> outcomes = kOutcomes, statuses = kPlanStatuses;
  std::set<std::string> points;
  s.for_each_task([&](const store::TaskRecord& t) {
    const auto& k = t.key;
    auto& g = groups[{k.environment, k.start, k.goal, k.sweep_point, k.env_hash}];
    g.environment = k.environment, g.start = k.start, g.goal = k.goal, g.sweep_point = k.sweep_point;
    g.env_hash = k.env_hash;
    store::TaskRecord copy = t;
    copy.traces.clear();
    g.tasks.push_back(std::move(copy));
    points.insert(k.sweep_point);
    for (const auto& e : t.episodes)
      if (enum_index(outcomes, e.outcome) < 0) outcomes.push_back(e.outcome);
    if (enum_index(statuses, t.plan.status) < 0) statuses.push_back(t.plan.status);
  });
  const std::vector<std::string> point_list(points.begin(), points.end());
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::string> used;
  for (auto& [key, g] : groups) {
    std::string name = fmt::format("{}.{}.{}", token(g.environment), token(g.start), token(g.goal));
    if (point_list.size() > 1) {
      const auto i = std::find(point_list.begin(), point_list.end(), g.sweep_point) - point_list.begin();
      name += fmt::format(".p{}", i);
    }
    for (int n = 2; !used.insert(name).second; ++n) name = fmt::format("{}.{}", name, n);
    out.emplace_back(name + ".log", log_text(g, meta, cfg, name, outcomes, statuses));
  }
  return out;
}

}  // namespace deixis::exports
