#include "report_charts.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deixis/report/stats.hpp"

namespace deixis::report {

using json = nlohmann::json;

namespace {

// Per repetition: outcome, success, metrics (for the pair panel and the drill-down).
json runs_json(const TaskData& t) {
  json out = json::array();
  for (const auto& e : t.runs)
    out.push_back({{"rep", e.rep},
                   {"success", e.success},
                   {"outcome", e.outcome},
                   {"detail", e.detail},
                   {"path_m", num_or_null(round_to(e.path_m, 0.01))},
                   {"ref_m", num_or_null(round_to(e.ref_m, 0.01))},
                   {"spl", num_or_null(round_to(e.spl, 0.001))},
                   {"time_s", num_or_null(round_to(e.time_s, 0.01))},
                   {"clearance_m", num_or_null(round_to(e.clearance_m, 0.001))},
                   {"soft_spl", num_or_null(round_to(e.soft_spl, 0.001))},
                   {"goal_distance_m", num_or_null(round_to(e.goal_distance_m, 0.01))},
                   {"executed", e.executed},
                   {"seed", std::to_string(e.seed)},  // text: JavaScript numbers hold 53 bits
                   {"trace", e.trace},
                   {"commands_issued", e.commands_issued}});
  return out;
}

// `deixis episode ...` that replays a task's runs (the seed is added per run).
std::string replay_command(const ReportModel& m, const TaskData& t) {
  std::string c = fmt::format("deixis episode --env environments/{}.yaml --start {} --goal {}", t.p.key.environment,
                              t.p.key.start, t.p.key.goal);
  if (!t.commands.empty()) c += " --commands " + sim::to_string(t.commands, ',');
  if (!m.info.robot.empty()) c += " --robot " + m.info.robot;
  for (const auto& [k, v] : m.info.params) c += fmt::format(" --param {}={}", k, v);
  const auto& pt = m.points[t.sweep].values;
  for (auto it = pt.begin(); it != pt.end(); ++it) c += fmt::format(" --param {}={}", it.key(), value_text(it.value()));
  return c;
}

// Five-number summaries with the mean (values sorted in place).
json box(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  auto q = [&v](double p) {
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(v.size() - 1, lo + 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
  };
  double sum = 0;
  for (double x : v) sum += x;
  return {{"min", round_to(v.front(), 0.0001)}, {"q1", round_to(q(0.25), 0.0001)}, {"median", round_to(q(0.5), 0.0001)},
          {"q3", round_to(q(0.75), 0.0001)}, {"max", round_to(v.back(), 0.0001)},
          {"mean", round_to(sum / static_cast<double>(v.size()), 0.0001)}, {"n", v.size()}};
}

// Per (environment and all pooled, set, measure): the box of the measure.
json boxes_json(const ReportModel& m) {
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> values;
  const std::string all = "(all environments)";
  auto add = [&](const TaskData& t, const char* measure, double v) {
    if (!std::isfinite(v)) return;
    values[{all, t.p.key.primitive_set, measure}].push_back(v);
    values[{t.p.key.environment, t.p.key.primitive_set, measure}].push_back(v);
  };
  for (const auto& t : m.tasks) {
    for (const auto& r : t.runs) {
      if (!r.executed) continue;
      add(t, "SPL (0–1)", r.spl);
      add(t, "SoftSPL (0–1)", r.soft_spl);
      add(t, "path length / reference (ratio)", r.ref_m > 0 ? r.path_m / r.ref_m : kNaN);
      add(t, "simulated time (s)", r.time_s);
      add(t, "minimum clearance (m)", r.clearance_m);
      add(t, "distance to goal at the end (m)", r.goal_distance_m);
    }
    if (t.p.reachable() && t.p.task_status == "done") {
      const auto& q = t.p.plan;
      add(t, "planning wall time (s)", q.plan_wall_s);
      add(t, "expansions (nodes)", double(q.expansions));
      add(t, "rollouts (runs)", double(q.rollouts));
      add(t, "simulated steps (control periods)", double(q.sim_steps));
    }
  }
  json out = json::array();
  for (auto& [k, v] : values) {
    json b = box(v);
    b["env"] = std::get<0>(k);
    b["set"] = std::get<1>(k);
    b["measure"] = std::get<2>(k);
    out.push_back(b);
  }
  return out;
}

}  // namespace

namespace {

json common_json(const ReportModel& m) {
  json d;
  d["experiment"] = m.meta.name;
  d["sets"] = m.sets;
  json colours = json::array();
  for (const auto& s : m.sets) colours.push_back(m.set_colour(s));
  d["set_colours"] = colours;
  json points = json::array();
  for (const auto& p : m.points) points.push_back(p.label);
  d["sweep_labels"] = points;
  d["swept"] = m.swept();
  d["variants"] = m.variants;
  d["environments"] = m.env_order;
  json files = json::array();
  for (const auto& e : m.env_order) files.push_back(m.env_files.at(e));
  d["env_files"] = files;
  d["db"] = m.db_path;
  d["robot_radius_m"] = m.info.robot_radius_m;
  return d;
}

}  // namespace

// Long (about 120 lines): the index's data blocks, each a few lines; read top
// to bottom, they mirror report.js's reads.
json index_data(const ReportModel& m) {
  json d = common_json(m);
  d["page"] = "index";
  std::map<std::string, int> point_of;
  for (std::size_t i = 0; i < m.points.size(); ++i) point_of[m.points[i].text] = static_cast<int>(i);
  json cov = json::array();
  for (const auto& r : m.coverage) {
    const auto& sr = r.success_ci;
    const auto cv = wilson(r.successful_pairs, r.reachable_pairs);
    const int k = point_of[r.sweep_point];
    cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "success rate (all)"},
                   {"value", num_or_null(r.success_rate)}, {"lo", num_or_null(sr.lo)}, {"hi", num_or_null(sr.hi)},
                   {"n", r.episodes}});
    cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "coverage"},
                   {"value", num_or_null(r.coverage)}, {"lo", num_or_null(cv.lo)}, {"hi", num_or_null(cv.hi)},
                   {"n", r.reachable_pairs},
                   // The range unknown pairs leave open (low = value), drawn as a band.
                   {"high", r.coverage_high > r.coverage_low ? num_or_null(r.coverage_high) : json(nullptr)},
                   {"unknown", r.budget_exhausted_pairs}});
    const auto ex = wilson(r.planned_pairs, r.reachable_pairs);
    cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "existence"},
                   {"value", num_or_null(r.existence)}, {"lo", num_or_null(ex.lo)}, {"hi", num_or_null(ex.hi)},
                   {"n", r.reachable_pairs}});
    cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "success over feasible pairs"},
                   {"value", num_or_null(r.plan_success_rate)}, {"lo", num_or_null(r.plan_success_ci.lo)},
                   {"hi", num_or_null(r.plan_success_ci.hi)}, {"n", r.found_episodes}});
  }
  d["coverage"] = cov;
  // Outcomes per environment x set (over sweep points).
  std::map<std::tuple<std::string, std::string, std::string>, int> outcomes;
  for (const auto& t : m.tasks)
    for (const auto& [o, n] : t.p.outcomes) outcomes[{t.p.key.environment, t.p.key.primitive_set, o}] += n;
  json out = json::array();
  for (const auto& [k, n] : outcomes)
    out.push_back({{"env", std::get<0>(k)}, {"set", std::get<1>(k)}, {"outcome", std::get<2>(k)}, {"episodes", n}});
  d["outcomes"] = out;

  // First covering set per pair, per environment (over sweep points).
  const auto by_ends = m.pairs_by_ends();
  std::set<PairKey> worse;
  for (const auto& w : worse_pairs(m)) {
    const auto& t = m.tasks[w.small];
    worse.insert({t.p.key.environment, t.sweep, t.p.key.start, t.p.key.goal});
  }
  std::map<std::pair<std::string, std::string>, int> needed;
  for (const auto& [key, ids] : by_ends) {
    std::string first, any_reachable;
    bool reachable = false, unknown = false;
    for (int ti : ids) {
      const auto& t = m.tasks[ti];
      reachable = reachable || t.p.reachable();
      unknown = unknown || t.p.coverage_unknown();
      if (first.empty() && t.p.reachable() && t.p.successful()) first = t.p.key.primitive_set;
    }
    // A pair that a larger set fails is not filed under its first covering set alone.
    ++needed[{std::get<0>(key),
              worse.count(key) ? std::string("covered, but a larger set fails")
              : first.empty()  ? (!reachable ? "unreachable" : unknown ? "unknown (budget or search cut)" : "not covered")
                               : first}];
  }
  json nd = json::array();
  for (const auto& [k, n] : needed) nd.push_back({{"env", k.first}, {"first_set", k.second}, {"pairs", n}});
  d["needed"] = nd;

  // Primitive use in the plans of covered pairs; landmark use in found plans.
  std::map<std::pair<std::string, std::string>, int> prim;
  std::map<std::tuple<std::string, std::string, std::string>, int> lm;
  for (const auto& t : m.tasks) {
    if (!t.p.planned()) continue;
    std::set<std::string> used;
    for (const auto& c : t.commands) {
      if (t.p.successful()) ++prim[{t.p.key.primitive_set, c.primitive}];
      used.insert(c.landmarks.begin(), c.landmarks.end());
    }
    for (const auto& l : used) ++lm[{t.p.key.environment, l, t.p.key.primitive_set}];
  }
  // Every primitive of every set, used or not (0 says it was never needed).
  for (const auto& s : m.sets)
    if (auto it = m.info.set_primitives.find(s); it != m.info.set_primitives.end())
      for (const auto& p : it->second) prim.try_emplace({s, p}, 0);
  json pj = json::array();
  for (const auto& [k, n] : prim) pj.push_back({{"set", k.first}, {"primitive", k.second}, {"commands", n}});
  d["primitive_use"] = pj;
  std::map<std::pair<std::string, std::string>, int> lm_total;
  for (const auto& [k, n] : lm) lm_total[{std::get<0>(k), std::get<1>(k)}] += n;
  std::vector<std::pair<std::pair<std::string, std::string>, int>> top(lm_total.begin(), lm_total.end());
  std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (top.size() > 20) top.resize(20);
  std::set<std::pair<std::string, std::string>> keep;
  for (const auto& [k, n] : top) keep.insert(k);
  json lj = json::array();
  for (const auto& [k, n] : lm) {
    const auto& [env, id, set] = k;
    if (!keep.count({env, id})) continue;
    lj.push_back({{"env", env}, {"landmark", id}, {"label", m.landmark_label(env, id) + " (" + env + ")"}, {"set", set},
                  {"plans", n}, {"total", lm_total.at({env, id})}});
  }
  d["landmark_use"] = lj;

  d["boxes"] = boxes_json(m);
  d["params"] = params_json(m);
  return d;
}

// An environment's page: its tasks (every run) and traces, numbered on the page.
json env_data(const ReportModel& m, const PageIndex& pg) {
  json d = common_json(m);
  d["page"] = "env";
  d["env"] = pg.env;
  d["env_index"] = m.env_index(pg.env);
  json tasks = json::array();
  for (int ti : pg.tasks) {
    const auto& t = m.tasks[ti];
    json cmds = json::array();
    for (const auto& c : t.commands) {
      json labels = json::array();
      for (const auto& l : c.landmarks) labels.push_back(m.landmark_label(t.p.key.environment, l));
      cmds.push_back({{"primitive", c.primitive}, {"landmarks", c.landmarks}, {"labels", labels}});
    }
    json outcomes = json::object();
    for (const auto& [o, n] : t.p.outcomes) outcomes[o] = n;
    json runs = runs_json(t);
    for (auto& r : runs)
      if (r["trace"].get<int>() >= 0) r["trace"] = pg.trace_local.at(r["trace"].get<int>());
    json traces = json::array();
    for (int tr : t.traces) traces.push_back(pg.trace_local.at(tr));
    tasks.push_back({{"env", t.p.key.environment}, {"start", t.p.key.start}, {"goal", t.p.key.goal},
                     {"set", t.p.key.primitive_set}, {"sweep", t.sweep}, {"task_id", t.p.task_id},
                     {"status", t.p.task_status}, {"error", t.p.error}, {"plan_status", t.p.plan_status},
                     {"plan_detail", t.p.plan_detail}, {"words", t.p.words}, {"commands", cmds},
                     {"reference_m", num_or_null(round_to(t.p.reference_length_m, 0.01))},
                     {"reps", t.p.repetitions}, {"successes", t.p.successes}, {"outcomes", outcomes},
                     {"ci", json::array({num_or_null(round_to(t.p.success_ci().lo, 0.001)),
                                         num_or_null(round_to(t.p.success_ci().hi, 0.001))})},
                     {"budget", t.p.plan.budget}, {"validation_runs", t.p.plan.validation_runs},
                     {"validation_successes", t.p.plan.validation_successes}, {"accepted", t.p.plan.accepted},
                     {"replay", replay_command(m, t)}, {"episodes", runs}, {"traces", traces}});
  }
  d["tasks"] = tasks;
  json traces = json::array();
  for (int gi : pg.traces) {
    const auto& tr = m.traces[gi];
    const auto& q = tr.series;
    json o = {{"t", q.t}, {"cam_left", q.cam_left}, {"cam_right", q.cam_right}, {"head_pan", q.head_pan},
              {"heading", q.heading}, {"speed", q.speed}, {"command", q.command}};
    o["task"] = pg.task_local.at(tr.task);
    o["rep"] = tr.repetition;
    o["stored_points"] = tr.stored_points;
    const RunData* run = m.run(tr);
    if (run && !run->success && !tr.points.empty()) o["failure"] = {{"t", round_to(tr.points.back().t, 0.01)}, {"outcome", run->outcome}};
    traces.push_back(o);
  }
  d["traces"] = traces;
  return d;
}

// Long (about 80 lines): the sweep parameters' table, one block per measure.
json params_json(const ReportModel& m) {
  json out = json::array();
  if (!m.swept()) return out;
  struct Acc {
    std::int64_t successes = 0, episodes = 0, covered = 0, reachable = 0;
    double spl = 0, spl_sq = 0;
  };
  // x axes: each swept key (grid) or the variant (variants).
  std::vector<std::pair<std::string, std::function<std::pair<json, std::string>(int)>>> axes;
  if (m.variants || m.sweep_keys.empty()) {
    axes.emplace_back("variant", [&m](int k) { return std::make_pair(json(k + 1), m.points[k].label); });
  } else {
    for (const auto& key : m.sweep_keys)
      axes.emplace_back(key, [&m, key](int k) {
        const json& v = m.points[k].values.contains(key) ? m.points[k].values[key] : json();
        return std::make_pair(v, value_text(v));
      });
  }
  for (const auto& [axis, value_of] : axes) {
    std::map<std::tuple<std::string, std::string, std::string>, Acc> acc;  // env|all, set, value text
    std::map<std::string, json> value_json;
    bool numeric = true;
    for (const auto& t : m.tasks) {
      const auto [v, text] = value_of(t.sweep);
      if (!v.is_number()) numeric = false;
      value_json[text] = v;
      for (const auto& env : {t.p.key.environment, std::string("(all environments)")}) {
        auto& a = acc[{env, t.p.key.primitive_set, text}];
        a.successes += t.p.successes;
        a.episodes += t.p.repetitions;
        if (t.p.reachable()) {
          ++a.reachable;
          if (t.p.successful()) ++a.covered;
        }
        a.spl += t.spl_sum;
        a.spl_sq += t.spl_sq;
      }
    }
    const bool by_variant = axis == "variant";
    for (const auto& [k, a] : acc) {
      const auto& [env, set, text] = k;
      const json& v = value_json[text];
      json base{{"param", by_variant ? std::string("variant") : m.short_key.count(axis) ? m.short_key.at(axis) : axis},
                {"param_full", axis}, {"env", env}, {"set", set}, {"x_label", text}};
      if (by_variant) base["x"] = v;
      else if (numeric) base["x"] = v;
      else base["x"] = text;
      base["numeric"] = numeric || by_variant;
      const auto sr = wilson(a.successes, a.episodes), cv = wilson(a.covered, a.reachable);
      json r1 = base, r2 = base, r3 = base;
      r1["metric"] = "success rate";
      r1["value"] = num_or_null(a.episodes ? double(a.successes) / a.episodes : NAN);
      r1["lo"] = num_or_null(sr.lo);
      r1["hi"] = num_or_null(sr.hi);
      r1["n"] = a.episodes;
      r2["metric"] = "coverage";
      r2["value"] = num_or_null(a.reachable ? double(a.covered) / a.reachable : NAN);
      r2["lo"] = num_or_null(cv.lo);
      r2["hi"] = num_or_null(cv.hi);
      r2["n"] = a.reachable;
      r3["metric"] = "mean SPL";
      if (a.episodes) {
        const double n = double(a.episodes), mean = a.spl / n;
        const double var = n > 1 ? std::max(0.0, (a.spl_sq - n * mean * mean) / (n - 1)) : 0.0;
        const double half = kZ95 * std::sqrt(var / n);
        r3["value"] = mean;
        r3["lo"] = std::max(0.0, mean - half);
        r3["hi"] = std::min(1.0, mean + half);
      } else {
        r3["value"] = nullptr;
        r3["lo"] = nullptr;
        r3["hi"] = nullptr;
      }
      r3["n"] = a.episodes;
      out.push_back(r1);
      out.push_back(r2);
      out.push_back(r3);
    }
  }
  return out;
}

}  // namespace deixis::report
