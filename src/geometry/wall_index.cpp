#include "deixis/geometry/wall_index.hpp"

#include <algorithm>
#include <cmath>

#include "deixis/geometry/polygon.hpp"

namespace deixis::geo {

WallIndex::WallIndex(std::vector<Segment> walls, double cell_size) : walls_(std::move(walls)) {
  if (walls_.empty()) {
    start_.assign(2, 0);
    return;
  }
  const Box b = bounding_box(walls_);
  const double w = std::max(b.width(), 1e-6), hgt = std::max(b.height(), 1e-6);
  if (cell_size <= 0) {
    // About two walls per cell on average, never so fine that the grid explodes.
    cell_size = std::sqrt(2.0 * w * hgt / static_cast<double>(walls_.size()));
    cell_size = std::clamp(cell_size, 0.05, std::max({w, hgt, 0.05}));  // lo <= hi, even for a tiny field
  }
  h_ = cell_size;
  while ((w / h_ + 1) * (hgt / h_ + 1) > 4.0e6) h_ *= 2;
  inv_h_ = 1.0 / h_;
  x0_ = b.xmin - 1e-9;
  y0_ = b.ymin - 1e-9;
  nx_ = std::max(1, static_cast<int>(std::ceil(w * inv_h_ + 1e-9)));
  ny_ = std::max(1, static_cast<int>(std::ceil(hgt * inv_h_ + 1e-9)));

  const size_t ncell = static_cast<size_t>(nx_) * ny_;
  std::vector<std::uint32_t> count(ncell + 1, 0);
  auto each_cell = [&](const Segment& s, auto&& fn) {
    const int i0 = cx(std::min(s.ax, s.bx)), i1 = cx(std::max(s.ax, s.bx));
    const int j0 = cy(std::min(s.ay, s.by)), j1 = cy(std::max(s.ay, s.by));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) fn(static_cast<size_t>(j) * nx_ + i);
  };
  for (const auto& s : walls_) each_cell(s, [&](size_t c) { ++count[c + 1]; });
  for (size_t c = 0; c < ncell; ++c) count[c + 1] += count[c];
  start_ = count;
  cell_walls_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const auto& s : walls_) each_cell(s, [&](size_t c) { cell_walls_[fill[c]++] = s; });
}

bool WallIndex::segment_clear(double ax, double ay, double bx, double by) const {
  if (walls_.empty()) return true;
  // Amanatides-Woo walk through the cells the segment passes.
  int i = cx(ax), j = cy(ay);
  const int iend = cx(bx), jend = cy(by);
  const double dx = bx - ax, dy = by - ay;
  const int si = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int sj = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = si != 0 ? h_ / std::abs(dx) : inf;
  const double tdy = sj != 0 ? h_ / std::abs(dy) : inf;
  double tx = si > 0 ? ((x0_ + (i + 1) * h_) - ax) / dx : (si < 0 ? ((x0_ + i * h_) - ax) / dx : inf);
  double ty = sj > 0 ? ((y0_ + (j + 1) * h_) - ay) / dy : (sj < 0 ? ((y0_ + j * h_) - ay) / dy : inf);
  int sides = 0;  // sight_blocked_sides, accumulated over the walls met
  for (int guard = 0; guard < nx_ + ny_ + 4; ++guard) {
    const std::uint32_t c = static_cast<std::uint32_t>(j * nx_ + i);
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
      if ((sides |= sight_blocked_sides(ax, ay, bx, by, cell_walls_[k])) == 3) return false;
    if (i == iend && j == jend) break;
    if (tx < ty) {
      if (tx > 1.0) break;
      tx += tdx;
      i += si;
    } else {
      if (ty > 1.0) break;
      ty += tdy;
      j += sj;
    }
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) break;
  }
  return true;
}

double WallIndex::nearest_distance(double px, double py, double max_range) const {
  double best2 = std::numeric_limits<double>::infinity();
  if (walls_.empty()) return best2;
  const int ci = cx(px), cj = cy(py);
  // Distance from p to the outside of its own cell, so ring k's far edge is known.
  const double ix = px - (x0_ + ci * h_), iy = py - (y0_ + cj * h_);
  const double inner = std::max(0.0, std::min({ix, iy, h_ - ix, h_ - iy}));
  const int kmax = std::max(nx_, ny_);
  auto visit = [&](int i, int j) {
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return;
    const std::uint32_t c = static_cast<std::uint32_t>(j * nx_ + i);
    for (std::uint32_t q = start_[c]; q < start_[c + 1]; ++q)
      best2 = std::min(best2, dist2_point_segment(px, py, cell_walls_[q]));
  };
  for (int k = 0; k <= kmax; ++k) {
    if (k == 0) {
      visit(ci, cj);
    } else {  // the square ring of cells at Chebyshev distance k
      for (int i = ci - k; i <= ci + k; ++i) {
        visit(i, cj - k);
        visit(i, cj + k);
      }
      for (int j = cj - k + 1; j <= cj + k - 1; ++j) {
        visit(ci - k, j);
        visit(ci + k, j);
      }
    }
    // Every unvisited cell is at least this far away.
    const double reach = inner + k * h_;
    if (best2 <= reach * reach || reach > max_range) break;
  }
  const double d = std::sqrt(best2);
  return d <= max_range ? d : std::numeric_limits<double>::infinity();
}

double WallIndex::capsule_clearance(double ax, double ay, double bx, double by, double cap) const {
  double best2 = cap * cap;
  const Segment p{ax, ay, bx, by};
  const Box q{std::min(ax, bx) - cap, std::min(ay, by) - cap, std::max(ax, bx) + cap, std::max(ay, by) + cap};
  for_each_in_box(q, [&](const Segment& s) { best2 = std::min(best2, dist2_segment_segment(p, s)); });
  return std::sqrt(best2);
}

bool WallIndex::naive_segment_clear(double ax, double ay, double bx, double by) const {
  int sides = 0;
  for (const auto& s : walls_)
    if ((sides |= sight_blocked_sides(ax, ay, bx, by, s)) == 3) return false;
  return true;
}

double WallIndex::naive_nearest_distance(double px, double py) const {
  double best2 = std::numeric_limits<double>::infinity();
  for (const auto& s : walls_) best2 = std::min(best2, dist2_point_segment(px, py, s));
  return std::sqrt(best2);
}

double WallIndex::naive_capsule_clearance(double ax, double ay, double bx, double by, double cap) const {
  double best2 = cap * cap;
  const Segment p{ax, ay, bx, by};
  for (const auto& s : walls_) best2 = std::min(best2, dist2_segment_segment(p, s));
  return std::sqrt(best2);
}

bool LocalWalls::cover(const WallIndex& index, double x, double y, double r, double margin) {
  // Still valid: a wall within r of (x, y) is within r + |(x, y) - centre| <= reach of the centre.
  const double mx = x - cx_, my = y - cy_;
  const double slack = reach_ - r;
  if (slack >= 0 && mx * mx + my * my <= slack * slack) return !overflow_;
  ++refreshes_;
  cx_ = x, cy_ = y;
  reach_ = r + std::max(0.0, margin);
  n_ = 0;
  overflow_ = false;
  // Rounding in the distance test only ever keeps a wall too many.
  const double keep2 = (reach_ + 1e-9) * (reach_ + 1e-9);
  index.for_each_in_box({x - reach_, y - reach_, x + reach_, y + reach_}, [&](const Segment& w) {
    if (overflow_ || dist2_point_segment(x, y, w) > keep2) return;
    if (n_ == kCapacity) {
      overflow_ = true;
      return;
    }
    ax_[n_] = w.ax, ay_[n_] = w.ay, bx_[n_] = w.bx, by_[n_] = w.by;
    ++n_;
  });
  return !overflow_;
}

}  // namespace deixis::geo
