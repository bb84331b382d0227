#pragma once
// The sonar ring: `count` sensors evenly spaced around the base (sensor 0
// facing forward, counter-clockwise), each reporting the nearest wall point
// inside its cone. Exact model (default): the cones are cut into angular bins
// at every cone edge, and each wall near the robot is clipped to the bins it
// spans, so each reading is the true nearest point in the cone. The paper's
// cheap model (corners): only polygon corners, plus edges interpolated
// between two corners in range.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "deixis/common/rng.hpp"
#include "deixis/geometry/wall_index.hpp"
#include "deixis/robot/profile.hpp"

namespace deixis::sensors {

constexpr int kMaxSonars = 64;
constexpr int kMaxSonarBins = 2 * kMaxSonars + 4;  // cone edges, plus splits of gaps wider than 90 deg

struct SonarScan {
  int count = 0;
  std::array<double, kMaxSonars> range{};  // m, max_range when nothing echoes
  double nearest() const;                  // min over all sensors
};

class SonarRing {
 public:
  explicit SonarRing(const robot::Sonar& cfg);
  const robot::Sonar& config() const { return cfg_; }
  int count() const { return cfg_.count; }
  double sensor_angle(int i) const { return sensor_angle_[i]; }  // rad, relative to the heading, in [0, 2pi)

  // Noise-free readings from the robot at (x, y) with heading (world frame).
  void scan(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const;
  // The same readings, from `near` (refreshed from `walls` as the robot
  // moves): the per-step form, which skips the grid query on most steps.
  // With `within` (m) below max_range only the walls nearer than it are
  // taken: every reading nearer than `within` is the same bit for bit, and
  // every other reads `within` or more (max_range when nothing echoes).
  void scan(const geo::WallIndex& walls, geo::LocalWalls& near, double x, double y, double heading, SonarScan& out,
            double within = std::numeric_limits<double>::infinity()) const;
  // m the robot may move between refreshes of the walls near it (a refresh
  // takes the walls within the scan's range + this).
  static constexpr double kLocalMargin = 1.0;
  // Adds Gaussian noise and clips to [min_range, max_range].
  void add_noise(SonarScan& s, Rng& rng) const;
  // Sensors whose closed cone contains direction a (rad, robot frame): first index and how many (circular).
  void sensors_covering(double a, int& first, int& n) const;
  // Sensors whose axis lies within `half` (rad, 1e-9 tolerance) of direction a: first index and how many.
  void sensors_within(double a, double half, int& first, int& n) const;

  // Brute-force reference: every wall against every cone, no index, no bins
  // (tests and benchmarks). widen (rad) widens each cone on both sides
  // (negative: narrows), to bracket readings of walls lying on a cone's edge.
  void scan_reference(const std::vector<geo::Segment>& walls, double x, double y, double heading, SonarScan& out,
                      double widen = 0.0) const;

 private:
  static constexpr int kLut = 4096;  // pseudo-angle cells of the bin lookup table
  void scan_exact(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const;
  void scan_corners(const geo::WallIndex& walls, double x, double y, double heading, SonarScan& out) const;
  // n walls (world frame) into the per-bin nearest distances, robot at (x, y), heading cos c, sin s.
  // Walls whose nearest point is range2 (m^2) or farther are left out.
  void add_walls(const double* ax, const double* ay, const double* bx, const double* by, int n, double x, double y,
                 double c, double s, double range2, double* bin2) const;
  // Bin holding direction (px, py) of the robot frame (not the zero vector).
  int bin_of(double px, double py) const;
  // The same for a direction in a cell beside an edge (bin_fast_ says kNearEdge).
  int bin_near_edge(double px, double py, int cell) const;
  // Table cell of a pseudo-angle in [0, 4].
  static int cell_of(double p) { return std::min(kLut - 1, static_cast<int>(p * (kLut / 4.0))); }
  // A wall the fast path cannot take (radial, or through the robot), clipped to every bin.
  void add_wall_clipped(double ax, double ay, double bx, double by, double* bin2) const;
  // Squared nearest distance per bin -> readings.
  void finish(const double* bin2, SonarScan& out) const;
  // Monotone in the angle of (x, y) over [0, 2 pi), in [0, 4): no trigonometry.
  // Quadrant base plus |y| or |x| over |x| + |y|, written with selects (the
  // quadrant is random from wall to wall, so branches mispredict).
  static double pseudo_angle(double x, double y) {
    const double ax = std::abs(x), ay = std::abs(y);
    const bool up = y >= 0, right = x >= 0;
    const double base = up ? (right ? 0.0 : 1.0) : (right ? 3.0 : 2.0);
    return base + (up == right ? ay : ax) / (ax + ay);
  }

  robot::Sonar cfg_;
  std::vector<double> sensor_angle_;
  std::vector<double> edge_;              // bin start angles, sorted, in [0, 2pi); bins <= 90 deg
  std::vector<double> edge_ux_, edge_uy_; // unit vectors of the bin edges
  std::vector<int> bin_first_sensor_;     // sensors covering each bin: [first, first + n) circular
  std::vector<int> bin_sensor_count_;
  std::vector<int> bin_sensors_, bin_sensor_start_;  // the same, flattened: bin b's sensors [start[b], start[b+1])
  std::vector<int> sensor_bins_, sensor_bin_start_;  // bins covering sensor i: [start[i], start[i+1])
  static constexpr std::uint8_t kNearEdge = 255;  // bin_fast_: an edge is near this cell
  static_assert(kMaxSonarBins < kNearEdge, "bin numbers must fit the tables");
  std::array<std::uint8_t, kLut> bin_lut_{};   // the bin at the start of each pseudo-angle cell
  std::array<std::uint8_t, kLut> bin_fast_{};  // the same where no edge is near the cell, else kNearEdge
  double spacing_ = 0;
};

}  // namespace deixis::sensors
