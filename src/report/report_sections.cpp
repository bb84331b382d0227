#include "report_sections.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "deixis/geometry/polygon.hpp"
#include "deixis/render/svg_map.hpp"
#include "html_escape.hpp"
#include "deixis/report/stats.hpp"

namespace deixis::report {

namespace {

// Coverage as "40%" or, while unknown pairs make it a range, "40–60%".
std::string coverage_range(const CoverageRow& r) { return coverage_text(r, 0, "–"); }
std::string fixed(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "–"; }
std::string range(const Interval& i, int decimals) {
  return std::isfinite(i.lo) ? fmt::format("{:.{}f}–{:.{}f}", i.lo, decimals, i.hi, decimals) : "";
}

}  // namespace

std::string pivot_html(const ReportModel& m);
std::string needed_html(const ReportModel& m, const PageIndex& pg);
std::string landmark_dependence_html(const ReportModel& m, const std::map<PairKey, std::vector<int>>& by_ends);

std::string header_html(const ReportModel& m, const PageIndex* page) {
  std::string h = "<header>\n<nav>";
  if (!page) {
    h += "<a href=\"#summary\">Summary</a><a href=\"#environments\">Environments</a>"
         "<a href=\"#catalog\">Catalog question</a><a href=\"#failures\">Failures</a>"
         "<a href=\"#distributions\">Distributions</a><a href=\"#costs\">Planning cost</a>"
         "<a href=\"#paired\">Set comparison</a>";
    if (m.swept()) h += "<a href=\"#params\">Parameter study</a>";
  } else {
    h += "<a href=\"index.html\">← all environments</a><a href=\"#environments\">Map and matrices</a>"
         "<a href=\"#pairs\">Pairs by set</a><a href=\"#failures\">Failures</a><a href=\"#drilldown\">Episode "
         "drill-down</a><label class=\"env-nav\">environment <select id=\"env-nav\">";
    for (const auto& e : m.env_order)
      h += fmt::format("<option value=\"{}\"{}>{}</option>", html_escape(m.env_files.at(e)), e == page->env ? " selected" : "",
                       html_escape(e));
    h += "</select></label>";
  }
  h += "</nav>\n";
  const std::string& description = m.info.description;
  h += fmt::format("<h1>Experiment <span class=\"name\">{}</span>{}</h1>\n", html_escape(m.meta.name),
                   page ? fmt::format(" · <span class=\"name\">{}</span>", html_escape(page->env)) : "");
  if (!description.empty() && !page) h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(description));
  h += "</header>\n";
  return h;
}

// Long (about 90 lines): one HTML section, written in page order.
std::string summary_html(const ReportModel& m) {
  std::string h = "<section id=\"summary\">\n<h2>Summary</h2>\n<dl class=\"facts\">\n";
  auto fact = [&h](const std::string& k, const std::string& v) {
    h += fmt::format("<div><dt>{}</dt><dd>{}</dd></div>\n", html_escape(k), html_escape(v));
  };
  std::int64_t successes = 0, episodes = 0, found_successes = 0, found_episodes = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> all_pairs, found_pairs;  // a pair's runs: one cluster
  for (const auto& t : m.tasks) {
    successes += t.p.successes;
    episodes += t.p.repetitions;
    all_pairs.emplace_back(t.p.successes, t.p.repetitions);
    if (t.p.planned()) {
      found_successes += t.p.successes;
      found_episodes += t.p.repetitions;
      found_pairs.emplace_back(t.p.successes, t.p.repetitions);
    }
  }
  fact("environments", std::to_string(m.env_order.size()));
  fact("primitive sets", fmt::format("{}", fmt::join(m.sets, ", ")));
  fact("tasks (start-goal pairs x sets x sweep points)", std::to_string(m.summary.tasks));
  fact("episodes", std::to_string(m.summary.episodes));
  fact("success rate (all episodes)", episodes ? fmt::format("{} ({} 95% CI over pairs)", pct(double(successes) / episodes),
                                                             pct_interval(cluster_bootstrap(all_pairs)))
                                               : "–");
  fact("success over feasible pairs (reachable, with a plan)",
       found_episodes ? fmt::format("{} ({} 95% CI over pairs)", pct(double(found_successes) / found_episodes),
                                    pct_interval(cluster_bootstrap(found_pairs)))
                      : "–");
  if (m.swept()) fact("sweep points", std::to_string(m.points.size()));
  if (m.info.repetitions) fact("noisy repetitions per plan", std::to_string(*m.info.repetitions));
  fact("code version", m.meta.code_version);
  fact("host", m.meta.host);
  fact("created (UTC)", m.meta.created_utc);
  fact("last written (UTC)", m.meta.updated_utc);
  const auto runs = m.store_runs;
  std::set<std::string> versions;
  for (const auto& r : runs) versions.insert(r.code_version);
  fact("runs", fmt::format("{}{}", runs.size(),
                           versions.size() > 1 ? fmt::format(" (code versions: {})", fmt::join(versions, ", ")) : ""));
  fact("config hash", m.meta.config_hash);
  h += "</dl>\n";
  if (m.summary.error || m.summary.crashed || m.summary.started_unfinished)
    h += fmt::format(
        "<p class=\"warning\">Incomplete result set: {} task(s) ended in an error, {} crashed, {} started but not "
        "finished. Their episodes count as failures (outcome <code>error</code>/<code>crashed</code>).</p>\n",
        m.summary.error, m.summary.crashed, m.summary.started_unfinished);
  if (m.traces_skipped)
    h += fmt::format("<p class=\"note\">{} stored traces are not embedded (limit {}); the database has them.</p>\n",
                     m.traces_skipped, m.opt.max_traces);
  h += "<p class=\"help\">Three measures per environment and primitive set. <b>Existence</b>: share of "
       "reachable start-goal pairs for which the planner found a plan. <b>Coverage</b>: share of reachable pairs "
       "whose plan succeeded in more than half of its executions; while some pairs are "
       "<span class=\"cell-key budget\">unknown</span> (the planning budget ran out before a plan was found or "
       "proved impossible, or a found plan was never accepted and failed, and the search stopped at "
       "<code>planner.max_validated</code> candidates or a budget before a robust one turned up) it is a range: low counts them as failures, high as successes. <b>Success</b>: the share "
       "of executions of the found plans that reached the goal, with a 95% interval that resamples pairs (the runs "
       "of one plan are one cluster, not independent trials). <b>Success rate</b>: all executions, failures of "
       "pairs without a plan included, with the same interval over pairs; coverage and existence intervals are 95% "
       "Wilson over pairs. <b>SPL</b>: success weighted by path length, S·l/max(p, l) (1 = the geometric shortest "
       "path); <b>SoftSPL</b>: (1 − d<sub>T</sub>/d<sub>0</sub>)·l/max(p, l), clipped to [0, 1], credit for getting "
       "closer; <b>distance to goal</b> d<sub>T</sub>: where a run ended, straight-line to the goal centre, m. Both "
       "as Habitat defines them; runs of pairs without a plan count 0 in SPL and SoftSPL and have no distance.</p>\n";
  h += "<div class=\"chart\" id=\"chart-summary\"></div>\n<p class=\"help\">Dots: the measured rate; lines: its 95% "
       "interval (Wilson over pairs for existence and coverage, a bootstrap over pairs for both success rates); the pale band on coverage reaches its high end (unknown pairs "
       "counted as successes). Narrow lines need many pairs.</p>\n";
  h += pivot_html(m);
  h += "<details><summary>All numbers (one row per environment, primitive set";
  if (m.swept()) h += " and sweep point";
  h += "; as coverage.csv)</summary>\n";
  h += "<table class=\"data\"><thead><tr><th>environment</th><th>primitive set</th>";
  if (m.swept()) h += "<th>sweep point</th>";
  h += "<th>pairs</th><th>reachable</th><th>found</th><th>no plan (proved)</th><th>budget exhausted (unknown)</th>"
       "<th>unreachable</th><th>no visible landmark</th><th>covered</th><th>existence</th><th>coverage</th>"
       "<th>success over feasible pairs</th><th>episodes</th><th>executions</th><th>success rate (all)</th><th>mean SPL</th>"
       "<th>mean SoftSPL</th><th>mean distance to goal (m)</th></tr></thead>\n<tbody>\n";
  std::map<std::string, int> point_of;
  for (std::size_t i = 0; i < m.points.size(); ++i) point_of[m.points[i].text] = static_cast<int>(i);
  auto rows = m.coverage;
  std::stable_sort(rows.begin(), rows.end(), [&](const CoverageRow& a, const CoverageRow& b) {
    if (a.environment != b.environment) return a.environment < b.environment;
    if (a.sweep_point != b.sweep_point) return point_of[a.sweep_point] < point_of[b.sweep_point];
    return m.set_rank(a.primitive_set) < m.set_rank(b.primitive_set);
  });
  for (const auto& r : rows) {
    h += fmt::format("<tr><td>{}</td><td><span class=\"swatch\" style=\"background:{}\"></span>{}</td>",
                     html_escape(r.environment), m.set_colour(r.primitive_set), html_escape(r.primitive_set));
    if (m.swept()) h += fmt::format("<td>{}</td>", html_escape(m.points[point_of[r.sweep_point]].label));
    h += fmt::format(
        "<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}{}</td><td class=\"n\">{}</td>"
        "<td class=\"n{}\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
        "<td class=\"n existence\">{}</td><td class=\"n coverage\">{} <small>{}</small></td>"
        "<td class=\"n plan-success\">{} <small>{}</small></td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
        "<td class=\"n success-all\">{} <small>{}</small></td><td class=\"n\">{} <small>{}</small></td>"
        "<td class=\"n\">{} <small>{}</small></td><td class=\"n\">{} <small>{}</small></td></tr>\n",
        r.pairs, r.reachable_pairs, r.planned_pairs,
        r.greedy_pairs ? fmt::format(" <small title=\"found by the greedy fallback after the fewest-commands search "
                                     "was cut: not known to have the fewest commands\">({} greedy)</small>",
                                     r.greedy_pairs)
                       : "",
        r.no_plan_pairs, r.budget_exhausted_pairs ? " unknown" : "",
        r.budget_exhausted_pairs, r.unreachable_pairs, r.no_visible_landmark_pairs, r.successful_pairs,
        pct(r.existence), html_escape(coverage_range(r)), pct_interval(r.coverage_low_ci), pct(r.plan_success_rate),
        pct_interval(r.plan_success_ci), r.episodes, r.executions, pct(r.success_rate), pct_interval(r.success_ci),
        fixed(r.mean_spl, 2), range(r.mean_spl_ci, 2), fixed(r.mean_soft_spl, 2), range(r.mean_soft_spl_ci, 2),
        fixed(r.mean_goal_distance_m, 2), range(r.goal_distance_ci, 2));
  }
  h += "</tbody></table>\n</details>\n</section>\n";
  return h;
}

// Environments down, primitive sets across: coverage (cell colour) and success rate, with intervals.
std::string pivot_html(const ReportModel& m) {
  std::map<std::tuple<std::string, int, std::string>, const CoverageRow*> at;
  std::map<std::string, int> point_of;
  for (std::size_t i = 0; i < m.points.size(); ++i) point_of[m.points[i].text] = static_cast<int>(i);
  for (const auto& r : m.coverage) at[{r.environment, point_of[r.sweep_point], r.primitive_set}] = &r;
  std::string h = "<h3>Existence, coverage and success by environment and primitive set</h3>\n<p class=\"help\">"
                  "Each cell: coverage in bold (the colour: its low end; a range while some pairs are unknown), "
                  "then existence (a plan was found) and the success of the found plans with its cluster "
                  "interval.</p>\n<table class=\"data pivot\"><thead><tr><th>environment</th>";
  if (m.swept()) h += "<th>sweep point</th>";
  for (const auto& s : m.sets)
    h += fmt::format("<th><span class=\"swatch\" style=\"background:{}\"></span>{}</th>", m.set_colour(s), html_escape(s));
  h += "</tr></thead><tbody>\n";
  for (const auto& env : m.env_order)
    for (std::size_t k = 0; k < m.points.size(); ++k) {
      std::string row = fmt::format("<tr><td>{}</td>", html_escape(env));
      if (m.swept()) row += fmt::format("<td>{}</td>", html_escape(m.points[k].label));
      bool any = false;
      for (const auto& s : m.sets) {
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
            "<td class=\"pv\"{} title=\"{} of {} reachable pairs covered ({} unknown: budget exhausted or search cut); plans "
            "found for {}; {} of {} executions of found plans reached the goal\"><b class=\"coverage\">{}</b>"
            "<br><span class=\"existence\">exists {}</span> · <span class=\"plan-success\">success {}</span> "
            "<small>{}</small></td>",
            style, r.successful_pairs, r.reachable_pairs, r.budget_exhausted_pairs + r.search_cut_pairs, r.planned_pairs,
            r.found_successes, r.found_episodes, html_escape(coverage_range(r)), pct(r.existence),
            pct(r.plan_success_rate), pct_interval(r.plan_success_ci));
      }
      if (any) h += row + "</tr>\n";
    }
  h += "</tbody></table>\n";
  return h;
}

std::string outcome_text(const TaskData& t) {
  std::string out;
  for (const auto& [o, n] : t.p.outcomes) out += (out.empty() ? "" : ", ") + fmt::format("{} x{}", o, n);
  return out;
}

std::string cell_title(const TaskData& t) {
  std::string s = fmt::format("{} → {} · {}\n", t.p.key.start, t.p.key.goal, t.p.key.primitive_set);
  if (t.p.task_status != "done") s += fmt::format("task {}: {}\n", t.p.task_status, t.p.error);
  if (t.p.planned())
    s += fmt::format("plan ({} command{}{}): {}\n", t.p.n_commands, t.p.n_commands == 1 ? "" : "s",
                     t.p.plan.search == "greedy" ? ", from the greedy fallback: not known to be the fewest" : "",
                     t.p.words);
  else
    s += fmt::format("{}: {}{}\n",
                     t.p.budget_exhausted()           ? "unknown, budget exhausted"
                     : t.p.plan_status == "no_plan" ? "proved: no plan within the bounds"
                                                    : "no plan",
                     t.p.plan_status, t.p.plan_detail.empty() ? "" : " – " + t.p.plan_detail);
  if (t.p.search_cut())
    s += fmt::format("never accepted, and the search stopped at {} first: a robust plan may exist\n",
                     t.p.plan.budget == "max_validated" ? "planner.max_validated candidates" : t.p.plan.budget);
  s += fmt::format("{} of {} executions reached the goal{} ({})", t.p.successes, t.p.repetitions,
                   t.p.repetitions ? fmt::format(", 95% {}", pct_interval(t.p.success_ci())) : "", outcome_text(t));
  if (!t.failure_detail.empty()) s += "\nfirst failure: " + t.failure_detail;
  return s;
}

double map_width(const ReportModel& m, const world::Environment& env) {
  const geo::Box b = geo::bounding_box(env.boundary);
  const double max_h = 520;
  const double aspect = b.width() / std::max(b.height(), 1e-3);
  const double w = (max_h - 48) * aspect + 48;
  // Wide buildings (corridors) get up to 1.6 x the width; the matrices then flow below.
  return std::clamp(w, 280.0, aspect > 1.6 ? 1.6 * m.opt.map_width_px : m.opt.map_width_px);
}

std::string map_svg(const ReportModel& m, const PageIndex& pg) {
  const std::string& name = pg.env;
  auto it = m.envs.find(name);
  if (it == m.envs.end())
    return "<p class=\"warning\">No environment file stored for this environment: no map.</p>";
  if (!it->second.env)
    return fmt::format("<p class=\"warning\">The stored environment file does not load ({}): no map.</p>",
                       html_escape(it->second.problem));
  const auto& env = *it->second.env;
  render::SvgMapOptions mo;
  mo.width_px = map_width(m, env);
  mo.standalone = false;
  std::string svg = render::svg_map(env, mo);
  std::vector<render::SvgPath> paths;
  for (std::size_t k = 0; k < pg.traces.size(); ++k) {
    const auto& tr = m.traces[pg.traces[k]];
    const auto& task = m.tasks[tr.task];
    render::SvgPath p;
    p.color = m.set_colour(task.p.key.primitive_set);
    p.width_px = 2.5;
    p.css_class = fmt::format("trace t{}", k);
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
          for (const auto& l : c.landmarks) labels.push_back(m.landmark_label(name, l));
          what += fmt::format(": {} {}", c.primitive, fmt::join(labels, " + "));
        }
        p.marker_titles.push_back(what);
      }
    }
    // A failed run: where it ended (the trace's last point) and why.
    const RunData* run = m.run(tr);
    if (run && !run->success && !tr.points.empty()) {
      const auto& q = tr.points.back();
      p.failure = world::Vec2(q.x, q.y);
      p.failure_title = fmt::format("{} at t = {:.1f} s{}", run->outcome, q.t, run->detail.empty() ? "" : ": " + run->detail);
      p.failure_label = run->outcome;
    }
    paths.push_back(std::move(p));
  }
  const std::string overlay = render::svg_paths(env, mo, paths);
  const auto end = svg.rfind("</svg>");
  if (end != std::string::npos) svg.insert(end, "<g class=\"overlay\">\n" + overlay + "</g>\n");
  // Landmarks whose label found no room: listed beside the map.
  const auto layout = render::label_layout(env, mo);
  if (!layout.unplaced.empty()) {
    std::vector<std::string> names;
    for (const auto& u : layout.unplaced) names.push_back(u.text + " (" + u.id + ")");
    svg += fmt::format("<details class=\"unlabelled\"><summary>{} landmark{} not labelled on the map for lack of room "
                       "(hover a mark for its name)</summary><p>{}</p></details>\n",
                       layout.unplaced.size(), layout.unplaced.size() == 1 ? "" : "s",
                       html_escape(fmt::format("{}", fmt::join(names, "; "))));
  }
  return svg;
}

std::string sweep_select(const ReportModel& m, const std::string& cls) {
  if (!m.swept()) return "";
  std::string h = fmt::format("<label class=\"sweep-select\">sweep point <select class=\"{}\">", cls);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    h += fmt::format("<option value=\"{}\">{}</option>", i, html_escape(m.points[i].label));
  h += "</select></label>\n";
  return h;
}

// The index's list of environments, each a link to its page.
std::string env_list_html(const ReportModel& m) {
  std::string h = "<section id=\"environments\">\n<h2>Environments</h2>\n<p class=\"help\">One page per environment "
                  "(map, start × goal matrices, pairs by set, failures and the episode drill-down); coverage per primitive "
                  "set";
  if (m.swept()) h += " at the first sweep point";
  h += ". Filter: <input type=\"search\" class=\"table-filter\" data-table=\"env-list\" placeholder=\"name\"></p>\n"
       "<table class=\"data sortable\" id=\"env-list\"><thead><tr><th>environment</th><th>pairs</th>";
  for (const auto& s : m.sets)
    h += fmt::format("<th><span class=\"swatch\" style=\"background:{}\"></span>{}</th>", m.set_colour(s), html_escape(s));
  h += "</tr></thead><tbody>\n";
  std::map<std::pair<std::string, std::string>, const CoverageRow*> at;
  for (const auto& r : m.coverage)
    if (!m.points.empty() && r.sweep_point == m.points[0].text) at[{r.environment, r.primitive_set}] = &r;
  for (const auto& env : m.env_order) {
    int pairs = 0;
    for (const auto& s : m.sets)
      if (auto it = at.find({env, s}); it != at.end()) pairs = std::max(pairs, it->second->pairs);
    h += fmt::format("<tr><td><a href=\"{}\">{}</a></td><td class=\"n\">{}</td>", html_escape(m.env_files.at(env)),
                     html_escape(env), pairs);
    for (const auto& s : m.sets) {
      auto it = at.find({env, s});
      h += it == at.end() ? "<td></td>" : fmt::format("<td class=\"n\">{}</td>", html_escape(coverage_range(*it->second)));
    }
    h += "</tr>\n";
  }
  h += "</tbody></table>\n</section>\n";
  return h;
}

std::string environment_html(const ReportModel& m, const PageIndex& pg) {
  std::string h = "<section id=\"environments\">\n<h2>Map and matrices</h2>\n";
  h += "<p class=\"help\">Each matrix is one primitive set: rows are starts, columns goals; the colour is the share "
       "of executions that reached the goal (0% <span class=\"legend-scale\"></span> 100%), the text "
       "successes/executions; <span class=\"cell-key unreachable\">n/r</span> the goal is unreachable for the robot, "
       "<span class=\"cell-key noplan\">no plan</span> proved: no command sequence within the planner's bounds "
       "reaches the goal, <span class=\"cell-key budget\">unknown</span> not known: the planning budget ran out "
       "before a plan was found or proved impossible, <span class=\"cell-key cut\">2/10 ?</span> its plan reached "
       "the goal in half the runs or fewer and was never accepted, and the search stopped (at planner.max_validated candidates or a budget) "
       "before one was: whether a robust plan exists is not known either. Hover a cell "
       "for the plan in words; click it to draw the executed paths of that pair (every set, in the set's colour) "
       "on the map.</p>\n";
  h += "<p class=\"legend\">Map: <span class=\"lg boundary\"></span>walls <span class=\"lg obstacle\"></span>obstacles "
       "<span class=\"lg landmark\"></span>landmarks (label; a tick shows the side it faces) <span class=\"lg start\">"
       "</span>starts (line = heading) <span class=\"lg goal\"></span>goals (goal radius) "
       "<span class=\"lg marker\"></span>a command starts <span class=\"lg failure\">✕</span>where a failed run "
       "ended. Paths, one colour per primitive set: ";
  for (const auto& s : m.sets)
    h += fmt::format("<span class=\"swatch\" style=\"background:{}\"></span>{} ", m.set_colour(s), html_escape(s));
  h += "</p>\n";
  const auto idx = m.task_index();
  {
    const auto& name = pg.env;
    const int e = m.env_index(name);
    auto it = m.envs.find(name);
    h += fmt::format("<article class=\"env\" id=\"env-{}\" data-env=\"{}\">\n<h3>{}</h3>\n", e, html_escape(name),
                     html_escape(name));
    if (it != m.envs.end() && it->second.env && !it->second.env->description.empty())
      h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(it->second.env->description));
    h += "<div class=\"env-body\">\n<div class=\"map-box\">\n" + map_svg(m, pg) + "</div>\n<div class=\"matrices\">\n";
    h += sweep_select(m, "env-sweep");
    const auto [starts, goals] = m.ends(name);
    for (std::size_t k = 0; k < m.points.size(); ++k) {
      h += fmt::format("<div class=\"sweep-block\" data-sweep=\"{}\"{}>\n", k, k == 0 ? "" : " hidden");
      for (const auto& set : m.sets) {
        h += fmt::format("<table class=\"matrix\" data-set=\"{}\"><caption><span class=\"swatch\" style=\"background:{}\">"
                         "</span>{}</caption>\n<tr><th class=\"corner\">start \\ goal</th>",
                         html_escape(set), m.set_colour(set), html_escape(set));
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
            const auto& t = m.tasks[ti->second];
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
              // Its plan fails, and the search stopped before it accepted one: unknown, not uncovered.
              if (t.p.coverage_unknown()) {
                cls += " cut";
                text += " ?";
              }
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

// Which set each pair of one environment needs.
std::string needed_html(const ReportModel& m, const PageIndex& pg) {
  std::string h;
  const auto by_ends = m.pairs_by_ends();
  h += "<h3>Which set each pair needs</h3>\n<p class=\"help\">Each cell: the first set that covers the pair and the "
       "primitives its plan uses; <span class=\"cell-key noplan\">none</span> no set covers it; <span "
       "class=\"cell-key budget\">unknown</span> no set covers it and a set's planning budget ran out on it (or its search stopped before it accepted a "
       "plan). Click "
       "to open the pair on the map.</p>\n";
  h += sweep_select(m, "catalog-sweep");
  for (std::size_t k = 0; k < m.points.size(); ++k) {
    h += fmt::format("<div class=\"sweep-block needed-block\" data-sweep=\"{}\"{}>\n", k, k == 0 ? "" : " hidden");
    {
      const auto& name = pg.env;
      const auto [starts, goals] = m.ends(name);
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
            const auto& t = m.tasks[ti];
            reachable = reachable || t.p.reachable();
            unknown = unknown || t.p.coverage_unknown();
            title += fmt::format("{}: {} of {} reached{}\n", t.p.key.primitive_set, t.p.successes, t.p.repetitions,
                                 t.p.planned() ? " – " + t.p.words : " – " + t.p.plan_status);
            if (first < 0 && t.p.reachable() && t.p.successful()) first = ti;
          }
          if (first >= 0) {
            const auto& t = m.tasks[first];
            std::set<std::string> prims;
            for (const auto& c : t.commands) prims.insert(c.primitive);
            h += fmt::format("<td class=\"cell needed-cell\" style=\"background:{}\" data-task=\"{}\" title=\"{}\" "
                             "tabindex=\"0\">{}<small>{}</small></td>",
                             m.set_colour(t.p.key.primitive_set), pg.task_local.at(first), html_escape(title),
                             html_escape(t.p.key.primitive_set), html_escape(fmt::format("{}", fmt::join(prims, ", "))));
          } else {
            // Not covered by any set; "unknown" when a set's budget ran out on it or its search was cut (it might have a plan).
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
  return h;
}

std::string catalog_html(const ReportModel& m) {
  std::string h = "<section id=\"catalog\">\n<h2>The catalog question: which primitives, through which landmarks?</h2>\n";
  h += "<p class=\"help\">Sets are ordered by size (fewest primitives first). A pair <b>needs</b> the first set that "
       "covers it (its plan succeeded in more than half of the executions). The bars count the pairs of each "
       "environment by the first set that covers them.</p>\n";
  h += "<div class=\"chart-row\"><div class=\"chart\" id=\"chart-needed\"></div><div class=\"chart\" "
       "id=\"chart-primitives\"></div></div>\n";
  const auto by_ends = m.pairs_by_ends();
  const auto worse = worse_pairs(m);
  h += fmt::format("<p class=\"{}\" id=\"worse-count\"><b>{}</b> pair{} covered by a primitive set and not by a larger "
                   "set that contains it{}.</p>\n",
                   worse.empty() ? "help" : "warning", worse.size(), worse.size() == 1 ? " is" : "s are",
                   worse.empty() ? "" : " (listed below; each environment's page highlights them in its table of pairs by set)");
  if (!worse.empty()) {
    h += "<table class=\"data sortable\" id=\"worse-pairs\"><thead><tr><th>environment</th><th>pair</th><th>covered by</th>"
         "<th>not by the larger</th></tr></thead><tbody>\n";
    for (const auto& w : worse) {
      const auto& t = m.tasks[w.small];
      const auto& u = m.tasks[w.large];
      h += fmt::format("<tr><td><a href=\"{}#pairs\">{}</a></td><td>{} → {}{}</td><td>{} ({}/{})</td><td>{} ({}/{})</td></tr>\n",
                       html_escape(m.env_files.at(t.p.key.environment)), html_escape(t.p.key.environment),
                       html_escape(t.p.key.start), html_escape(t.p.key.goal),
                       m.swept() ? " [" + html_escape(m.points[t.sweep].label) + "]" : "", html_escape(t.p.key.primitive_set),
                       t.p.successes, t.p.repetitions, html_escape(u.p.key.primitive_set), u.p.successes,
                       u.p.repetitions);
    }
    h += "</tbody></table>\n";
  }
  // Landmarks.
  h += "<h3>Landmarks used most</h3>\n<p class=\"help\">How many found plans issue a command through each landmark "
       "(top 20), by primitive set.</p>\n<div class=\"chart\" id=\"chart-landmarks\"></div>\n";
  h += "<h3>Landmarks without which pairs fail</h3>\n<p class=\"help\">A pair depends on a landmark when every plan "
       "found for it (over all primitive sets) issues a command through that landmark: take the landmark away and "
       "the planner has no known alternative. (The planner returns one plan per set, so this is an upper bound on "
       "how indispensable a landmark is.)</p>\n";
  h += landmark_dependence_html(m, by_ends);
  h += "</section>\n";
  return h;
}

std::string landmark_dependence_html(const ReportModel& m, const std::map<PairKey, std::vector<int>>& by_ends) {
  struct Dep {
    int pairs = 0, covered = 0;
    std::vector<std::string> which;
  };
  std::map<std::pair<std::string, std::string>, Dep> deps;
  for (const auto& [key, ids] : by_ends) {
    std::optional<std::set<std::string>> common;
    bool covered = false;
    for (int ti : ids) {
      const auto& t = m.tasks[ti];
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
      if (m.swept()) w += " [" + m.points[std::get<1>(key)].label + "]";
      d.which.push_back(w);
    }
  }
  if (deps.empty()) return "<p>No pair depends on a single landmark (or no plan was found).</p>\n";
  std::vector<std::pair<std::pair<std::string, std::string>, Dep>> rows(deps.begin(), deps.end());
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second.pairs > b.second.pairs; });
  std::string h = "<p class=\"help\">Filter: <input type=\"search\" class=\"table-filter\" data-table=\"landmark-dependence\" "
                  "placeholder=\"environment, landmark, pair\">; click a header to sort.</p>\n"
                  "<table class=\"data sortable\" id=\"landmark-dependence\"><thead><tr><th>environment</th><th>landmark</th>"
                  "<th>pairs depending on it</th><th>of them covered</th><th>pairs (start → goal)</th></tr></thead>\n<tbody>\n";
  for (const auto& [k, d] : rows) {
    const std::string label = m.landmark_label(k.first, k.second);
    h += fmt::format("<tr><td>{}</td><td>{}{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"pairs\">{}</td></tr>\n",
                     html_escape(k.first), html_escape(label),
                     label == k.second ? "" : fmt::format(" <small>({})</small>", html_escape(k.second)), d.pairs,
                     d.covered, html_escape(d.which.size() > 30 ? fmt::format("{}; … and {} more", fmt::join(d.which.begin(), d.which.begin() + 30, "; "),
                                                                     d.which.size() - 30)
                                                       : fmt::format("{}", fmt::join(d.which, "; "))));
  }
  h += "</tbody></table>\n";
  return h;
}

namespace {

// Failure classes in table order: a run that failed, then a pair that never executed.
const std::vector<std::string>& failure_classes() {
  static const std::vector<std::string> c = {"collision", "target_lost", "missed_goal", "stuck", "timeout",
                                             "no_plan", "budget_exhausted", "no_visible_landmark", "unreachable",
                                             "error", "crashed"};
  return c;
}
bool executed_class(const std::string& c) {
  return c == "collision" || c == "target_lost" || c == "missed_goal" || c == "stuck" || c == "timeout";
}

// A reason's text with its numbers taken out, so that "(59 states expanded)"
// and "(68 states expanded)" are one reason.
std::string reason_key(const std::string& d) {
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(d[i]))) {
      while (i + 1 < d.size() && (std::isdigit(static_cast<unsigned char>(d[i + 1])) || d[i + 1] == '.' || d[i + 1] == '-'))
        ++i;
      out += '#';
    } else {
      out += d[i];
    }
  }
  return out;
}

struct ClassAcc {
  std::map<std::string, std::int64_t> runs;           // per set
  std::map<std::string, std::set<int>> pairs;         // per set: tasks
  std::map<std::string, std::pair<std::int64_t, std::set<int>>> by_env;  // runs, tasks
  struct Reason {
    std::string example;
    std::int64_t n = 0;
    std::vector<std::pair<int, int>> runs;  // (task, rep; -1: the pair never ran)
  };
  std::map<std::string, Reason> reasons;
};

std::map<std::string, ClassAcc> failure_table(const ReportModel& m, const PageIndex* pg) {
  std::map<std::string, ClassAcc> out;
  for (const auto& c : failure_classes()) out[c];
  auto add = [&](const std::string& cls, int ti, int rep, const std::string& detail, bool run) {
    auto& a = out[cls];
    const auto& t = m.tasks[ti];
    if (run) ++a.runs[t.p.key.primitive_set];
    a.pairs[t.p.key.primitive_set].insert(ti);
    auto& e = a.by_env[t.p.key.environment];
    if (run) ++e.first;
    e.second.insert(ti);
    auto& r = a.reasons[reason_key(detail)];
    if (r.example.empty()) r.example = detail;
    ++r.n;
    if (r.runs.size() < 40) r.runs.emplace_back(ti, rep);
  };
  for (std::size_t i = 0; i < m.tasks.size(); ++i) {
    const auto& t = m.tasks[i];
    if (pg && t.p.key.environment != pg->env) continue;
    const int ti = static_cast<int>(i);
    if (t.p.task_status != "done") {
      add(t.p.task_status, ti, -1, t.p.error, false);
    } else if (!t.p.planned()) {
      add(t.p.plan_status, ti, -1, t.p.plan_detail, false);
    } else {
      for (const auto& r : t.runs)
        if (!r.success) add(r.outcome, ti, r.rep, r.detail, r.executed);
    }
  }
  return out;
}

}  // namespace

// Long (about 90 lines): the reason table, one row per class, details inside.
std::string failures_html(const ReportModel& m, const PageIndex* pg) {
  std::string h = "<section id=\"failures\">\n<h2>Failures by reason</h2>\n";
  h += "<p class=\"help\">Every failure by its class: the outcome of a run that failed (<code>collision</code>, "
       "<code>target_lost</code>, <code>missed_goal</code>, <code>stuck</code>, <code>timeout</code>) or why a pair "
       "never executed (<code>no_plan</code>: proved, no command sequence within the bounds; "
       "<code>budget_exhausted</code>: unknown, the planning budget ran out; <code>no_visible_landmark</code>; "
       "<code>unreachable</code>: no collision-free path for the robot; <code>error</code>, <code>crashed</code>: the "
       "task failed). Each cell: failed runs · pairs. Pairs that never executed have no runs. Click a class for the "
       "individual reasons";
  h += pg ? " and the runs (each opens in the drill-down)." : " and the environments.";
  if (m.swept()) h += " Over all sweep points.";
  h += "</p>\n";
  if (!pg) h += "<div class=\"chart\" id=\"chart-failures\"></div>\n";
  const auto table = failure_table(m, pg);
  std::vector<std::string> order = failure_classes();
  for (const auto& [c, a] : table)
    if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
  h += "<table class=\"data failures\" id=\"failure-table\"><thead><tr><th>reason</th><th>kind</th>";
  for (const auto& s : m.sets)
    h += fmt::format("<th><span class=\"swatch\" style=\"background:{}\"></span>{}</th>", m.set_colour(s), html_escape(s));
  h += "<th>all sets</th>";
  if (!pg) h += "<th>environments</th>";
  h += "</tr></thead><tbody>\n";
  const auto local_task = [&](int ti) { return pg ? pg->task_local.at(ti) : ti; };
  for (const auto& c : order) {
    const auto& a = table.at(c);
    std::int64_t runs = 0;
    std::set<int> pairs;
    for (const auto& [s, n] : a.runs) runs += n;
    for (const auto& [s, p] : a.pairs) pairs.insert(p.begin(), p.end());
    const bool ran = executed_class(c);
    h += fmt::format("<tr class=\"{}\" data-class=\"{}\"><td><code>{}</code></td><td>{}</td>", pairs.empty() ? "zero" : "",
                     html_escape(c), html_escape(c), ran ? "run failed" : "never executed");
    auto cell = [&](std::int64_t r, std::size_t p) {
      return ran ? fmt::format("<td class=\"n\">{} · {}</td>", r, p) : fmt::format("<td class=\"n\">– · {}</td>", p);
    };
    for (const auto& s : m.sets) {
      auto r = a.runs.find(s);
      auto p = a.pairs.find(s);
      h += cell(r == a.runs.end() ? 0 : r->second, p == a.pairs.end() ? 0 : p->second.size());
    }
    h += cell(runs, pairs.size());
    if (!pg) h += fmt::format("<td class=\"n\">{}</td>", a.by_env.size());
    h += "</tr>\n";
    if (pairs.empty()) continue;
    // Details: the individual reasons (numbers taken out), most frequent first.
    std::vector<const std::pair<const std::string, ClassAcc::Reason>*> reasons;
    for (const auto& r : a.reasons) reasons.push_back(&r);
    std::stable_sort(reasons.begin(), reasons.end(), [](auto* x, auto* y) { return x->second.n > y->second.n; });
    h += fmt::format("<tr class=\"details-row\"><td colspan=\"{}\"><details><summary>{} distinct reason{}{}</summary><ul>",
                     m.sets.size() + 3 + (pg ? 0 : 1), reasons.size(), reasons.size() == 1 ? "" : "s",
                     pg ? "" : fmt::format(" in {} environment{}", a.by_env.size(), a.by_env.size() == 1 ? "" : "s"));
    std::size_t shown = 0;
    for (const auto* r : reasons) {
      if (++shown > 25) {
        h += fmt::format("<li>… and {} more</li>", reasons.size() - 25);
        break;
      }
      h += fmt::format("<li><b>{}×</b> {}", r->second.n, html_escape(r->second.example.empty() ? "(no detail)" : r->second.example));
      if (pg) {
        h += " <span class=\"runs\">";
        for (const auto& [ti, rep] : r->second.runs) {
          const auto& t = m.tasks[ti];
          const std::string what = fmt::format("{} → {} · {}{}", t.p.key.start, t.p.key.goal, t.p.key.primitive_set,
                                               rep >= 0 ? fmt::format(" · rep {}", rep) : "");
          h += fmt::format("<a href=\"#run={}.{}\" class=\"run-link\">{}</a> ", local_task(ti), std::max(rep, 0),
                           html_escape(what));
        }
        h += "</span>";
      }
      h += "</li>";
    }
    h += "</ul>";
    if (!pg) {
      h += "<p>By environment (runs · pairs): ";
      std::vector<std::pair<std::string, std::pair<std::int64_t, std::size_t>>> envs;
      for (const auto& [e, v] : a.by_env) envs.push_back({e, {v.first, v.second.size()}});
      std::stable_sort(envs.begin(), envs.end(), [](const auto& x, const auto& y) { return x.second.second > y.second.second; });
      std::size_t k = 0;
      for (const auto& [e, v] : envs) {
        if (++k > 60) {
          h += fmt::format("… and {} more", envs.size() - 60);
          break;
        }
        h += fmt::format("<a href=\"{}#failures\">{}</a> {} · {}; ", html_escape(m.env_files.at(e)), html_escape(e),
                         ran ? std::to_string(v.first) : "–", v.second);
      }
      h += "</p>";
    }
    h += "</details></td></tr>\n";
  }
  h += "</tbody></table>\n</section>\n";
  return h;
}

std::string distributions_html(const ReportModel&) {
  return "<section id=\"distributions\">\n<h2>Distributions by primitive set</h2>\n<p class=\"help\">As Planner Arena "
         "shows a benchmark: per primitive set the distribution of one measure (choose it, and an environment or all "
         "pooled). Boxes: quartiles; line: median; whiskers: minimum and maximum; dot: mean; over executed runs "
         "(SPL, SoftSPL, path length over the reference, simulated time, minimum clearance, distance to the goal at "
         "the end) or over planned pairs (planning time, expansions). Units are in the measure's name.</p>\n"
         "<div class=\"chart\" id=\"chart-distributions\"></div>\n</section>\n";
}

std::string costs_html(const ReportModel&) {
  std::string h = "<section id=\"costs\">\n<h2>Planning cost</h2>\n";
  h += "<p class=\"help\">What planning one start-goal pair cost, by primitive set: nodes expanded by the search, "
       "noisy validation rollouts of candidate plans, control steps simulated while planning (search and "
       "validation), and planning wall time. Boxes: quartiles; whiskers: minimum and maximum over the pairs "
       "(unreachable pairs and failed tasks left out; the axis is logarithmic above 1). Wall time depends on the "
       "machine and its load.</p>\n<div class=\"chart\" id=\"chart-costs\"></div>\n</section>\n";
  return h;
}

// One row per pair: every set's k/n and plan; a pair that a larger set does worse on is marked.
std::string pairs_html(const ReportModel& m, const PageIndex& pg) {
  std::string h = "<section id=\"pairs\">\n<h2>Pairs by primitive set</h2>\n";
  const auto worse = worse_pairs(m);
  std::set<PairKey> flagged;
  for (const auto& w : worse) {
    const auto& t = m.tasks[w.small];
    if (t.p.key.environment == pg.env) flagged.insert({t.p.key.environment, t.sweep, t.p.key.start, t.p.key.goal});
  }
  h += fmt::format("<p class=\"help\">One row per pair: each set's successful runs / runs and its plan (hover for the "
                   "plan in words). <span class=\"cell-key worse\">marked</span> rows: a set covers the pair and a "
                   "larger set containing it does not ({} here). Filter: <input type=\"search\" class=\"table-filter\" "
                   "data-table=\"pair-table\" placeholder=\"start, goal, plan\"> <label><input type=\"checkbox\" "
                   "class=\"only-worse\" data-table=\"pair-table\"> only marked rows</label>. Click a header to sort.</p>\n",
                   flagged.size());
  h += "<table class=\"data sortable pairs\" id=\"pair-table\"><thead><tr><th>start → goal</th>";
  if (m.swept()) h += "<th>sweep point</th>";
  for (const auto& s : m.sets)
    h += fmt::format("<th><span class=\"swatch\" style=\"background:{}\"></span>{}</th>", m.set_colour(s), html_escape(s));
  h += "</tr></thead><tbody>\n";
  for (const auto& [key, ids] : m.pairs_by_ends()) {
    if (std::get<0>(key) != pg.env) continue;
    const bool bad = flagged.count(key) > 0;
    h += fmt::format("<tr{}><td>{} → {}</td>", bad ? " class=\"worse\"" : "", html_escape(std::get<2>(key)),
                     html_escape(std::get<3>(key)));
    if (m.swept()) h += fmt::format("<td>{}</td>", html_escape(m.points[std::get<1>(key)].label));
    std::map<std::string, int> by_set;
    for (int ti : ids) by_set[m.tasks[ti].p.key.primitive_set] = ti;
    for (const auto& s : m.sets) {
      auto it = by_set.find(s);
      if (it == by_set.end()) {
        h += "<td></td>";
        continue;
      }
      const auto& t = m.tasks[it->second];
      std::string text = t.p.planned() ? fmt::format("{}/{}", t.p.successes, t.p.repetitions) : t.p.plan_status;
      const double rate = t.p.repetitions ? double(t.p.successes) / t.p.repetitions : 0.0;
      h += fmt::format("<td class=\"n pair-cell{}\" data-sort=\"{:.4f}\" data-task=\"{}\" title=\"{}\"><b>{}</b> <small>{}</small></td>",
                       t.p.covered() ? " covered" : "", t.p.planned() ? rate : -1.0, pg.task_local.at(it->second),
                       html_escape(cell_title(t)), html_escape(text), html_escape(t.p.commands));
    }
    h += "</tr>\n";
  }
  h += "</tbody></table>\n";
  h += needed_html(m, pg);
  h += "</section>\n";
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
std::vector<Paired> paired_rows(const ReportModel& m) {
  std::vector<Paired> out;
  const auto idx = m.task_index();
  for (const auto& env : m.env_order)
    for (std::size_t i = 0; i < m.sets.size(); ++i)
      for (std::size_t j = i + 1; j < m.sets.size(); ++j) {
        Paired r{env, m.sets[i], m.sets[j]};
        for (const auto& [key, ti] : idx) {
          const auto& [e, sweep, start, goal, set] = key;
          if (e != env || set != m.sets[i]) continue;
          auto other = idx.find({env, sweep, start, goal, m.sets[j]});
          if (other == idx.end()) continue;
          std::map<int, bool> a;
          for (const auto& ep : m.tasks[ti].runs) a[ep.rep] = ep.success;
          for (const auto& ep : m.tasks[other->second].runs) {
            auto it = a.find(ep.rep);
            if (it == a.end()) continue;
            const bool sa = it->second, sb = ep.success;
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

std::string paired_html(const ReportModel& m) {
  std::string h = "<section id=\"paired\">\n<h2>Paired set comparison</h2>\n";
  h += "<p class=\"help\">For each environment and each two primitive sets: the executions of the same start-goal "
       "pair, sweep point and repetition under both sets (identical noise, so the sets are compared on the same "
       "runs). Only the discordant executions – one set reached the goal, the other did not – tell the sets apart; "
       "p is the exact two-sided McNemar test on them (binomial, 1/2). A pair without a plan counts as a failure "
       "of its set.</p>\n";
  const auto rows = paired_rows(m);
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
        html_escape(r.env), m.set_colour(r.a), html_escape(r.a), m.set_colour(r.b), html_escape(r.b), r.n, r.both,
        r.a_only, r.b_only, r.neither, r.a_only + r.b_only ? fmt::format("{:.3g}", r.p) : "–");
  h += "</tbody></table>\n</section>\n";
  return h;
}

std::string params_html(const ReportModel& m) {
  if (!m.swept()) return "";
  std::string h = "<section id=\"params\">\n<h2>Parameter study</h2>\n";
  if (m.variants)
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

std::string drilldown_html(const ReportModel& m, const PageIndex& pg) {
  std::string h = "<section id=\"drilldown\">\n<h2>Episode drill-down</h2>\n";
  h += "<p class=\"help\">Every run of this environment: choose by primitive set, pair and outcome, then the run. Each "
       "shows the <code>deixis episode</code> command that replays it. Runs stored with a trace (<code>traces:</code> "
       "in the experiment) show the path on the map (white dots: where each command began; a cross: where a failed "
       "run ended) and, as in Crisman 1993 Figures 4 and 5, the two camera pans (relative to the head), the head pan "
       "(relative to the base) and the speed against time, command starts as grey rules and the failure as a "
       "vermillion one. Traces are thinned for display";
  if (m.traces_skipped) h += fmt::format("; {} stored traces are not embedded (at most {} per page)", m.traces_skipped, m.opt.max_traces);
  h += "; the full trace: the <code>deixis trace</code> command shown with each run.</p>\n";
  h += "<div class=\"drill-filters\"><label>primitive set <select id=\"drill-set\"><option value=\"\">all</option>";
  for (const auto& s : m.sets) h += fmt::format("<option>{}</option>", html_escape(s));
  h += "</select></label> <label>pair <select id=\"drill-pair\"><option value=\"\">all</option>";
  std::set<std::pair<std::string, std::string>> seen;
  for (int ti : pg.tasks) {
    const auto& k = m.tasks[ti].p.key;
    if (seen.insert({k.start, k.goal}).second)
      h += fmt::format("<option value=\"{}\">{} → {}</option>", html_escape(k.start + "\x1f" + k.goal), html_escape(k.start),
                       html_escape(k.goal));
  }
  h += "</select></label> <label>outcome <select id=\"drill-outcome\"><option value=\"\">all</option><option "
       "value=\"failed\">any failure</option>";
  std::set<std::string> outcomes;
  for (int ti : pg.tasks)
    for (const auto& r : m.tasks[ti].runs)
      if (r.executed) outcomes.insert(r.outcome);
  for (const auto& o : outcomes) h += fmt::format("<option>{}</option>", html_escape(o));
  h += "</select></label> <label><input type=\"checkbox\" id=\"drill-traced\"> only runs with a trace</label>"
       "<br><label>run <select id=\"trace-select\"></select></label> <span id=\"drill-count\"></span></div>\n";
  h += "<div class=\"drill\"><div class=\"map-box\" id=\"drill-map\"></div><div>"
       "<div id=\"drill-facts\"></div><div class=\"chart\" id=\"chart-cameras\"></div><div class=\"chart\" "
       "id=\"chart-head\"></div><div class=\"chart\" id=\"chart-speed\"></div></div></div>\n</section>\n";
  return h;
}

}  // namespace deixis::report
