#include "report/report_sections.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "geometry/polygon.hpp"
#include "render/svg_map.hpp"
#include "report/html_escape.hpp"
#include "report/stats.hpp"

namespace deixis::report {

namespace {

// Coverage as "40%" or, while unknown pairs make it a range, "40–60%".
std::string coverage_range(const CoverageRow& r) { return coverage_text(r, 0, "–"); }

}  // namespace

std::string pivot_html(const ReportModel& m);
std::string landmark_dependence_html(const ReportModel& m, const std::map<PairKey, std::vector<int>>& by_ends);

std::string header_html(const ReportModel& m) {
  std::string h = "<header>\n<nav><a href=\"#summary\">Summary</a><a href=\"#environments\">Environments</a>"
                  "<a href=\"#catalog\">Catalog question</a><a href=\"#failures\">Failures</a>"
                  "<a href=\"#costs\">Planning cost</a><a href=\"#paired\">Set comparison</a>";
  if (m.swept()) h += "<a href=\"#params\">Parameter study</a>";
  h += "<a href=\"#drilldown\">Episode drill-down</a></nav>\n";
  const std::string& description = m.info.description;
  h += fmt::format("<h1>Experiment <span class=\"name\">{}</span></h1>\n", html_escape(m.meta.name));
  if (!description.empty()) h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(description));
  h += "</header>\n";
  return h;
}

// Long (about 90 lines): one HTML section, written in page order.
std::string summary_html(const ReportModel& m) {
  std::string h = "<section id=\"summary\">\n<h2>Summary</h2>\n<dl class=\"facts\">\n";
  auto fact = [&h](const std::string& k, const std::string& v) {
    h += fmt::format("<div><dt>{}</dt><dd>{}</dd></div>\n", html_escape(k), html_escape(v));
  };
  std::int64_t successes = 0, episodes = 0;
  for (const auto& r : m.coverage) {
    successes += r.successes;
    episodes += r.episodes;
  }
  fact("environments", std::to_string(m.env_order.size()));
  fact("primitive sets", fmt::format("{}", fmt::join(m.sets, ", ")));
  fact("tasks (start-goal pairs x sets x sweep points)", std::to_string(m.summary.tasks));
  fact("episodes", std::to_string(m.summary.episodes));
  fact("success rate (all episodes)", episodes ? fmt::format("{} ({} 95% CI)", pct(double(successes) / episodes),
                                                             pct_interval(wilson(successes, episodes)))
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
       "proved impossible) it is a range: low counts them as failures, high as successes. <b>Success</b>: the share "
       "of executions of the found plans that reached the goal, with a 95% interval that resamples pairs (the runs "
       "of one plan are one cluster, not independent trials). <b>Success rate</b> (all executions, failures of "
       "pairs without a plan included) and coverage intervals are 95% Wilson. <b>SPL</b>: success weighted by path "
       "length (1 = the geometric shortest path).</p>\n";
  h += "<div class=\"chart\" id=\"chart-summary\"></div>\n<p class=\"help\">Dots: the measured rate; lines: its 95% "
       "interval (Wilson over pairs for existence and coverage, over executions for the success rate, a bootstrap "
       "over pairs for the success of found plans); the pale band on coverage reaches its high end (unknown pairs "
       "counted as successes). Narrow lines need many pairs.</p>\n";
  h += pivot_html(m);
  h += "<details><summary>All numbers (one row per environment, primitive set";
  if (m.swept()) h += " and sweep point";
  h += "; as coverage.csv)</summary>\n";
  h += "<table class=\"data\"><thead><tr><th>environment</th><th>primitive set</th>";
  if (m.swept()) h += "<th>sweep point</th>";
  h += "<th>pairs</th><th>reachable</th><th>found</th><th>no plan (proved)</th><th>budget exhausted (unknown)</th>"
       "<th>unreachable</th><th>no visible landmark</th><th>covered</th><th>existence</th><th>coverage</th>"
       "<th>success of found plans</th><th>episodes</th><th>success rate</th><th>mean SPL</th></tr></thead>\n<tbody>\n";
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

std::string outcome_text(const TaskData& t) {
  std::string out;
  for (const auto& [o, n] : t.p.outcomes) out += (out.empty() ? "" : ", ") + fmt::format("{} x{}", o, n);
  return out;
}

std::string cell_title(const TaskData& t) {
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

double map_width(const ReportModel& m, const world::Environment& env) {
  const geo::Box b = geo::bounding_box(env.boundary);
  const double max_h = 520;
  const double aspect = b.width() / std::max(b.height(), 1e-3);
  const double w = (max_h - 48) * aspect + 48;
  // Wide buildings (corridors) get up to 1.6 x the width; the matrices then flow below.
  return std::clamp(w, 280.0, aspect > 1.6 ? 1.6 * m.opt.map_width_px : m.opt.map_width_px);
}

std::string map_svg(const ReportModel& m, const std::string& name) {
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
  mo.labels = env.landmarks.size() <= 40;
  mo.fit_labels = true;
  std::string svg = render::svg_map(env, mo);
  std::vector<render::SvgPath> paths;
  for (std::size_t i = 0; i < m.traces.size(); ++i) {
    const auto& tr = m.traces[i];
    const auto& task = m.tasks[tr.task];
    if (task.p.key.environment != name) continue;
    render::SvgPath p;
    p.color = m.set_colour(task.p.key.primitive_set);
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
          for (const auto& l : c.landmarks) labels.push_back(m.landmark_label(name, l));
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

std::string sweep_select(const ReportModel& m, const std::string& cls) {
  if (!m.swept()) return "";
  std::string h = fmt::format("<label class=\"sweep-select\">sweep point <select class=\"{}\">", cls);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    h += fmt::format("<option value=\"{}\">{}</option>", i, html_escape(m.points[i].label));
  h += "</select></label>\n";
  return h;
}

std::string environments_html(const ReportModel& m) {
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
  for (const auto& s : m.sets)
    h += fmt::format("<span class=\"swatch\" style=\"background:{}\"></span>{} ", m.set_colour(s), html_escape(s));
  h += "</p>\n";
  const auto idx = m.task_index();
  for (std::size_t e = 0; e < m.env_order.size(); ++e) {
    const auto& name = m.env_order[e];
    auto it = m.envs.find(name);
    h += fmt::format("<article class=\"env\" id=\"env-{}\" data-env=\"{}\">\n<h3>{}</h3>\n", e, html_escape(name),
                     html_escape(name));
    if (it != m.envs.end() && it->second.env && !it->second.env->description.empty())
      h += fmt::format("<p class=\"description\">{}</p>\n", html_escape(it->second.env->description));
    h += "<div class=\"env-body\">\n<div class=\"map-box\">\n" + map_svg(m, name) + "</div>\n<div class=\"matrices\">\n";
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

std::string catalog_html(const ReportModel& m) {
  std::string h = "<section id=\"catalog\">\n<h2>The catalog question: which primitives, through which landmarks?</h2>\n";
  h += "<p class=\"help\">Sets are ordered by size (fewest primitives first). A pair <b>needs</b> the first set that "
       "covers it (its plan succeeded in more than half of the executions). The bars count the pairs of each "
       "environment by the first set that covers them.</p>\n";
  h += "<div class=\"chart-row\"><div class=\"chart\" id=\"chart-needed\"></div><div class=\"chart\" "
       "id=\"chart-primitives\"></div></div>\n";
  // Needed-set matrices.
  const auto by_ends = m.pairs_by_ends();
  h += "<h3>Which set each pair needs</h3>\n<p class=\"help\">Each cell: the first set that covers the pair and the "
       "primitives its plan uses; <span class=\"cell-key noplan\">none</span> no set covers it; <span "
       "class=\"cell-key budget\">unknown</span> no set covers it and a set's planning budget ran out on it. Click "
       "to open the pair "
       "in its environment.</p>\n";
  h += sweep_select(m, "catalog-sweep");
  for (std::size_t k = 0; k < m.points.size(); ++k) {
    h += fmt::format("<div class=\"sweep-block needed-block\" data-sweep=\"{}\"{}>\n", k, k == 0 ? "" : " hidden");
    for (std::size_t e = 0; e < m.env_order.size(); ++e) {
      const auto& name = m.env_order[e];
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
            unknown = unknown || t.p.budget_exhausted();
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
                             m.set_colour(t.p.key.primitive_set), first, html_escape(title),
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
  std::string h = "<table class=\"data\" id=\"landmark-dependence\"><thead><tr><th>environment</th><th>landmark</th>"
                  "<th>pairs depending on it</th><th>of them covered</th><th>pairs (start → goal)</th></tr></thead>\n<tbody>\n";
  for (const auto& [k, d] : rows) {
    const std::string label = m.landmark_label(k.first, k.second);
    h += fmt::format("<tr><td>{}</td><td>{}{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"pairs\">{}</td></tr>\n",
                     html_escape(k.first), html_escape(label),
                     label == k.second ? "" : fmt::format(" <small>({})</small>", html_escape(k.second)), d.pairs,
                     d.covered, html_escape(fmt::format("{}", fmt::join(d.which, "; "))));
  }
  h += "</tbody></table>\n";
  return h;
}

std::string failures_html(const ReportModel& m) {
  std::string h = "<section id=\"failures\">\n<h2>Failures by reason</h2>\n";
  h += "<p class=\"help\">Executions by outcome per environment and primitive set";
  if (m.swept()) h += ", over all sweep points";
  h += ". <code>unreachable</code>: no collision-free path exists for the robot; <code>no_plan</code> / "
       "<code>no_visible_landmark</code>: the operator model has no command sequence (proved within the bounds); "
       "<code>budget_exhausted</code>: unknown, the planning budget ran out first; <code>collision</code>, "
       "<code>target_lost</code>, <code>stuck</code>, <code>timeout</code>, <code>missed_goal</code>: the plan "
       "failed under noise.</p>\n<div class=\"chart\" id=\"chart-failures\"></div>\n";
  // Most frequent reasons in words.
  std::map<std::tuple<std::string, std::string, std::string>, int> reasons;
  for (const auto& t : m.tasks)
    for (const auto& e : t.runs)
      if (!e.success) {
        std::string d = e.detail;
        if (d.size() > 160) d = d.substr(0, 157) + "...";
        ++reasons[{t.p.key.environment, e.outcome, d}];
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

std::string costs_html(const ReportModel&) {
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

std::string drilldown_html(const ReportModel& m) {
  std::string h = "<section id=\"drilldown\">\n<h2>Episode drill-down</h2>\n";
  if (m.traces.empty()) {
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
  for (std::size_t i = 0; i < m.traces.size(); ++i) {
    const auto& tr = m.traces[i];
    const auto& t = m.tasks[tr.task];
    if (t.p.key.environment != group) {
      if (!group.empty()) h += "</optgroup>";
      group = t.p.key.environment;
      h += fmt::format("<optgroup label=\"{}\">", html_escape(group));
    }
    std::string label = fmt::format("{} · {} → {} · {}", t.p.key.environment, t.p.key.start, t.p.key.goal,
                                    t.p.key.primitive_set);
    if (m.swept()) label += " · " + m.points[t.sweep].label;
    std::string outcome;
    if (const auto* e = m.run(tr)) outcome = e->outcome;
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
}  // namespace deixis::report
