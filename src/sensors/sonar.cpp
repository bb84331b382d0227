#include "deixis/sensors/sonar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "deixis/common/angles.hpp"

namespace deixis::sensors {

namespace {
constexpr double kTwoPi = 2.0 * kPi;
double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
}
// Squared distance from the robot (the origin) to the nearest point of the
// wall A + t d, t in [0, 1], inside the wedge from direction u0
// counter-clockwise to u1 (narrower than 180 degrees): clipped to the two
// half-planes cross(u0, P) >= 0 and cross(P, u1) >= 0. +inf when none of it is inside.
double nearest2_in_wedge(double ax, double ay, double dx, double dy, double u0x, double u0y, double u1x, double u1y) {
  double t0 = 0, t1 = 1;
  auto clip = [&](double f0, double df) {  // keep f0 + t df >= 0
    if (df == 0) {
      if (f0 < 0) t1 = -1;
      return;
    }
    const double t = -f0 / df;
    if (df > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  };
  clip(geo::cross(u0x, u0y, ax, ay), geo::cross(u0x, u0y, dx, dy));
  clip(geo::cross(ax, ay, u1x, u1y), geo::cross(dx, dy, u1x, u1y));
  if (t0 > t1) return std::numeric_limits<double>::infinity();
  const double len2 = dx * dx + dy * dy;
  const double tf = len2 > 0 ? std::clamp(-(ax * dx + ay * dy) / len2, t0, t1) : t0;
  const double px = ax + tf * dx, py = ay + tf * dy;
  return px * px + py * py;
}

// True when direction a lies in the cone centred on c with half-width h.
bool in_cone(double a, double c, double h) { return std::abs(wrap_pi(a - c)) <= h + 1e-12; }
}  // namespace

double SonarScan::nearest() const {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) m = std::min(m, range[i]);
  return m;
}

SonarRing::SonarRing(const robot::Sonar& cfg) : cfg_(cfg) {
  cfg_.count = std::clamp(cfg_.count, 1, kMaxSonars);
  const int n = cfg_.count;
  spacing_ = kTwoPi / n;
  const double h = std::min(cfg_.cone, kTwoPi) / 2;
  for (int i = 0; i < n; ++i) sensor_angle_.push_back(i * spacing_);
  // Bin edges at every cone edge; bins between consecutive edges.
  for (int i = 0; i < n; ++i) {
    edge_.push_back(wrap_2pi(sensor_angle_[i] - h));
    edge_.push_back(wrap_2pi(sensor_angle_[i] + h));
  }
  std::sort(edge_.begin(), edge_.end());
  edge_.erase(std::unique(edge_.begin(), edge_.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
              edge_.end());
  // No bin wider than 90 degrees (sparse rings leave wide gaps), so the
  // cross-product membership tests in bin_of stay valid.
  for (size_t b = 0; b < edge_.size(); ++b) {
    const double hi = b + 1 < edge_.size() ? edge_[b + 1] : edge_[0] + kTwoPi;
    if (hi - edge_[b] > kPi / 2) {
      edge_.insert(edge_.begin() + static_cast<std::ptrdiff_t>(b) + 1, wrap_2pi(edge_[b] + kPi / 2));
      std::sort(edge_.begin(), edge_.end());
      b = static_cast<size_t>(-1);  // rescan from the start
    }
  }
  const int nb = static_cast<int>(edge_.size());
  if (nb > kMaxSonarBins) throw std::logic_error("sonar ring: more angular bins than kMaxSonarBins");
  for (int b = 0; b < nb; ++b) {
    edge_ux_.push_back(std::cos(edge_[b]));
    edge_uy_.push_back(std::sin(edge_[b]));
    const double lo = edge_[b], hi = b + 1 < nb ? edge_[b + 1] : edge_[0] + kTwoPi;
    const double mid = 0.5 * (lo + hi);
    int first = -1, cnt = 0;
    for (int k = 0; k < n; ++k) {
      // Scan circularly from the sensor just past mid-h so coverage is contiguous.
      const int i = (static_cast<int>(std::floor((mid - h) / spacing_)) + k + n) % n;
      if (in_cone(mid, sensor_angle_[i], h)) {
        if (first < 0) first = i;
        ++cnt;
      }
    }
    bin_first_sensor_.push_back(first < 0 ? 0 : first);
    bin_sensor_count_.push_back(cnt);
  }
  bin_sensor_start_.push_back(0);
  for (int b = 0; b < nb; ++b) {
    for (int k = 0; k < bin_sensor_count_[b]; ++k) bin_sensors_.push_back((bin_first_sensor_[b] + k) % n);
    bin_sensor_start_.push_back(static_cast<int>(bin_sensors_.size()));
  }
  // Pseudo-angle table: the bin at the start of each cell, by angle.
  for (int k = 0; k < kLut; ++k) {
    const double p = 4.0 * k / kLut;
    double px, py;  // a direction with pseudo-angle p (the inverse of pseudo_angle)
    if (p < 1) px = 1 - p, py = p;
    else if (p < 2) px = 1 - p, py = 2 - p;
    else if (p < 3) px = p - 3, py = 2 - p;
    else px = p - 3, py = p - 4;
    const double a = wrap_2pi(std::atan2(py, px));
    const auto it = std::upper_bound(edge_.begin(), edge_.end(), a);
    bin_lut_[k] = static_cast<std::uint8_t>(it == edge_.begin() ? nb - 1 : static_cast<int>(it - edge_.begin()) - 1);
  }
  // Cells not beside an edge's cell: a direction whose pseudo-angle falls
  // there is a whole cell (1/1024 of a quadrant; rounding is ~1e-15) from
  // every edge, so it is in the cell's bin and bin_of answers from the table.
  bin_fast_ = bin_lut_;
  for (int b = 0; b < nb; ++b) {
    const int ke = cell_of(pseudo_angle(edge_ux_[b], edge_uy_[b]));
    for (int d = -1; d <= 1; ++d) bin_fast_[(ke + d + kLut) % kLut] = kNearEdge;
  }
  // The bins each sensor covers (the inverse of bin_sensors_), for finish().
  std::vector<std::vector<int>> bins_of(n);
  for (int b = 0; b < nb; ++b)
    for (int k = bin_sensor_start_[b]; k < bin_sensor_start_[b + 1]; ++k) bins_of[bin_sensors_[k]].push_back(b);
  sensor_bin_start_.push_back(0);
  for (int i = 0; i < n; ++i) {
    sensor_bins_.insert(sensor_bins_.end(), bins_of[i].begin(), bins_of[i].end());
    sensor_bin_start_.push_back(static_cast<int>(sensor_bins_.size()));
  }
}

void SonarRing::sensors_covering(double a, int& first, int& n) const {
  // Closed cones, decided from the sensor axes rather than the bins: a
  // direction on a cone edge belongs to every sensor meeting there whatever
  // the rounding. (Steering candidates k * 30 deg off a target straight ahead
  // fall exactly on the edges of 24 x 30 deg cones; a bin lookup gave 2 of
  // the 3 sensors there, chosen by the last bit of the angle.)
  sensors_within(a, std::min(cfg_.cone, kTwoPi) / 2, first, n);
}

void SonarRing::sensors_within(double a, double half, int& first, int& n) const {
  // Sensor i qualifies when |a - i spacing| <= half (mod 2 pi), with 1e-9 rad
  // of tolerance: i in [ceil((a - half) / spacing), floor((a + half) / spacing)].
  const int N = cfg_.count;
  const double h = half + 1e-9;
  const double lo = std::ceil((a - h) / spacing_), hi = std::floor((a + h) / spacing_);
  n = static_cast<int>(std::min<double>(N, std::max(0.0, hi - lo + 1)));
  // lo is a whole number: its remainder by integer division is fmod's, exactly, without the libm call.
  const int f = std::abs(lo) < 1e15 ? static_cast<int>(static_cast<long long>(lo) % N)
                                    : static_cast<int>(std::fmod(lo, N));
  first = n > 0 ? (f < 0 ? f + N : f) : 0;
}

void SonarRing::scan(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const {
  if (cfg_.model == robot::SonarModel::corners) scan_corners(walls, x, y, heading, out);
  else scan_exact(walls, x, y, heading, out);
}

int SonarRing::bin_of(double px, double py) const {
  const int cell = cell_of(pseudo_angle(px, py));
  return bin_fast_[cell] != kNearEdge ? bin_fast_[cell] : bin_near_edge(px, py, cell);
}

int SonarRing::bin_near_edge(double px, double py, int cell) const {
  // The table guesses; cross products with the bin edges decide, so
  // membership is exact and consistent for every caller.
  const int nb = static_cast<int>(edge_ux_.size());
  int b = bin_lut_[cell];
  for (int k = 0; k < nb; ++k) {  // past the next edge: later bin
    const int e = b + 1 == nb ? 0 : b + 1;
    if (nb == 1 || geo::cross(edge_ux_[e], edge_uy_[e], px, py) < 0) break;
    b = e;
  }
  for (int k = 0; k < nb; ++k) {  // before this bin's edge: earlier bin
    if (nb == 1 || geo::cross(edge_ux_[b], edge_uy_[b], px, py) >= 0) break;
    b = b == 0 ? nb - 1 : b - 1;
  }
  return b;
}

namespace {
constexpr int kChunk = 64;  // walls per pass of the vectorised first phase
}  // namespace

void SonarRing::add_walls(const double* wax, const double* way, const double* wbx, const double* wby, int n, double x,
                          double y, double c, double s, double range2, double* bin2) const {
  const int nb = static_cast<int>(edge_ux_.size());
  const double R2 = range2;
  // Phase 1, straight-line code over arrays (the compiler vectorises it): each
  // wall in the robot frame, ordered counter-clockwise as seen from the robot,
  // and its nearest point (parameter tf on the line; near2 clamped to the wall).
  alignas(64) double Ax[kChunk], Ay[kChunk], Bx[kChunk], By[kChunk], Tf[kChunk], Near2[kChunk], Area[kChunk];
  alignas(64) int Cell[kChunk];  // A's pseudo-angle cell (divisions here pipeline across walls)
  for (int j = 0; j < n; ++j) {
    const double ax0 = wax[j] - x, ay0 = way[j] - y, bx0 = wbx[j] - x, by0 = wby[j] - y;
    const double ax1 = c * ax0 + s * ay0, ay1 = -s * ax0 + c * ay0;
    const double bx1 = c * bx0 + s * by0, by1 = -s * bx0 + c * by0;
    const double area = ax1 * by1 - ay1 * bx1;  // twice the triangle robot-A-B
    const bool flip = area < 0;
    const double ax = flip ? bx1 : ax1, ay = flip ? by1 : ay1, bx = flip ? ax1 : bx1, by = flip ? ay1 : by1;
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    // A zero-length wall gives -0 / 1 here: tf 0 in effect. The division is
    // not conditional, so the loop has no branches.
    const double tf = -(ax * dx + ay * dy) / (len2 > 0 ? len2 : 1.0);
    const double tc = tf < 0.0 ? 0.0 : (1.0 < tf ? 1.0 : tf);  // std::clamp(tf, 0, 1)
    const double nx = ax + tc * dx, ny = ay + tc * dy;
    Ax[j] = ax, Ay[j] = ay, Bx[j] = bx, By[j] = by, Tf[j] = tf;
    Near2[j] = nx * nx + ny * ny;
    Area[j] = flip ? -area : area;
    const double p = pseudo_angle(ax, ay);  // NaN for A at the robot: such walls never use it
    Cell[j] = cell_of(p >= 0 && p <= 4 ? p : 0.0);
  }
  // The walls in range, listed without a branch per wall.
  int in_range[kChunk], m = 0;
  for (int j = 0; j < n; ++j) {
    in_range[m] = j;
    m += !(Near2[j] >= R2);
  }
  // Phase 2, the walls in range: walk the bins each spans.
  for (int q = 0; q < m; ++q) {
    const int j = in_range[q];
    const double near2 = Near2[j];
    const double ax = Ax[j], ay = Ay[j], bx = Bx[j], by = By[j], tf = Tf[j];
    if (!(Area[j] > 0)) {  // radial wall, or the robot on its line: clip bin by bin
      add_wall_clipped(ax, ay, bx, by, bin2);
      continue;
    }
    const double dx = bx - ax, dy = by - ay;
    int b = bin_fast_[Cell[j]];
    if (b == kNearEdge) b = bin_near_edge(ax, ay, Cell[j]);
    // A on the bin's start edge also touches the bin before (cones are closed).
    if (geo::cross(edge_ux_[b], edge_uy_[b], ax, ay) == 0) b = b == 0 ? nb - 1 : b - 1;
    // Walk the bins from A's counter-clockwise until the one holding B. Along
    // the wall the distance is convex, so away from the foot a bin's nearest
    // point is where the wall enters or leaves it.
    double t_in = 0, r2_in = ax * ax + ay * ay;
    for (int guard = 0; guard < nb; ++guard) {
      const int e = b + 1 == nb ? 0 : b + 1;
      const double ux = edge_ux_[e], uy = edge_uy_[e];
      const bool last = geo::cross(ux, uy, bx, by) < 0;  // B before the next edge
      double t_out, r2_out;
      if (last) {
        t_out = 1;
        r2_out = bx * bx + by * by;
      } else {
        // Where the wall crosses edge e; kept on the wall and past t_in, so a
        // wall lying along the edge (0 / 0 here: NaN) still gives one of its own points.
        const double t = -geo::cross(ux, uy, ax, ay) / geo::cross(ux, uy, dx, dy);
        t_out = t >= t_in ? std::min(t, 1.0) : t_in;
        const double px = ax + t_out * dx, py = ay + t_out * dy;
        r2_out = px * px + py * py;
      }
      // The bin holding the foot of the perpendicular gets the wall's nearest point.
      const double v = tf >= t_in && tf <= t_out ? near2 : std::min(r2_in, r2_out);
      if (v < bin2[b]) bin2[b] = v;
      if (last) break;
      t_in = t_out;
      r2_in = r2_out;
      b = e;
    }
  }
}

void SonarRing::scan_exact(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const {
  const int nb = static_cast<int>(edge_ux_.size());
  const double R = cfg_.max_range, R2 = R * R;
  std::array<double, kMaxSonarBins> bin2;  // nearest distance per bin, squared
  for (int b = 0; b < nb; ++b) bin2[b] = R2;
  const double c = std::cos(heading), s = std::sin(heading);
  alignas(64) double ax[kChunk], ay[kChunk], bx[kChunk], by[kChunk];
  int n = 0;
  walls.for_each_in_box({x - R, y - R, x + R, y + R}, [&](const geo::Segment& w) {
    ax[n] = w.ax, ay[n] = w.ay, bx[n] = w.bx, by[n] = w.by;
    if (++n == kChunk) {
      add_walls(ax, ay, bx, by, n, x, y, c, s, R2, bin2.data());
      n = 0;
    }
  });
  add_walls(ax, ay, bx, by, n, x, y, c, s, R2, bin2.data());
  finish(bin2.data(), out);
}

void SonarRing::scan(const geo::WallIndex& walls, geo::LocalWalls& near, double x, double y, double heading,
                     SonarScan& out, double within) const {
  // Only walls nearer than `range` count; the bins start at max_range, so a
  // sensor nothing nearer echoes in reads as it would with every wall taken
  // or farther (a wall in range gives all of its bins, near or not).
  const double range = std::min(within, cfg_.max_range);
  if (cfg_.model != robot::SonarModel::exact || !near.cover(walls, x, y, range, kLocalMargin))
    return scan(walls, x, y, heading, out);
  const int nb = static_cast<int>(edge_ux_.size());
  const double R2 = cfg_.max_range * cfg_.max_range;
  std::array<double, kMaxSonarBins> bin2;
  for (int b = 0; b < nb; ++b) bin2[b] = R2;
  const double c = std::cos(heading), s = std::sin(heading);
  for (int o = 0; o < near.size(); o += kChunk)
    add_walls(near.ax() + o, near.ay() + o, near.bx() + o, near.by() + o, std::min(kChunk, near.size() - o), x, y, c,
              s, range * range, bin2.data());
  finish(bin2.data(), out);
}

void SonarRing::add_wall_clipped(double ax, double ay, double bx, double by, double* bin2) const {
  const int nb = static_cast<int>(edge_ux_.size());
  for (int b = 0; b < nb; ++b) {
    const int e = b + 1 == nb ? 0 : b + 1;
    bin2[b] = std::min(bin2[b], nearest2_in_wedge(ax, ay, bx - ax, by - ay, edge_ux_[b], edge_uy_[b], edge_ux_[e],
                                                  edge_uy_[e]));
  }
}

void SonarRing::finish(const double* bin2, SonarScan& out) const {
  const int n = cfg_.count;
  const double R2 = cfg_.max_range * cfg_.max_range;
  out.count = n;
  for (int i = 0; i < n; ++i) {
    double m = R2;
    for (int k = sensor_bin_start_[i]; k < sensor_bin_start_[i + 1]; ++k) m = std::min(m, bin2[sensor_bins_[k]]);
    out.range[i] = m;
  }
  for (int i = 0; i < n; ++i) out.range[i] = std::max(cfg_.min_range, std::sqrt(out.range[i]));
}

void SonarRing::scan_reference(const std::vector<geo::Segment>& walls, double x, double y, double heading,
                               SonarScan& out, double widen) const {
  // Every wall against every cone: clip to the cone's two half-planes (cones
  // are narrower than 180 degrees) and take the nearest point left.
  const int n = cfg_.count;
  const double R = cfg_.max_range, h = cfg_.cone / 2 + widen;
  out.count = n;
  for (int i = 0; i < n; ++i) {
    const double lo = heading + sensor_angle_[i] - h, hi = heading + sensor_angle_[i] + h;
    const double ux0 = std::cos(lo), uy0 = std::sin(lo), ux1 = std::cos(hi), uy1 = std::sin(hi);
    double best2 = R * R;
    for (const auto& w : walls)
      best2 = std::min(best2, nearest2_in_wedge(w.ax - x, w.ay - y, w.bx - w.ax, w.by - w.ay, ux0, uy0, ux1, uy1));
    out.range[i] = std::max(cfg_.min_range, std::sqrt(best2));
  }
}

void SonarRing::scan_corners(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const {
  const int n = cfg_.count;
  const double R = cfg_.max_range, h = cfg_.cone / 2;
  out.count = n;
  for (int i = 0; i < n; ++i) out.range[i] = R;
  const geo::Box box{x - R, y - R, x + R, y + R};
  walls.for_each_in_box(box, [&](const geo::Segment& w) {
    // Each polygon edge starts at one corner, so edge start points visit every corner once.
    const double ax = w.ax - x, ay = w.ay - y, bx = w.bx - x, by = w.by - y;
    const double da = std::hypot(ax, ay), db = std::hypot(bx, by);
    if (da < R) {
      const double a = std::atan2(ay, ax) - heading;
      for (int i = 0; i < n; ++i)
        if (in_cone(a, sensor_angle_[i], h)) out.range[i] = std::min(out.range[i], da);
    }
    // The paper interpolates sensors between the corners of one object: along
    // an edge with both corners in range, each sensor whose axis crosses it.
    if (da < R && db < R) {
      const double dx = bx - ax, dy = by - ay;
      for (int i = 0; i < n; ++i) {
        const double th = heading + sensor_angle_[i];
        const double ux = std::cos(th), uy = std::sin(th);
        const double den = geo::cross(ux, uy, dx, dy);
        if (std::abs(den) < 1e-12) continue;
        const double t = -geo::cross(ux, uy, ax, ay) / den;  // along the edge
        const double r = geo::cross(ax, ay, dx, dy) / den;            // along the ray
        if (t >= 0 && t <= 1 && r > 0) out.range[i] = std::min(out.range[i], r);
      }
    }
  });
  for (int i = 0; i < n; ++i) out.range[i] = std::max(cfg_.min_range, out.range[i]);
}

void SonarRing::add_noise(SonarScan& s, Rng& rng) const {
  if (cfg_.noise <= 0) return;
  for (int i = 0; i < s.count; ++i) {
    if (s.range[i] >= cfg_.max_range) continue;  // no echo stays no echo
    s.range[i] = std::clamp(s.range[i] + rng.normal(cfg_.noise), cfg_.min_range, cfg_.max_range);
  }
}

}  // namespace deixis::sensors
