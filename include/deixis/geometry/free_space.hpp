#pragma once
// The geometric reference path: the shortest collision-free path of a disc of
// radius r (the robot) among the walls of an environment, its length, and
// whether the goal can be reached at all. See docs/reference-path.md.
//
// Method: exact tangent graph. The disc's configuration space is the free
// space eroded by r; its shortest paths are straight bitangents between
// r-circles around the convex corners of the walls, joined by arcs of those
// circles. The graph of all collision-free bitangents is built once per
// (environment, radius); a query adds its own tangents and runs Dijkstra.
// Lengths are exact (tangent lengths + r * arc angle) up to floating point.
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "deixis/geometry/types.hpp"

namespace deixis::geo {

class WallIndex;

// Built once per (boundary, obstacles, radius); read-only afterwards, cheap to
// copy (shared), and safe to query from any number of threads at once.
class FreeSpace {
 public:
  FreeSpace() = default;  // empty: nothing has room, nothing is reachable

  double radius() const;  // m
  // p is a valid disc centre: inside the boundary, outside every obstacle, and
  // at least radius - kClearanceTol from every wall.
  bool has_room(Vec2 p) const;
  // Distance from p to the nearest wall (m; +inf without walls).
  double clearance(Vec2 p) const;
  const WallIndex& walls() const;

  std::size_t corner_count() const;   // convex corners (r-circles) of the walls
  std::size_t edge_count() const;     // collision-free bitangents in the graph
  std::size_t node_count() const;     // tangent points in the graph

  struct Impl;  // defined in free_space.cpp
  const Impl* impl() const { return impl_.get(); }

 private:
  friend FreeSpace build_free_space(const Ring&, const std::vector<Ring>&, double);
  std::shared_ptr<const Impl> impl_;
};

// A disc may touch a wall this much closer than r (floating-point slack, m).
inline constexpr double kClearanceTol = 1e-9;

// boundary: free space inside (simple ring, either orientation); obstacles:
// solid simple rings inside it. radius > 0 and finite (m), else
// std::invalid_argument. Rings with fewer than 3 vertices are ignored.
FreeSpace build_free_space(const Ring& boundary, const std::vector<Ring>& obstacles, double radius);

enum class PathStatus {
  reachable,
  start_blocked,  // `from` has no room for the disc (too close to a wall, in an obstacle, outside)
  goal_blocked,   // `to` has no room for the disc
  disconnected,   // both have room, but no collision-free path joins them (e.g. a gap < 2r)
};
const char* to_string(PathStatus s);

struct ReferencePath {
  bool reachable = false;
  PathStatus status = PathStatus::disconnected;
  // m: exact length of the shortest path (straight legs + r * arc angles);
  // +inf when not reachable, 0 when from == to.
  double length_m = std::numeric_limits<double>::infinity();
  // Disc-centre polyline from `from` to `to` (empty when not reachable). Arcs
  // are drawn as tangent polylines that circumscribe the exact arc (they keep
  // >= r from its corner and bulge outward by at most kArcBulge * r), so every
  // leg keeps >= r - kClearanceTol from every wall; its length exceeds
  // length_m by at most a factor 1 + 7e-5.
  std::vector<Vec2> points;
};

// Largest outward bulge of the drawn arc polylines, relative to r.
inline constexpr double kArcBulge = 1e-4;

// Shortest path between two disc centres.
ReferencePath shortest_path(const FreeSpace& fs, Vec2 from, Vec2 to);

// One start, many goals (one Dijkstra run): result[i] is the path to goals[i].
// Cheaper than goals.size() calls of shortest_path.
std::vector<ReferencePath> shortest_paths(const FreeSpace& fs, Vec2 from, const std::vector<Vec2>& goals);

// Every start to every goal: result[s][g]. Each end's tangents are computed
// once, then one Dijkstra per start: the cheapest way to fill an environment's
// start x goal table.
std::vector<std::vector<ReferencePath>> path_matrix(const FreeSpace& fs, const std::vector<Vec2>& starts,
                                                    const std::vector<Vec2>& goals);

}  // namespace deixis::geo
