#include "deixis/advise/advise.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/csv.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/common/error.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/render/svg_map.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/sim/command.hpp"
#include "deixis/world/world.hpp"

namespace deixis::advise {

bool PairRef::operator<(const PairRef& o) const {
  return std::tie(start, goal, primitive_set, sweep_point) < std::tie(o.start, o.goal, o.primitive_set, o.sweep_point);
}

namespace {

using Clock = std::chrono::steady_clock;

// One pair of the sweep, as the advisor sees it.
struct Pair {
  PairResult res;
  std::size_t point = 0;
  const world::Start* start = nullptr;
  const world::Goal* goal = nullptr;
  std::uint64_t pair_seed = 0;
  bool uncovered = false;
};

// What one sweep point's searches share: its robot and catalog, the free space
// (landmarks do not change it) and the edge cache. Edges are keyed by exact
// state and command text, and a command's simulation sees only its own
// targets, so adding landmarks under new ids leaves every cached edge valid.
struct PointCtx {
  robot::RobotProfile profile;
  primitives::Catalog catalog;
  geo::FreeSpace fs;
  plan::EdgeCache cache;
  plan::Bounds bounds;
};

bool sees(const world::World& w, const world::Landmark& l, const world::Goal& g, double reach) {
  return (l.at - g.at).norm() <= g.radius + reach && world::World::on_visible_side(l, l.at, g.at) &&
         w.line_of_sight(g.at, l.at);
}

struct Candidate {
  world::Landmark l;
  std::vector<int> relevant;  // indices of uncovered pairs it could help
  int value = 0;              // upper bound until evaluated this round, then the gain
  int round = -1;             // the round its value was computed in (-1: the bound)
  std::vector<int> gains;     // pairs covered by its last evaluation
  bool chosen = false;
};

}  // namespace

// Long (about 210 lines): four steps in order (the sweep's pairs, the
// candidates and their relevance, the CELF rounds, the confirmation) over one
// set of pair records that each step annotates; a candidate for a split along them.
Report advise(const experiment::Spec& spec, std::size_t env_index, const std::vector<store::TaskRecord>& tasks,
              const Options& opt) {
  const auto t0 = Clock::now();
  if (env_index >= spec.environments.size()) throw contract_violation("advise: environment index out of range");
  const world::Environment& env = spec.environments[env_index];
  const auto points = experiment::sweep_points(spec);
  std::map<std::string, std::size_t> point_of;
  for (std::size_t i = 0; i < points.size(); ++i) point_of[points[i].json] = i;
  Report rep;
  rep.env = env;

  // ---- the sweep's pairs
  std::vector<Pair> pairs;
  for (const auto& t : tasks) {
    if (t.key.environment != env.name) continue;
    if (t.key.env_hash != env.file_hash)
      throw bad_input(fmt::format("the results for '{}' were made from another version of its file (hash {}, now {})",
                                  env.name, t.key.env_hash, env.file_hash));
    const auto pt = point_of.find(t.key.sweep_point);
    const world::Start* s = env.find_start(t.key.start);
    const world::Goal* g = env.find_goal(t.key.goal);
    if (pt == point_of.end() || !s || !g || !spec.catalog.find_set(t.key.primitive_set))
      throw bad_input(fmt::format("task {} ({} -> {}, {}) is not a task of this experiment", t.task_id, t.key.start,
                                  t.key.goal, t.key.primitive_set));
    Pair p;
    p.res.pair = {t.key.start, t.key.goal, t.key.primitive_set, t.key.sweep_point};
    p.res.before = t.plan.status;
    p.res.repetitions = static_cast<int>(t.episodes.size());
    for (const auto& e : t.episodes) p.res.before_successes += e.success;
    p.res.covered_before = t.plan.status != "unreachable" && 2 * p.res.before_successes > p.res.repetitions;
    p.uncovered = t.status == store::TaskStatus::done && t.plan.status != "unreachable" && !p.res.covered_before;
    p.point = pt->second;
    p.start = s;
    p.goal = g;
    p.pair_seed = experiment::pair_hash(spec.seed, env.name, env.file_hash, s->id, g->id, t.key.sweep_point);
    pairs.push_back(std::move(p));
  }
  if (pairs.empty()) throw bad_input(fmt::format("the database holds no results for environment '{}'", env.name));
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.res.pair < b.res.pair; });
  std::vector<int> uncovered;
  for (int i = 0; i < static_cast<int>(pairs.size()); ++i)
    if (pairs[static_cast<size_t>(i)].uncovered) uncovered.push_back(i);
  rep.uncovered = static_cast<int>(uncovered.size());
  rep.log.push_back(fmt::format("{}: {} pairs in the sweep, {} reachable and not covered", env.name, pairs.size(),
                                uncovered.size()));

  // ---- candidates: the automatic landmarks not already (nearly) there
  const world::World base(env);
  std::set<std::string> ids;
  for (const auto& l : env.landmarks) ids.insert(l.id);
  std::vector<Candidate> cands;
  for (auto l : mapimport::auto_landmarks(env, opt.candidates)) {
    bool near = false;
    for (const auto& m : env.landmarks) near = near || (m.at - l.at).norm() < opt.separation_m;
    if (near) continue;
    l.id = "add_" + l.id;
    while (ids.count(l.id)) l.id = "add_" + l.id;
    ids.insert(l.id);
    l.label = "Proposed: " + l.label;
    Candidate c;
    c.l = std::move(l);
    for (int u : uncovered)
      if (sees(base, c.l, *pairs[static_cast<size_t>(u)].goal, opt.reach_m)) c.relevant.push_back(u);
    c.value = static_cast<int>(c.relevant.size());
    rep.relevant += c.value > 0;
    cands.push_back(std::move(c));
  }
  rep.candidates = static_cast<int>(cands.size());
  rep.log.push_back(fmt::format("{} automatic candidates (door jambs, wall signs, corners) at least {} m from every "
                                "landmark; {} see the goal of an uncovered pair within its radius + {} m",
                                cands.size(), opt.separation_m, rep.relevant, opt.reach_m));

  // ---- scoring: re-plan a candidate's pairs with it and the chosen ones added
  std::vector<std::unique_ptr<PointCtx>> ctx(points.size());
  auto point_ctx = [&](std::size_t p) -> PointCtx& {
    if (!ctx[p]) {
      auto c = std::make_unique<PointCtx>();
      c->profile = spec.robot_profile;
      c->catalog = spec.catalog;
      experiment::apply_point(points[p], c->profile, c->catalog);
      c->fs = plan::build_free_space(env, c->profile.radius);
      c->bounds = spec.planner;
      c->bounds.max_expansions = std::min(c->bounds.max_expansions, opt.score_max_expansions);
      c->bounds.max_plan_steps = std::min(c->bounds.max_plan_steps, opt.score_max_plan_steps);
      c->bounds.rollout_max_steps = spec.episode.max_steps;
      c->bounds.rollout_max_time_s = spec.episode.max_time_s;
      ctx[p] = std::move(c);
    }
    return *ctx[p];
  };
  std::vector<world::Landmark> chosen;
  std::set<int> predicted;  // uncovered pairs predicted covered so far
  auto evaluate = [&](Candidate& c) {
    world::Environment e = env;
    e.landmarks.insert(e.landmarks.end(), chosen.begin(), chosen.end());
    e.landmarks.push_back(c.l);
    const world::World w(e);
    std::map<std::size_t, std::pair<std::unique_ptr<sim::Simulator>, std::unique_ptr<plan::PlanMemo>>> sims;
    c.gains.clear();
    for (int u : c.relevant) {
      if (predicted.count(u)) continue;
      const Pair& p = pairs[static_cast<size_t>(u)];
      PointCtx& pc = point_ctx(p.point);
      auto& sm = sims[p.point];
      if (!sm.first) sm = {std::make_unique<sim::Simulator>(w, pc.profile, pc.catalog), std::make_unique<plan::PlanMemo>()};
      const plan::Planner planner(*sm.first, pc.fs, pc.bounds, &pc.cache, sm.second.get());
      const auto plan = planner.plan(*p.start, *p.goal, *spec.catalog.find_set(p.res.pair.primitive_set), p.pair_seed);
      ++rep.replans;
      if (plan.status == plan::Status::found && plan.validation.accepted) c.gains.push_back(u);
    }
    ++rep.evaluations;
  };
  for (int round = 0; round < opt.add; ++round) {
    Candidate* pick = nullptr;
    while (true) {
      Candidate* top = nullptr;
      for (auto& c : cands)
        if (!c.chosen && c.value > 0 && (!top || c.value > top->value)) top = &c;  // ties: the first listed
      if (!top) break;
      if (top->round == round) {
        pick = top;
        break;
      }
      if (rep.evaluations >= opt.max_evaluations) {
        // Out of evaluations: the best evaluated this round, if any.
        for (auto& c : cands)
          if (!c.chosen && c.round == round && c.value > 0 && (!pick || c.value > pick->value)) pick = &c;
        rep.log.push_back(fmt::format("round {}: stopped at the limit of {} evaluations", round + 1, opt.max_evaluations));
        break;
      }
      const int bound = top->value;
      evaluate(*top);
      top->value = static_cast<int>(top->gains.size());
      top->round = round;
      rep.log.push_back(fmt::format("round {}: evaluated {} (bound {}): {} pairs", round + 1, top->l.id, bound, top->value));
    }
    if (!pick) {
      rep.log.push_back(fmt::format("round {}: no candidate covers another pair; stopping", round + 1));
      break;
    }
    pick->chosen = true;
    chosen.push_back(pick->l);
    Proposal pr;
    pr.landmark = pick->l;
    pr.predicted = pick->value;
    for (int u : pick->gains) {
      predicted.insert(u);
      pairs[static_cast<size_t>(u)].res.addition = pick->l.id;
    }
    rep.proposals.push_back(pr);
    rep.log.push_back(fmt::format("round {}: chose {} at ({:.3f}, {:.3f}), predicted to cover {} pairs", round + 1,
                                  pick->l.id, pick->l.at.x(), pick->l.at.y(), pick->value));
    // Later rounds count only pairs still uncovered: every other value is stale.
    for (auto& c : cands)
      if (!c.chosen && c.round == round) c.round = -1;
  }
  rep.predicted = static_cast<int>(predicted.size());
  rep.env.landmarks.insert(rep.env.landmarks.end(), chosen.begin(), chosen.end());

  // ---- confirmation: the affected pairs as the sweep ran them (same name and
  // file hash, so the same task ids and seeds), with the additions.
  if (!chosen.empty()) {
    const world::World after(rep.env);
    std::set<PairRef> affected;
    for (const auto& p : pairs)
      for (const auto& l : chosen)
        if (p.res.before != "unreachable" && sees(after, l, *p.goal, opt.reach_m)) affected.insert(p.res.pair);
    experiment::Spec s2 = spec;
    s2.environments = {rep.env};
    s2.generated.clear();
    std::vector<experiment::Task> todo;
    for (auto& t : experiment::expand(s2, points))
      if (affected.count({t.start, t.goal, t.primitive_set, points[t.point].json})) todo.push_back(std::move(t));
    run::Executor ex(s2, points);
    ex.expect(todo);
    std::vector<store::TaskRecord> recs(todo.size());
    tbb::task_arena arena(opt.threads > 0 ? opt.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) { recs[i] = ex.run(todo[i]); });
    });
    rep.rerun = static_cast<long>(recs.size());
    std::map<PairRef, const store::TaskRecord*> by;
    for (const auto& r : recs) by[{r.key.start, r.key.goal, r.key.primitive_set, r.key.sweep_point}] = &r;
    for (auto& p : pairs) {
      const auto it = by.find(p.res.pair);
      if (it == by.end()) {
        p.res.covered_after = p.res.covered_before;
        continue;
      }
      const auto& r = *it->second;
      p.res.after = r.plan.status;
      p.res.after_successes = 0;
      for (const auto& e : r.episodes) p.res.after_successes += e.success;
      p.res.covered_after = r.plan.status != "unreachable" && 2 * p.res.after_successes > static_cast<int>(r.episodes.size());
      if (auto cmds = format::parse_commands_json(r.plan.commands)) p.res.plan_after = sim::to_string(*cmds);
    }
  } else {
    for (auto& p : pairs) p.res.covered_after = p.res.covered_before;
  }
  for (auto& p : pairs) {
    if (p.uncovered && p.res.covered_after) {
      ++rep.confirmed;
      for (auto& pr : rep.proposals)
        if (pr.landmark.id == p.res.addition) ++pr.confirmed;
    }
    if (p.res.covered_before && !p.res.covered_after) ++rep.regressions;
    if (p.uncovered || !p.res.after.empty()) rep.pairs.push_back(p.res);
  }
  rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  rep.log.push_back(fmt::format("confirmation: {} tasks re-run with the sweep's configuration and seeds; {} of {} "
                                "uncovered pairs covered (predicted {}), {} covered pairs lost; {:.1f} s",
                                rep.rerun, rep.confirmed, rep.uncovered, rep.predicted, rep.regressions, rep.wall_s));
  return rep;
}

}  // namespace deixis::advise

namespace deixis::advise {

namespace {
void write_text(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Error(ErrorKind::io, fmt::format("{}: cannot write the file", tmp));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(ErrorKind::io, fmt::format("{}: {}", path, ec.message()));
}

std::string md_cell(std::string s) {
  for (char& c : s)
    if (c == '|' || c == '\n') c = ' ';
  return s;
}
}  // namespace

std::vector<std::string> write_report(const Report& r, const std::string& dir, const std::vector<std::string>& header) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const std::string base = (fs::path(dir) / r.env.name).string();
  std::vector<std::string> written;

  // The environment with the additions, checked as `deixis validate` will.
  std::vector<std::string> h = header;
  for (const auto& p : r.proposals)
    h.push_back(fmt::format("Added {} ({}) at ({:.3f}, {:.3f}): predicted to cover {} pairs, covered {} in the "
                            "confirmation.", p.landmark.id, p.landmark.label, p.landmark.at.x(), p.landmark.at.y(),
                            p.predicted, p.confirmed));
  const std::string text = load::environment_yaml(r.env, h);
  auto check = load::check_environment_text(text, base + ".yaml");
  if (!check.env) throw InputError(check.problems);
  write_text(base + ".yaml", text);
  written.push_back(base + ".yaml");

  // The table: one row per pair considered.
  auto landmark_of = [&](const std::string& id) -> const world::Landmark* {
    for (const auto& p : r.proposals)
      if (p.landmark.id == id) return &p.landmark;
    return nullptr;
  };
  std::string csv = csv_row({"addition", "x_m", "y_m", "facing_deg", "start", "goal", "primitive_set", "sweep_point",
                             "before", "before_successes", "repetitions", "after", "after_successes", "covered_before",
                             "covered_after", "plan_after"});
  std::string md = fmt::format("# Landmark advice for {}\n\n", md_cell(r.env.name));
  md += fmt::format("{} candidates ({} relevant to an uncovered pair), {} evaluations, {} re-plans; {} of {} uncovered "
                    "pairs predicted covered, {} confirmed; {} covered pairs lost; {} tasks re-run; {:.1f} s.\n\n",
                    r.candidates, r.relevant, r.evaluations, r.replans, r.predicted, r.uncovered, r.confirmed,
                    r.regressions, r.rerun, r.wall_s);
  md += "| addition | at (m) | predicted | confirmed |\n|---|---|---|---|\n";
  for (const auto& p : r.proposals)
    md += fmt::format("| {} | ({:.2f}, {:.2f}) | {} | {} |\n", md_cell(p.landmark.id), p.landmark.at.x(),
                      p.landmark.at.y(), p.predicted, p.confirmed);
  md += "\n| addition | start | goal | set | sweep point | before | after | covered before | covered after | plan after |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& q : r.pairs) {
    const auto* l = landmark_of(q.addition);
    csv += csv_row({q.addition, l ? num(l->at.x()) : "", l ? num(l->at.y()) : "",
                    l && l->facing ? num(rad2deg(*l->facing)) : "", q.pair.start, q.pair.goal, q.pair.primitive_set,
                    q.pair.sweep_point, q.before, std::to_string(q.before_successes), std::to_string(q.repetitions),
                    q.after, q.after.empty() ? "" : std::to_string(q.after_successes), q.covered_before ? "1" : "0",
                    q.covered_after ? "1" : "0", q.plan_after});
    md += fmt::format("| {} | {} | {} | {} | {} | {} ({}/{}) | {} | {} | {} | {} |\n", md_cell(q.addition),
                      md_cell(q.pair.start), md_cell(q.pair.goal), md_cell(q.pair.primitive_set),
                      md_cell(q.pair.sweep_point), q.before, q.before_successes, q.repetitions,
                      q.after.empty() ? "not re-run" : fmt::format("{} ({}/{})", q.after, q.after_successes, q.repetitions),
                      q.covered_before ? "yes" : "no", q.covered_after ? "yes" : "no", md_cell(q.plan_after));
  }
  md += "\n## What was tried\n\n";
  for (const auto& l : r.log) md += "- " + md_cell(l) + "\n";
  write_text(base + "-advice.csv", csv);
  write_text(base + "-advice.md", md);
  written.push_back(base + "-advice.csv");
  written.push_back(base + "-advice.md");

  // The map: each proposal marked, with lines to the goals it covers.
  std::vector<render::SvgPath> paths;
  for (const auto& p : r.proposals) {
    render::SvgPath sp;
    sp.color = "#2ca02c";
    sp.width_px = 1.0;
    sp.css_class = "proposal";
    for (const auto& q : r.pairs)
      if (q.addition == p.landmark.id && q.covered_after)
        if (const auto* g = r.env.find_goal(q.pair.goal)) sp.points.push_back(p.landmark.at), sp.points.push_back(g->at);
    sp.markers.push_back(p.landmark.at);
    sp.marker_titles.push_back(fmt::format("{}: predicted {}, confirmed {}", p.landmark.id, p.predicted, p.confirmed));
    paths.push_back(std::move(sp));
  }
  write_text(base + "-advice.svg", render::svg_map(r.env, {}, paths));
  written.push_back(base + "-advice.svg");
  return written;
}

}  // namespace deixis::advise
