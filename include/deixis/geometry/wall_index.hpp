#pragma once
// Uniform-grid spatial index over wall segments. Read-only after construction
// and safe to share across threads; queries allocate nothing and cost in
// proportion to the walls near the query, not to all walls.
//
// Why a grid: the catalog's walls have roughly constant local density, and
// queries are small (a robot disc, a sonar range, a sight line). A grid gives
// O(1) cell lookup and a straight DDA walk for sight lines; 5-15x faster than
// CGAL's AABB tree here (bench/wall_index_bench.cpp, docs/performance.md).
#include <cstdint>
#include <limits>
#include <vector>

#include "deixis/geometry/primitives.hpp"
#include "deixis/geometry/types.hpp"

namespace deixis::geo {

class WallIndex {
 public:
  WallIndex() = default;
  // cell_size <= 0 picks one from the wall density.
  explicit WallIndex(std::vector<Segment> walls, double cell_size = 0.0);

  const std::vector<Segment>& walls() const { return walls_; }
  double cell_size() const { return h_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  Box bounds() const { return {x0_, y0_, x0_ + nx_ * h_, y0_ + ny_ * h_}; }

  // Line of sight: true unless walls block the segment on both sides (see
  // sight_blocked_sides): a wall crossing it properly blocks; grazing a corner
  // or running along a face does not; passing through a solid corner to
  // corner, or through a zero-width gap where two walls meet, does.
  bool segment_clear(double ax, double ay, double bx, double by) const;

  // Distance from a point to the nearest wall, or +inf if none within max_range.
  double nearest_distance(double px, double py, double max_range = std::numeric_limits<double>::infinity()) const;

  // Smallest distance from segment ab to any wall, capped at `cap` (returns cap
  // when nothing is closer). A robot disc of radius r swept from a to b
  // collides iff this is < r.
  double capsule_clearance(double ax, double ay, double bx, double by, double cap) const;

  // Calls f(const Segment&) once for every wall whose bounding box overlaps the
  // query box (a superset of the walls within it; exact tests are the caller's).
  template <class F>
  void for_each_in_box(Box q, F&& f) const;

  // Brute-force references (tests and benchmarks).
  bool naive_segment_clear(double ax, double ay, double bx, double by) const;
  double naive_nearest_distance(double px, double py) const;
  double naive_capsule_clearance(double ax, double ay, double bx, double by, double cap) const;

 private:
  int cx(double x) const;
  int cy(double y) const;

  std::vector<Segment> walls_;
  std::vector<Segment> cell_walls_;   // walls copied per cell, cell-major (CSR payload)
  std::vector<std::uint32_t> start_;  // nx*ny + 1 offsets into cell_walls_
  double x0_ = 0, y0_ = 0, h_ = 1, inv_h_ = 1;
  int nx_ = 1, ny_ = 1;
};

inline int WallIndex::cx(double x) const {
  const double c = (x - x0_) * inv_h_;
  if (!(c > 0)) return 0;
  return c >= nx_ ? nx_ - 1 : static_cast<int>(c);
}
inline int WallIndex::cy(double y) const {
  const double c = (y - y0_) * inv_h_;
  if (!(c > 0)) return 0;
  return c >= ny_ ? ny_ - 1 : static_cast<int>(c);
}

// The walls near a moving point, copied out of the index as plain arrays:
// the simulator keeps one per command for the sonar, which would otherwise
// query the grid (and skip the walls it meets in several cells) every control
// step. After cover(index, x, y, r) returns true, every wall within distance
// r of (x, y) is in the set; the set is refreshed from the index only when
// (x, y) has moved more than the margin since the last refresh, so every call
// must pass the same index. Fixed capacity, so a step never allocates;
// cover() returns false when more walls are in reach, and the caller queries
// the index instead.
class LocalWalls {
 public:
  static constexpr int kCapacity = 512;

  LocalWalls() = default;
  LocalWalls(const LocalWalls&) = delete;  // 16 kB: meant to live in one command's frame
  LocalWalls& operator=(const LocalWalls&) = delete;

  // margin (m): how far (x, y) may move before the next refresh; a refresh
  // takes the walls within r + margin of (x, y).
  bool cover(const WallIndex& index, double x, double y, double r, double margin);
  int size() const { return n_; }
  int refreshes() const { return refreshes_; }
  // Endpoints (world frame, m), size() of each.
  const double* ax() const { return ax_; }
  const double* ay() const { return ay_; }
  const double* bx() const { return bx_; }
  const double* by() const { return by_; }

 private:
  alignas(64) double ax_[kCapacity];
  alignas(64) double ay_[kCapacity];
  alignas(64) double bx_[kCapacity];
  alignas(64) double by_[kCapacity];
  int n_ = 0, refreshes_ = 0;
  double cx_ = 0, cy_ = 0;
  double reach_ = -1;    // m; negative: nothing collected yet
  bool overflow_ = false;  // more than kCapacity walls within reach_ of the centre
};

template <class F>
void WallIndex::for_each_in_box(Box q, F&& f) const {
  if (walls_.empty()) return;
  const int i0 = cx(q.xmin), i1 = cx(q.xmax), j0 = cy(q.ymin), j1 = cy(q.ymax);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::uint32_t c = static_cast<std::uint32_t>(j * nx_ + i);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const Segment& s = cell_walls_[k];
        // A wall sits in every cell its box overlaps; visit it only from the
        // cell holding the low corner of (wall box ∩ query box), so once.
        const double lx = std::max(std::min(s.ax, s.bx), q.xmin);
        const double ly = std::max(std::min(s.ay, s.by), q.ymin);
        if (std::max(s.ax, s.bx) < q.xmin || std::max(s.ay, s.by) < q.ymin || lx > q.xmax || ly > q.ymax) continue;
        if (cx(lx) != i || cy(ly) != j) continue;
        f(s);
      }
    }
  }
}

}  // namespace deixis::geo
