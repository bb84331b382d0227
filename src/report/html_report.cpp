#include "deixis/report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deixis/common/version.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/render/svg_map.hpp"
#include "assets.hpp"
#include "deixis/report/csv_report.hpp"
#include "html_escape.hpp"
#include "deixis/report/stats.hpp"

namespace deixis::report {

namespace {

using json = nlohmann::json;

// Tableau 10, the Vega default: the same colour names a primitive set on maps and charts.
constexpr const char* kPalette[] = {"#4c78a8", "#f58518", "#54a24b", "#e45756", "#72b7b2",
                                    "#eeca3b", "#b279a2", "#ff9da6", "#9d755d", "#bab0ac"};

// Rounded to a multiple of step (0.01, 0.001): dividing by the integer 1/step
// keeps the shortest decimal text ("0.696", not "0.6960000000000001").
double round_to(double v, double step) {
  const double inv = std::round(1.0 / step);
  return std::isfinite(v) ? std::round(v * inv) / inv : v;
}
json num_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Evenly thinned indices 0..n-1 (first and last kept).
std::vector<std::size_t> thin(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> out;
  if (n == 0) return out;
  if (n <= max_points || max_points < 2) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < max_points; ++k) out.push_back(k * (n - 1) / (max_points - 1));
  return out;
}

// Unreadable commands (an older or damaged store) show as none.
std::vector<sim::Command> parse_commands(const std::string& commands_json) {
  auto cmds = format::parse_commands_json(commands_json);
  return cmds ? std::move(*cmds) : std::vector<sim::Command>{};
}

struct TraceData {
  int task = 0;  // index into tasks
  int repetition = 0;
  std::vector<store::TracePoint> points;  // thinned for the map
  json series;                            // thinned time series for the charts
};

struct TaskData {
  PairSummary p;
  std::vector<sim::Command> commands;
  int sweep = 0;  // index into the sorted sweep points
  std::string failure_detail;  // the first failed episode's reason
  double spl_sum = 0, spl_sq = 0;
  double time_sum = 0;
  std::vector<int> traces;  // indices into traces
  std::vector<json> episodes;  // per repetition: outcome, success, metrics (for the drill-down)
};

struct EnvData {
  std::string name, hash;
  std::optional<world::Environment> env;
  std::string problem;  // why the map is missing
};

struct SweepPoint {
  std::string text;  // canonical JSON
  json values;
  std::string label;
};

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// The shortest dotted suffix of each key that no other key shares.
std::map<std::string, std::string> short_keys(const std::vector<std::string>& keys) {
  std::map<std::string, std::string> out;
  auto suffix = [](const std::string& k, int parts) {
    std::size_t pos = k.size();
    for (int i = 0; i < parts; ++i) {
      const auto p = k.rfind('.', pos == 0 ? 0 : pos - 1);
      if (p == std::string::npos || pos == 0) return k;
      pos = p;
    }
    return k.substr(pos + 1);
  };
  for (const auto& k : keys) {
    for (int parts = 1; parts <= 16; ++parts) {
      const std::string s = suffix(k, parts);
      bool unique = true;
      for (const auto& o : keys)
        if (o != k && suffix(o, parts) == s) unique = false;
      if (unique || s == k) {
        out[k] = s;
        break;
      }
    }
    if (!out.count(k)) out[k] = k;
  }
  return out;
}

// Orders values: numbers numerically, then everything else by text.
bool value_less(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() < b.get<double>();
  if (a.is_number() != b.is_number()) return a.is_number();
  return value_text(a) < value_text(b);
}

// Cell colour for a success rate: red (0) - yellow (0.5) - green (1).
std::string rate_colour(double r) {
  struct C {
    double r, g, b;
  };
  const C lo{215, 48, 39}, mid{254, 224, 139}, hi{26, 152, 80};
  const C a = r < 0.5 ? lo : mid, b = r < 0.5 ? mid : hi;
  const double t = r < 0.5 ? r / 0.5 : (r - 0.5) / 0.5;
  auto mix = [t](double x, double y) { return static_cast<int>(std::lround(x + (y - x) * t)); };
  return fmt::format("#{:02x}{:02x}{:02x}", mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

// The page shows whole percents and an en dash.
std::string pct(double v) { return percent(v, 0, "–"); }
std::string pct_interval(const Interval& i) { return std::isfinite(i.lo) ? percent_range(i.lo, i.hi, 0, "–") : ""; }
// Coverage as "40%" or, while unknown pairs make it a range, "40–60%".
std::string coverage_range(const CoverageRow& r) { return coverage_text(r, 0, "–"); }

class Builder {
 public:
  Builder(const store::ResultStore& db, const HtmlReportOptions& opt) : db_(db), opt_(opt) {}

  std::string build() {
    gather();
    json data = data_json();
    std::string h;
    h.reserve(4 << 20);
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline' "
         "'unsafe-eval'; style-src 'unsafe-inline'; img-src data: blob:\">\n";
    h += fmt::format("<title>{} – deixis report</title>\n", html_escape(meta_.name));
    // Counts script errors and console errors on <html data-console-errors> (the browser test reads it).
    h += "<script>(function(){var d=document.documentElement;function bump(){d.setAttribute('data-console-errors',"
         "String(+(d.getAttribute('data-console-errors')||0)+1));}window.addEventListener('error',bump);"
         "window.addEventListener('unhandledrejection',bump);var e=console.error;console.error=function(){bump();"
         "return e.apply(console,arguments);};})();</script>\n";
    h += "<style>\n";
    h += assets::report_css();
    h += "\n</style>\n</head>\n<body data-rendered=\"false\">\n";
    h += header_html();
    h += summary_html();
    h += environments_html();
    h += catalog_html();
    h += failures_html();
    h += costs_html();
    h += paired_html();
    h += params_html();
    h += drilldown_html();
    h += fmt::format(
        "<footer>Written by deixis {} ({}) from <code>{}</code>. Charts: {} (embedded; the page fetches nothing). "
        "Tables: episodes.csv, tasks.csv, coverage.csv beside this file.</footer>\n",
        html_escape(deixis::version()), html_escape(deixis::code_version()), html_escape(db_.path()),
        html_escape(assets::library_versions()));
    h += "<script type=\"application/json\" id=\"deixis-data\">";
    h += json_for_script(data);
    h += "</script>\n";
    for (auto js : {assets::vega_js(), assets::vega_lite_js(), assets::vega_embed_js(), assets::report_js()}) {
      h += "<script>\n";
      h += js;
      h += "\n</script>\n";
    }
    h += "</body>\n</html>\n";
    return h;
  }

 private:
  const store::ResultStore& db_;
  const HtmlReportOptions& opt_;
  store::ExperimentMeta meta_;
  json config_;
  std::vector<TaskData> tasks_;
  std::vector<TraceData> traces_;
  std::size_t traces_skipped_ = 0;
  std::vector<CoverageRow> coverage_;
  std::vector<std::string> sets_;  // ordered: fewest primitives first
  std::map<std::string, std::string> set_colour_;
  std::vector<SweepPoint> points_;
  std::vector<std::string> sweep_keys_;
  std::map<std::string, std::string> short_key_;
  bool variants_ = false;
  std::vector<std::string> env_order_;
  std::map<std::string, EnvData> envs_;
  store::StoreSummary summary_;
  double robot_radius_ = 0;

  bool swept() const { return points_.size() > 1 || (points_.size() == 1 && points_[0].text != "{}"); }

  const world::Landmark* landmark(const std::string& env, const std::string& id) const {
    auto it = envs_.find(env);
    if (it == envs_.end() || !it->second.env) return nullptr;
    return it->second.env->find_landmark(id);
  }
  std::string landmark_label(const std::string& env, const std::string& id) const {
    const auto* l = landmark(env, id);
    return l && !l->label.empty() ? l->label : id;
  }

  // Long (about 160 lines) on purpose: the report's one pass over the store
  // (tasks stream by once, traces thinned as they come); splitting it means
  // passing its per-task state between pieces. A candidate for a later split.
  void gather() {
    meta_ = db_.meta();
    summary_ = db_.summary();
    try {
      config_ = json::parse(meta_.config_json);
    } catch (const json::exception&) {
      config_ = json::object();
    }
    if (config_.contains("robot") && config_["robot"].is_object() && config_["robot"].contains("params") &&
        config_["robot"]["params"].contains("radius") && config_["robot"]["params"]["radius"].is_number())
      robot_radius_ = config_["robot"]["params"]["radius"].get<double>();
    variants_ = config_.contains("variants") && config_["variants"].is_array() && !config_["variants"].empty();

    for (const auto& f : db_.environments()) {
      EnvData& e = envs_[f.name];
      e.name = f.name;
      e.hash = f.file_hash;
      auto check = load::check_environment_text(f.yaml, f.name + ".yaml");
      if (check.env) {
        e.env = std::move(check.env);
        e.problem.clear();
      } else {
        e.problem = check.problems.empty() ? "the stored environment file does not load" : check.problems.front().message;
      }
    }

    std::map<std::string, int> point_index;
    std::vector<std::string> point_texts;
    db_.for_each_task(
        [&](const store::TaskRecord& t) {
          TaskData d;
          d.p = pair_summary(t);
          d.commands = parse_commands(t.plan.commands);
          if (!point_index.count(t.key.sweep_point)) {
            point_index[t.key.sweep_point] = static_cast<int>(point_texts.size());
            point_texts.push_back(t.key.sweep_point);
          }
          d.sweep = point_index[t.key.sweep_point];
          for (const auto& e : t.episodes) {
            if (!e.success && d.failure_detail.empty()) d.failure_detail = e.outcome + (e.detail.empty() ? "" : ": " + e.detail);
            const double spl = std::isfinite(e.spl) ? e.spl : 0.0;
            d.spl_sum += spl;
            d.spl_sq += spl * spl;
            d.time_sum += e.sim_time_s;
            d.episodes.push_back({{"rep", e.repetition},
                                  {"success", e.success},
                                  {"outcome", e.outcome},
                                  {"detail", e.detail},
                                  {"path_m", num_or_null(round_to(e.path_length_m, 0.01))},
                                  {"ref_m", num_or_null(round_to(e.reference_length_m, 0.01))},
                                  {"spl", num_or_null(round_to(e.spl, 0.001))},
                                  {"time_s", num_or_null(round_to(e.sim_time_s, 0.01))},
                                  {"clearance_m", num_or_null(round_to(e.min_clearance_m, 0.001))},
                                  {"commands_issued", e.commands_issued}});
          }
          const int task_index = static_cast<int>(tasks_.size());
          for (const auto& [rep, pts] : t.traces) {
            if (traces_.size() >= opt_.max_traces) {
              ++traces_skipped_;
              continue;
            }
            TraceData tr;
            tr.task = task_index;
            tr.repetition = rep;
            for (auto i : thin(pts.size(), opt_.max_path_points)) tr.points.push_back(pts[i]);
            json t_ = json::array(), cl = json::array(), cr = json::array(), hp = json::array(), hd = json::array(),
                 v = json::array(), ci = json::array();
            for (auto i : thin(pts.size(), opt_.max_series_points)) {
              const auto& q = pts[i];
              t_.push_back(round_to(q.t, 0.01));
              cl.push_back(round_to(q.cam_left_deg, 0.01));
              cr.push_back(round_to(q.cam_right_deg, 0.01));
              hp.push_back(round_to(q.head_pan_deg, 0.01));
              hd.push_back(round_to(q.heading_deg, 0.01));
              v.push_back(round_to(q.speed, 0.001));
              ci.push_back(q.command_index);
            }
            tr.series = {{"t", t_}, {"cam_left", cl}, {"cam_right", cr}, {"head_pan", hp},
                         {"heading", hd}, {"speed", v}, {"command", ci}};
            d.traces.push_back(static_cast<int>(traces_.size()));
            traces_.push_back(std::move(tr));
          }
          tasks_.push_back(std::move(d));
        },
        {.episodes = true, .traces = true});

    std::vector<PairSummary> pairs;
    pairs.reserve(tasks_.size());
    for (const auto& t : tasks_) pairs.push_back(t.p);
    coverage_ = coverage_rows(pairs);

    // Sweep points sorted by their values (variants: in the experiment's order).
    for (const auto& text : point_texts) {
      SweepPoint sp;
      sp.text = text;
      try {
        sp.values = json::parse(text);
      } catch (const json::exception&) {
        sp.values = json::object();
      }
      if (!sp.values.is_object()) sp.values = json::object();
      points_.push_back(sp);
    }
    std::set<std::string> keys;
    for (const auto& p : points_)
      for (auto it = p.values.begin(); it != p.values.end(); ++it) keys.insert(it.key());
    sweep_keys_.assign(keys.begin(), keys.end());
    short_key_ = short_keys(sweep_keys_);
    auto variant_index = [&](const SweepPoint& p) {
      if (!variants_) return -1;
      const auto& vs = config_["variants"];
      for (std::size_t i = 0; i < vs.size(); ++i)
        if (vs[i] == p.values) return static_cast<int>(i);
      return -1;
    };
    std::vector<int> order(points_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const int va = variant_index(points_[a]), vb = variant_index(points_[b]);
      if (va != vb) return va < vb;
      for (const auto& k : sweep_keys_) {
        const json& x = points_[a].values.contains(k) ? points_[a].values[k] : json();
        const json& y = points_[b].values.contains(k) ? points_[b].values[k] : json();
        if (value_less(x, y)) return true;
        if (value_less(y, x)) return false;
      }
      return points_[a].text < points_[b].text;
    });
    std::vector<SweepPoint> sorted;
    std::vector<int> new_index(points_.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      new_index[order[i]] = static_cast<int>(i);
      sorted.push_back(points_[order[i]]);
    }
    points_ = std::move(sorted);
    for (auto& t : tasks_) t.sweep = new_index[t.sweep];
    for (std::size_t i = 0; i < points_.size(); ++i) {
      auto& p = points_[i];
      std::string label;
      for (auto it = p.values.begin(); it != p.values.end(); ++it)
        label += (label.empty() ? "" : ", ") + short_key_[it.key()] + " = " + value_text(it.value());
      p.label = label.empty() ? "(no sweep)" : (variants_ ? fmt::format("#{} {}", i + 1, label) : label);
    }

    // Primitive sets: fewest primitives first (their names sort arbitrarily).
    std::map<std::string, int> set_size;
    if (config_.contains("primitive_sets") && config_["primitive_sets"].is_object())
      for (auto it = config_["primitive_sets"].begin(); it != config_["primitive_sets"].end(); ++it)
        set_size[it.key()] = it.value().is_array() ? static_cast<int>(it.value().size()) : 0;
    std::set<std::string> seen;
    for (const auto& t : tasks_)
      if (seen.insert(t.p.key.primitive_set).second) sets_.push_back(t.p.key.primitive_set);
    std::stable_sort(sets_.begin(), sets_.end(), [&](const std::string& a, const std::string& b) {
      const int sa = set_size.count(a) ? set_size[a] : 1000, sb = set_size.count(b) ? set_size[b] : 1000;
      return sa != sb ? sa < sb : a < b;
    });
    for (std::size_t i = 0; i < sets_.size(); ++i) set_colour_[sets_[i]] = kPalette[i % std::size(kPalette)];

    std::set<std::string> env_seen;
    for (const auto& t : tasks_)
      if (env_seen.insert(t.p.key.environment).second) env_order_.push_back(t.p.key.environment);
  }

  // ---------- page parts ----------

  std::string header_html() const {
    std::string h = "<header>\n<nav><a href=\"#summary\">Summary</a><a href=\"#environments\">Environments</a>"
                    "<a href=\"#catalog\">Catalog question</a><a href=\"#failures\">Failures</a>"
                    "<a href=\"#costs\">Planning cost</a><a href=\"#paired\">Set comparison</a>";
    if (swept()) h += "<a href=\"#params\">Parameter study</a>";
    h += "<a href=\"#drilldown\">Episode drill-down</a></nav>\n";
    const std::string description =
        config_.contains("description") && config_["description"].is_string() ? config_["description"].get<std::string>() : "";
    h += fmt::format("<h1>Experiment <span class=\"name\">{}</span></h1>\n", html_escape(meta_.name));
    if (!description.empty()) h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(description));
    h += "</header>\n";
    return h;
  }

  // Long (about 90 lines): one HTML section, written in page order.
  std::string summary_html() const {
    std::string h = "<section id=\"summary\">\n<h2>Summary</h2>\n<dl class=\"facts\">\n";
    auto fact = [&h](const std::string& k, const std::string& v) {
      h += fmt::format("<div><dt>{}</dt><dd>{}</dd></div>\n", html_escape(k), html_escape(v));
    };
    std::int64_t successes = 0, episodes = 0;
    for (const auto& r : coverage_) {
      successes += r.successes;
      episodes += r.episodes;
    }
    fact("environments", std::to_string(env_order_.size()));
    fact("primitive sets", fmt::format("{}", fmt::join(sets_, ", ")));
    fact("tasks (start-goal pairs x sets x sweep points)", std::to_string(summary_.tasks));
    fact("episodes", std::to_string(summary_.episodes));
    fact("success rate (all episodes)", episodes ? fmt::format("{} ({} 95% CI)", pct(double(successes) / episodes),
                                                               pct_interval(wilson(successes, episodes)))
                                                 : "–");
    if (swept()) fact("sweep points", std::to_string(points_.size()));
    if (config_.contains("repetitions")) fact("noisy repetitions per plan", value_text(config_["repetitions"]));
    fact("code version", meta_.code_version);
    fact("host", meta_.host);
    fact("created (UTC)", meta_.created_utc);
    fact("last written (UTC)", meta_.updated_utc);
    const auto runs = db_.runs();
    std::set<std::string> versions;
    for (const auto& r : runs) versions.insert(r.code_version);
    fact("runs", fmt::format("{}{}", runs.size(),
                             versions.size() > 1 ? fmt::format(" (code versions: {})", fmt::join(versions, ", ")) : ""));
    fact("config hash", meta_.config_hash);
    h += "</dl>\n";
    if (summary_.error || summary_.crashed || summary_.started_unfinished)
      h += fmt::format(
          "<p class=\"warning\">Incomplete result set: {} task(s) ended in an error, {} crashed, {} started but not "
          "finished. Their episodes count as failures (outcome <code>error</code>/<code>crashed</code>).</p>\n",
          summary_.error, summary_.crashed, summary_.started_unfinished);
    if (traces_skipped_)
      h += fmt::format("<p class=\"note\">{} stored traces are not embedded (limit {}); the database has them.</p>\n",
                       traces_skipped_, opt_.max_traces);
    h += "<p class=\"help\">Three measures per environment and primitive set. <b>Existence</b>: share of "
         "reachable start-goal pairs for which the planner found a plan. <b>Coverage</b>: share of reachable pairs "
         "whose plan succeeded in more than half of its executions; while some pairs are "
         "<span class=\"cell-key budget\">unknown</span> (the planning budget ran out before a plan was found or "
         "proved impossible) it is a range: low counts them as failures, high as successes. <b>Success</b>: the share "
         "of executions of the found plans that reached the goal, with a 95% interval that resamples pairs (the runs "
         "of one plan are one cluster, not independent trials). <b>Success rate</b> (all executions, failures of "
         "pairs without a plan included) and coverage intervals are 95% Wilson. <b>SPL</b>: success weighted by path "
         "length (1 = the geometric shortest path).</p>\n";
    h += "<div class=\"chart\" id=\"chart-summary\"></div>\n<p class=\"help\">Dots: the measured rate; lines: its 95% "
         "interval (Wilson over pairs for existence and coverage, over executions for the success rate, a bootstrap "
         "over pairs for the success of found plans); the pale band on coverage reaches its high end (unknown pairs "
         "counted as successes). Narrow lines need many pairs.</p>\n";
    h += pivot_html();
    h += "<details><summary>All numbers (one row per environment, primitive set";
    if (swept()) h += " and sweep point";
    h += "; as coverage.csv)</summary>\n";
    h += "<table class=\"data\"><thead><tr><th>environment</th><th>primitive set</th>";
    if (swept()) h += "<th>sweep point</th>";
    h += "<th>pairs</th><th>reachable</th><th>found</th><th>no plan (proved)</th><th>budget exhausted (unknown)</th>"
         "<th>unreachable</th><th>no visible landmark</th><th>covered</th><th>existence</th><th>coverage</th>"
         "<th>success of found plans</th><th>episodes</th><th>success rate</th><th>mean SPL</th></tr></thead>\n<tbody>\n";
    std::map<std::string, int> point_of;
    for (std::size_t i = 0; i < points_.size(); ++i) point_of[points_[i].text] = static_cast<int>(i);
    auto rows = coverage_;
    std::stable_sort(rows.begin(), rows.end(), [&](const CoverageRow& a, const CoverageRow& b) {
      if (a.environment != b.environment) return a.environment < b.environment;
      if (a.sweep_point != b.sweep_point) return point_of[a.sweep_point] < point_of[b.sweep_point];
      return set_rank(a.primitive_set) < set_rank(b.primitive_set);
    });
    for (const auto& r : rows) {
      h += fmt::format("<tr><td>{}</td><td><span class=\"swatch\" style=\"background:{}\"></span>{}</td>",
                       html_escape(r.environment), set_colour(r.primitive_set), html_escape(r.primitive_set));
      if (swept()) h += fmt::format("<td>{}</td>", html_escape(points_[point_of[r.sweep_point]].label));
      h += fmt::format(
          "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
          "<td class=\"n{}\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
          "<td class=\"n existence\">{}</td><td class=\"n coverage\">{} <small>{}</small></td>"
          "<td class=\"n plan-success\">{} <small>{}</small></td><td class=\"n\">{}</td>"
          "<td class=\"n\">{} <small>{}</small></td><td class=\"n\">{}</td></tr>\n",
          r.pairs, r.reachable_pairs, r.planned_pairs, r.no_plan_pairs, r.budget_exhausted_pairs ? " unknown" : "",
          r.budget_exhausted_pairs, r.unreachable_pairs, r.no_visible_landmark_pairs, r.successful_pairs,
          pct(r.existence), html_escape(coverage_range(r)), pct_interval(r.coverage_low_ci), pct(r.plan_success_rate),
          pct_interval(r.plan_success_ci), r.episodes, pct(r.success_rate), pct_interval(wilson(r.successes, r.episodes)),
          std::isfinite(r.mean_spl) ? fmt::format("{:.2f}", r.mean_spl) : "–");
    }
    h += "</tbody></table>\n</details>\n</section>\n";
    return h;
  }

  // Environments down, primitive sets across: coverage (cell colour) and success rate, with intervals.
  std::string pivot_html() const {
    std::map<std::tuple<std::string, int, std::string>, const CoverageRow*> at;
    std::map<std::string, int> point_of;
    for (std::size_t i = 0; i < points_.size(); ++i) point_of[points_[i].text] = static_cast<int>(i);
    for (const auto& r : coverage_) at[{r.environment, point_of[r.sweep_point], r.primitive_set}] = &r;
    std::string h = "<h3>Existence, coverage and success by environment and primitive set</h3>\n<p class=\"help\">"
                    "Each cell: coverage in bold (the colour: its low end; a range while some pairs are unknown), "
                    "then existence (a plan was found) and the success of the found plans with its cluster "
                    "interval.</p>\n<table class=\"data pivot\"><thead><tr><th>environment</th>";
    if (swept()) h += "<th>sweep point</th>";
    for (const auto& s : sets_)
      h += fmt::format("<th><span class=\"swatch\" style=\"background:{}\"></span>{}</th>", set_colour(s), html_escape(s));
    h += "</tr></thead><tbody>\n";
    for (const auto& env : env_order_)
      for (std::size_t k = 0; k < points_.size(); ++k) {
        std::string row = fmt::format("<tr><td>{}</td>", html_escape(env));
        if (swept()) row += fmt::format("<td>{}</td>", html_escape(points_[k].label));
        bool any = false;
        for (const auto& s : sets_) {
          auto it = at.find({env, static_cast<int>(k), s});
          if (it == at.end()) {
            row += "<td></td>";
            continue;
          }
          any = true;
          const auto& r = *it->second;
          const std::string style =
              std::isfinite(r.coverage) ? fmt::format(" style=\"background:{}\"", rate_colour(r.coverage)) : "";
          row += fmt::format(
              "<td class=\"pv\"{} title=\"{} of {} reachable pairs covered ({} unknown: budget exhausted); plans "
              "found for {}; {} of {} executions of found plans reached the goal\"><b class=\"coverage\">{}</b>"
              "<br><span class=\"existence\">exists {}</span> · <span class=\"plan-success\">success {}</span> "
              "<small>{}</small></td>",
              style, r.successful_pairs, r.reachable_pairs, r.budget_exhausted_pairs, r.planned_pairs,
              r.found_successes, r.found_episodes, html_escape(coverage_range(r)), pct(r.existence),
              pct(r.plan_success_rate), pct_interval(r.plan_success_ci));
        }
        if (any) h += row + "</tr>\n";
      }
    h += "</tbody></table>\n";
    return h;
  }

  int set_rank(const std::string& s) const {
    auto it = std::find(sets_.begin(), sets_.end(), s);
    return static_cast<int>(it - sets_.begin());
  }
  std::string set_colour(const std::string& s) const {
    auto it = set_colour_.find(s);
    return it == set_colour_.end() ? "#888" : it->second;
  }

  // Starts and goals of an environment that occur in tasks, in file order.
  std::pair<std::vector<std::string>, std::vector<std::string>> ends(const std::string& env) const {
    std::set<std::string> s, g;
    for (const auto& t : tasks_)
      if (t.p.key.environment == env) {
        s.insert(t.p.key.start);
        g.insert(t.p.key.goal);
      }
    std::vector<std::string> starts, goals;
    auto it = envs_.find(env);
    if (it != envs_.end() && it->second.env) {
      for (const auto& st : it->second.env->starts)
        if (s.erase(st.id)) starts.push_back(st.id);
      for (const auto& gl : it->second.env->goals)
        if (g.erase(gl.id)) goals.push_back(gl.id);
    }
    starts.insert(starts.end(), s.begin(), s.end());
    goals.insert(goals.end(), g.begin(), g.end());
    return {starts, goals};
  }

  std::string outcome_text(const TaskData& t) const {
    std::string out;
    for (const auto& [o, n] : t.p.outcomes) out += (out.empty() ? "" : ", ") + fmt::format("{} x{}", o, n);
    return out;
  }

  std::string cell_title(const TaskData& t) const {
    std::string s = fmt::format("{} → {} · {}\n", t.p.key.start, t.p.key.goal, t.p.key.primitive_set);
    if (t.p.task_status != "done") s += fmt::format("task {}: {}\n", t.p.task_status, t.p.error);
    if (t.p.planned())
      s += fmt::format("plan ({} command{}): {}\n", t.p.n_commands, t.p.n_commands == 1 ? "" : "s", t.p.words);
    else
      s += fmt::format("{}: {}{}\n",
                       t.p.budget_exhausted()           ? "unknown, budget exhausted"
                       : t.p.plan_status == "no_plan" ? "proved: no plan within the bounds"
                                                      : "no plan",
                       t.p.plan_status, t.p.plan_detail.empty() ? "" : " – " + t.p.plan_detail);
    s += fmt::format("{} of {} executions reached the goal{} ({})", t.p.successes, t.p.repetitions,
                     t.p.repetitions ? fmt::format(", 95% {}", pct_interval(t.p.success_ci())) : "", outcome_text(t));
    if (!t.failure_detail.empty()) s += "\nfirst failure: " + t.failure_detail;
    return s;
  }

  std::map<std::tuple<std::string, int, std::string, std::string, std::string>, int> task_index() const {
    std::map<std::tuple<std::string, int, std::string, std::string, std::string>, int> idx;
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const auto& k = tasks_[i].p.key;
      idx[{k.environment, tasks_[i].sweep, k.start, k.goal, k.primitive_set}] = static_cast<int>(i);
    }
    return idx;
  }

  double map_width(const world::Environment& env) const {
    const geo::Box b = geo::bounding_box(env.boundary);
    const double max_h = 520;
    const double aspect = b.width() / std::max(b.height(), 1e-3);
    const double w = (max_h - 48) * aspect + 48;
    // Wide buildings (corridors) get up to 1.6 x the width; the matrices then flow below.
    return std::clamp(w, 280.0, aspect > 1.6 ? 1.6 * opt_.map_width_px : opt_.map_width_px);
  }

  std::string map_svg(const std::string& name) const {
    auto it = envs_.find(name);
    if (it == envs_.end())
      return "<p class=\"warning\">No environment file stored for this environment: no map.</p>";
    if (!it->second.env)
      return fmt::format("<p class=\"warning\">The stored environment file does not load ({}): no map.</p>",
                         html_escape(it->second.problem));
    const auto& env = *it->second.env;
    render::SvgMapOptions mo;
    mo.width_px = map_width(env);
    mo.standalone = false;
    mo.labels = env.landmarks.size() <= 40;
    mo.fit_labels = true;
    std::string svg = render::svg_map(env, mo);
    std::vector<render::SvgPath> paths;
    for (std::size_t i = 0; i < traces_.size(); ++i) {
      const auto& tr = traces_[i];
      const auto& task = tasks_[tr.task];
      if (task.p.key.environment != name) continue;
      render::SvgPath p;
      p.color = set_colour(task.p.key.primitive_set);
      p.width_px = 2.5;
      p.css_class = fmt::format("trace t{}", i);
      int last_cmd = -1;
      for (const auto& q : tr.points) {
        p.points.emplace_back(q.x, q.y);
        if (q.command_index >= 0 && q.command_index != last_cmd) {
          last_cmd = q.command_index;
          p.markers.emplace_back(q.x, q.y);
          std::string what = fmt::format("command {}", q.command_index + 1);
          if (q.command_index < static_cast<int>(task.commands.size())) {
            const auto& c = task.commands[q.command_index];
            std::vector<std::string> labels;
            for (const auto& l : c.landmarks) labels.push_back(landmark_label(name, l));
            what += fmt::format(": {} {}", c.primitive, fmt::join(labels, " + "));
          }
          p.marker_titles.push_back(what);
        }
      }
      paths.push_back(std::move(p));
    }
    const std::string overlay = render::svg_paths(env, mo, paths);
    const auto end = svg.rfind("</svg>");
    if (end != std::string::npos) svg.insert(end, "<g class=\"overlay\">\n" + overlay + "</g>\n");
    return svg;
  }

  std::string sweep_select(const std::string& cls) const {
    if (!swept()) return "";
    std::string h = fmt::format("<label class=\"sweep-select\">sweep point <select class=\"{}\">", cls);
    for (std::size_t i = 0; i < points_.size(); ++i)
      h += fmt::format("<option value=\"{}\">{}</option>", i, html_escape(points_[i].label));
    h += "</select></label>\n";
    return h;
  }

  std::string environments_html() const {
    std::string h = "<section id=\"environments\">\n<h2>Environments</h2>\n";
    h += "<p class=\"help\">Each matrix is one primitive set: rows are starts, columns goals; the colour is the share "
         "of executions that reached the goal (0% <span class=\"legend-scale\"></span> 100%), the text "
         "successes/executions; <span class=\"cell-key unreachable\">n/r</span> the goal is unreachable for the robot, "
         "<span class=\"cell-key noplan\">no plan</span> proved: no command sequence within the planner's bounds "
         "reaches the goal, <span class=\"cell-key budget\">unknown</span> not known: the planning budget ran out "
         "before a plan was found or proved impossible. Hover a cell "
         "for the plan in words; click it to draw the executed paths of that pair (every set, in the set's colour) "
         "on the map.</p>\n";
    h += "<p class=\"legend\">Map: <span class=\"lg boundary\"></span>walls <span class=\"lg obstacle\"></span>obstacles "
         "<span class=\"lg landmark\"></span>landmarks (label; a tick shows the side it faces) <span class=\"lg start\">"
         "</span>starts (line = heading) <span class=\"lg goal\"></span>goals (goal radius) "
         "<span class=\"lg marker\"></span>a command starts. Primitive sets: ";
    for (const auto& s : sets_)
      h += fmt::format("<span class=\"swatch\" style=\"background:{}\"></span>{} ", set_colour(s), html_escape(s));
    h += "</p>\n";
    const auto idx = task_index();
    for (std::size_t e = 0; e < env_order_.size(); ++e) {
      const auto& name = env_order_[e];
      auto it = envs_.find(name);
      h += fmt::format("<article class=\"env\" id=\"env-{}\" data-env=\"{}\">\n<h3>{}</h3>\n", e, html_escape(name),
                       html_escape(name));
      if (it != envs_.end() && it->second.env && !it->second.env->description.empty())
        h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(it->second.env->description));
      h += "<div class=\"env-body\">\n<div class=\"map-box\">\n" + map_svg(name) + "</div>\n<div class=\"matrices\">\n";
      h += sweep_select("env-sweep");
      const auto [starts, goals] = ends(name);
      for (std::size_t k = 0; k < points_.size(); ++k) {
        h += fmt::format("<div class=\"sweep-block\" data-sweep=\"{}\"{}>\n", k, k == 0 ? "" : " hidden");
        for (const auto& set : sets_) {
          h += fmt::format("<table class=\"matrix\" data-set=\"{}\"><caption><span class=\"swatch\" style=\"background:{}\">"
                           "</span>{}</caption>\n<tr><th class=\"corner\">start \\ goal</th>",
                           html_escape(set), set_colour(set), html_escape(set));
          for (const auto& g : goals) h += fmt::format("<th class=\"goal\">{}</th>", html_escape(g));
          h += "</tr>\n";
          for (const auto& s : starts) {
            h += fmt::format("<tr><th class=\"start\">{}</th>", html_escape(s));
            for (const auto& g : goals) {
              auto ti = idx.find({name, static_cast<int>(k), s, g, set});
              if (ti == idx.end()) {
                h += "<td class=\"cell none\"></td>";
                continue;
              }
              const auto& t = tasks_[ti->second];
              std::string cls = "cell", text, style;
              if (!t.p.reachable()) {
                cls += " unreachable";
                text = "n/r";
              } else if (t.p.task_status != "done") {
                cls += " error";
                text = t.p.task_status;
              } else if (t.p.budget_exhausted()) {
                cls += " budget";
                text = "unknown";
              } else if (!t.p.planned()) {
                cls += " noplan";
                text = "no plan";
              } else {
                const double r = t.p.repetitions ? double(t.p.successes) / t.p.repetitions : 0.0;
                style = fmt::format(" style=\"background:{}\"", rate_colour(r));
                text = fmt::format("{}/{}", t.p.successes, t.p.repetitions);
              }
              h += fmt::format("<td class=\"{}\"{} data-task=\"{}\" title=\"{}\" tabindex=\"0\">{}</td>", cls, style,
                               ti->second, html_escape(cell_title(t)), html_escape(text));
            }
            h += "</tr>\n";
          }
          h += "</table>\n";
        }
        h += "</div>\n";
      }
      h += "<div class=\"pair-panel\"><p class=\"hint\">Click a cell to see that pair's plans and executed paths.</p></div>\n";
      h += "</div>\n</div>\n</article>\n";
    }
    h += "</section>\n";
    return h;
  }

  // Per (environment, sweep point, start, goal): the tasks of every set.
  std::map<std::tuple<std::string, int, std::string, std::string>, std::vector<int>> pairs_by_ends() const {
    std::map<std::tuple<std::string, int, std::string, std::string>, std::vector<int>> out;
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const auto& k = tasks_[i].p.key;
      out[{k.environment, tasks_[i].sweep, k.start, k.goal}].push_back(static_cast<int>(i));
    }
    for (auto& [k, v] : out)
      std::sort(v.begin(), v.end(), [&](int a, int b) {
        return set_rank(tasks_[a].p.key.primitive_set) < set_rank(tasks_[b].p.key.primitive_set);
      });
    return out;
  }

  std::string catalog_html() const {
    std::string h = "<section id=\"catalog\">\n<h2>The catalog question: which primitives, through which landmarks?</h2>\n";
    h += "<p class=\"help\">Sets are ordered by size (fewest primitives first). A pair <b>needs</b> the first set that "
         "covers it (its plan succeeded in more than half of the executions). The bars count the pairs of each "
         "environment by the first set that covers them.</p>\n";
    h += "<div class=\"chart-row\"><div class=\"chart\" id=\"chart-needed\"></div><div class=\"chart\" "
         "id=\"chart-primitives\"></div></div>\n";
    // Needed-set matrices.
    const auto by_ends = pairs_by_ends();
    h += "<h3>Which set each pair needs</h3>\n<p class=\"help\">Each cell: the first set that covers the pair and the "
         "primitives its plan uses; <span class=\"cell-key noplan\">none</span> no set covers it; <span "
         "class=\"cell-key budget\">unknown</span> no set covers it and a set's planning budget ran out on it. Click "
         "to open the pair "
         "in its environment.</p>\n";
    h += sweep_select("catalog-sweep");
    for (std::size_t k = 0; k < points_.size(); ++k) {
      h += fmt::format("<div class=\"sweep-block needed-block\" data-sweep=\"{}\"{}>\n", k, k == 0 ? "" : " hidden");
      for (std::size_t e = 0; e < env_order_.size(); ++e) {
        const auto& name = env_order_[e];
        const auto [starts, goals] = ends(name);
        h += fmt::format("<table class=\"matrix needed\"><caption>{}</caption>\n<tr><th class=\"corner\">start \\ goal</th>",
                         html_escape(name));
        for (const auto& g : goals) h += fmt::format("<th class=\"goal\">{}</th>", html_escape(g));
        h += "</tr>\n";
        for (const auto& s : starts) {
          h += fmt::format("<tr><th class=\"start\">{}</th>", html_escape(s));
          for (const auto& g : goals) {
            auto it = by_ends.find({name, static_cast<int>(k), s, g});
            if (it == by_ends.end()) {
              h += "<td class=\"cell none\"></td>";
              continue;
            }
            std::string title = fmt::format("{} → {}\n", s, g);
            int first = -1;
            bool reachable = false, unknown = false;
            for (int ti : it->second) {
              const auto& t = tasks_[ti];
              reachable = reachable || t.p.reachable();
              unknown = unknown || t.p.budget_exhausted();
              title += fmt::format("{}: {} of {} reached{}\n", t.p.key.primitive_set, t.p.successes, t.p.repetitions,
                                   t.p.planned() ? " – " + t.p.words : " – " + t.p.plan_status);
              if (first < 0 && t.p.reachable() && t.p.successful()) first = ti;
            }
            if (first >= 0) {
              const auto& t = tasks_[first];
              std::set<std::string> prims;
              for (const auto& c : t.commands) prims.insert(c.primitive);
              h += fmt::format("<td class=\"cell needed-cell\" style=\"background:{}\" data-task=\"{}\" title=\"{}\" "
                               "tabindex=\"0\">{}<small>{}</small></td>",
                               set_colour(t.p.key.primitive_set), first, html_escape(title),
                               html_escape(t.p.key.primitive_set), html_escape(fmt::format("{}", fmt::join(prims, ", "))));
            } else {
              // Not covered by any set; "unknown" when a set's budget ran out on it (it might have a plan).
              h += fmt::format("<td class=\"cell {}\" title=\"{}\">{}</td>",
                               !reachable ? "unreachable" : unknown ? "unknown" : "uncovered", html_escape(title),
                               !reachable ? "n/r" : unknown ? "unknown" : "none");
            }
          }
          h += "</tr>\n";
        }
        h += "</table>\n";
      }
      h += "</div>\n";
    }
    // Landmarks.
    h += "<h3>Landmarks used most</h3>\n<p class=\"help\">How many found plans issue a command through each landmark "
         "(top 20), by primitive set.</p>\n<div class=\"chart\" id=\"chart-landmarks\"></div>\n";
    h += "<h3>Landmarks without which pairs fail</h3>\n<p class=\"help\">A pair depends on a landmark when every plan "
         "found for it (over all primitive sets) issues a command through that landmark: take the landmark away and "
         "the planner has no known alternative. (The planner returns one plan per set, so this is an upper bound on "
         "how indispensable a landmark is.)</p>\n";
    h += landmark_dependence_html(by_ends);
    h += "</section>\n";
    return h;
  }

  std::string landmark_dependence_html(
      const std::map<std::tuple<std::string, int, std::string, std::string>, std::vector<int>>& by_ends) const {
    struct Dep {
      int pairs = 0, covered = 0;
      std::vector<std::string> which;
    };
    std::map<std::pair<std::string, std::string>, Dep> deps;
    for (const auto& [key, ids] : by_ends) {
      std::optional<std::set<std::string>> common;
      bool covered = false;
      for (int ti : ids) {
        const auto& t = tasks_[ti];
        covered = covered || (t.p.reachable() && t.p.successful());
        if (!t.p.planned()) continue;
        std::set<std::string> used;
        for (const auto& c : t.commands) used.insert(c.landmarks.begin(), c.landmarks.end());
        if (!common) {
          common = used;
        } else {
          std::set<std::string> both;
          std::set_intersection(common->begin(), common->end(), used.begin(), used.end(), std::inserter(both, both.end()));
          common = both;
        }
      }
      if (!common) continue;
      for (const auto& l : *common) {
        auto& d = deps[{std::get<0>(key), l}];
        ++d.pairs;
        if (covered) ++d.covered;
        std::string w = std::get<2>(key) + " → " + std::get<3>(key);
        if (swept()) w += " [" + points_[std::get<1>(key)].label + "]";
        d.which.push_back(w);
      }
    }
    if (deps.empty()) return "<p>No pair depends on a single landmark (or no plan was found).</p>\n";
    std::vector<std::pair<std::pair<std::string, std::string>, Dep>> rows(deps.begin(), deps.end());
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second.pairs > b.second.pairs; });
    std::string h = "<table class=\"data\" id=\"landmark-dependence\"><thead><tr><th>environment</th><th>landmark</th>"
                    "<th>pairs depending on it</th><th>of them covered</th><th>pairs (start → goal)</th></tr></thead>\n<tbody>\n";
    for (const auto& [k, d] : rows) {
      const std::string label = landmark_label(k.first, k.second);
      h += fmt::format("<tr><td>{}</td><td>{}{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"pairs\">{}</td></tr>\n",
                       html_escape(k.first), html_escape(label),
                       label == k.second ? "" : fmt::format(" <small>({})</small>", html_escape(k.second)), d.pairs,
                       d.covered, html_escape(fmt::format("{}", fmt::join(d.which, "; "))));
    }
    h += "</tbody></table>\n";
    return h;
  }

  std::string failures_html() const {
    std::string h = "<section id=\"failures\">\n<h2>Failures by reason</h2>\n";
    h += "<p class=\"help\">Executions by outcome per environment and primitive set";
    if (swept()) h += ", over all sweep points";
    h += ". <code>unreachable</code>: no collision-free path exists for the robot; <code>no_plan</code> / "
         "<code>no_visible_landmark</code>: the operator model has no command sequence (proved within the bounds); "
         "<code>budget_exhausted</code>: unknown, the planning budget ran out first; <code>collision</code>, "
         "<code>target_lost</code>, <code>stuck</code>, <code>timeout</code>, <code>missed_goal</code>: the plan "
         "failed under noise.</p>\n<div class=\"chart\" id=\"chart-failures\"></div>\n";
    // Most frequent reasons in words.
    std::map<std::tuple<std::string, std::string, std::string>, int> reasons;
    for (const auto& t : tasks_)
      for (const auto& e : t.episodes)
        if (!e["success"].get<bool>()) {
          std::string d = e["detail"].get<std::string>();
          if (d.size() > 160) d = d.substr(0, 157) + "...";
          ++reasons[{t.p.key.environment, e["outcome"].get<std::string>(), d}];
        }
    if (!reasons.empty()) {
      std::vector<std::pair<std::tuple<std::string, std::string, std::string>, int>> rows(reasons.begin(), reasons.end());
      std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      if (rows.size() > 15) rows.resize(15);
      h += "<h3>Most frequent failure reasons</h3>\n<table class=\"data\"><thead><tr><th>environment</th><th>outcome</th>"
           "<th>reason</th><th>executions</th></tr></thead><tbody>\n";
      for (const auto& [k, n] : rows)
        h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"n\">{}</td></tr>\n", html_escape(std::get<0>(k)),
                         html_escape(std::get<1>(k)), html_escape(std::get<2>(k)), n);
      h += "</tbody></table>\n";
    }
    h += "</section>\n";
    return h;
  }

  std::string costs_html() const {
    std::string h = "<section id=\"costs\">\n<h2>Planning cost</h2>\n";
    h += "<p class=\"help\">What planning one start-goal pair cost, by primitive set: nodes expanded by the search, "
         "noisy validation rollouts of candidate plans, control steps simulated while planning (search and "
         "validation), and planning wall time. Boxes: quartiles; whiskers: minimum and maximum over the pairs "
         "(unreachable pairs and failed tasks left out; the axis is logarithmic above 1). Wall time depends on the "
         "machine and its load.</p>\n<div class=\"chart\" id=\"chart-costs\"></div>\n</section>\n";
    return h;
  }

  // Paired set comparison: every two sets on the same pairs and repetitions.
  // With pair-seeded noise both sets run a pair's repetition on identical noise,
  // so the episodes are paired and only the discordant ones carry information.
  struct Paired {
    std::string env, a, b;
    std::int64_t n = 0, both = 0, a_only = 0, b_only = 0, neither = 0;
    double p = 1;  // exact two-sided McNemar
  };
  std::vector<Paired> paired_rows() const {
    std::vector<Paired> out;
    const auto idx = task_index();
    for (const auto& env : env_order_)
      for (std::size_t i = 0; i < sets_.size(); ++i)
        for (std::size_t j = i + 1; j < sets_.size(); ++j) {
          Paired r{env, sets_[i], sets_[j]};
          for (const auto& [key, ti] : idx) {
            const auto& [e, sweep, start, goal, set] = key;
            if (e != env || set != sets_[i]) continue;
            auto other = idx.find({env, sweep, start, goal, sets_[j]});
            if (other == idx.end()) continue;
            std::map<int, bool> a;
            for (const auto& ep : tasks_[ti].episodes) a[ep["rep"].get<int>()] = ep["success"].get<bool>();
            for (const auto& ep : tasks_[other->second].episodes) {
              auto it = a.find(ep["rep"].get<int>());
              if (it == a.end()) continue;
              const bool sa = it->second, sb = ep["success"].get<bool>();
              ++r.n;
              if (sa && sb) ++r.both;
              else if (sa) ++r.a_only;
              else if (sb) ++r.b_only;
              else ++r.neither;
            }
          }
          r.p = mcnemar_exact(r.a_only, r.b_only).p_two_sided;
          out.push_back(r);
        }
    return out;
  }

  std::string paired_html() const {
    std::string h = "<section id=\"paired\">\n<h2>Paired set comparison</h2>\n";
    h += "<p class=\"help\">For each environment and each two primitive sets: the executions of the same start-goal "
         "pair, sweep point and repetition under both sets (identical noise, so the sets are compared on the same "
         "runs). Only the discordant executions – one set reached the goal, the other did not – tell the sets apart; "
         "p is the exact two-sided McNemar test on them (binomial, 1/2). A pair without a plan counts as a failure "
         "of its set.</p>\n";
    const auto rows = paired_rows();
    if (rows.empty()) return h + "<p>Fewer than two primitive sets: nothing to compare.</p>\n</section>\n";
    h += "<table class=\"data paired\"><thead><tr><th>environment</th><th>set A</th><th>set B</th>"
         "<th>paired executions</th><th>both reached</th><th>only A</th><th>only B</th><th>neither</th>"
         "<th>McNemar p (exact, two-sided)</th></tr></thead><tbody>\n";
    for (const auto& r : rows)
      h += fmt::format(
          "<tr><td>{}</td><td><span class=\"swatch\" style=\"background:{}\"></span>{}</td><td><span "
          "class=\"swatch\" style=\"background:{}\"></span>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
          "<td class=\"n discordant\">{}</td><td class=\"n discordant\">{}</td><td class=\"n\">{}</td>"
          "<td class=\"n mcnemar-p\">{}</td></tr>\n",
          html_escape(r.env), set_colour(r.a), html_escape(r.a), set_colour(r.b), html_escape(r.b), r.n, r.both,
          r.a_only, r.b_only, r.neither, r.a_only + r.b_only ? fmt::format("{:.3g}", r.p) : "–");
    h += "</tbody></table>\n</section>\n";
    return h;
  }

  std::string params_html() const {
    if (!swept()) return "";
    std::string h = "<section id=\"params\">\n<h2>Parameter study</h2>\n";
    if (variants_)
      h += "<p class=\"help\">The experiment lists variants (parameter sets changed together): each metric against the "
           "variant, one line per primitive set, 95% intervals (Wilson for rates; mean ± 1.96 standard errors for SPL). "
           "Choose an environment or all of them pooled.</p>\n";
    else
      h += "<p class=\"help\">Each metric against each swept parameter (pooled over the other swept parameters), one "
           "line per primitive set, 95% intervals (Wilson for rates; mean ± 1.96 standard errors for SPL). Choose an "
           "environment or all of them pooled.</p>\n";
    h += "<div id=\"param-charts\"></div>\n</section>\n";
    return h;
  }

  std::string drilldown_html() const {
    std::string h = "<section id=\"drilldown\">\n<h2>Episode drill-down</h2>\n";
    if (traces_.empty()) {
      h += "<p>No episode of this result set was stored with a trace (set <code>traces:</code> in the experiment).</p>\n"
           "</section>\n";
      return h;
    }
    h += "<p class=\"help\">Episodes stored with a trace. Left: the executed path on the map (white dots: where each "
         "command began; hover for the command). Right: the joint angles over time, as in Crisman 1993 Figures 4 and 5 "
         "– the two camera pans (relative to the head) and the head pan (relative to the base) – and the speed; "
         "grey rules mark command starts.</p>\n";
    h += "<label>episode <select id=\"trace-select\">";
    std::string group;
    for (std::size_t i = 0; i < traces_.size(); ++i) {
      const auto& tr = traces_[i];
      const auto& t = tasks_[tr.task];
      if (t.p.key.environment != group) {
        if (!group.empty()) h += "</optgroup>";
        group = t.p.key.environment;
        h += fmt::format("<optgroup label=\"{}\">", html_escape(group));
      }
      std::string label = fmt::format("{} · {} → {} · {}", t.p.key.environment, t.p.key.start, t.p.key.goal,
                                      t.p.key.primitive_set);
      if (swept()) label += " · " + points_[t.sweep].label;
      std::string outcome;
      for (const auto& e : t.episodes)
        if (e["rep"].get<int>() == tr.repetition) outcome = e["outcome"].get<std::string>();
      label += fmt::format(" · rep {} · {}", tr.repetition, outcome);
      h += fmt::format("<option value=\"{}\">{}</option>", i, html_escape(label));
    }
    if (!group.empty()) h += "</optgroup>";
    h += "</select></label>\n<div class=\"drill\"><div class=\"map-box\" id=\"drill-map\"></div><div>"
         "<div id=\"drill-facts\"></div><div class=\"chart\" id=\"chart-cameras\"></div><div class=\"chart\" "
         "id=\"chart-head\"></div><div class=\"chart\" id=\"chart-speed\"></div></div></div>\n</section>\n";
    return h;
  }

  // ---------- data for the charts and the interactive parts ----------

  // Long (about 150 lines): a flat list of the page's data blocks, each a
  // few lines; read top to bottom, they mirror report.js's reads.
  json data_json() const {
    json d;
    d["experiment"] = meta_.name;
    d["sets"] = sets_;
    json colours = json::array();
    for (const auto& s : sets_) colours.push_back(set_colour(s));
    d["set_colours"] = colours;
    json points = json::array();
    for (const auto& p : points_) points.push_back(p.label);
    d["sweep_labels"] = points;
    d["swept"] = swept();
    d["variants"] = variants_;
    d["environments"] = env_order_;

    std::map<std::string, int> point_of;
    for (std::size_t i = 0; i < points_.size(); ++i) point_of[points_[i].text] = static_cast<int>(i);
    json cov = json::array();
    for (const auto& r : coverage_) {
      const auto sr = wilson(r.successes, r.episodes), cv = wilson(r.successful_pairs, r.reachable_pairs);
      const int k = point_of[r.sweep_point];
      cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "success rate"},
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
      cov.push_back({{"env", r.environment}, {"set", r.primitive_set}, {"sweep", k}, {"metric", "success of found plans"},
                     {"value", num_or_null(r.plan_success_rate)}, {"lo", num_or_null(r.plan_success_ci.lo)},
                     {"hi", num_or_null(r.plan_success_ci.hi)}, {"n", r.found_episodes}});
    }
    d["coverage"] = cov;

    // Tasks (for the pair panel and drill-down).
    json tasks = json::array();
    for (const auto& t : tasks_) {
      json cmds = json::array();
      for (const auto& c : t.commands) {
        json labels = json::array();
        for (const auto& l : c.landmarks) labels.push_back(landmark_label(t.p.key.environment, l));
        cmds.push_back({{"primitive", c.primitive}, {"landmarks", c.landmarks}, {"labels", labels}});
      }
      json outcomes = json::object();
      for (const auto& [o, n] : t.p.outcomes) outcomes[o] = n;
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
                       {"episodes", t.episodes}, {"traces", t.traces}});
    }
    d["tasks"] = tasks;

    json traces = json::array();
    for (const auto& tr : traces_) {
      json o = tr.series;
      o["task"] = tr.task;
      o["rep"] = tr.repetition;
      o["env_index"] = std::find(env_order_.begin(), env_order_.end(), tasks_[tr.task].p.key.environment) - env_order_.begin();
      traces.push_back(o);
    }
    d["traces"] = traces;

    // Outcomes per environment x set (over sweep points).
    std::map<std::tuple<std::string, std::string, std::string>, int> outcomes;
    for (const auto& t : tasks_)
      for (const auto& [o, n] : t.p.outcomes) outcomes[{t.p.key.environment, t.p.key.primitive_set, o}] += n;
    json out = json::array();
    for (const auto& [k, n] : outcomes)
      out.push_back({{"env", std::get<0>(k)}, {"set", std::get<1>(k)}, {"outcome", std::get<2>(k)}, {"episodes", n}});
    d["outcomes"] = out;

    // First covering set per pair, per environment (over sweep points).
    const auto by_ends = pairs_by_ends();
    std::map<std::pair<std::string, std::string>, int> needed;
    for (const auto& [key, ids] : by_ends) {
      std::string first, any_reachable;
      bool reachable = false, unknown = false;
      for (int ti : ids) {
        const auto& t = tasks_[ti];
        reachable = reachable || t.p.reachable();
        unknown = unknown || t.p.budget_exhausted();
        if (first.empty() && t.p.reachable() && t.p.successful()) first = t.p.key.primitive_set;
      }
      ++needed[{std::get<0>(key),
                first.empty() ? (!reachable ? "unreachable" : unknown ? "unknown (budget exhausted)" : "not covered")
                              : first}];
    }
    json nd = json::array();
    for (const auto& [k, n] : needed) nd.push_back({{"env", k.first}, {"first_set", k.second}, {"pairs", n}});
    d["needed"] = nd;

    // Primitive use in the plans of covered pairs; landmark use in found plans.
    std::map<std::pair<std::string, std::string>, int> prim;
    std::map<std::tuple<std::string, std::string, std::string>, int> lm;
    for (const auto& t : tasks_) {
      if (!t.p.planned()) continue;
      std::set<std::string> used;
      for (const auto& c : t.commands) {
        if (t.p.successful()) ++prim[{t.p.key.primitive_set, c.primitive}];
        used.insert(c.landmarks.begin(), c.landmarks.end());
      }
      for (const auto& l : used) ++lm[{t.p.key.environment, l, t.p.key.primitive_set}];
    }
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
      lj.push_back({{"env", env}, {"landmark", id}, {"label", landmark_label(env, id) + " (" + env + ")"}, {"set", set},
                    {"plans", n}, {"total", lm_total.at({env, id})}});
    }
    d["landmark_use"] = lj;

    // Planning cost per task (pairs the planner searched).
    json costs = json::array();
    for (const auto& t : tasks_) {
      if (!t.p.reachable() || t.p.task_status != "done") continue;
      const auto& q = t.p.plan;
      for (const auto& [metric, v] : {std::pair<const char*, double>{"expansions", double(q.expansions)},
                                      {"rollouts", double(q.rollouts)},
                                      {"simulated steps", double(q.sim_steps)},
                                      {"planning wall time (s)", q.plan_wall_s}})
        if (std::isfinite(v))
          costs.push_back({{"env", t.p.key.environment}, {"set", t.p.key.primitive_set}, {"metric", metric},
                           {"value", round_to(v, 0.0001)}});
    }
    d["costs"] = costs;

    d["params"] = params_json();
    d["robot_radius_m"] = robot_radius_;
    return d;
  }

  // Long (about 80 lines): the sweep parameters' table, one block per measure.
  json params_json() const {
    json out = json::array();
    if (!swept()) return out;
    struct Acc {
      std::int64_t successes = 0, episodes = 0, covered = 0, reachable = 0;
      double spl = 0, spl_sq = 0;
    };
    // x axes: each swept key (grid) or the variant (variants).
    std::vector<std::pair<std::string, std::function<std::pair<json, std::string>(int)>>> axes;
    if (variants_ || sweep_keys_.empty()) {
      axes.emplace_back("variant", [this](int k) { return std::make_pair(json(k + 1), points_[k].label); });
    } else {
      for (const auto& key : sweep_keys_)
        axes.emplace_back(key, [this, key](int k) {
          const json& v = points_[k].values.contains(key) ? points_[k].values[key] : json();
          return std::make_pair(v, value_text(v));
        });
    }
    for (const auto& [axis, value_of] : axes) {
      std::map<std::tuple<std::string, std::string, std::string>, Acc> acc;  // env|all, set, value text
      std::map<std::string, json> value_json;
      bool numeric = true;
      for (const auto& t : tasks_) {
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
        json base{{"param", by_variant ? std::string("variant") : short_key_.count(axis) ? short_key_.at(axis) : axis},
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
          const double n = double(a.episodes), m = a.spl / n;
          const double var = n > 1 ? std::max(0.0, (a.spl_sq - n * m * m) / (n - 1)) : 0.0;
          const double half = kZ95 * std::sqrt(var / n);
          r3["value"] = m;
          r3["lo"] = std::max(0.0, m - half);
          r3["hi"] = std::min(1.0, m + half);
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
};

}  // namespace

std::string html_report(const store::ResultStore& db, const HtmlReportOptions& opt) { return Builder(db, opt).build(); }

json meta_json(const store::ResultStore& db) {
  const auto& m = db.meta();
  json j;
  j["format"] = "deixis.result-meta.v1";
  j["experiment"] = m.name;
  j["config_hash"] = m.config_hash;
  try {
    j["config"] = json::parse(m.config_json);
  } catch (const json::exception&) {
    j["config"] = m.config_json;
  }
  j["code_version"] = m.code_version;
  j["host"] = m.host;
  j["created_utc"] = m.created_utc;
  j["updated_utc"] = m.updated_utc;
  json envs = json::array();
  for (const auto& e : db.environments()) envs.push_back({{"name", e.name}, {"file_hash", e.file_hash}});
  j["environments"] = envs;
  const auto s = db.summary();
  j["summary"] = {{"tasks", s.tasks}, {"done", s.done}, {"error", s.error}, {"crashed", s.crashed},
                  {"episodes", s.episodes}, {"successes", s.successes}, {"traces", s.traces}};
  json runs = json::array();
  for (const auto& r : db.runs())
    runs.push_back({{"started_utc", r.started_utc}, {"ended_utc", r.ended_utc}, {"code_version", r.code_version},
                    {"host", r.host}, {"status", r.status}, {"tasks_written", r.tasks_written}});
  j["runs"] = runs;
  return j;
}

}  // namespace deixis::report
