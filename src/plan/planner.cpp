#include "deixis/plan/planner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/common/stats.hpp"
#include "deixis/sensors/camera.hpp"

namespace deixis::plan {

const char* to_string(Status s) {
  switch (s) {
    case Status::found: return "found";
    case Status::unreachable: return "unreachable";
    case Status::no_visible_landmark: return "no_visible_landmark";
    case Status::no_plan: return "no_plan";
    case Status::budget_exhausted: return "budget_exhausted";
  }
  return "unknown";
}

const char* to_string(Fallback f) {
  switch (f) {
    case Fallback::none: return "none";
    case Fallback::greedy: return "greedy";
  }
  return "unknown";
}

namespace {

// The greedy fallback's order: a command's target's distance from the goal
// plus this much per command so far (m), so that of two routes toward the
// goal the one with fewer commands goes first (0.5 simulated the fewest
// steps of 0.5, 2, 4 and 8 m on experiments/bench-plan.yaml; docs/performance.md).
constexpr double kGreedyMetresPerCommand = 0.5;

std::atomic<std::uint64_t> g_simulated_steps{0};  // relaxed: a statistic, never a result

// max_commands: auto. A command moves the robot at most about a tracking
// range; in real rooms (detours, landmarks off the route) about half of one,
// hence two commands per tracking range of the shortest path, plus two for
// the first and last legs. The cap keeps a long corridor's search finite.
constexpr double kAutoCommandsPerTrackingRange = 2.0;
constexpr int kAutoExtraCommands = 2;
constexpr int kAutoMaxCommands = 24;

bool has_moving(const world::Environment& env) {
  for (const auto& l : env.landmarks)
    if (l.motion.kind != world::LandmarkMotion::Kind::none) return true;
  return false;
}

// A place: the planner's model counts states this close as one.
struct Place {
  long long ix, iy, ih, it;
  bool operator==(const Place&) const = default;
};
struct PlaceHash {
  size_t operator()(const Place& p) const {
    StableHasher h;
    h.add(static_cast<std::uint64_t>(p.ix)).add(static_cast<std::uint64_t>(p.iy));
    h.add(static_cast<std::uint64_t>(p.ih)).add(static_cast<std::uint64_t>(p.it));
    return static_cast<size_t>(h.digest());
  }
};

struct Node {
  sim::RobotState state;  // the actual end state of the command that led here
  int depth = 0;          // commands so far
  double cost = 0;        // m driven so far
  int parent = -1;
  sim::Command via;
};

// Every field of a state, exactly (its bits): an edge is cached only for the
// very same state. Raw bytes, not text: 96 of them against about 250 in hex
// floats, and a large group's cache holds hundreds of thousands.
std::string state_key(const sim::RobotState& s) {
  const double f[] = {s.x,          s.y,          s.heading,          s.heading_rate,      s.speed,      s.cam_left.angle,
                      s.cam_left.velocity, s.cam_right.angle, s.cam_right.velocity, s.head.angle, s.head.velocity, s.time};
  return std::string(reinterpret_cast<const char*>(f), sizeof f);
}

std::string commands_key(const std::vector<sim::Command>& cmds) {
  std::string k;
  for (const auto& c : cmds) k += sim::to_string(c) + ";";
  return k;
}

std::vector<std::string> sorted_set(std::vector<std::string> set) {
  std::sort(set.begin(), set.end());
  set.erase(std::unique(set.begin(), set.end()), set.end());
  return set;
}

// A candidate plan and how it validated.
struct Candidate {
  std::vector<sim::Command> commands;
  Validation v;
  std::string from;  // "" own search, else the subset set's name
  std::string search;  // the search that found it (Plan::search)
};

// Robustness first (lower bound), then fewer commands, then a shorter nominal path.
bool better(const Candidate& a, const Candidate& b) {
  if (a.v.accepted != b.v.accepted) return a.v.accepted;
  if (a.v.lower != b.v.lower) return a.v.lower > b.v.lower;
  if (a.commands.size() != b.commands.size()) return a.commands.size() < b.commands.size();
  return a.v.nominal_path_length_m < b.v.nominal_path_length_m;
}

std::string cut_name(const std::string& budget) {
  return budget == "max_validated" ? "planner.max_validated candidates" : "the budget " + budget;
}

// The words for a found plan that was never accepted, when the search was cut.
std::string cut_words(const std::string& budget) {
  if (budget.empty()) return "";
  return fmt::format("; unknown whether a robust plan exists: the search stopped at {} before one was accepted",
                     cut_name(budget));
}

}  // namespace

std::uint64_t simulated_steps() { return g_simulated_steps.load(std::memory_order_relaxed); }

Planner::Planner(const sim::Simulator& sim, const geo::FreeSpace& fs, Bounds b, EdgeCache* cache, PlanMemo* memo)
    : sim_(sim), fs_(fs), bounds_(b), cache_(cache), memo_(memo) {
  if (!memo_) {
    own_memo_ = std::make_unique<PlanMemo>();
    memo_ = own_memo_.get();
  }
}

std::vector<const world::Landmark*> Planner::visible(const sim::RobotState& s) const {
  const auto& env = sim_.world().env();
  const auto& P = sim_.profile();
  // Within the reach of the head: the cameras can be turned to it.
  const double reach = P.head_pan.max + P.camera_left.max + P.camera.fov / 2;
  const double range2 = P.tracking_range * P.tracking_range;
  std::vector<std::pair<double, const world::Landmark*>> out;
  const world::Vec2 from(s.x, s.y);
  for (const auto& l : env.landmarks) {
    const world::Vec2 pos = world::landmark_position(l, s.time);
    // The range first (landmark_in_sight tests it too): an imported map has
    // a thousand landmarks, nearly all out of range.
    if ((pos - from).squaredNorm() > range2) continue;
    const double bearing = wrap_pi(std::atan2(pos.y() - s.y, pos.x() - s.x) - s.heading);
    if (std::abs(bearing) > reach) continue;
    if (!sensors::landmark_in_sight(sim_.world(), l, pos, from, P.tracking_range)) continue;
    out.emplace_back((pos - from).norm(), &l);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second->id < b.second->id;
  });
  std::vector<const world::Landmark*> ls;
  ls.reserve(out.size());
  for (const auto& [d, l] : out) ls.push_back(l);
  return ls;
}

std::vector<std::string> Planner::visible_landmarks(const sim::RobotState& s) const {
  std::vector<std::string> ids;
  for (const auto* l : visible(s)) ids.push_back(l->id);
  return ids;
}

// Made rank by rank in the header's order, so that a state that sees fifty
// landmarks (an imported map) does not build their 1,225 pairs to keep forty.
std::vector<sim::Command> Planner::candidates(const sim::RobotState& s, const std::vector<std::string>& set,
                                             bool* cut) const {
  const auto vis = visible(s);
  std::vector<std::pair<const std::string*, int>> prims;  // (name, landmark count)
  for (const auto& pname : set) {
    const auto* e = sim_.catalog().find(pname);
    // Goals are positions: a primitive that only turns cannot bring one closer.
    const int n = e ? e->impl->landmark_count() : 0;
    if (e && e->impl->moves() && (n == 1 || n == 2)) prims.emplace_back(&pname, n);
  }
  const auto keep = static_cast<size_t>(std::max(0, bounds_.max_candidates));
  const size_t cap = keep + (cut ? 1 : 0);  // one more, to tell whether any was left out
  std::vector<sim::Command> cmds;
  for (size_t j = 0; j < vis.size() && cmds.size() < cap; ++j)
    for (size_t p = 0; p < prims.size() && cmds.size() < cap; ++p) {
      const std::string& pname = *prims[p].first;
      if (prims[p].second == 1) {
        cmds.push_back({pname, {vis[j]->id}});
        continue;
      }
      const world::Vec2 b = world::landmark_position(*vis[j], s.time);
      for (size_t i = 0; i < j && cmds.size() < cap; ++i) {
        const double w = (world::landmark_position(*vis[i], s.time) - b).norm();
        if (w > 2 * sim_.profile().radius && w < bounds_.max_gap) cmds.push_back({pname, {vis[i]->id, vis[j]->id}});
      }
    }
  if (cut) *cut = cmds.size() > keep;
  if (cmds.size() > keep) cmds.pop_back();
  return cmds;
}

double Planner::reach(const std::vector<std::string>& set) const {
  const auto& P = sim_.profile();
  double d = 0;
  for (const auto& name : set) {
    const auto* e = sim_.catalog().find(name);
    if (!e || !e->impl->moves()) continue;
    // Never farther than the top speed for the command's whole time-out; with
    // landmarks that stand still, the primitive's own (tighter) bound.
    const double kinematic = P.max_speed * e->params.timeout;
    const double own = has_moving(sim_.world().env()) ? kinematic : e->impl->reach(e->params, P.tracking_range);
    d = std::max(d, std::min(kinematic, own));
  }
  return d;
}

int Planner::command_bound(double reference_length_m) const {
  if (!bounds_.max_commands_auto || reference_length_m < 0) return bounds_.max_commands;
  const double per = sim_.profile().tracking_range / kAutoCommandsPerTrackingRange;
  const int k = static_cast<int>(std::ceil(reference_length_m / per)) + kAutoExtraCommands;
  return std::clamp(k, bounds_.max_commands, std::max(bounds_.max_commands, kAutoMaxCommands));
}

Validation Planner::validate(const world::Start& start, const world::Goal& goal, const std::vector<sim::Command>& cmds,
                             std::uint64_t pair_seed) const {
  const std::string key = fmt::format("{}|{}|{}|{}", hex64(pair_seed), start.id, goal.id, commands_key(cmds));
  Validation out;
  memo_->validations.get_or_compute(key, out, [&] {
    Validation v;
    const sim::RobotState s0 = sim::start_state(start);
    // The plan's own noise-free run (as the search saw it): no episode budget,
    // so a plan that exists is found even if the evaluation's budget ends it.
    sim::Options nominal;
    nominal.noise = false;
    const auto n = sim_.run(s0, cmds, nominal, &goal);
    v.steps += n.steps;
    v.nominal_reached = n.outcome == sim::Outcome::reached;
    v.nominal_path_length_m = n.path_length_m;
    v.nominal_time_s = n.sim_time_s;
    if (!bounds_.validate_noise) {
      g_simulated_steps.fetch_add(v.steps, std::memory_order_relaxed);
      v.runs = 1;
      v.successes = v.nominal_reached ? 1 : 0;
      v.lower = v.successes;  // deterministic: no uncertainty
      v.accepted = v.nominal_reached;
      return v;
    }
    const int N = bounds_.validation_runs;
    // The fewest successes out of N whose lower bound meets the threshold:
    // the sequential test stops as soon as that is reached or out of reach.
    int needed = N + 1;
    for (int s = 0; s <= N; ++s)
      if (wilson(s, N).lo >= bounds_.min_success) {
        needed = s;
        break;
      }
    if (!v.nominal_reached) {  // not a plan: nothing to judge
      g_simulated_steps.fetch_add(v.steps, std::memory_order_relaxed);
      return v;
    }
    for (int k = 0; k < N; ++k) {
      // Decided either way: stop. (A threshold no N runs can meet runs them
      // all: the lower bound still ranks the candidates.)
      if (v.successes >= needed || (needed <= N && v.successes + (N - k) < needed)) break;
      StableHasher h;
      h.add(std::string_view("deixis.validate.v1")).add(pair_seed).add(commands_key(cmds)).add(static_cast<std::uint64_t>(k));
      sim::Options opt;
      opt.max_steps = bounds_.rollout_max_steps;
      opt.max_time = bounds_.rollout_max_time_s;
      opt.noise = true;
      opt.seed = h.digest();
      const auto r = sim_.run(s0, cmds, opt, &goal);
      v.steps += r.steps;
      ++v.runs;
      if (r.outcome == sim::Outcome::reached) ++v.successes;
    }
    v.lower = v.runs > 0 ? wilson(v.successes, v.runs).lo : 0.0;
    v.accepted = v.successes >= needed;
    g_simulated_steps.fetch_add(v.steps, std::memory_order_relaxed);
    return v;
  });
  return out;
}

// One lazy A* for a pair and a set (Planner::search). The open list holds
// commands not yet simulated, each with an optimistic count of the commands
// its plan needs in all (f). A command is simulated only when it reaches the
// top; the state it ends in is then expanded at once, which costs no
// simulation (its commands are queued). `out` collects the counters.
struct Planner::Search {
  struct Pending {
    int parent;  // node the command starts from
    sim::Command cmd;
  };
  // (f, deeper first, the target's distance from the goal, cost driven so
  // far, first queued). f is admissible (the proofs rest on it); within one f
  // the command whose target is nearest the goal goes first, since a command
  // ends near its target whatever its bound allows. The greedy fallback
  // queues (0, 0, that distance plus kGreedyMetresPerCommand per command,
  // ...): best first toward the goal; f still decides what is queued at all,
  // so its open list empties only when the same bounded model is exhausted.
  using Item = std::tuple<int, int, double, double, int>;

  const Planner& pl;
  const world::Start& start;
  const world::Goal& goal;
  const std::vector<std::string>& set;
  std::uint64_t pair_seed;
  bool moving;  // some landmark moves: places include time, end radii do not hold
  double D;     // m, the farthest one command of the set moves the robot
  int K;        // the command bound
  Plan& out;
  bool greedy;                     // the fallback's order (else fewest commands)
  std::uint64_t expansions0 = 0;   // out's counts when this search began: each search has its own budgets
  std::uint64_t steps0 = 0;
  std::string first_cut;           // greedy: what cut the fewest-commands search before it (Plan::budget's words)

  std::vector<Node> nodes;
  std::vector<Pending> pending;
  std::unordered_map<Place, int, PlaceHash> depth_of;  // place -> lowest depth it was reached at
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  std::vector<Candidate> found;

  double gap(const sim::RobotState& s) const {
    return std::max(0.0, std::hypot(s.x - goal.at.x(), s.y - goal.at.y()) - goal.radius);
  }
  bool in_goal(const sim::RobotState& s) const { return std::hypot(s.x - goal.at.x(), s.y - goal.at.y()) <= goal.radius; }
  // Admissible: a command moves the robot at most D, and every plan from a
  // state needs at least one more command.
  int h(const sim::RobotState& s) const {
    return D > 0 ? std::max(1, static_cast<int>(std::ceil(gap(s) / D - 1e-9))) : 1;
  }
  int commands_to(double gap_m) const { return D > 0 ? static_cast<int>(std::ceil(gap_m / D - 1e-9)) : 0; }
  Place place(const sim::RobotState& s) const {
    const double qh = pl.bounds_.dedup_heading;
    const long long turns = std::max(1LL, std::llround(2 * kPi / qh));
    const long long ih = ((std::llround(wrap_pi(s.heading) / qh) % turns) + turns) % turns;  // -pi and pi: one cell
    return Place{std::llround(s.x / pl.bounds_.dedup_xy), std::llround(s.y / pl.bounds_.dedup_xy), ih,
                 moving ? std::llround(s.time / pl.bounds_.dedup_time) : 0};
  }

  std::vector<sim::Command> candidates(const sim::RobotState& s) {
    bool cut = false;
    auto cmds = pl.candidates(s, set, &cut);
    out.capped += cut ? 1 : 0;
    return cmds;
  }

  EdgeCache::Edge edge(const sim::RobotState& from, const sim::Command& c) {
    EdgeCache::Edge e;
    auto simulate = [&] {
      sim::RobotState s = from;
      const auto r = pl.sim_.run_command(s, c, nullptr, nullptr, 0);
      g_simulated_steps.fetch_add(r.steps, std::memory_order_relaxed);
      return EdgeCache::Edge{r.outcome, s, r.path_length, r.duration, r.min_clearance, r.steps};
    };
    const bool hit = pl.cache_ ? pl.cache_->get_or_compute(state_key(from) + "|" + sim::to_string(c), e, simulate)
                               : (e = simulate(), false);
    ++(hit ? out.cache_hits : out.cache_misses);
    out.sim_steps += e.steps;  // counted whether cached or not: the budget must not depend on other tasks
    return e;
  }

  // A command's target point at time t: its landmark, or the midpoint of two.
  world::Vec2 target(const sim::Command& c, double t) const {
    std::vector<const world::Landmark*> ls;
    for (const auto& id : c.landmarks) ls.push_back(pl.sim_.world().find_landmark(id));
    return pl.sim_.target_point(ls, t);
  }
  double target_gap(const Node& from, const sim::Command& c) const {
    const world::Vec2 t = target(c, from.state.time);
    return std::max(0.0, std::hypot(t.x() - goal.at.x(), t.y() - goal.at.y()) - goal.radius);
  }
  double end_radius(const sim::Command& c) const {
    const auto* e = pl.sim_.catalog().find(c.primitive);
    return e->impl->end_radius(e->params, pl.sim_.profile().tracking_range);
  }
  // What a command could do at best: end within its end radius of its target
  // (landmarks standing still), and never farther than D from where it starts.
  double optimistic_gap(const Node& from, const sim::Command& c, double to_target_gap) const {
    double g = std::max(0.0, gap(from.state) - D);
    if (!moving) g = std::max(g, to_target_gap - end_radius(c));
    return g;
  }

  void expand(int idx) {
    ++out.expansions;
    const int d = nodes[idx].depth + 1;
    for (auto& c : candidates(nodes[idx].state)) {
      const double tg = target_gap(nodes[idx], c);
      const int f = d + commands_to(optimistic_gap(nodes[idx], c, tg));
      if (f > K) continue;  // no plan through it within the bound
      pending.push_back({idx, std::move(c)});
      const int seq = static_cast<int>(pending.size()) - 1;
      if (greedy) open.emplace(0, 0, tg + kGreedyMetresPerCommand * d, nodes[idx].cost, seq);
      else open.emplace(f, -d, tg, nodes[idx].cost, seq);
    }
  }

  std::vector<sim::Command> rebuild(int idx, const sim::Command& last) const {
    std::vector<sim::Command> cmds{last};
    for (int i = idx; nodes[i].parent >= 0; i = nodes[i].parent) cmds.push_back(nodes[i].via);
    std::reverse(cmds.begin(), cmds.end());
    return cmds;
  }

  // The model's bounds (Primitive::reach, end_radius): a command beyond them
  // is not counted (and the first such is kept as an example).
  bool beyond_bounds(const Node& from, const sim::Command& c, const EdgeCache::Edge& e) {
    const world::Vec2 t = target(c, e.end.time);
    const double moved = std::hypot(e.end.x - from.state.x, e.end.y - from.state.y);
    const double off = std::hypot(e.end.x - t.x(), e.end.y - t.y());
    const double R = end_radius(c);
    if (!(moved > D + 1e-9 || (!moving && off > R + 1e-9))) return false;
    if (out.excluded++ == 0)
      out.excluded_example = fmt::format("{} ended {:.2f} m from its target after moving {:.2f} m (bounds {:.2f} m, {:.2f} m)",
                                         sim::to_string(c), off, moved, R, D);
    return true;
  }

  // A complete candidate, judged from the true start under noise. True when
  // the search is done: candidates come in order of length, so none later can
  // beat an accepted plan that no run failed. (The sequential test stops an
  // accepted run at the successes it needs, so no failure means the highest
  // lower bound there is.) The greedy fallback stops at its first accepted
  // plan, and has no candidate cap (its budgets bound it).
  bool take_candidate(int idx, const sim::Command& c) {
    Candidate cand{rebuild(idx, c), {}, "", greedy ? "greedy" : "fewest_commands"};
    cand.v = pl.validate(start, goal, cand.commands, pair_seed);
    ++out.candidates;
    out.rollouts += static_cast<std::uint64_t>(pl.bounds_.validate_noise ? cand.v.runs : 0);
    out.rollout_steps += cand.v.steps;
    out.sim_steps += cand.v.steps;
    bool done = false;
    if (cand.v.nominal_reached) {
      found.push_back(std::move(cand));
      const auto& v = found.back().v;
      if (v.accepted && (greedy || v.successes == v.runs)) done = true;
    }
    if (done) return true;
    if (greedy || out.candidates < pl.bounds_.max_validated) return false;
    out.budget = "max_validated";  // stopped before a plan was accepted: a robust one may still exist
    return true;
  }

  void run(const sim::RobotState& s0) {
    out.best_distance_m = out.best_distance_m < 0 ? gap(s0) : std::min(out.best_distance_m, gap(s0));
    nodes.reserve(1024);
    nodes.push_back({s0, 0, 0.0, -1, {}});
    depth_of[place(s0)] = 0;
    if (h(s0) <= K) expand(0);
    while (!open.empty()) {
      const int pi = std::get<4>(open.top());
      open.pop();
      if (out.sim_steps - steps0 >= pl.bounds_.max_plan_steps) {
        out.budget = "max_plan_steps";
        return;
      }
      const int idx = pending[pi].parent;
      const sim::Command c = pending[pi].cmd;
      const Node from = nodes[idx];  // a copy: expand() may grow `nodes`
      const auto e = edge(from.state, c);
      if (e.outcome != sim::Outcome::reached || beyond_bounds(from, c, e)) continue;
      out.best_distance_m = std::min(out.best_distance_m, gap(e.end));
      const int d = from.depth + 1;
      if (in_goal(e.end) && take_candidate(idx, c)) return;
      if (d + h(e.end) > K) continue;  // cannot reach the goal within the bound from there
      const Place p = place(e.end);
      auto it = depth_of.find(p);
      if (it != depth_of.end() && it->second <= d) continue;
      if (out.expansions - expansions0 >= pl.bounds_.max_expansions) {
        out.budget = "max_expansions";
        return;
      }
      depth_of[p] = d;
      nodes.push_back({e.end, d, from.cost + e.path_length, idx, c});
      expand(static_cast<int>(nodes.size()) - 1);
    }
  }

  // The status and its words: the best candidate found, else unknown (a
  // budget ran out), else proved none within the bound.
  void conclude() {
    if (!found.empty()) {
      const auto best = std::min_element(found.begin(), found.end(), better);
      out.status = Status::found;
      out.commands = best->commands;
      out.validation = best->v;
      out.nominal_path_length_m = best->v.nominal_path_length_m;
      out.nominal_time_s = best->v.nominal_time_s;
      // A budget or the candidate cap that stopped the search before a plan
      // was accepted stays: whether a robust plan exists is then unknown.
      if (best->v.accepted) out.budget.clear();
      out.detail = fmt::format("{} command{}, {}/{} validation runs reached the goal (lower bound {:.2f}{}); {} candidate{} "
                               "after {} expansions{}{}",
                               out.commands.size(), out.commands.size() == 1 ? "" : "s", best->v.successes, best->v.runs,
                               best->v.lower, best->v.accepted ? ", accepted" : ", below planner.min_success",
                               out.candidates, out.candidates == 1 ? "" : "s", out.expansions,
                               greedy ? fmt::format("; the fewest-commands search stopped at {} before a plan was "
                                                    "accepted, and this is the greedy fallback's choice: not known to "
                                                    "have the fewest commands",
                                                    cut_name(first_cut))
                                      : "",
                               cut_words(out.budget));
      return;
    }
    if (!out.budget.empty()) {
      out.status = Status::budget_exhausted;
      out.detail = fmt::format("unknown: the budget {} ran out after {} expansions and {} control steps{}; closest "
                               "approach {:.2f} m from the goal",
                               out.budget, out.expansions, out.sim_steps,
                               greedy ? fmt::format(" (the fewest-commands search stopped at {}, then the greedy "
                                                    "fallback at its own)",
                                                    cut_name(first_cut))
                                      : "",
                               out.best_distance_m);
      return;
    }
    out.status = Status::no_plan;
    // The proof is about the model, in which states in one place are one
    // state (the first to reach it): say so, with the place's size.
    // The candidate cap is part of the model too: say where it left commands out.
    out.detail = fmt::format("proved: no sequence of at most {} commands from [{}] ends inside the goal, states within "
                             "{:g} m and {:g} deg taken as one ({} states expanded{}; closest approach {:.2f} m{}{})",
                             K, fmt::join(set, ", "), pl.bounds_.dedup_xy, rad2deg(pl.bounds_.dedup_heading),
                             out.expansions,
                             greedy ? fmt::format(", the bounds exhausted by the greedy fallback after the "
                                                  "fewest-commands search stopped at {}",
                                                  cut_name(first_cut))
                                    : "",
                             out.best_distance_m,
                             out.excluded ? fmt::format("; {} commands beyond the model's bounds not counted, e.g. {}",
                                                        out.excluded, out.excluded_example)
                                          : "",
                             out.capped ? fmt::format("; at {} of the {} states expanded more commands were in sight "
                                                      "than planner.max_candidates ({}): only the nearest were tried",
                                                      out.capped, out.expansions, pl.bounds_.max_candidates)
                                        : "");
  }
};

Plan Planner::search(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set,
                     std::uint64_t pair_seed, int length_limit, bool may_fall_back) const {
  Plan out;
  const auto& env = sim_.world().env();

  // The reference first: a goal the disc cannot reach is not searched.
  const auto ref = geo::shortest_path(fs_, start.at, goal.at);
  if (!ref.reachable) {
    out.status = Status::unreachable;
    out.detail = fmt::format("no collision-free path for the robot's {:.2f} m disc ({})", fs_.radius(),
                             geo::to_string(ref.status));
    return out;
  }
  out.reference_length_m = ref.length_m;
  out.max_commands = command_bound(ref.length_m);

  const sim::RobotState s0 = sim::start_state(start);
  if (visible_landmarks(s0).empty()) {
    out.status = Status::no_visible_landmark;
    out.detail = "no landmark is in sight of the cameras from the start";
    return out;
  }

  const int K = std::min(out.max_commands, length_limit);
  Search s{*this, start, goal, set, pair_seed, has_moving(env), reach(set), K, out, false, 0, 0, "", {}, {}, {}, {}, {}};
  s.run(s0);
  s.conclude();
  out.search = "fewest_commands";
  // Cut before a plan was accepted, and no subset has one: the pair's answer
  // is unknown so far. The greedy fallback searches the same bounded model
  // again, with budgets of its own, and judges its candidates beside the
  // first search's. (Where a subset's plan was accepted the answer is known,
  // and the fallback is not worth its time: it seeks a robust plan, not a
  // shorter one.)
  if (may_fall_back && bounds_.fallback == Fallback::greedy && !out.budget.empty()) {
    Search g{*this, start, goal, set, pair_seed, has_moving(env), reach(set), K, out, true, out.expansions,
             out.sim_steps, out.budget, {}, {}, {}, {}, {}};
    out.budget.clear();
    g.found = std::move(s.found);
    g.run(s0);
    g.conclude();
    out.search = "greedy";
  }
  return out;
}

Plan Planner::plan(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set,
                   std::uint64_t pair_seed) const {
  const auto key_set = sorted_set(set);
  const std::string key = fmt::format("{}|{}|{}|{}", hex64(pair_seed), start.id, goal.id, fmt::join(key_set, ","));
  Plan out;
  memo_->plans.get_or_compute(key, out, [&] {
    // A superset considers the plan each named subset chooses (same pair, same
    // validation seeds), so its choice is never less robust. A subset's plan
    // that was accepted without a failed rollout cannot be beaten by a longer
    // plan, so the superset's own search stops at its length.
    std::vector<Candidate> subs;
    int limit = std::numeric_limits<int>::max();
    bool sub_accepted = false;  // the pair has a robust plan already: its answer is known
    for (const auto& [name, prims] : sim_.catalog().sets) {
      const auto sub = sorted_set(prims);
      if (sub.size() >= key_set.size() || !std::includes(key_set.begin(), key_set.end(), sub.begin(), sub.end()))
        continue;
      const Plan p = plan(start, goal, prims, pair_seed);
      if (p.status != Status::found) continue;
      subs.push_back({p.commands, p.validation, name, p.search});
      sub_accepted = sub_accepted || p.validation.accepted;
      if (p.validation.accepted && p.validation.successes == p.validation.runs)
        limit = std::min(limit, static_cast<int>(p.commands.size()));
    }
    Plan own = search(start, goal, set, pair_seed, limit, !sub_accepted);
    if (own.status == Status::unreachable || own.status == Status::no_visible_landmark) return own;
    Candidate best;
    bool have = own.status == Status::found;
    if (have) best = {own.commands, own.validation, "", own.search};
    for (const auto& c : subs)
      if (!have || better(c, best)) best = c, have = true;
    if (have && !best.from.empty()) {
      own.status = Status::found;
      own.commands = best.commands;
      own.validation = best.v;
      own.nominal_path_length_m = best.v.nominal_path_length_m;
      own.nominal_time_s = best.v.nominal_time_s;
      if (best.v.accepted) own.budget.clear();  // else this set's own search says whether it was cut
      own.chosen_from = best.from;
      own.search = best.search;  // the plan's own origin: a subset's greedy plan is not known to be the shortest
      // The figures beside this text (expansions, candidates) are this set's
      // own search, not the subset's: say so, with those numbers.
      own.detail = fmt::format("{} command{} (the plan of subset {}), {}/{} validation runs reached the goal (lower "
                               "bound {:.2f}{}); this set's own search: {} candidate{} after {} expansions",
                               own.commands.size(), own.commands.size() == 1 ? "" : "s", best.from, best.v.successes,
                               best.v.runs, best.v.lower, best.v.accepted ? ", accepted" : ", below planner.min_success",
                               own.candidates, own.candidates == 1 ? "" : "s", own.expansions) +
                   cut_words(own.budget);
    }
    return own;
  });
  return out;
}

geo::FreeSpace build_free_space(const world::Environment& env, double radius) {
  std::vector<geo::Ring> rings;
  rings.reserve(env.obstacles.size());
  for (const auto& o : env.obstacles) rings.push_back(o.polygon);
  return geo::build_free_space(env.boundary, rings, radius);
}

std::string plan_in_words(const std::vector<sim::Command>& commands, const world::Environment& env) {
  auto label = [&](const std::string& id) {
    const auto* l = env.find_landmark(id);
    return l && !l->label.empty() ? fmt::format("the {}", l->label) : id;
  };
  std::string out;
  for (size_t i = 0; i < commands.size(); ++i) {
    const auto& c = commands[i];
    const std::string& p = c.primitive;
    std::string phrase;
    if (p == "approach") phrase = fmt::format("approach {}", label(c.landmarks[0]));
    else if (p == "pass_left") phrase = fmt::format("pass left of {}", label(c.landmarks[0]));
    else if (p == "pass_right") phrase = fmt::format("pass right of {}", label(c.landmarks[0]));
    else if (p == "go_between" && c.landmarks.size() == 2)
      phrase = fmt::format("go between {} and {}", label(c.landmarks[0]), label(c.landmarks[1]));
    else if (p == "face") phrase = fmt::format("face {}", label(c.landmarks[0]));
    else {
      phrase = p;
      for (const auto& l : c.landmarks) phrase = fmt::format("{} {}", phrase, label(l));
    }
    out = i == 0 ? phrase : fmt::format("{}, then {}", out, phrase);
  }
  return out;
}

}  // namespace deixis::plan
