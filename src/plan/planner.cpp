#include "plan/planner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/angles.hpp"
#include "sensors/camera.hpp"

namespace deixis::plan {

const char* to_string(Status s) {
  switch (s) {
    case Status::found: return "found";
    case Status::unreachable: return "unreachable";
    case Status::no_visible_landmark: return "no_visible_landmark";
    case Status::no_plan: return "no_plan";
  }
  return "unknown";
}

bool EdgeCache::get_or_compute(const std::string& key, Edge& out, const std::function<Edge()>& compute) {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    auto it = map_.find(key);
    if (it == map_.end()) break;
    if (it->second.ready) {
      out = it->second.edge;
      return true;
    }
    done_.wait(lock);  // in flight on another thread (or erased after it threw)
  }
  map_.emplace(key, Slot{});
  lock.unlock();
  Edge e;
  try {
    e = compute();
  } catch (...) {
    lock.lock();
    map_.erase(key);
    done_.notify_all();
    throw;
  }
  lock.lock();
  map_[key] = {e, true};
  done_.notify_all();
  out = e;
  return false;
}

std::size_t EdgeCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return map_.size();
}

Planner::Planner(const sim::Simulator& sim, const geo::FreeSpace& fs, Bounds b, EdgeCache* cache)
    : sim_(sim), fs_(fs), bounds_(b), cache_(cache) {}

namespace {

constexpr int kMaxVerifications = 8;  // goal states whose command list fails the nominal check from the true start

bool has_moving(const world::Environment& env) {
  for (const auto& l : env.landmarks)
    if (l.motion.kind != world::LandmarkMotion::Kind::none) return true;
  return false;
}

struct Quant {
  long long ix, iy, ih, it;
  bool operator==(const Quant&) const = default;
};
struct QuantHash {
  size_t operator()(const Quant& q) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (long long v : {q.ix, q.iy, q.ih, q.it}) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
    return static_cast<size_t>(h);
  }
};

struct Node {
  sim::RobotState state;  // snapped
  int depth = 0;
  double cost = 0;        // m driven so far
  int parent = -1;
  sim::Command via;
};

}  // namespace

std::vector<std::string> Planner::visible_landmarks(const sim::RobotState& s) const {
  const auto& env = sim_.world().env();
  const auto& P = sim_.profile();
  // Within the reach of the head: the cameras can be turned to it.
  const double reach = P.head_pan.max + P.camera_left.max + P.camera.fov / 2;
  std::vector<std::pair<double, std::string>> out;
  const world::Vec2 from(s.x, s.y);
  for (const auto& l : env.landmarks) {
    const world::Vec2 pos = world::landmark_position(l, s.time);
    const double bearing = wrap_pi(std::atan2(pos.y() - s.y, pos.x() - s.x) - s.heading);
    if (std::abs(bearing) > reach) continue;
    if (!sensors::landmark_in_sight(sim_.world(), l, pos, from, P.tracking_range)) continue;
    out.emplace_back((pos - from).norm(), l.id);
  }
  std::sort(out.begin(), out.end());
  std::vector<std::string> ids;
  for (auto& [d, id] : out) ids.push_back(std::move(id));
  return ids;
}

Plan Planner::search(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set,
                     int max_commands) const {
  Plan out;
  const auto& env = sim_.world().env();
  const double q = bounds_.quantum_xy, qh = bounds_.quantum_heading;
  const bool moving = has_moving(env);

  // The reference first: a goal the disc cannot reach is not searched.
  const auto ref = geo::shortest_path(fs_, start.at, goal.at);
  if (!ref.reachable) {
    out.status = Status::unreachable;
    out.detail = fmt::format("no collision-free path for the robot's {:.2f} m disc ({})", fs_.radius(),
                             geo::to_string(ref.status));
    return out;
  }
  out.reference_length_m = ref.length_m;

  const sim::RobotState s0 = sim::start_state(start);
  if (visible_landmarks(s0).empty()) {
    out.status = Status::no_visible_landmark;
    out.detail = "no landmark is in sight of the cameras from the start";
    return out;
  }

  auto quantize = [&](const sim::RobotState& s) {
    return Quant{std::llround(s.x / q), std::llround(s.y / q), std::llround(wrap_pi(s.heading) / qh) % std::llround(2 * kPi / qh),
                 moving ? std::llround(s.time / 0.5) : 0};
  };
  auto snap = [&](const sim::RobotState& s) {
    const Quant k = quantize(s);
    sim::RobotState r;  // stopped, head and cameras centred: the operator re-points from here
    r.x = k.ix * q;
    r.y = k.iy * q;
    r.heading = wrap_pi(k.ih * qh);
    r.time = moving ? k.it * 0.5 : 0.0;
    return r;
  };
  auto in_goal = [&](const sim::RobotState& s) {
    return std::hypot(s.x - goal.at.x(), s.y - goal.at.y()) <= goal.radius;
  };

  // Candidate commands from a state: each primitive of the set on each visible
  // landmark (pairs of nearby landmarks for two-landmark primitives), nearest first.
  auto candidates = [&](const sim::RobotState& s) {
    const auto vis = visible_landmarks(s);  // nearest first
    std::vector<std::pair<size_t, sim::Command>> ranked;  // (rank of the nearest landmark used, command)
    for (const auto& pname : set) {
      const auto* e = sim_.catalog().find(pname);
      // Goals are positions: a primitive that only turns cannot bring one closer.
      if (!e || !e->impl->moves()) continue;
      if (e->impl->landmark_count() == 1) {
        for (size_t i = 0; i < vis.size(); ++i) ranked.push_back({i, {pname, {vis[i]}}});
      } else if (e->impl->landmark_count() == 2) {
        for (size_t i = 0; i < vis.size(); ++i)
          for (size_t j = i + 1; j < vis.size(); ++j) {
            const auto* a = env.find_landmark(vis[i]);
            const auto* b = env.find_landmark(vis[j]);
            const double gap = (world::landmark_position(*a, s.time) - world::landmark_position(*b, s.time)).norm();
            // A pair worth driving between: wider than the robot, narrower than a hall.
            if (gap > 2 * sim_.profile().radius && gap < 4.0) ranked.push_back({j, {pname, {vis[i], vis[j]}}});
          }
      }
    }
    // Nearest landmarks first, every primitive of the set for each, so a larger
    // set never crowds out the commands a smaller set would try.
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<sim::Command> cmds;
    for (auto& [r, c] : ranked) {
      if (static_cast<int>(cmds.size()) >= bounds_.max_candidates) break;
      cmds.push_back(std::move(c));
    }
    return cmds;
  };

  auto edge = [&](const sim::RobotState& from, const sim::Command& c, EdgeCache::Edge& e) {
    const Quant k = quantize(from);
    std::string key = fmt::format("{},{},{},{}|{}", k.ix, k.iy, k.ih, k.it, sim::to_string(c));
    // The true start is not snapped: key it exactly, else a snapped state of
    // another pair in the same cell shares its edges and the order in which
    // tasks ran (threads, shards) would decide the plan.
    const sim::RobotState sn = snap(from);
    if (sn.x != from.x || sn.y != from.y || sn.heading != from.heading || sn.time != from.time)
      key = fmt::format("start {:a},{:a},{:a},{:a}|{}", from.x, from.y, from.heading, from.time, sim::to_string(c));
    auto simulate = [&] {
      sim::RobotState s = from;
      const auto r = sim_.run_command(s, c, nullptr, nullptr, 0);
      out.sim_steps += r.steps;
      return EdgeCache::Edge{r.outcome, s, r.path_length, r.duration, r.min_clearance, r.steps};
    };
    const bool hit = cache_ ? cache_->get_or_compute(key, e, simulate) : (e = simulate(), false);
    ++(hit ? out.cache_hits : out.cache_misses);
  };

  std::vector<Node> nodes;
  std::unordered_map<Quant, double, QuantHash> best;  // place (coarse quantum) -> cheapest (at the lowest depth)
  auto place = [&](const sim::RobotState& s) {
    return Quant{std::llround(s.x / bounds_.dedup_xy), std::llround(s.y / bounds_.dedup_xy),
                 std::llround(wrap_pi(s.heading) / bounds_.dedup_heading) % std::llround(2 * kPi / bounds_.dedup_heading),
                 moving ? std::llround(s.time / 0.5) : 0};
  };
  using Item = std::tuple<int, double, int>;          // depth, cost + heuristic, node index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](const sim::RobotState& s) {
    return std::max(0.0, std::hypot(s.x - goal.at.x(), s.y - goal.at.y()) - goal.radius);
  };
  nodes.push_back({s0, 0, 0.0, -1, {}});
  open.emplace(0, h(s0), 0);
  int verifications = 0;
  std::string last_failure;

  while (!open.empty()) {
    const auto [depth, f, idx] = open.top();
    open.pop();
    (void)f;
    const Node node = nodes[idx];
    if (node.depth > 0 && in_goal(node.state)) {
      // Rebuild the command list and confirm it from the true start (the search
      // ran from snapped states).
      std::vector<sim::Command> cmds;
      for (int i = idx; nodes[i].parent >= 0; i = nodes[i].parent) cmds.push_back(nodes[i].via);
      std::reverse(cmds.begin(), cmds.end());
      sim::Options opt;
      opt.noise = false;
      const auto check = sim_.run(s0, cmds, opt, &goal);
      out.sim_steps += check.steps;
      if (check.outcome == sim::Outcome::reached) {
        out.status = Status::found;
        out.commands = std::move(cmds);
        out.nominal_path_length_m = check.path_length_m;
        out.nominal_time_s = check.sim_time_s;
        out.detail = fmt::format("{} command{} found after {} expansions", out.commands.size(),
                                 out.commands.size() == 1 ? "" : "s", out.expansions);
        return out;
      }
      last_failure = fmt::format("{} failed its nominal check: {}", plan_in_words(cmds, env), check.detail);
      if (++verifications >= kMaxVerifications) {
        out.stopped_by = fmt::format("gave up after {} plans failed their nominal check", kMaxVerifications);
        break;
      }
      continue;
    }
    if (node.depth >= max_commands) continue;
    if (out.expansions >= static_cast<std::uint64_t>(bounds_.max_expansions)) {
      out.stopped_by = fmt::format("the expansion budget (max_expansions {}) ran out", bounds_.max_expansions);
      break;
    }
    ++out.expansions;
    const sim::RobotState from = node.depth == 0 ? node.state : snap(node.state);
    for (const auto& c : candidates(from)) {
      EdgeCache::Edge e;
      edge(from, c, e);
      if (e.outcome != sim::Outcome::reached) continue;
      const Quant k = place(e.end);
      const double cost = node.cost + e.path_length;
      auto it = best.find(k);
      if (it != best.end() && it->second <= cost) continue;
      best[k] = cost;
      nodes.push_back({e.end, node.depth + 1, cost, idx, c});
      open.emplace(node.depth + 1, cost + h(e.end), static_cast<int>(nodes.size()) - 1);
    }
  }
  out.status = Status::no_plan;
  out.detail = fmt::format("no sequence of at most {} commands from [{}] ends inside the goal ({} states expanded{}{})",
                           max_commands, [&] {
                             std::string s;
                             for (size_t i = 0; i < set.size(); ++i) s += (i ? ", " : "") + set[i];
                             return s;
                           }(),
                           out.expansions, out.stopped_by.empty() ? "" : "; " + out.stopped_by,
                           last_failure.empty() ? "" : "; " + last_failure);
  return out;
}

Plan Planner::plan(const world::Start& start, const world::Goal& goal, const std::vector<std::string>& set) const {
  // Widen the set one primitive at a time (its prefixes, in the set's order),
  // each search looking only for plans with fewer commands than the best so
  // far. A larger set then never does worse than a smaller one within the same
  // budget: its extra branching cannot crowd out the plan the smaller set finds.
  Plan best;
  std::uint64_t expansions = 0, steps = 0, hits = 0, misses = 0;
  std::string stopped_by;  // the first search that ended early, and why
  for (size_t n = 1; n <= set.size(); ++n) {
    const std::vector<std::string> prefix(set.begin(), set.begin() + static_cast<std::ptrdiff_t>(n));
    const bool have = best.status == Status::found;
    const int limit = have ? static_cast<int>(best.commands.size()) - 1 : bounds_.max_commands;
    if (limit < 1) break;
    Plan p = search(start, goal, prefix, limit);
    expansions += p.expansions;
    steps += p.sim_steps;
    hits += p.cache_hits;
    misses += p.cache_misses;
    if (stopped_by.empty() && !p.stopped_by.empty()) stopped_by = fmt::format("[{}]: {}", fmt::join(prefix, ", "), p.stopped_by);
    if (p.status == Status::unreachable || p.status == Status::no_visible_landmark) return p;
    if (p.status == Status::found || !have) best = std::move(p);
  }
  if (best.status != Status::found && set.size() > 1)
    best.detail = fmt::format("no sequence of at most {} commands from [{}] ends inside the goal ({} states expanded{})",
                              bounds_.max_commands, fmt::join(set, ", "), expansions,
                              stopped_by.empty() ? "" : "; search " + stopped_by);
  best.expansions = expansions;
  best.sim_steps = steps;
  best.cache_hits = hits;
  best.cache_misses = misses;
  return best;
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
