#pragma once
// World: an Environment with its spatial index, built once and then read-only,
// shared by every thread of a sweep. Per-episode state lives elsewhere.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>

#include "deixis/geometry/wall_index.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::world {

class World {
 public:
  explicit World(Environment env, double cell_size = 0.0);

  const Environment& env() const { return env_; }
  // The landmark with this id (the first, as Environment::find_landmark), or
  // null; by hash, since the planner looks landmarks up per command and an
  // imported map has a thousand.
  const Landmark* find_landmark(const std::string& id) const;
  const geo::WallIndex& walls() const { return index_; }
  // The walls that block sight (all but the non-occluding obstacles).
  const geo::WallIndex& sight_walls() const { return sight_ ? *sight_ : index_; }

  // Inside the boundary, outside every obstacle, and at least `clearance` from every wall.
  bool in_free_space(Vec2 p, double clearance = 0.0) const;
  // Inside the boundary and not strictly inside an obstacle (on a wall or an edge is fine).
  bool inside_or_on_walls(Vec2 p, double tol = 1e-6) const;
  // Clear sight line between two points; a point on a wall (a sign) is not blocked by it.
  bool line_of_sight(Vec2 from, Vec2 to) const;
  // `from` lies on the side a landmark faces (always true without `facing`).
  static bool on_visible_side(const Landmark& l, Vec2 landmark_pos, Vec2 from);

 private:
  Environment env_;
  std::unordered_map<std::string, std::size_t> landmark_index_;  // id -> index in env_.landmarks
  geo::WallIndex index_;
  std::shared_ptr<const geo::WallIndex> sight_;  // null when every wall occludes
  std::vector<geo::Box> obstacle_boxes_;
  // Obstacles by lattice cell (CSR over the boundary's box): a point query tests only the
  // obstacles whose box meets its cell, so imported maps with many obstacles stay fast.
  template <class F>
  bool any_obstacle_at(Vec2 p, F&& f) const;
  geo::Box grid_box_;
  double grid_h_ = 1.0;  // m
  int gnx_ = 0, gny_ = 0;
  std::vector<std::uint32_t> grid_start_, grid_items_;
};

std::vector<geo::Segment> wall_segments(const Environment& env);

}  // namespace deixis::world
