#include "world/world.hpp"

#include <cmath>

#include "geometry/polygon.hpp"

namespace deixis::world {

std::vector<geo::Segment> wall_segments(const Environment& env) {
  std::vector<geo::Segment> segs;
  segs.reserve(env.wall_count());
  geo::append_edges(env.boundary, segs);
  for (const auto& o : env.obstacles) geo::append_edges(o.polygon, segs);
  return segs;
}

World::World(Environment env, double cell_size)
    : env_(std::move(env)), index_(wall_segments(env_), cell_size) {
  bool all_occlude = true;
  for (const auto& o : env_.obstacles) {
    obstacle_boxes_.push_back(geo::bounding_box(o.polygon));
    all_occlude = all_occlude && o.occludes;
  }
  if (!all_occlude) {
    std::vector<geo::Segment> segs;
    geo::append_edges(env_.boundary, segs);
    for (const auto& o : env_.obstacles)
      if (o.occludes) geo::append_edges(o.polygon, segs);
    sight_ = std::make_shared<const geo::WallIndex>(std::move(segs), index_.cell_size());
  }
}

bool World::inside_or_on_walls(Vec2 p, double tol) const {
  const bool on_boundary = geo::distance_to_boundary(env_.boundary, p.x(), p.y()) <= tol;
  if (!on_boundary && !geo::point_in_ring(env_.boundary, p.x(), p.y())) return false;
  for (size_t i = 0; i < env_.obstacles.size(); ++i) {
    if (!obstacle_boxes_[i].contains(p.x(), p.y())) continue;
    const auto& poly = env_.obstacles[i].polygon;
    if (geo::point_in_ring(poly, p.x(), p.y()) && geo::distance_to_boundary(poly, p.x(), p.y()) > tol) return false;
  }
  return true;
}

bool World::in_free_space(Vec2 p, double clearance) const {
  if (!geo::point_in_ring(env_.boundary, p.x(), p.y())) return false;
  for (size_t i = 0; i < env_.obstacles.size(); ++i)
    if (obstacle_boxes_[i].contains(p.x(), p.y()) && geo::point_in_ring(env_.obstacles[i].polygon, p.x(), p.y()))
      return false;
  const double d = index_.nearest_distance(p.x(), p.y(), clearance + 1.0);
  return d > 0 && d >= clearance;
}

bool World::line_of_sight(Vec2 from, Vec2 to) const {
  // Shrink the ends a little: a target on a wall touches that wall, which must not hide it.
  const Vec2 d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return true;
  const Vec2 e = d * (1e-6 / len);
  const Vec2 a = from + e, b = to - e;
  return sight_walls().segment_clear(a.x(), a.y(), b.x(), b.y());
}

bool World::on_visible_side(const Landmark& l, Vec2 pos, Vec2 from) {
  if (!l.facing) return true;
  const Vec2 f(std::cos(*l.facing), std::sin(*l.facing));
  return f.dot(from - pos) > 0;
}

}  // namespace deixis::world
