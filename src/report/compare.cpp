#include "deixis/report/compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/files.hpp"
#include "deixis/common/version.hpp"
#include "deixis/report/csv_report.hpp"
#include "html_escape.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::report {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_all(const std::string& path) {
  if (const auto why = not_a_regular_file(path); !why.empty()) throw CompareError(fmt::format("{}: {}", path, why));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CompareError(fmt::format("{}: cannot read", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw CompareError(fmt::format("{}: cannot read", path));
  return ss.str();
}

// RFC 4180 records (quoted fields may hold commas, quotes and newlines).
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, in_quotes = false, any = false;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || quoted) throw CompareError(fmt::format("{}:{}: stray quote inside a field", path, line));
      in_quotes = quoted = any = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      quoted = false;
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      row.clear();
      field.clear();
      quoted = any = false;
      ++line;
    } else {
      if (quoted) throw CompareError(fmt::format("{}:{}: text after a closing quote", path, line));
      field += c;
      any = true;
    }
  }
  if (in_quotes) throw CompareError(fmt::format("{}: ends inside a quoted field", path));
  if (any || !field.empty()) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

ResultSet load_csv(const std::string& shown, const fs::path& csv) {
  ResultSet rs;
  rs.source = shown;
  rs.kind = "episodes.csv";
  const auto rows = parse_csv(read_all(csv.string()), csv.string());
  if (rows.empty()) throw CompareError(fmt::format("{}: empty file, not an episodes.csv", csv.string()));
  const auto& head = rows[0];
  auto col = [&](const std::string& name) {
    auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end())
      throw CompareError(fmt::format("{}: no column '{}': not an episodes.csv written by deixis report", csv.string(), name));
    return static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t c_exp = col("experiment"), c_env = col("environment"), c_hash = col("env_hash"),
                    c_start = col("start"), c_goal = col("goal"), c_set = col("primitive_set"),
                    c_pt = col("sweep_point"), c_rep = col("repetition"), c_ok = col("success"),
                    c_out = col("outcome"), c_det = col("detail"), c_ts = col("task_status"),
                    c_ps = col("plan_status"), c_cmd = col("commands");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& f = rows[r];
    if (f.size() != head.size())
      throw CompareError(fmt::format("{}: record {} has {} fields, the header {}", csv.string(), r + 1, f.size(), head.size()));
    ScenarioEpisode e;
    e.environment = f[c_env];
    e.env_hash = f[c_hash];
    e.start = f[c_start];
    e.goal = f[c_goal];
    e.primitive_set = f[c_set];
    e.sweep_point = f[c_pt];
    try {
      std::size_t used = 0;
      e.repetition = std::stoi(f[c_rep], &used);
      if (used != f[c_rep].size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw CompareError(fmt::format("{}: record {}: repetition '{}' is not a number", csv.string(), r + 1, f[c_rep]));
    }
    if (f[c_ok] != "0" && f[c_ok] != "1")
      throw CompareError(fmt::format("{}: record {}: success '{}' is not 0 or 1", csv.string(), r + 1, f[c_ok]));
    e.success = f[c_ok] == "1";
    e.outcome = f[c_out];
    e.detail = f[c_det];
    e.task_status = f[c_ts];
    e.plan_status = f[c_ps];
    e.commands = f[c_cmd];
    if (rs.experiment.empty()) rs.experiment = f[c_exp];
    rs.episodes.push_back(std::move(e));
  }
  const fs::path meta = csv.parent_path() / "meta.json";
  std::error_code ec;
  if (fs::exists(meta, ec)) {
    try {
      const json m = json::parse(read_all(meta.string()));
      if (m.contains("experiment") && m["experiment"].is_string()) rs.experiment = m["experiment"];
      if (m.contains("config_hash") && m["config_hash"].is_string()) rs.config_hash = m["config_hash"];
      if (m.contains("config")) rs.config_json = m["config"].dump();
    } catch (const json::exception& e) {
      throw CompareError(fmt::format("{}: not valid JSON: {}", meta.string(), e.what()));
    }
  }
  return rs;
}

ResultSet load_db(const std::string& path) {
  ResultSet rs;
  rs.source = path;
  rs.kind = "database";
  try {
    const auto db = store::ResultStore::open_read_only(path, /*verify=*/true);  // a damaged file is an error, not a result
    rs.experiment = db.meta().name;
    rs.config_hash = db.meta().config_hash;
    rs.config_json = db.meta().config_json;
    db.for_each_task([&](const store::TaskRecord& t) {
      const std::string cmds = commands_text(t.plan.commands);
      for (const auto& e : t.episodes)
        rs.episodes.push_back({t.key.environment, t.key.env_hash, t.key.start, t.key.goal, t.key.primitive_set,
                               t.key.sweep_point, e.repetition, e.success, e.outcome, e.detail,
                               std::string(store::to_string(t.status)), t.plan.status, cmds});
    });
  } catch (const store::StoreError& e) {
    throw CompareError(e.what());
  }
  return rs;
}

using PairKey = std::tuple<std::string, std::string, std::string, std::string, std::string>;  // env, start, goal, set, point
using EpisodeKey = std::tuple<std::string, std::string, std::string, std::string, std::string, int>;
using GroupKey = std::tuple<std::string, std::string, std::string>;  // env, set, point

EpisodeKey key_of(const ScenarioEpisode& e) {
  return {e.environment, e.start, e.goal, e.primitive_set, e.sweep_point, e.repetition};
}
PairKey pair_of(const ScenarioEpisode& e) { return {e.environment, e.start, e.goal, e.primitive_set, e.sweep_point}; }

// Differing leaves of two JSON documents as dotted paths (at most `limit`).
void json_diff(const json& a, const json& b, const std::string& path, std::vector<std::string>& out, std::size_t limit) {
  if (out.size() >= limit || a == b) return;
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
    for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
    for (const auto& k : keys) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!a.contains(k)) out.push_back(p + " (only in CURRENT)");
      else if (!b.contains(k)) out.push_back(p + " (only in BASE)");
      else json_diff(a[k], b[k], p, out, limit);
      if (out.size() >= limit) return;
    }
    return;
  }
  std::string av = a.dump(), bv = b.dump();
  if (av.size() > 60) av = av.substr(0, 57) + "...";
  if (bv.size() > 60) bv = bv.substr(0, 57) + "...";
  out.push_back(fmt::format("{}: {} -> {}", path.empty() ? "(config)" : path, av, bv));
}

std::string outcome_counts(const std::vector<const ScenarioEpisode*>& eps) {
  std::map<std::string, int> n;
  for (const auto* e : eps) ++n[e->outcome];
  std::string out;
  for (const auto& [o, k] : n) out += (out.empty() ? "" : ", ") + fmt::format("{} x{}", o, k);
  return out;
}

// A pair as csv_report's PairSummary, so coverage means exactly what the report says.
PairSummary summary_of(const std::vector<const ScenarioEpisode*>& eps) {
  PairSummary p;
  const auto& f = *eps.front();
  p.key = {"", f.environment, f.env_hash, f.start, f.goal, f.primitive_set, f.sweep_point};
  p.task_status = f.task_status;
  p.plan_status = f.plan_status;
  p.commands = f.commands;
  std::map<std::string, int> outcomes;
  for (const auto* e : eps) {
    ++p.repetitions;
    if (e->success) ++p.successes;
    ++outcomes[e->outcome];
  }
  p.outcomes.assign(outcomes.begin(), outcomes.end());
  return p;
}

bool covered(const PairSummary& p) { return p.covered(); }

bool proved_or_unknown(const std::string& plan_status) {
  return plan_status == "no_plan" || plan_status == "budget_exhausted";
}

std::string signed_pts(double v) { return std::isfinite(v) ? fmt::format("{:+.1f}", 100 * v) : "-"; }
std::string interval_pts(const Interval& i) {
  return std::isfinite(i.lo) ? fmt::format("[{:+.1f}, {:+.1f}]", 100 * i.lo, 100 * i.hi) : "";
}
std::string pvalue(double p) { return p < 0.001 ? "<0.001" : fmt::format("{:.3f}", p); }
std::string p_is(double p) { return p < 0.001 ? "p < 0.001" : fmt::format("p = {:.3f}", p); }

}  // namespace

ResultSet load_result_set(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (!fs::exists(p, ec)) throw CompareError(fmt::format("{}: no such file or folder", path));
  if (fs::is_directory(p, ec)) {
    const fs::path csv = p / "episodes.csv";
    if (!fs::exists(csv, ec))
      throw CompareError(fmt::format("{}: a folder without episodes.csv (give a database, an episodes.csv or a report folder)", path));
    return load_csv(path, csv);
  }
  if (const auto why = not_a_regular_file(path); !why.empty()) throw CompareError(fmt::format("{}: {}", path, why));
  std::string head;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CompareError(fmt::format("{}: cannot read", path));
    head.resize(16);
    in.read(head.data(), 16);
    head.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (head == std::string("SQLite format 3\0", 16)) return load_db(path);
  if (p.extension() == ".csv") return load_csv(path, p);
  throw CompareError(fmt::format("{}: neither a deixis results database nor an episodes.csv", path));
}

// Long (about 160 lines): match the common episodes, group them by pair and
// scenario, then the rates and tests per group; the steps share the matched
// tables. A split along those steps is a candidate for later.
CompareResult compare(const ResultSet& base, const ResultSet& current, const CompareOptions& opt) {
  CompareResult r;
  r.base_source = base.source;
  r.current_source = current.source;
  r.tolerance = opt.tolerance;
  r.alpha = opt.alpha;

  const bool other_name = base.experiment != current.experiment;
  const bool other_config = !base.config_hash.empty() && !current.config_hash.empty() && base.config_hash != current.config_hash;
  if ((other_name || other_config) && !opt.unpaired) {
    std::vector<std::string> diffs;
    if (other_config) {
      try {
        json_diff(json::parse(base.config_json), json::parse(current.config_json), "", diffs, 8);
      } catch (const json::exception&) {
      }
    }
    throw DifferentExperiments(fmt::format(
        "{} and {} are results of different experiments ({}{}{}): refusing an unpaired comparison", base.source,
        current.source,
        other_name ? fmt::format("BASE is '{}', CURRENT is '{}'", base.experiment, current.experiment)
                   : fmt::format("config hash {} vs {}", base.config_hash, current.config_hash),
        diffs.empty() ? "" : ": ", fmt::join(diffs, "; ")));
  }
  if (other_name)
    r.warnings.push_back(fmt::format("different experiments: BASE is '{}', CURRENT is '{}'", base.experiment, current.experiment));
  if (base.config_hash.empty() || current.config_hash.empty()) {
    r.warnings.push_back(fmt::format("the experiment config of {} is unknown (an episodes.csv without meta.json): "
                                     "configurations not checked",
                                     base.config_hash.empty() ? "BASE" : "CURRENT"));
  } else if (base.config_hash != current.config_hash) {
    std::vector<std::string> diffs;
    try {
      json_diff(json::parse(base.config_json), json::parse(current.config_json), "", diffs, 8);
    } catch (const json::exception&) {
    }
    r.warnings.push_back(fmt::format("experiment configs differ (config hash {} vs {}){}{}", base.config_hash,
                                     current.config_hash, diffs.empty() ? "" : ": ", fmt::join(diffs, "; ")));
  }

  std::map<EpisodeKey, const ScenarioEpisode*> b, c;
  for (const auto& e : base.episodes) b[key_of(e)] = &e;
  for (const auto& e : current.episodes) c[key_of(e)] = &e;
  std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>> hashes;
  for (const auto& [k, e] : b) hashes[e->environment].first.insert(e->env_hash);
  for (const auto& [k, e] : c) hashes[e->environment].second.insert(e->env_hash);
  for (const auto& [env, h] : hashes)
    if (!h.first.empty() && !h.second.empty() && h.first != h.second)
      r.warnings.push_back(fmt::format("environment file '{}' differs (hash {} vs {}): its scenarios are compared by id",
                                       env, fmt::join(h.first, "/"), fmt::join(h.second, "/")));

  // Common episodes, grouped by pair.
  std::map<PairKey, std::pair<std::vector<const ScenarioEpisode*>, std::vector<const ScenarioEpisode*>>> pairs;
  for (const auto& [k, e] : b) {
    auto it = c.find(k);
    if (it == c.end()) {
      ++r.only_base;
      continue;
    }
    ++r.common_episodes;
    auto& pr = pairs[pair_of(*e)];
    pr.first.push_back(e);
    pr.second.push_back(it->second);
  }
  for (const auto& [k, e] : c)
    if (!b.count(k)) ++r.only_current;
  if (r.only_base || r.only_current)
    r.warnings.push_back(fmt::format("scenarios differ: {} episode(s) only in BASE and {} only in CURRENT are not "
                                     "compared; {} common episode(s) are",
                                     r.only_base, r.only_current, r.common_episodes));
  if (r.common_episodes == 0)
    throw CompareError(fmt::format("{} and {} have no scenario in common: nothing to compare", base.source, current.source));
  if (r.only_base > 0 && !opt.allow_missing) {
    r.missing = fmt::format("{} episode(s) of BASE are missing from CURRENT: what was not run cannot pass", r.only_base);
    r.regressed = true;
  }

  struct Acc {
    std::vector<PairSummary> base, current;
    std::int64_t ep_lost = 0, ep_gained = 0, pair_lost = 0, pair_gained = 0;
  };
  std::map<GroupKey, Acc> groups;
  Acc all;
  for (const auto& [pk, eps] : pairs) {
    const auto& [env, start, goal, set, point] = pk;
    const PairSummary pb = summary_of(eps.first), pc = summary_of(eps.second);
    std::int64_t lost = 0, gained = 0;
    for (std::size_t i = 0; i < eps.first.size(); ++i) {
      if (eps.first[i]->success && !eps.second[i]->success) ++lost;
      if (!eps.first[i]->success && eps.second[i]->success) ++gained;
    }
    const bool cb = covered(pb), cc = covered(pc);
    for (Acc* a : {&groups[{env, set, point}], &all}) {
      a->base.push_back(pb);
      a->current.push_back(pc);
      a->ep_lost += lost;
      a->ep_gained += gained;
      if (cb && !cc) ++a->pair_lost;
      if (!cb && cc) ++a->pair_gained;
    }
    if (pb.plan_status != pc.plan_status && proved_or_unknown(pb.plan_status) && proved_or_unknown(pc.plan_status)) {
      r.knowledge.push_back({env, start, goal, set, point, outcome_counts(eps.first), outcome_counts(eps.second),
                             pb.commands, pc.commands, pb.plan_status, pc.plan_status, eps.second.front()->detail});
    } else if (cb != cc) {
      FlippedPair f{env, start, goal, set, point, outcome_counts(eps.first), outcome_counts(eps.second),
                    pb.commands, pc.commands, pb.plan_status, pc.plan_status, ""};
      for (const auto* e : cb ? eps.second : eps.first)
        if (!e->success) {
          f.failure_reason = e->outcome + (e->detail.empty() ? "" : ": " + e->detail);
          break;
        }
      (cb ? r.lost : r.gained).push_back(std::move(f));
    }
  }

  auto side = [](const std::vector<PairSummary>& ps) {
    Side s;
    // coverage_rows is the report's own aggregate; all pairs here share one group key.
    std::vector<PairSummary> same = ps;
    for (auto& p : same) p.key = {"", "", "", "", "", "", ""};
    const auto rows = coverage_rows(same);
    const CoverageRow& row = rows.front();
    s.episodes = row.episodes;
    s.successes = row.successes;
    s.reachable_pairs = row.reachable_pairs;
    s.covered_pairs = row.successful_pairs;
    s.budget_exhausted_pairs = row.budget_exhausted_pairs;
    s.success_rate = row.success_rate;
    s.coverage = row.coverage;
    s.success_ci = wilson(s.successes, s.episodes);
    s.coverage_ci = wilson(s.covered_pairs, s.reachable_pairs);
    return s;
  };
  auto finish = [&](GroupChange& g, const Acc& a) {
    g.base = side(a.base);
    g.current = side(a.current);
    g.episodes = mcnemar_exact(a.ep_lost, a.ep_gained);
    g.pairs = mcnemar_exact(a.pair_lost, a.pair_gained);
    g.success_change = paired_difference(a.ep_lost, a.ep_gained, g.base.successes, g.base.episodes);
    // Pairs reachable on either side; a pair counts as covered as in the report.
    std::int64_t either_reachable = 0, base_covered = 0;
    for (std::size_t i = 0; i < a.base.size(); ++i)
      if (a.base[i].reachable() || a.current[i].reachable()) {
        ++either_reachable;
        if (covered(a.base[i])) ++base_covered;
      }
    g.coverage_change = paired_difference(a.pair_lost, a.pair_gained, base_covered, either_reachable);
    std::vector<std::string> why;
    const double d_success = g.current.success_rate - g.base.success_rate;
    const double d_coverage = g.current.coverage - g.base.coverage;
    if (opt.tolerance) {
      if (std::isfinite(d_success) && d_success < -*opt.tolerance)
        why.push_back(fmt::format("success rate dropped {:.1f} points (tolerance {:.1f})", -100 * d_success, 100 * *opt.tolerance));
      if (std::isfinite(d_coverage) && d_coverage < -*opt.tolerance)
        why.push_back(fmt::format("coverage dropped {:.1f} points (tolerance {:.1f})", -100 * d_coverage, 100 * *opt.tolerance));
    } else {
      if (g.episodes.lost > g.episodes.gained && g.episodes.p_drop < opt.alpha)
        why.push_back(fmt::format("success rate dropped significantly ({} executions lost, {} gained; McNemar {})",
                                  g.episodes.lost, g.episodes.gained, p_is(g.episodes.p_drop)));
      if (g.pairs.lost > g.pairs.gained && g.pairs.p_drop < opt.alpha)
        why.push_back(fmt::format("coverage dropped significantly ({} pairs lost, {} gained; McNemar {})",
                                  g.pairs.lost, g.pairs.gained, p_is(g.pairs.p_drop)));
    }
    g.regressed = !why.empty();
    g.why = fmt::format("{}", fmt::join(why, "; "));
    r.regressed = r.regressed || g.regressed;
  };
  for (const auto& [k, a] : groups) {
    GroupChange g;
    std::tie(g.environment, g.primitive_set, g.sweep_point) = k;
    finish(g, a);
    r.groups.push_back(std::move(g));
  }
  GroupChange overall;
  overall.environment = "(all)";
  overall.primitive_set = "(all)";
  overall.sweep_point = "";
  finish(overall, all);
  r.groups.push_back(std::move(overall));
  return r;
}

std::string compare_text(const CompareResult& r) {
  std::string o = fmt::format("deixis compare\n  BASE    {}\n  CURRENT {}\n", r.base_source, r.current_source);
  if (!r.warnings.empty()) o += fmt::format("{} warning(s) on stderr\n", r.warnings.size());
  o += fmt::format("{} common episodes compared; rule: {}\n\n", r.common_episodes,
                   r.tolerance ? fmt::format("a rate that drops more than {:.1f} points is a regression", 100 * *r.tolerance)
                               : fmt::format("a drop significant at {} (one-sided exact McNemar) is a regression", r.alpha));
  bool swept = false;
  std::size_t w_env = 11, w_set = 13, w_pt = 11;
  for (const auto& g : r.groups) {
    swept = swept || (!g.sweep_point.empty() && g.sweep_point != "{}");
    w_env = std::max(w_env, g.environment.size());
    w_set = std::max(w_set, g.primitive_set.size());
    w_pt = std::max(w_pt, g.sweep_point.size());
  }
  std::string head = fmt::format("{:<{}}  {:<{}}  ", "environment", w_env, "primitive_set", w_set);
  if (swept) head += fmt::format("{:<{}}  ", "sweep_point", w_pt);
  o += head + fmt::format("{:>8} {:>8} {:>7} {:>5} {:>7}   {:>8} {:>8} {:>7} {:>5} {:>7}  verdict\n", "success", "->",
                          "change", "flips", "p", "coverage", "->", "change", "flips", "p");
  for (const auto& g : r.groups) {
    std::string line = fmt::format("{:<{}}  {:<{}}  ", g.environment, w_env, g.primitive_set, w_set);
    if (swept) line += fmt::format("{:<{}}  ", g.sweep_point, w_pt);
    line += fmt::format("{:>8} {:>8} {:>7} {:>5} {:>7}   {:>8} {:>8} {:>7} {:>5} {:>7}  {}\n", percent(g.base.success_rate),
                        percent(g.current.success_rate), signed_pts(g.current.success_rate - g.base.success_rate),
                        fmt::format("-{}+{}", g.episodes.lost, g.episodes.gained), pvalue(g.episodes.p_drop),
                        percent(g.base.coverage), percent(g.current.coverage), signed_pts(g.current.coverage - g.base.coverage),
                        fmt::format("-{}+{}", g.pairs.lost, g.pairs.gained), pvalue(g.pairs.p_drop),
                        g.regressed ? "REGRESSION: " + g.why : "ok");
    o += line;
  }
  o += "(flips: -lost +gained; p: one-sided exact McNemar for a drop; change in points)\n";
  auto list = [&o](const char* title, const std::vector<FlippedPair>& v) {
    if (v.empty()) return;
    o += fmt::format("\n{} ({}):\n", title, v.size());
    for (const auto& f : v) {
      o += fmt::format("  {}: {} -> {} [{}{}]\n", f.environment, f.start, f.goal, f.primitive_set,
                       f.sweep_point.empty() || f.sweep_point == "{}" ? "" : " " + f.sweep_point);
      o += fmt::format("      BASE    {}; plan {} {}\n", f.base_outcomes, f.base_plan_status, f.base_commands);
      o += fmt::format("      CURRENT {}; plan {} {}\n", f.current_outcomes, f.current_plan_status, f.current_commands);
      if (!f.failure_reason.empty()) o += fmt::format("      reason: {}\n", f.failure_reason);
    }
  };
  list("pairs that flipped from success to failure", r.lost);
  list("pairs that flipped from failure to success", r.gained);
  const auto& all = r.groups.back();
  if (all.base.budget_exhausted_pairs || all.current.budget_exhausted_pairs)
    o += fmt::format("\ncoverage counts budget_exhausted pairs (unknown: BASE {}, CURRENT {}) as not covered\n",
                     all.base.budget_exhausted_pairs, all.current.budget_exhausted_pairs);
  if (!r.knowledge.empty()) {
    o += fmt::format("\nknowledge changed (no_plan = proved none <-> budget_exhausted = unknown; not a regression or "
                     "an improvement) ({}):\n",
                     r.knowledge.size());
    for (const auto& f : r.knowledge)
      o += fmt::format("  {}: {} -> {} [{}{}]: {} -> {}\n", f.environment, f.start, f.goal, f.primitive_set,
                       f.sweep_point.empty() || f.sweep_point == "{}" ? "" : " " + f.sweep_point, f.base_plan_status,
                       f.current_plan_status);
  }
  if (!r.missing.empty()) o += fmt::format("\nmissing: {}\n", r.missing);
  o += r.regressed ? "\nverdict: REGRESSION\n" : "\nverdict: no regression\n";
  return o;
}

// Long (about 80 lines): one HTML page, written in page order.
std::string compare_html(const CompareResult& r) {
  auto e = [](const std::string& s) { return html_escape(s); };
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>deixis compare</title>\n"
                  "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">\n"
                  "<style>body{font:14px/1.45 system-ui,'DejaVu Sans',sans-serif;margin:20px auto;max-width:1560px;"
                  "padding:0 20px;color:#1d2430}table{border-collapse:collapse;margin:8px 0 18px;font-size:12px}"
                  "th,td{border:1px solid #d9dde3;padding:3px 8px;text-align:left;vertical-align:top}th{background:#eef1f5}"
                  "td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}.bad{background:#fde2e0}"
                  ".warning{background:#fff4e5;border-left:4px solid #f58518;padding:6px 10px;margin:4px 0}"
                  ".verdict{font-size:20px;font-weight:700}.verdict.bad{color:#b3261e;background:none}"
                  ".verdict.ok{color:#1a7a3a}td.verdict-cell{min-width:260px}small{color:#5b6472}code{font-size:92%}</style></head>\n<body>\n";
  h += "<h1>deixis compare</h1>\n";
  h += fmt::format("<p>BASE <code>{}</code><br>CURRENT <code>{}</code></p>\n", e(r.base_source), e(r.current_source));
  h += fmt::format("<p class=\"verdict {}\">{}</p>\n", r.regressed ? "bad" : "ok",
                   r.regressed ? "Regression" : "No regression");
  for (const auto& w : r.warnings) h += fmt::format("<p class=\"warning\">{}</p>\n", e(w));
  if (!r.missing.empty()) h += fmt::format("<p class=\"warning\">Missing: {}</p>\n", e(r.missing));
  h += fmt::format("<p>{} common episodes compared. Rule: {}. Changes in percentage points with 95% intervals of the "
                   "paired difference; p: one-sided exact McNemar test on the flipped outcomes.</p>\n",
                   r.common_episodes,
                   e(r.tolerance ? fmt::format("a rate that drops more than {:.1f} points is a regression", 100 * *r.tolerance)
                                 : fmt::format("a drop significant at {} is a regression", r.alpha)));
  bool swept = false;
  for (const auto& g : r.groups) swept = swept || (!g.sweep_point.empty() && g.sweep_point != "{}");
  h += fmt::format("<table><thead><tr><th>environment</th><th>primitive set</th>{}<th>success BASE</th>",
                   swept ? "<th>sweep point</th>" : "");
  h += "<th>success CURRENT</th><th>change</th><th>executions lost / gained</th><th>p</th><th>coverage BASE</th>"
       "<th>coverage CURRENT</th><th>change</th><th>pairs lost / gained</th><th>p</th><th>verdict</th></tr></thead><tbody>\n";
  for (const auto& g : r.groups) {
    h += fmt::format(
        "<tr{}><td>{}</td><td>{}</td>{}<td class=\"n\">{} <small>of {}</small></td><td class=\"n\">{}</td>"
        "<td class=\"n\">{} <small>{}</small></td><td class=\"n\">{} / {}</td><td class=\"n\">{}</td>"
        "<td class=\"n\">{} <small>of {}</small></td><td class=\"n\">{}</td><td class=\"n\">{} <small>{}</small></td>"
        "<td class=\"n\">{} / {}</td><td class=\"n\">{}</td><td class=\"verdict-cell\">{}</td></tr>\n",
        g.regressed ? " class=\"bad\"" : "", e(g.environment), e(g.primitive_set),
        swept ? "<td>" + e(g.sweep_point) + "</td>" : std::string(), percent(g.base.success_rate),
        g.base.episodes, percent(g.current.success_rate), signed_pts(g.current.success_rate - g.base.success_rate),
        e(interval_pts(g.success_change)), g.episodes.lost, g.episodes.gained, pvalue(g.episodes.p_drop),
        percent(g.base.coverage), g.base.reachable_pairs, percent(g.current.coverage),
        signed_pts(g.current.coverage - g.base.coverage), e(interval_pts(g.coverage_change)), g.pairs.lost,
        g.pairs.gained, pvalue(g.pairs.p_drop), g.regressed ? e("regression: " + g.why) : "ok");
  }
  h += "</tbody></table>\n";
  auto list = [&](const char* title, const std::vector<FlippedPair>& v) {
    h += fmt::format("<h2>{} ({})</h2>\n", title, v.size());
    if (v.empty()) {
      h += "<p>None.</p>\n";
      return;
    }
    h += "<table><thead><tr><th>environment</th><th>start → goal</th><th>primitive set</th><th>sweep point</th>"
         "<th>BASE outcomes</th><th>BASE plan</th><th>CURRENT outcomes</th><th>CURRENT plan</th><th>reason</th></tr>"
         "</thead><tbody>\n";
    for (const auto& f : v)
      h += fmt::format("<tr><td>{}</td><td>{} → {}</td><td>{}</td><td>{}</td><td>{}</td><td>{} <code>{}</code></td>"
                       "<td>{}</td><td>{} <code>{}</code></td><td>{}</td></tr>\n",
                       e(f.environment), e(f.start), e(f.goal), e(f.primitive_set), e(f.sweep_point), e(f.base_outcomes),
                       e(f.base_plan_status), e(f.base_commands), e(f.current_outcomes), e(f.current_plan_status),
                       e(f.current_commands), e(f.failure_reason));
    h += "</tbody></table>\n";
  };
  list("Pairs that flipped from success to failure", r.lost);
  list("Pairs that flipped from failure to success", r.gained);
  h += fmt::format("<h2 id=\"knowledge\">Knowledge changed ({})</h2>\n<p>Pairs whose plan status went between "
                   "<code>no_plan</code> (proved: no command sequence within the bounds) and "
                   "<code>budget_exhausted</code> (unknown: a budget ran out first). Neither side covers them: this is "
                   "a change of what is known, not of coverage, and counts as neither a regression nor an "
                   "improvement.</p>\n",
                   r.knowledge.size());
  if (r.knowledge.empty()) {
    h += "<p>None.</p>\n";
  } else {
    h += "<table><thead><tr><th>environment</th><th>start → goal</th><th>primitive set</th><th>sweep point</th>"
         "<th>BASE plan status</th><th>CURRENT plan status</th><th>CURRENT detail</th></tr></thead><tbody>\n";
    for (const auto& f : r.knowledge)
      h += fmt::format("<tr><td>{}</td><td>{} → {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       e(f.environment), e(f.start), e(f.goal), e(f.primitive_set), e(f.sweep_point),
                       e(f.base_plan_status), e(f.current_plan_status), e(f.failure_reason));
    h += "</tbody></table>\n";
  }
  h += fmt::format("<p><small>deixis {} ({})</small></p>\n</body></html>\n", e(deixis::version()), e(deixis::code_version()));
  return h;
}

}  // namespace deixis::report
