#include "deixis/world/world.hpp"

#include <algorithm>
#include <cmath>

#include "deixis/geometry/polygon.hpp"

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
  for (std::size_t i = 0; i < env_.landmarks.size(); ++i) landmark_index_.emplace(env_.landmarks[i].id, i);  // first kept
  bool all_occlude = true;
  for (const auto& o : env_.obstacles) {
    obstacle_boxes_.push_back(geo::bounding_box(o.polygon));
    all_occlude = all_occlude && o.occludes;
  }
  // About two obstacles per cell on average; at most 4096 x 4096 cells.
  grid_box_ = geo::bounding_box(env_.boundary);
  if (!obstacle_boxes_.empty() && grid_box_.width() > 0 && grid_box_.height() > 0) {
    const double area = grid_box_.width() * grid_box_.height();
    grid_h_ = std::sqrt(2.0 * area / static_cast<double>(obstacle_boxes_.size()));
    grid_h_ = std::max({grid_h_, grid_box_.width() / 4096, grid_box_.height() / 4096});
    gnx_ = std::max(1, static_cast<int>(std::ceil(grid_box_.width() / grid_h_)));
    gny_ = std::max(1, static_cast<int>(std::ceil(grid_box_.height() / grid_h_)));
    auto range = [&](const geo::Box& b, int& x0, int& y0, int& x1, int& y1) {
      x0 = std::clamp(static_cast<int>(std::floor((b.xmin - grid_box_.xmin) / grid_h_)), 0, gnx_ - 1);
      y0 = std::clamp(static_cast<int>(std::floor((b.ymin - grid_box_.ymin) / grid_h_)), 0, gny_ - 1);
      x1 = std::clamp(static_cast<int>(std::floor((b.xmax - grid_box_.xmin) / grid_h_)), 0, gnx_ - 1);
      y1 = std::clamp(static_cast<int>(std::floor((b.ymax - grid_box_.ymin) / grid_h_)), 0, gny_ - 1);
    };
    grid_start_.assign(static_cast<size_t>(gnx_) * gny_ + 1, 0);
    for (const auto& b : obstacle_boxes_) {
      int x0, y0, x1, y1;
      range(b, x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) ++grid_start_[static_cast<size_t>(y) * gnx_ + x + 1];
    }
    for (size_t i = 1; i < grid_start_.size(); ++i) grid_start_[i] += grid_start_[i - 1];
    grid_items_.resize(grid_start_.back());
    std::vector<std::uint32_t> fill(grid_start_.begin(), grid_start_.end() - 1);
    for (size_t i = 0; i < obstacle_boxes_.size(); ++i) {
      int x0, y0, x1, y1;
      range(obstacle_boxes_[i], x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) grid_items_[fill[static_cast<size_t>(y) * gnx_ + x]++] = static_cast<std::uint32_t>(i);
    }
  }
  if (!all_occlude) {
    std::vector<geo::Segment> segs;
    geo::append_edges(env_.boundary, segs);
    for (const auto& o : env_.obstacles)
      if (o.occludes) geo::append_edges(o.polygon, segs);
    sight_ = std::make_shared<const geo::WallIndex>(std::move(segs), index_.cell_size());
  }
}

template <class F>
bool World::any_obstacle_at(Vec2 p, F&& f) const {
  if (grid_start_.empty()) {
    for (size_t i = 0; i < obstacle_boxes_.size(); ++i)
      if (f(i)) return true;
    return false;
  }
  // Outside the lattice: the nearest cell holds every obstacle whose box could contain p.
  const int x = std::clamp(static_cast<int>(std::floor((p.x() - grid_box_.xmin) / grid_h_)), 0, gnx_ - 1);
  const int y = std::clamp(static_cast<int>(std::floor((p.y() - grid_box_.ymin) / grid_h_)), 0, gny_ - 1);
  const size_t c = static_cast<size_t>(y) * gnx_ + x;
  for (std::uint32_t k = grid_start_[c]; k < grid_start_[c + 1]; ++k)
    if (f(grid_items_[k])) return true;
  return false;
}

bool World::inside_or_on_walls(Vec2 p, double tol) const {
  const bool on_boundary = geo::distance_to_boundary(env_.boundary, p.x(), p.y()) <= tol;
  if (!on_boundary && !geo::point_in_ring(env_.boundary, p.x(), p.y())) return false;
  return !any_obstacle_at(p, [&](size_t i) {
    if (!obstacle_boxes_[i].contains(p.x(), p.y())) return false;
    const auto& poly = env_.obstacles[i].polygon;
    return geo::point_in_ring(poly, p.x(), p.y()) && geo::distance_to_boundary(poly, p.x(), p.y()) > tol;
  });
}

bool World::in_free_space(Vec2 p, double clearance) const {
  if (!geo::point_in_ring(env_.boundary, p.x(), p.y())) return false;
  if (any_obstacle_at(p, [&](size_t i) {
        return obstacle_boxes_[i].contains(p.x(), p.y()) && geo::point_in_ring(env_.obstacles[i].polygon, p.x(), p.y());
      }))
    return false;
  const double d = index_.nearest_distance(p.x(), p.y(), clearance + 1.0);
  return d > 0 && d >= clearance;
}

const Landmark* World::find_landmark(const std::string& id) const {
  const auto it = landmark_index_.find(id);
  return it == landmark_index_.end() ? nullptr : &env_.landmarks[it->second];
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
