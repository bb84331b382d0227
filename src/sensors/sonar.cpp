#include "sensors/sonar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angles.hpp"

namespace deixis::sensors {

namespace {
constexpr double kTwoPi = 2.0 * kPi;
double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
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
  const int nb = static_cast<int>(edge_.size());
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
}

int SonarRing::bin_of(double a) const {
  // Last edge <= a (bins wrap: before the first edge is the last bin).
  const auto it = std::upper_bound(edge_.begin(), edge_.end(), a);
  if (it == edge_.begin()) return static_cast<int>(edge_.size()) - 1;
  return static_cast<int>(it - edge_.begin()) - 1;
}

void SonarRing::sensors_covering(double a, int& first, int& n) const {
  // Closed cones, decided per sensor rather than by the bins: a direction on
  // a cone edge belongs to every sensor meeting there whatever the rounding.
  // (Steering candidates k * 30 deg off a target straight ahead fall exactly
  // on the edges of 24 x 30 deg cones; the bin lookup gave 2 of the 3 sensors
  // there, chosen by the last bit of the angle.)
  const int N = cfg_.count;
  const double h = std::min(cfg_.cone, kTwoPi) / 2 + 1e-9;
  first = 0;
  n = 0;
  int any = -1;
  for (int i = 0; i < N && any < 0; ++i)
    if (in_cone(a, sensor_angle_[i], h)) any = i;
  if (any < 0) return;
  first = any;
  while (n < N && in_cone(a, sensor_angle_[(first - 1 + N) % N], h) && (first - 1 + N) % N != any) first = (first - 1 + N) % N;
  while (n < N && in_cone(a, sensor_angle_[(first + n) % N], h)) ++n;
}

void SonarRing::scan(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const {
  if (cfg_.model == robot::SonarModel::corners) scan_corners(walls, x, y, heading, out);
  else scan_exact(walls, x, y, heading, out);
}

void SonarRing::scan_exact(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const {
  const int n = cfg_.count;
  const int nb = static_cast<int>(edge_.size());
  const double R = cfg_.max_range, R2 = R * R;
  // Nearest distance per bin, squared.
  std::array<double, 2 * kMaxSonars> bin2;
  for (int b = 0; b < nb; ++b) bin2[b] = R2;
  const double c = std::cos(heading), s = std::sin(heading);
  const geo::Box box{x - R, y - R, x + R, y + R};
  walls.for_each_in_box(box, [&](const geo::Segment& w) {
    if (geo::dist2_point_segment(x, y, w) >= R2) return;
    // Robot frame.
    const double ax0 = w.ax - x, ay0 = w.ay - y, bx0 = w.bx - x, by0 = w.by - y;
    const double ax = c * ax0 + s * ay0, ay = -s * ax0 + c * ay0;
    const double bx = c * bx0 + s * by0, by = -s * bx0 + c * by0;
    const double dx = bx - ax, dy = by - ay;
    double aa = std::atan2(ay, ax), ab = std::atan2(by, bx);
    if (aa < 0) aa += kTwoPi;
    if (ab < 0) ab += kTwoPi;
    // Walk the bins from A to B the short way round (a wall never wraps past the robot).
    const bool ccw = geo::cross(ax, ay, bx, by) >= 0;
    int b0 = bin_of(ccw ? aa : ab), b1 = bin_of(ccw ? ab : aa);
    // One bin of slack each way guards endpoints that sit on a bin edge; clipping below is exact.
    b0 = (b0 - 1 + nb) % nb;
    b1 = (b1 + 1) % nb;
    const double len2 = dx * dx + dy * dy;
    for (int b = b0, guard = 0; guard <= nb; b = (b + 1) % nb, ++guard) {
      if (bin_sensor_count_[b] > 0) {
        const int e = (b + 1) % nb;
        // Clip t in [0,1] to cross(u0, P) >= 0 and cross(P, u1) >= 0 (bins are < 180 degrees).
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
        clip(geo::cross(edge_ux_[b], edge_uy_[b], ax, ay), geo::cross(edge_ux_[b], edge_uy_[b], dx, dy));
        clip(geo::cross(ax, ay, edge_ux_[e], edge_uy_[e]), geo::cross(dx, dy, edge_ux_[e], edge_uy_[e]));
        if (t0 <= t1) {
          const double tf = len2 > 0 ? std::clamp(-(ax * dx + ay * dy) / len2, t0, t1) : t0;
          const double px = ax + tf * dx, py = ay + tf * dy;
          bin2[b] = std::min(bin2[b], px * px + py * py);
        }
      }
      if (b == b1) break;
    }
  });
  out.count = n;
  for (int i = 0; i < n; ++i) out.range[i] = R2;
  for (int b = 0; b < nb; ++b) {
    for (int k = 0; k < bin_sensor_count_[b]; ++k) {
      const int i = (bin_first_sensor_[b] + k) % n;
      out.range[i] = std::min(out.range[i], bin2[b]);
    }
  }
  for (int i = 0; i < n; ++i) out.range[i] = std::max(cfg_.min_range, std::sqrt(out.range[i]));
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
