#include "deixis/world/validate.hpp"

#include <cmath>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "deixis/geometry/polygon.hpp"
#include "deixis/world/world.hpp"

namespace deixis::world {
namespace {

constexpr double kMaxCoordinate = 1e9;  // m

// Structural checks of one ring; true when it is safe to use geometrically.
bool check_ring(const Ring& r, const std::string& path, Diagnostics& out) {
  auto err = [&](std::string msg) { out.push_back({"", 0, 0, path, std::move(msg)}); };
  for (const auto& p : r) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      err("vertex coordinates must be finite numbers");
      return false;
    }
    // Far beyond any real site; squares and cross products would overflow.
    if (std::abs(p.x()) > kMaxCoordinate || std::abs(p.y()) > kMaxCoordinate) {
      err(fmt::format("vertex ({}, {}) is out of range: coordinates must be within +-1e9 m", p.x(), p.y()));
      return false;
    }
  }
  if (r.size() < 3) {
    err(fmt::format("a polygon needs at least 3 vertices, got {}", r.size()));
    return false;
  }
  for (size_t i = 0; i < r.size(); ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % r.size()];
    if ((p - q).norm() < 1e-9) {
      err(fmt::format("vertices {} and {} coincide at ({}, {})", i, (i + 1) % r.size(), p.x(), p.y()));
      return false;
    }
  }
  // All vertices on one line: no interior at all. Measured off the line from
  // the first vertex to the farthest one (linear in the vertex count; within a
  // factor 2 of the largest cross product over all pairs).
  double span = 0, off = 0;
  Vec2 far = r[0];
  for (const auto& p : r)
    if (const double d = (p - r[0]).norm(); d > span) span = d, far = p;
  const Vec2 u = far - r[0];
  for (const auto& q : r) off = std::max(off, std::abs(geo::cross(u.x(), u.y(), q.x() - r[0].x(), q.y() - r[0].y())));
  if (off <= 1e-12 * std::max(1.0, span * span)) {
    err("polygon has zero area: its vertices are collinear");
    return false;
  }
  if (!geo::is_simple(r)) {
    const auto pairs = geo::self_intersections(r, 1);
    if (!pairs.empty())
      err(fmt::format("polygon is self-intersecting: edge {} ({}-{}) meets edge {} ({}-{})", pairs[0].first,
                      pairs[0].first, (pairs[0].first + 1) % r.size(), pairs[0].second, pairs[0].second,
                      (pairs[0].second + 1) % r.size()));
    else
      err("polygon is not simple (self-intersecting)");
    return false;
  }
  if (std::abs(geo::signed_area(r)) < 1e-9) {
    err("polygon has zero area");
    return false;
  }
  return true;
}

// Ids (and the environment's name) are one line: they head table rows,
// terminal lines and messages. They are CSV cells of their own, so they do not
// start like a spreadsheet formula. The loader already refuses other control
// characters and invalid UTF-8. `extra` lists characters a kind may not use.
// Returns what is wrong ("must not ...") or "".
std::string bad_id(const std::string& id, const char* extra) {
  if (!id.empty() && std::string_view("=+-@").find(id[0]) != std::string_view::npos)
    return fmt::format("must not start with '{}' (a spreadsheet would read the CSV cell as a formula)", id[0]);
  for (char c : id) {
    if (c == '\n') return "must not contain a line break";
    if (c == '\t') return "must not contain a tab";
    for (const char* e = extra; *e; ++e)
      if (c == *e)
        return fmt::format("must not contain '{}' (commands name landmarks as approach:L and go_between:L1+L2, "
                           "separated by ',')", c);
  }
  return "";
}

// Landmark ids are named in commands. (The planner's edge cache keys on that text too.)
constexpr const char* kLandmarkIdForbidden = ",+";

template <class T>
void check_ids(const std::vector<T>& v, const std::string& kind, Diagnostics& out, const char* extra = "") {
  std::set<std::string> seen;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string path = fmt::format("$.{}[{}].id", kind, i);
    if (v[i].id.empty()) out.push_back({"", 0, 0, path, "id must not be empty"});
    else if (const auto bad = bad_id(v[i].id, extra); !bad.empty())
      out.push_back({"", 0, 0, path, fmt::format("{} id {}", kind.substr(0, kind.size() - 1), bad)});
    else if (!seen.insert(v[i].id).second)
      out.push_back({"", 0, 0, path, fmt::format("duplicate {} id '{}'", kind.substr(0, kind.size() - 1), v[i].id)});
  }
}

}  // namespace

// Long (about 85 lines): one check after another (polygons, then the
// placement of landmarks, moving targets, starts and goals), each a short
// loop; the diagnostics come out in this order.
Diagnostics validate(const Environment& env, const ValidationOptions& opt) {
  Diagnostics out;
  auto err = [&](std::string path, std::string msg) { out.push_back({"", 0, 0, std::move(path), std::move(msg)}); };

  if (env.name.empty()) err("$.name", "name must not be empty");
  else if (const auto bad = bad_id(env.name, ""); !bad.empty()) err("$.name", "the name " + bad);
  const bool boundary_ok = check_ring(env.boundary, "$.boundary", out);
  std::vector<bool> obstacle_ok(env.obstacles.size(), false);
  for (size_t i = 0; i < env.obstacles.size(); ++i) {
    const std::string path = fmt::format("$.obstacles[{}].polygon", i);
    obstacle_ok[i] = check_ring(env.obstacles[i].polygon, path, out);
    if (obstacle_ok[i] && boundary_ok && !geo::ring_inside(env.boundary, env.obstacles[i].polygon)) {
      // Say which: a vertex strictly inside means part of it is in the room.
      bool part_inside = false;
      for (const auto& p : env.obstacles[i].polygon)
        part_inside = part_inside || (geo::point_in_ring(env.boundary, p.x(), p.y()) &&
                                      geo::distance_to_boundary(env.boundary, p.x(), p.y()) > 1e-9);
      const std::string& id = env.obstacles[i].id;
      err(path, part_inside ? fmt::format("obstacle '{}' crosses the boundary: part of it lies outside", id)
                            : fmt::format("obstacle '{}' lies outside the boundary (obstacles may touch walls, "
                                          "not cross them)", id));
      obstacle_ok[i] = false;
    }
  }
  check_ids(env.obstacles, "obstacles", out);
  check_ids(env.landmarks, "landmarks", out, kLandmarkIdForbidden);
  check_ids(env.starts, "starts", out);
  check_ids(env.goals, "goals", out);

  for (size_t i = 0; i < env.goals.size(); ++i)
    if (!(env.goals[i].radius > 0))
      err(fmt::format("$.goals[{}].radius", i), fmt::format("radius must be > 0, got {}", env.goals[i].radius));
  for (size_t i = 0; i < env.landmarks.size(); ++i) {
    const auto& m = env.landmarks[i].motion;
    if (m.kind == LandmarkMotion::Kind::polyline) {
      if (!(m.speed > 0)) err(fmt::format("$.landmarks[{}].motion.speed", i), "speed must be > 0");
      if (m.path.empty()) err(fmt::format("$.landmarks[{}].motion.path", i), "path needs at least one point");
    }
    if (m.kind == LandmarkMotion::Kind::spiral && !(m.duration > 0))
      err(fmt::format("$.landmarks[{}].motion.duration_s", i), "duration_s must be > 0");
  }

  // Placement needs sound geometry: skip it if a polygon is broken.
  bool all_ok = boundary_ok;
  for (bool b : obstacle_ok) all_ok = all_ok && b;
  if (!all_ok) return out;

  const World w(env);
  for (size_t i = 0; i < env.landmarks.size(); ++i) {
    const auto& l = env.landmarks[i];
    if (!w.inside_or_on_walls(l.at))
      err(fmt::format("$.landmarks[{}].at", i),
          fmt::format("landmark '{}' at ({}, {}) is outside the free space (it may sit on a wall or an obstacle's "
                      "edge, not inside)", l.id, l.at.x(), l.at.y()));
    if (l.motion.kind != LandmarkMotion::Kind::none) {
      // Sample the scripted path: a moving target must stay in the environment.
      const double T = l.motion.kind == LandmarkMotion::Kind::spiral ? l.motion.duration : 0;
      double len = 0;
      Vec2 p = l.at;
      for (const auto& q : l.motion.path) len += (q - p).norm(), p = q;
      const double total = l.motion.kind == LandmarkMotion::Kind::polyline ? len / l.motion.speed : T;
      for (int k = 0; k <= 200 && total > 0; ++k) {
        const Vec2 q = landmark_position(l, total * k / 200.0);
        if (!w.inside_or_on_walls(q)) {
          err(fmt::format("$.landmarks[{}].motion", i),
              fmt::format("the moving landmark leaves the free space near ({:.2f}, {:.2f})", q.x(), q.y()));
          break;
        }
      }
    }
  }
  auto check_room = [&](Vec2 p, const std::string& path, const std::string& what, const std::string& id) {
    if (!w.in_free_space(p, 0.0)) {
      err(path, fmt::format("{} '{}' at ({}, {}) is not in free space", what, id, p.x(), p.y()));
    } else if (!w.in_free_space(p, opt.robot_radius)) {
      err(path, fmt::format("{} '{}' at ({}, {}) has no room for the robot: nearest wall {:.3f} m, robot radius {} m",
                            what, id, p.x(), p.y(), w.walls().nearest_distance(p.x(), p.y()), opt.robot_radius));
    }
  };
  for (size_t i = 0; i < env.starts.size(); ++i)
    check_room(env.starts[i].at, fmt::format("$.starts[{}].at", i), "start", env.starts[i].id);
  for (size_t i = 0; i < env.goals.size(); ++i)
    check_room(env.goals[i].at, fmt::format("$.goals[{}].at", i), "goal", env.goals[i].id);
  return out;
}

}  // namespace deixis::world
