// The sonar ring against hand-computed geometry (24 sensors, 30 degree cones,
// so neighbouring cones overlap by half: sensor i covers [15i - 15, 15i + 15] deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "deixis/common/angles.hpp"
#include "deixis/common/rng.hpp"
#include "deixis/sensors/sonar.hpp"

namespace deixis::sensors {
namespace {

robot::Sonar config(int count = 24, double cone_deg = 30, robot::SonarModel m = robot::SonarModel::exact) {
  robot::Sonar c;
  c.count = count;
  c.cone = deg2rad(cone_deg);
  c.max_range = 6.0;
  c.min_range = 0.05;
  c.noise = 0.0;
  c.model = m;
  return c;
}

SonarScan scan(const robot::Sonar& cfg, const std::vector<geo::Segment>& walls, double x = 0, double y = 0,
               double heading = 0) {
  const geo::WallIndex index(walls);
  const SonarRing ring(cfg);
  SonarScan s;
  ring.scan(index, x, y, heading, s);
  return s;
}

// The edges of a closed polygon (every corner starts one edge, as in an environment).
std::vector<geo::Segment> ring_walls(const std::vector<geo::Vec2>& r) {
  std::vector<geo::Segment> w;
  for (size_t i = 0; i < r.size(); ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % r.size()];
    w.push_back({p.x(), p.y(), q.x(), q.y()});
  }
  return w;
}

// Nearest distance from the origin to the wall x = d (|y| large) inside the cone [lo, hi] deg.
double wall_ahead_reading(double d, double lo_deg, double hi_deg, double max_range) {
  if (lo_deg <= 0 && hi_deg >= 0) return d;
  const double a = std::min(std::abs(lo_deg), std::abs(hi_deg));
  if (a >= 90) return max_range;
  return std::min(max_range, d / std::cos(deg2rad(a)));
}

TEST(Sonar, SensorLayout) {
  const SonarRing ring(config());
  ASSERT_EQ(ring.count(), 24);
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(ring.sensor_angle(i), deg2rad(15 * i), 1e-12);
  // Every direction lies in exactly two overlapping cones (edges belong to the bin after them).
  for (double a = 0.5; a < 360; a += 7.3) {
    int first, n;
    ring.sensors_covering(deg2rad(a), first, n);
    EXPECT_EQ(n, 2) << a;
    EXPECT_EQ(first, (static_cast<int>(std::ceil((a - 15) / 15)) + 24) % 24) << a;
  }
}

TEST(Sonar, DirectionOnAConeEdgeBelongsToEverySensorThere) {
  // 15 k deg is the edge of two cones and the axis of a third: three sensors,
  // whatever the last bit of the angle (the mediator's 30 degree candidates
  // off a target straight ahead land exactly there).
  const SonarRing ring(config());
  for (int k = -24; k <= 24; ++k) {
    const double a = k * deg2rad(15);
    for (double eps : {0.0, 1e-15, -1e-15}) {
      int first, n;
      ring.sensors_covering(a + eps, first, n);
      EXPECT_EQ(n, 3) << k;
      EXPECT_EQ(first, ((k - 1) % 24 + 24) % 24) << k;
    }
  }
  // Sparse ring: no sensor in the gaps.
  const SonarRing four(config(4, 30));
  int first, n;
  four.sensors_covering(deg2rad(45), first, n);
  EXPECT_EQ(n, 0);
  four.sensors_covering(deg2rad(95), first, n);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(first, 1);
}

TEST(Sonar, WallAheadOverlappingCones) {
  // Wall x = 3 from y = -20 to 20; robot at the origin facing +x.
  const auto s = scan(config(), {{3, -20, 3, 20}});
  ASSERT_EQ(s.count, 24);
  for (int i = 0; i < 24; ++i) {
    const double c = 15.0 * i > 180 ? 15.0 * i - 360 : 15.0 * i;
    EXPECT_NEAR(s.range[i], wall_ahead_reading(3, c - 15, c + 15, 6.0), 1e-9) << "sensor " << i;
  }
  // Spelled out: sensors 23, 0, 1 contain the foot of the perpendicular.
  EXPECT_NEAR(s.range[0], 3.0, 1e-12);
  EXPECT_NEAR(s.range[1], 3.0, 1e-12);
  EXPECT_NEAR(s.range[23], 3.0, 1e-12);
  EXPECT_NEAR(s.range[2], 3.0 / std::cos(deg2rad(15)), 1e-9);   // [15, 45]: 3.1058
  EXPECT_NEAR(s.range[3], 3.0 / std::cos(deg2rad(30)), 1e-9);   // [30, 60]: 3.4641
  EXPECT_NEAR(s.range[4], 3.0 / std::cos(deg2rad(45)), 1e-9);   // [45, 75]: 4.2426
  EXPECT_NEAR(s.range[5], 6.0, 1e-9);                           // [60, 90]: 6.0 = max range exactly
  EXPECT_NEAR(s.range[6], 6.0, 1e-12);                          // beyond max range
  EXPECT_NEAR(s.range[12], 6.0, 1e-12);                         // behind
  EXPECT_NEAR(s.nearest(), 3.0, 1e-12);
}

TEST(Sonar, RobotFrameFollowsPoseAndHeading) {
  // Same wall seen from (10, 5) heading 90 deg: the wall y = 8 is 3 m ahead.
  const auto s = scan(config(), {{-10, 8, 30, 8}}, 10, 5, deg2rad(90));
  EXPECT_NEAR(s.range[0], 3.0, 1e-9);
  EXPECT_NEAR(s.range[2], 3.0 / std::cos(deg2rad(15)), 1e-9);
  EXPECT_NEAR(s.range[22], 3.0 / std::cos(deg2rad(15)), 1e-9);
  EXPECT_NEAR(s.range[12], 6.0, 1e-12);
  // Heading 180: the same wall is on the robot's right (sensor 18 faces -90 deg).
  const auto r = scan(config(), {{-10, 8, 30, 8}}, 10, 5, deg2rad(180));
  EXPECT_NEAR(r.range[18], 3.0, 1e-9);
  EXPECT_NEAR(r.range[6], 6.0, 1e-9);
  EXPECT_NEAR(r.range[0], 6.0, 1e-9);
}

TEST(Sonar, NearestPointInConeNotEndpoint) {
  // A short wall on y = 3 from (2, 3) to (0.5, 3): polar angles 56.3 to 80.5
  // deg; the foot of the perpendicular (0, 3) lies outside it. Along y = 3 the
  // distance 3 / sin(angle) falls toward 90 deg, so each cone's reading is
  // where its upper edge (or the wall's end) cuts the wall.
  const auto s = scan(config(), {{2, 3, 0.5, 3}});
  EXPECT_NEAR(s.range[4], 3.0 / std::sin(deg2rad(75)), 1e-9);
  // Sensor 5 [60, 90] contains the wall's nearest point, its end (0.5, 3).
  EXPECT_NEAR(s.range[5], std::hypot(0.5, 3.0), 1e-9);
  // Sensor 3 [30, 60]: the part from 56.3 to 60 deg, nearest at 60 deg.
  EXPECT_NEAR(s.range[3], 3.0 / std::sin(deg2rad(60)), 1e-9);
  // Sensor 6 [75, 105]: the part from 75 to 80.5 deg, nearest at the end (0.5, 3).
  EXPECT_NEAR(s.range[6], std::hypot(0.5, 3.0), 1e-9);
  EXPECT_NEAR(s.range[2], 6.0, 1e-12);
  EXPECT_NEAR(s.range[7], 6.0, 1e-12);
}

TEST(Sonar, CornerAtConeEdge) {
  // A square whose nearest corner C sits exactly on the 15 degree line (the
  // upper edge of sensor 0, the lower edge of sensor 2, inside sensor 1), at
  // 2 m. One side runs radially out from C along the 15 degree line, the
  // other perpendicular to it, so every other point has a larger angle.
  const double a = deg2rad(15);
  const geo::Vec2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const geo::Vec2 c = 2.0 * u, p1 = c + u, p2 = c + u + v, p3 = c + v;
  const auto walls = ring_walls({c, p1, p2, p3});
  const auto s = scan(config(), walls);
  EXPECT_NEAR(s.range[0], 2.0, 1e-9);  // the corner, on the cone's edge (closed cones)
  EXPECT_NEAR(s.range[1], 2.0, 1e-9);
  EXPECT_NEAR(s.range[2], 2.0, 1e-9);
  // Sensor 3 [30, 60]: the side C + b v reaches 30 deg at b = 2 tan 15, 2 / cos 15 away.
  EXPECT_NEAR(s.range[3], 2.0 / std::cos(a), 1e-9);
  // Sensor 4 [45, 75]: the square spans 15 .. 15 + atan(1/2) = 41.6 deg: nothing.
  EXPECT_NEAR(s.range[4], 6.0, 1e-12);
  EXPECT_NEAR(s.range[23], 6.0, 1e-12);
  // Turn the robot 0.01 deg clockwise: the corner moves just outside sensor 0's cone.
  const auto t = scan(config(), walls, 0, 0, deg2rad(-0.01));
  EXPECT_NEAR(t.range[0], 6.0, 1e-12);
  EXPECT_NEAR(t.range[1], 2.0, 1e-9);
  EXPECT_NEAR(t.range[2], 2.0, 1e-9);
  // And 0.01 deg counter-clockwise: sensor 0 sees the radial side, nearest at the corner.
  const auto w = scan(config(), walls, 0, 0, deg2rad(0.01));
  EXPECT_NEAR(w.range[0], 2.0, 1e-6);
  EXPECT_NEAR(w.range[2], 2.0 / std::cos(deg2rad(0.01)), 1e-6);
}

TEST(Sonar, WallOutsideEveryConeOrBeyondRange) {
  // Four sensors with 30 degree cones leave 60 degree gaps: a wall at 37..53 deg is unseen.
  const auto gap = scan(config(4, 30), {{2, 1.5, 1.5, 2}});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(gap.range[i], 6.0, 1e-12) << i;
  // ... the same wall turned into sensor 0's cone is seen.
  const auto seen = scan(config(4, 30), {{2.5, -0.3, 2.5, 0.3}});
  EXPECT_NEAR(seen.range[0], 2.5, 1e-12);
  // 24 sensors cover every direction, but a wall 7 m away is beyond the 6 m range.
  const auto far = scan(config(), {{7, -20, 7, 20}, {-20, 7, 20, 7}});
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(far.range[i], 6.0, 1e-12) << i;
  // Nothing at all.
  const auto none = scan(config(), {});
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(none.range[i], 6.0, 1e-12);
}

TEST(Sonar, MinRangeFloor) {
  const auto s = scan(config(), {{0.01, -1, 0.01, 1}});
  EXPECT_NEAR(s.range[0], 0.05, 1e-12);
}

TEST(Sonar, CornersModelMissesLongFlatWall) {
  // A long wall (a 10 cm thick slab) 3 m ahead whose corners are 50 m away:
  // the exact model sees it in every forward cone; the corner model nothing.
  const auto wall = ring_walls({{3, -50}, {3.1, -50}, {3.1, 50}, {3, 50}});
  const auto exact = scan(config(), wall);
  const auto corners = scan(config(24, 30, robot::SonarModel::corners), wall);
  EXPECT_NEAR(exact.range[0], 3.0, 1e-12);
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(corners.range[i], 6.0, 1e-12) << i;
  // With both corners in range the corner model interpolates along the sensor axes.
  const auto short_wall = ring_walls({{3, -2}, {3.1, -2}, {3.1, 2}, {3, 2}});
  const auto c2 = scan(config(24, 30, robot::SonarModel::corners), short_wall);
  EXPECT_NEAR(c2.range[0], 3.0, 1e-12);                                 // axis hits (3, 0)
  EXPECT_NEAR(c2.range[1], 3.0 / std::cos(deg2rad(15)), 1e-9);          // axis at 15 deg
  EXPECT_NEAR(c2.range[2], 3.0 / std::cos(deg2rad(30)), 1e-9);          // axis at 30 deg hits y = 1.73
  EXPECT_NEAR(c2.range[3], std::hypot(3.0, 2.0), 1e-9);                 // only the corner (33.7 deg)
  const auto e2 = scan(config(), short_wall);
  EXPECT_NEAR(e2.range[1], 3.0, 1e-12);  // exact: the cone [0, 30] contains the perpendicular foot
  EXPECT_NEAR(e2.range[3], 3.0 / std::cos(deg2rad(30)), 1e-9);  // exact: the wall at the cone's 30 deg edge
}

// n walls starting in [-half, half]^2, random directions, lengths in [min_len, min_len + spread).
std::vector<geo::Segment> random_walls(Rng& rng, int n, double half, double min_len, double spread) {
  std::vector<geo::Segment> walls;
  for (int k = 0; k < n; ++k) {
    const double x = rng.uniform() * 2 * half - half, y = rng.uniform() * 2 * half - half;
    const double a = rng.uniform() * 2 * kPi, l = min_len + rng.uniform() * spread;
    walls.push_back({x, y, x + l * std::cos(a), y + l * std::sin(a)});
  }
  return walls;
}

TEST(Sonar, ExactMatchesDenseSampling) {
  // Random walls around the robot: each exact reading equals the minimum over
  // densely sampled wall points inside the cone (to the sampling resolution).
  Rng rng(7);
  const auto cfg = config();
  const SonarRing ring(cfg);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<geo::Segment> walls = random_walls(rng, 6, 5, 0.2, 4);
    const double heading = rng.uniform() * 2 * kPi;
    const geo::WallIndex index(walls);
    SonarScan s;
    ring.scan(index, 0, 0, heading, s);
    for (int i = 0; i < 24; ++i) {
      double best = cfg.max_range;
      for (const auto& w : walls)
        for (int k = 0; k <= 4000; ++k) {
          const double t = k / 4000.0;
          const double px = w.ax + t * (w.bx - w.ax), py = w.ay + t * (w.by - w.ay);
          const double ang = wrap_pi(std::atan2(py, px) - heading - ring.sensor_angle(i));
          if (std::abs(ang) <= cfg.cone / 2) best = std::min(best, std::hypot(px, py));
        }
      best = std::max(best, cfg.min_range);
      EXPECT_LE(s.range[i], best + 1e-9) << "trial " << trial << " sensor " << i;
      EXPECT_GE(s.range[i], best - 0.005) << "trial " << trial << " sensor " << i;
    }
  }
}

// The binned scan against the brute-force reference (every wall against every
// cone), to rounding: random walls, walls through bin edges and radial walls,
// dense and sparse rings, narrow and wide cones.
TEST(Sonar, ExactMatchesBruteForceReference) {
  Rng rng(11);
  struct Ring {
    int count;
    double cone_deg;
  };
  for (const Ring r : {Ring{24, 30}, Ring{24, 15}, Ring{16, 40}, Ring{4, 30}, Ring{1, 10}, Ring{7, 170}}) {
    const auto cfg = config(r.count, r.cone_deg);
    const SonarRing ring(cfg);
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<geo::Segment> walls = random_walls(rng, 8, 7, 0.05, 6);
      // A radial wall, and a wall whose end sits exactly on a 15 degree line.
      const double ra = deg2rad(15.0 * static_cast<int>(rng.uniform() * 24));
      walls.push_back({1.5 * std::cos(ra), 1.5 * std::sin(ra), 3 * std::cos(ra), 3 * std::sin(ra)});
      walls.push_back({2 * std::cos(ra), 2 * std::sin(ra), 2 * std::cos(ra) + 1, 2 * std::sin(ra) - 2});
      const double heading = trial % 3 == 0 ? 0.0 : rng.uniform() * 2 * kPi;
      const geo::WallIndex index(walls);
      SonarScan fast, ref, wide, narrow;
      ring.scan(index, 0, 0, heading, fast);
      ring.scan_reference(walls, 0, 0, heading, ref);
      ring.scan_reference(walls, 0, 0, heading, wide, 1e-9);
      ring.scan_reference(walls, 0, 0, heading, narrow, -1e-9);
      ASSERT_EQ(fast.count, ref.count);
      for (int i = 0; i < fast.count; ++i) {
        // Exact, up to which cone a wall lying on a cone edge counts in (1e-9 rad).
        EXPECT_GE(fast.range[i], wide.range[i] - 1e-9) << r.count << "x" << r.cone_deg << " trial " << trial << " sensor " << i;
        EXPECT_LE(fast.range[i], narrow.range[i] + 1e-9) << r.count << "x" << r.cone_deg << " trial " << trial << " sensor " << i;
        if (wide.range[i] == narrow.range[i]) {
          EXPECT_NEAR(fast.range[i], ref.range[i], 1e-9);
        }
      }
    }
  }
}

// 400 walls over a 40 m square, up to 1.5 m long, every tenth up to 12 m.
std::vector<geo::Segment> scattered_walls(Rng& rng) {
  std::vector<geo::Segment> walls;
  for (int k = 0; k < 400; ++k) {
    const double x = rng.uniform() * 40, y = rng.uniform() * 40;
    const double a = rng.uniform() * 2 * kPi, l = 0.05 + rng.uniform() * (k % 10 == 0 ? 12 : 1.5);
    walls.push_back({x, y, x + l * std::cos(a), y + l * std::sin(a)});
  }
  return walls;
}
// One step of a random walk over that square: up to 0.3 m and 0.2 rad.
void walk(Rng& rng, double& x, double& y, double& heading) {
  x = std::clamp(x + rng.uniform() * 0.6 - 0.3, 0.0, 40.0);
  y = std::clamp(y + rng.uniform() * 0.6 - 0.3, 0.0, 40.0);
  heading += rng.uniform() * 0.4 - 0.2;
}

// The per-step scan reads the walls near the robot from a LocalWalls set
// refreshed as it moves; it must give the index scan's readings bit for bit
// (same walls, same arithmetic), for every ring layout and both models.
TEST(Sonar, ScanFromLocalWallsEqualsIndexScanExactly) {
  Rng rng(12);
  std::vector<geo::Segment> walls = scattered_walls(rng);
  walls.push_back({20, 20, 20, 20});  // zero length
  const geo::WallIndex index(walls);
  for (const auto model : {robot::SonarModel::exact, robot::SonarModel::corners})
    for (const auto& [count, cone] : std::vector<std::pair<int, double>>{{24, 30}, {16, 40}, {7, 170}, {1, 10}}) {
      const SonarRing ring(config(count, cone, model));
      geo::LocalWalls near;
      double x = 20, y = 20, heading = 0;
      for (int k = 0; k < 400; ++k) {
        walk(rng, x, y, heading);
        SonarScan a, b;
        ring.scan(index, x, y, heading, a);
        ring.scan(index, near, x, y, heading, b);
        ASSERT_EQ(a.count, b.count);
        for (int i = 0; i < a.count; ++i)
          ASSERT_EQ(a.range[i], b.range[i]) << count << "x" << cone << " step " << k << " sensor " << i;
      }
      if (model == robot::SonarModel::exact) {
        EXPECT_LT(near.refreshes(), 400 / 3);
      }
    }
}

// A scan taking only the walls nearer than `within` (the mediator's form):
// every reading nearer than that is the full scan's bit for bit, every other
// at least `within`, whatever the ring, along random walks.
TEST(Sonar, ShortScanKeepsEveryReadingNearerThanItsRange) {
  Rng rng(13);
  const std::vector<geo::Segment> walls = scattered_walls(rng);
  const geo::WallIndex index(walls);
  int beyond = 0;  // readings the short scan left out
  for (const auto& [count, cone] : std::vector<std::pair<int, double>>{{24, 30}, {16, 40}, {7, 170}})
    for (const double within : {0.8, 2.0, 3.44, 5.9}) {
      const SonarRing ring(config(count, cone));
      geo::LocalWalls near, near_short;
      double x = 20, y = 20, heading = 0;
      int short_readings = 0;
      for (int k = 0; k < 300; ++k) {
        walk(rng, x, y, heading);
        SonarScan a, b;
        ring.scan(index, near, x, y, heading, a);
        ring.scan(index, near_short, x, y, heading, b, within);
        for (int i = 0; i < a.count; ++i) {
          if (a.range[i] < within) {
            ASSERT_EQ(a.range[i], b.range[i]) << count << "x" << cone << " within " << within << " sensor " << i;
            ++short_readings;
          } else {
            ASSERT_GE(b.range[i], within) << count << "x" << cone << " within " << within << " sensor " << i;
            beyond += b.range[i] != a.range[i];
          }
        }
      }
      EXPECT_GT(short_readings, 100);
    }
  EXPECT_GT(beyond, 1000);
}

TEST(Sonar, NoiseStatisticsAndDeterminism) {
  robot::Sonar cfg = config();
  cfg.noise = 0.02;
  const SonarRing ring(cfg);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  Rng rng(42);
  for (int k = 0; k < n; ++k) {
    SonarScan s;
    s.count = 24;
    for (int i = 0; i < 24; ++i) s.range[i] = i == 12 ? 6.0 : 3.0;
    ring.add_noise(s, rng);
    EXPECT_EQ(s.range[12], 6.0);  // no echo stays no echo
    sum += s.range[0];
    sum2 += s.range[0] * s.range[0];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 3.0, 4 * 0.02 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 0.02, 0.02 * 0.04);               // about 8 standard errors of the sd (0.5%)
  // Same seed: the same readings; another seed: different ones.
  auto draw = [&](std::uint64_t seed) {
    Rng r(seed);
    SonarScan s;
    s.count = 24;
    for (int i = 0; i < 24; ++i) s.range[i] = 2.0;
    ring.add_noise(s, r);
    return s.range;
  };
  EXPECT_EQ(draw(5), draw(5));
  EXPECT_NE(draw(5), draw(6));
}

}  // namespace
}  // namespace deixis::sensors
