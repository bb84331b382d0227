#include "report_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "deixis/format/commands_json.hpp"
#include "deixis/load/environment_file.hpp"
#include "run_measures.hpp"

namespace deixis::report {

namespace {

using json = nlohmann::json;

// Colour-blind-safe categorical colours (Okabe & Ito 2008; then Tol's muted
// scheme), one per primitive set on maps and charts. Vermillion (#d55e00) is
// kept out: it marks failure points only.
constexpr const char* kPalette[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9",
                                    "#332288", "#999933", "#882255", "#44aa99", "#000000"};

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

double finite_or_nan(double v) { return std::isfinite(v) ? v : kNaN; }

RunData run_data(const store::EpisodeRow& e, const TaskData& d, const world::Environment* env) {
  RunData r;
  r.rep = e.repetition;
  r.seed = e.seed;
  r.success = e.success;
  r.outcome = e.outcome;
  r.detail = e.detail;
  const RunMeasures rm = run_measures(e, d.p.key, d.p.reference_length_m, env);
  r.executed = rm.executed && d.p.planned() && d.p.task_status == "done";
  r.commands_issued = e.commands_issued;
  r.commands_completed = e.commands_completed;
  const double l = e.reference_length_m >= 0 ? e.reference_length_m : d.p.reference_length_m;
  r.ref_m = l >= 0 ? l : kNaN;
  r.spl = rm.spl;
  r.soft_spl = rm.soft_spl;
  if (!r.executed) return r;  // no path, time or clearance: nothing ran
  r.goal_distance_m = rm.goal_distance_m;
  r.path_m = finite_or_nan(e.path_length_m);
  r.time_s = finite_or_nan(e.sim_time_s);
  r.clearance_m = finite_or_nan(e.min_clearance_m);
  r.final_x = e.final_x;
  r.final_y = e.final_y;
  return r;
}

}  // namespace

double round_to(double v, double step) {
  // Dividing by the integer 1/step keeps the shortest decimal text ("0.696").
  const double inv = std::round(1.0 / step);
  return std::isfinite(v) ? std::round(v * inv) / inv : v;
}
json num_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string rate_colour(double r) {
  // Viridis (dark purple 0 through teal to yellow 1): ordered in lightness,
  // readable with any colour vision; cell text is dark with a light halo.
  struct C {
    double r, g, b;
  };
  static const C stops[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  r = std::clamp(std::isfinite(r) ? r : 0.0, 0.0, 1.0);
  const double x = r * 4;
  const int i = std::min(3, static_cast<int>(x));
  const double t = x - i;
  auto mix = [t](double a, double b) { return static_cast<int>(std::lround(a + (b - a) * t)); };
  const C a = stops[i], b = stops[i + 1];
  return fmt::format("#{:02x}{:02x}{:02x}", mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

std::string pct(double v) { return percent(v, 0, "–"); }
std::string pct_interval(const Interval& i) { return std::isfinite(i.lo) ? percent_range(i.lo, i.hi, 0, "–") : ""; }

ExperimentInfo experiment_info(const std::string& config_json) {
  ExperimentInfo info;
  json c;
  try {
    c = json::parse(config_json);
  } catch (const json::exception&) {
    return info;
  }
  if (!c.is_object()) return info;
  if (auto it = c.find("description"); it != c.end() && it->is_string()) info.description = *it;
  if (auto it = c.find("repetitions"); it != c.end() && it->is_number_integer()) info.repetitions = it->get<int>();
  if (auto it = c.find("robot"); it != c.end() && it->is_object()) {
    if (auto n = it->find("name"); n != it->end() && n->is_string()) info.robot = *n;
    if (auto p = it->find("params"); p != it->end() && p->is_object())
      if (auto r = p->find("radius"); r != p->end() && r->is_number()) info.robot_radius_m = r->get<double>();
  }
  if (auto it = c.find("params"); it != c.end() && it->is_object())
    for (auto p = it->begin(); p != it->end(); ++p) info.params.emplace_back(p.key(), value_text(p.value()));
  if (auto it = c.find("variants"); it != c.end() && it->is_array())
    for (const auto& v : *it) info.variants.push_back(v);
  if (auto it = c.find("primitive_sets"); it != c.end() && it->is_object())
    for (auto s = it->begin(); s != it->end(); ++s) {
      auto& prims = info.set_primitives[s.key()];
      if (s.value().is_array())
        for (const auto& p : s.value())
          if (p.is_string()) prims.push_back(p.get<std::string>());
    }
  return info;
}

int ReportModel::set_rank(const std::string& s) const {
  return static_cast<int>(std::find(sets.begin(), sets.end(), s) - sets.begin());
}
std::string ReportModel::set_colour(const std::string& s) const {
  auto it = set_colours.find(s);
  return it == set_colours.end() ? "#888" : it->second;
}
int ReportModel::env_index(const std::string& env) const {
  return static_cast<int>(std::find(env_order.begin(), env_order.end(), env) - env_order.begin());
}
const world::Landmark* ReportModel::landmark(const std::string& env, const std::string& id) const {
  auto it = envs.find(env);
  if (it == envs.end() || !it->second.env) return nullptr;
  return it->second.env->find_landmark(id);
}
std::string ReportModel::landmark_label(const std::string& env, const std::string& id) const {
  const auto* l = landmark(env, id);
  return l && !l->label.empty() ? l->label : id;
}

std::pair<std::vector<std::string>, std::vector<std::string>> ReportModel::ends(const std::string& env) const {
  std::set<std::string> s, g;
  for (const auto& t : tasks)
    if (t.p.key.environment == env) {
      s.insert(t.p.key.start);
      g.insert(t.p.key.goal);
    }
  std::vector<std::string> starts, goals;
  auto it = envs.find(env);
  if (it != envs.end() && it->second.env) {
    for (const auto& st : it->second.env->starts)
      if (s.erase(st.id)) starts.push_back(st.id);
    for (const auto& gl : it->second.env->goals)
      if (g.erase(gl.id)) goals.push_back(gl.id);
  }
  starts.insert(starts.end(), s.begin(), s.end());
  goals.insert(goals.end(), g.begin(), g.end());
  return {starts, goals};
}

std::map<TaskKey5, int> ReportModel::task_index() const {
  std::map<TaskKey5, int> idx;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& k = tasks[i].p.key;
    idx[{k.environment, tasks[i].sweep, k.start, k.goal, k.primitive_set}] = static_cast<int>(i);
  }
  return idx;
}

std::map<PairKey, std::vector<int>> ReportModel::pairs_by_ends() const {
  std::map<PairKey, std::vector<int>> out;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& k = tasks[i].p.key;
    out[{k.environment, tasks[i].sweep, k.start, k.goal}].push_back(static_cast<int>(i));
  }
  for (auto& [k, v] : out)
    std::sort(v.begin(), v.end(), [&](int a, int b) {
      return set_rank(tasks[a].p.key.primitive_set) < set_rank(tasks[b].p.key.primitive_set);
    });
  return out;
}

const RunData* ReportModel::run(const TraceData& tr) const {
  for (const auto& r : tasks[tr.task].runs)
    if (r.rep == tr.repetition) return &r;
  return nullptr;
}

PageIndex page_index(const ReportModel& m, const std::string& env) {
  PageIndex p;
  p.env = env;
  for (std::size_t i = 0; i < m.tasks.size(); ++i)
    if (m.tasks[i].p.key.environment == env) {
      p.task_local[static_cast<int>(i)] = static_cast<int>(p.tasks.size());
      p.tasks.push_back(static_cast<int>(i));
    }
  for (std::size_t i = 0; i < m.traces.size(); ++i)
    if (m.tasks[m.traces[i].task].p.key.environment == env) {
      p.trace_local[static_cast<int>(i)] = static_cast<int>(p.traces.size());
      p.traces.push_back(static_cast<int>(i));
    }
  return p;
}

bool contains_set(const ReportModel& m, const std::string& large, const std::string& small) {
  if (large == small) return false;
  auto a = m.info.set_primitives.find(large), b = m.info.set_primitives.find(small);
  if (a == m.info.set_primitives.end() || b == m.info.set_primitives.end()) return false;
  const std::set<std::string> big(a->second.begin(), a->second.end());
  for (const auto& p : b->second)
    if (!big.count(p)) return false;
  return a->second.size() > b->second.size() || big.size() > b->second.size();
}

std::vector<WorsePair> worse_pairs(const ReportModel& m) {
  std::vector<WorsePair> out;
  for (const auto& [key, ids] : m.pairs_by_ends())
    for (int a : ids)
      for (int b : ids) {
        const auto& s = m.tasks[a].p;
        const auto& l = m.tasks[b].p;
        if (s.covered() && !l.covered() && l.reachable() && contains_set(m, l.key.primitive_set, s.key.primitive_set))
          out.push_back({a, b});
      }
  return out;
}

// Long (about 110 lines): the report's one streaming pass over the store
// (tasks stream by once, traces thinned as they come), then the orderings.
ReportModel gather_model(const store::ResultStore& db, const HtmlReportOptions& opt) {
  ReportModel m;
  m.opt = opt;
  m.db_path = db.path();
  m.meta = db.meta();
  m.summary = db.summary();
  m.store_runs = db.runs();
  m.info = experiment_info(m.meta.config_json);
  m.variants = !m.info.variants.empty();

  for (const auto& f : db.environments()) {
    EnvData& e = m.envs[f.name];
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
  std::map<std::string, std::size_t> traces_in;  // per environment (each has its own page)
  db.for_each_task(
      [&](const store::TaskRecord& t) {
        auto env_it = m.envs.find(t.key.environment);
        const world::Environment* env =
            env_it == m.envs.end() || !env_it->second.env ? nullptr : &*env_it->second.env;
        TaskData d;
        d.p = pair_summary(t, env);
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
          d.runs.push_back(run_data(e, d, env));
        }
        const int task_index = static_cast<int>(m.tasks.size());
        for (const auto& [rep, pts] : t.traces) {
          if (traces_in[t.key.environment]++ >= opt.max_traces) {
            ++m.traces_skipped;
            continue;
          }
          TraceData tr;
          tr.task = task_index;
          tr.repetition = rep;
          tr.stored_points = pts.size();
          for (auto i : thin(pts.size(), opt.max_path_points)) tr.points.push_back(pts[i]);
          auto& s = tr.series;
          for (auto i : thin(pts.size(), opt.max_series_points)) {
            const auto& q = pts[i];
            s.t.push_back(round_to(q.t, 0.01));
            s.cam_left.push_back(round_to(q.cam_left_deg, 0.01));
            s.cam_right.push_back(round_to(q.cam_right_deg, 0.01));
            s.head_pan.push_back(round_to(q.head_pan_deg, 0.01));
            s.heading.push_back(round_to(q.heading_deg, 0.01));
            s.speed.push_back(round_to(q.speed, 0.001));
            s.command.push_back(q.command_index);
          }
          const int ti = static_cast<int>(m.traces.size());
          for (auto& r : d.runs)
            if (r.rep == rep) r.trace = ti;
          d.traces.push_back(ti);
          m.traces.push_back(std::move(tr));
        }
        m.tasks.push_back(std::move(d));
      },
      {.episodes = true, .traces = true});

  std::vector<PairSummary> pairs;
  pairs.reserve(m.tasks.size());
  for (const auto& t : m.tasks) pairs.push_back(t.p);
  m.coverage = coverage_rows(pairs);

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
    m.points.push_back(sp);
  }
  std::set<std::string> keys;
  for (const auto& p : m.points)
    for (auto it = p.values.begin(); it != p.values.end(); ++it) keys.insert(it.key());
  m.sweep_keys.assign(keys.begin(), keys.end());
  m.short_key = short_keys(m.sweep_keys);
  auto variant_index = [&](const SweepPoint& p) {
    for (std::size_t i = 0; i < m.info.variants.size(); ++i)
      if (m.info.variants[i] == p.values) return static_cast<int>(i);
    return -1;
  };
  std::vector<int> order(m.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const int va = variant_index(m.points[a]), vb = variant_index(m.points[b]);
    if (va != vb) return va < vb;
    for (const auto& k : m.sweep_keys) {
      const json& x = m.points[a].values.contains(k) ? m.points[a].values[k] : json();
      const json& y = m.points[b].values.contains(k) ? m.points[b].values[k] : json();
      if (value_less(x, y)) return true;
      if (value_less(y, x)) return false;
    }
    return m.points[a].text < m.points[b].text;
  });
  std::vector<SweepPoint> sorted;
  std::vector<int> new_index(m.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    new_index[order[i]] = static_cast<int>(i);
    sorted.push_back(m.points[order[i]]);
  }
  m.points = std::move(sorted);
  for (auto& t : m.tasks) t.sweep = new_index[t.sweep];
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    auto& p = m.points[i];
    std::string label;
    for (auto it = p.values.begin(); it != p.values.end(); ++it)
      label += (label.empty() ? "" : ", ") + m.short_key[it.key()] + " = " + value_text(it.value());
    p.label = label.empty() ? "(no sweep)" : (m.variants ? fmt::format("#{} {}", i + 1, label) : label);
  }

  // Primitive sets: fewest primitives first (their names sort arbitrarily).
  std::set<std::string> seen;
  for (const auto& t : m.tasks)
    if (seen.insert(t.p.key.primitive_set).second) m.sets.push_back(t.p.key.primitive_set);
  auto size_of = [&](const std::string& s) {
    auto it = m.info.set_primitives.find(s);
    return it == m.info.set_primitives.end() ? 1000 : static_cast<int>(it->second.size());
  };
  std::stable_sort(m.sets.begin(), m.sets.end(), [&](const std::string& a, const std::string& b) {
    const int sa = size_of(a), sb = size_of(b);
    return sa != sb ? sa < sb : a < b;
  });
  for (std::size_t i = 0; i < m.sets.size(); ++i) m.set_colours[m.sets[i]] = kPalette[i % std::size(kPalette)];

  std::set<std::string> env_seen, files;
  for (const auto& t : m.tasks)
    if (env_seen.insert(t.p.key.environment).second) m.env_order.push_back(t.p.key.environment);
  // File names from the names, kept to [A-Za-z0-9_-] (names come from YAML files).
  for (const auto& env : m.env_order) {
    std::string slug;
    for (char c : env) slug += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
    if (slug.size() > 60) slug.resize(60);
    std::string file = "env-" + slug + ".html";
    for (int k = 2; files.count(file); ++k) file = fmt::format("env-{}-{}.html", slug, k);
    files.insert(file);
    m.env_files[env] = file;
  }
  return m;
}

}  // namespace deixis::report
