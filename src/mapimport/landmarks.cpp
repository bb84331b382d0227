#include "deixis/mapimport/landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "deixis/common/rng.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/world/world.hpp"

namespace deixis::mapimport {
namespace {

using geo::Vec2;

// A corner of the walls that juts into free space, and the direction it faces (unit).
struct Corner {
  Vec2 at, facing;
};

// A wall edge with the free side to its `normal` (unit).
struct Wall {
  Vec2 a, b, normal;
};

// Rings with the solid on a known side: obstacles are solid inside, the boundary outside.
void collect(const geo::Ring& r, bool solid_inside, std::vector<Corner>& corners, std::vector<Wall>& walls) {
  const size_t n = r.size();
  const double orient = geo::signed_area(r) > 0 ? 1.0 : -1.0;  // +1 counter-clockwise
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = r[(i + n - 1) % n];
    const Vec2& v = r[i];
    const Vec2& q = r[(i + 1) % n];
    const Vec2 u = v - p, w = q - v;
    const double turn = orient * geo::cross(u.x(), u.y(), w.x(), w.y());  // > 0: convex vertex of the ring
    // The solid's angle is below 180 degrees: an obstacle's convex vertex, the boundary's reflex one.
    if ((solid_inside && turn > 1e-12) || (!solid_inside && turn < -1e-12)) {
      const Vec2 into_solid = (p - v).normalized() + (q - v).normalized();
      if (into_solid.norm() > 1e-12) corners.push_back({v, -into_solid.normalized()});
    }
    // Left normal of a counter-clockwise ring points inside.
    Vec2 left(-w.y(), w.x());
    left = left.normalized() * orient;
    walls.push_back({v, q, solid_inside ? Vec2(-left) : left});
  }
}

// Points bucketed on a square lattice: neighbours within `cell` cost a 3 x 3 block look-up.
class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell > 0 ? cell : 1.0) {}
  void add(Vec2 p, size_t id) { map_[key(cx(p.x()), cy(p.y()))].push_back({p, id}); }
  // Calls f(point, id) for every point within `cell` of p (and a few farther).
  template <class F>
  void near(Vec2 p, F&& f) const {
    const long x = cx(p.x()), y = cy(p.y());
    for (long a = x - 1; a <= x + 1; ++a)
      for (long b = y - 1; b <= y + 1; ++b)
        if (auto it = map_.find(key(a, b)); it != map_.end())
          for (const auto& [q, id] : it->second) f(q, id);
  }

 private:
  long cx(double x) const { return static_cast<long>(std::floor(x / cell_)); }
  long cy(double y) const { return static_cast<long>(std::floor(y / cell_)); }
  static std::uint64_t key(long a, long b) {
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffu);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::pair<Vec2, size_t>>> map_;
};

}  // namespace

std::vector<world::Landmark> auto_landmarks(const world::Environment& env, const LandmarkOptions& opt) {
  std::vector<Corner> corners;
  std::vector<Wall> walls;
  collect(env.boundary, false, corners, walls);
  for (const auto& o : env.obstacles) collect(o.polygon, true, corners, walls);
  const world::World w(env);
  const double probe = 1e-3;  // m: a target's front must be free (not a corner where two solids touch)
  auto front_free = [&](Vec2 p, Vec2 f) { return w.in_free_space(p + probe * f, 0.0); };
  std::vector<char> usable(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) usable[i] = front_free(corners[i].at, corners[i].facing);

  std::vector<world::Landmark> out;
  PointHash placed(opt.min_separation_m);
  auto far_enough = [&](Vec2 p) {
    bool ok = true;
    placed.near(p, [&](Vec2 q, size_t) { ok = ok && (q - p).norm() >= opt.min_separation_m; });
    return ok;
  };
  auto add = [&](std::string id, std::string label, Vec2 at, Vec2 facing) {
    placed.add(at, out.size());
    world::Landmark l;
    l.id = std::move(id);
    l.label = std::move(label);
    l.at = at;
    l.facing = std::atan2(facing.y(), facing.x());
    out.push_back(std::move(l));
  };

  // Doors: two corners a door's width apart that face each other and the same side of the gap,
  // with free space between them. Each corner pairs with its nearest such partner, both ways.
  // Both faces of a thin wall's doorway get their jambs, however close: each is seen from its own side.
  std::vector<char> is_jamb(corners.size(), 0);
  if (opt.doors) {
    std::vector<long> partner(corners.size(), -1);
    std::vector<double> dist(corners.size(), 1e300);
    PointHash hash(opt.door_max_m);
    for (size_t i = 0; i < corners.size(); ++i)
      if (usable[i]) hash.add(corners[i].at, i);
    for (size_t i = 0; i < corners.size(); ++i) {
      if (!usable[i]) continue;
      // In index order, so ties between equally near partners go the same way every time.
      std::vector<size_t> cand;
      hash.near(corners[i].at, [&](Vec2, size_t k) { cand.push_back(k); });
      std::sort(cand.begin(), cand.end());
      for (size_t k : cand) {
        if (k == i) continue;
        const Vec2 d = corners[k].at - corners[i].at;
        const double len = d.norm();
        if (len < opt.door_min_m || len > opt.door_max_m || len >= dist[i]) continue;
        const Vec2 n(-d.y(), d.x());
        const Vec2 &fi = corners[i].facing, &fk = corners[k].facing;
        if (fi.dot(d) <= 0 || fk.dot(-d) <= 0 || (fi.dot(n) > 0) != (fk.dot(n) > 0)) continue;
        if (!w.in_free_space((corners[i].at + corners[k].at) / 2, 0.0) || !w.line_of_sight(corners[i].at, corners[k].at))
          continue;
        dist[i] = len, partner[i] = static_cast<long>(k);
      }
    }
    int doors = 0;
    for (size_t i = 0; i < corners.size(); ++i) {
      const long k = partner[i];
      if (k < 0 || static_cast<size_t>(k) < i || partner[static_cast<size_t>(k)] != static_cast<long>(i)) continue;
      ++doors;
      is_jamb[i] = is_jamb[static_cast<size_t>(k)] = 1;
      add(fmt::format("jamb_{}a", doors), fmt::format("Door {} jamb a", doors), corners[i].at, corners[i].facing);
      add(fmt::format("jamb_{}b", doors), fmt::format("Door {} jamb b", doors), corners[static_cast<size_t>(k)].at,
          corners[static_cast<size_t>(k)].facing);
    }
  }
  if (opt.signs && opt.sign_spacing_m > 0) {
    int signs = 0;
    for (const auto& wl : walls) {
      const double len = (wl.b - wl.a).norm();
      const int n = static_cast<int>(std::floor(len / opt.sign_spacing_m + 1e-9));
      for (int k = 0; k < n; ++k) {
        const Vec2 p = wl.a + (wl.b - wl.a) * ((k + 0.5) / n);
        // A wall face flush against another solid shows nothing.
        if (!front_free(p, wl.normal) || !w.in_free_space(p + 0.3 * wl.normal, 0.0) || !far_enough(p)) continue;
        ++signs;
        add(fmt::format("sign_{}", signs), fmt::format("Sign {}", signs), p, wl.normal);
      }
    }
  }
  if (opt.corners) {
    int n = 0;
    for (size_t i = 0; i < corners.size(); ++i) {
      if (!usable[i] || is_jamb[i] || !far_enough(corners[i].at)) continue;
      ++n;
      add(fmt::format("corner_{}", n), fmt::format("Corner {}", n), corners[i].at, corners[i].facing);
    }
  }
  return out;
}

std::vector<std::string> sample_starts_goals(world::Environment& env, const SampleOptions& opt) {
  std::vector<std::string> notes;
  if (opt.starts <= 0 && opt.goals <= 0) return notes;
  const world::World w(env);
  const geo::Box box = geo::bounding_box(env.boundary);
  Rng rng(opt.seed);
  auto sample = [&](int want, const char* kind, auto&& put) {
    int got = 0;
    for (int i = 0; i < want; ++i) {
      bool ok = false;
      for (int t = 0; t < opt.max_tries && !ok; ++t) {
        const Vec2 p(box.xmin + rng.uniform() * box.width(), box.ymin + rng.uniform() * box.height());
        if (w.in_free_space(p, opt.clearance_m)) put(i + 1, p), ok = true;
      }
      if (!ok) break;
      ++got;
    }
    if (got < want)
      notes.push_back(fmt::format("Only {} of {} {} found a place {} m clear of the walls.", got, want, kind, opt.clearance_m));
    return got;
  };
  const int s = sample(opt.starts, "starts", [&](int i, Vec2 p) { env.starts.push_back({fmt::format("s{}", i), p, 0.0}); });
  const int g = sample(opt.goals, "goals", [&](int i, Vec2 p) {
    env.goals.push_back({fmt::format("g{}", i), p, opt.goal_radius_m});
  });
  notes.insert(notes.begin(), fmt::format("Starts s<n> ({}) and goals g<n> ({}, radius {} m) sampled uniformly in the "
                                          "free space, {} m clear of the walls, seed {}.",
                                          s, g, opt.goal_radius_m, opt.clearance_m, opt.seed));
  return notes;
}

std::vector<std::string> drop_unfit(world::Environment& env, double robot_radius_m) {
  std::vector<std::string> notes;
  const world::World w(env);
  auto filter = [&](auto& v, const char* kind) {
    std::erase_if(v, [&](const auto& x) {
      if (w.in_free_space(x.at, robot_radius_m)) return false;
      notes.push_back(fmt::format("Dropped {} {} at ({:.10g}, {:.10g}): no room for a robot of radius {} m (nearest wall {:.3f} m).",
                                  kind, x.id, x.at.x(), x.at.y(), robot_radius_m,
                                  w.in_free_space(x.at, 0) ? w.walls().nearest_distance(x.at.x(), x.at.y()) : 0.0));
      return true;
    });
  };
  filter(env.starts, "start");
  filter(env.goals, "goal");
  return notes;
}

}  // namespace deixis::mapimport
