// Reference path of a disc: hand-computed lengths, reachability, clearance,
// and a cross-check against an independent (brute-force, polygonal) method.
#include "deixis/common/error.hpp"
#include "deixis/geometry/free_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <thread>

#include "deixis/geometry/polygon.hpp"
#include "deixis/geometry/spl.hpp"
#include "deixis/geometry/wall_index.hpp"

namespace deixis::geo {
namespace {

constexpr double kPi = std::numbers::pi;

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

WallIndex index_of(const Ring& boundary, const std::vector<Ring>& obstacles) {
  std::vector<Segment> w;
  append_edges(boundary, w);
  for (const auto& o : obstacles) append_edges(o, w);
  return WallIndex(std::move(w));
}

double polyline_length(const std::vector<Vec2>& pts) {
  double s = 0;
  for (size_t i = 1; i < pts.size(); ++i) s += (pts[i] - pts[i - 1]).norm();
  return s;
}

// Every leg of the drawn path keeps >= r - 1e-6 from every wall, and it runs from `from` to `to`.
void expect_clear(const ReferencePath& p, const Ring& boundary, const std::vector<Ring>& obstacles, double r,
                  Vec2 from, Vec2 to) {
  ASSERT_TRUE(p.reachable);
  ASSERT_GE(p.points.size(), 2u);
  EXPECT_EQ(p.points.front(), from);
  EXPECT_EQ(p.points.back(), to);
  const WallIndex idx = index_of(boundary, obstacles);
  for (size_t i = 1; i < p.points.size(); ++i) {
    const Vec2 a = p.points[i - 1], b = p.points[i];
    EXPECT_GE(idx.naive_capsule_clearance(a.x(), a.y(), b.x(), b.y(), r), r - 1e-6)
        << "leg " << i << " (" << a.x() << "," << a.y() << ")-(" << b.x() << "," << b.y() << ")";
    EXPECT_GE(idx.capsule_clearance(a.x(), a.y(), b.x(), b.y(), r), r - 1e-6);
  }
  // The drawn arcs are a little longer than the exact ones, never shorter.
  const double drawn = polyline_length(p.points);
  EXPECT_GE(drawn, p.length_m - 1e-9);
  EXPECT_LE(drawn, p.length_m * (1 + 7e-5) + 1e-9);
}

TEST(FreeSpace, StraightUnobstructedLineIsTheDistance) {
  const Ring box = rect(0, 0, 10, 10);
  const FreeSpace fs = build_free_space(box, {}, 0.3);
  const Vec2 a(1, 1), b(8, 5);
  const ReferencePath p = shortest_path(fs, a, b);
  ASSERT_TRUE(p.reachable);
  EXPECT_EQ(p.status, PathStatus::reachable);
  EXPECT_NEAR(p.length_m, std::sqrt(49.0 + 16.0), 1e-12);
  EXPECT_EQ(p.points.size(), 2u);
  expect_clear(p, box, {}, 0.3, a, b);
}

TEST(FreeSpace, SamePointIsZeroLength) {
  const FreeSpace fs = build_free_space(rect(0, 0, 10, 10), {}, 0.3);
  const ReferencePath p = shortest_path(fs, {2, 2}, {2, 2});
  ASSERT_TRUE(p.reachable);
  EXPECT_EQ(p.length_m, 0.0);
}

// L-shaped corridor, 2 m wide: the horizontal arm y in [0,2], the vertical arm
// x in [0,2]; the inner corner at (2,2). Robot radius 0.5.
const Ring kL = {{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}};

TEST(FreeSpace, LCorridorHuggingTheInnerCorner) {
  // From (8,1.5) the disc slides along the inner walls (0.5 from them): 6 m to
  // (2,1.5), a quarter circle of radius 0.5 about (2,2) to (1.5,2), 6 m up to
  // (1.5,8). Length 12 + pi/4 = 12.785398...
  const FreeSpace fs = build_free_space(kL, {}, 0.5);
  EXPECT_EQ(fs.corner_count(), 1u);  // only the inner corner bulges into the free space
  const Vec2 a(8, 1.5), b(1.5, 8);
  const ReferencePath p = shortest_path(fs, a, b);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length_m, 12 + kPi / 4, 1e-9);
  expect_clear(p, kL, {}, 0.5, a, b);
}

TEST(FreeSpace, LCorridorDiagonalTangentsAndArc) {
  // From A = (8,1) to B = (1,8) around the circle of radius r = 0.5 about c = (2,2).
  // |A - c| = |B - c| = sqrt(37); each tangent leg is sqrt(37 - 0.25) = 6.06218 m.
  // Tangent point angles (about c): for A, atan2(-1, 6) - acos(0.5/sqrt 37) =
  // -9.4623 - 85.2850 deg = -94.7473 deg; for B, atan2(6, -1) + acos(0.5/sqrt 37) =
  // 99.4623 + 85.2850 = 184.7473 deg. Arc: 360 - 94.7473 - 184.7473 = 80.5054 deg
  // = 1.405084 rad, times r = 0.702542 m. Total 12.124356 + 0.702542 = 12.826898 m.
  const FreeSpace fs = build_free_space(kL, {}, 0.5);
  const Vec2 a(8, 1), b(1, 8);
  const double d = std::sqrt(37.0);
  const double leg = std::sqrt(37.0 - 0.25);
  const double ta = std::atan2(-1.0, 6.0) - std::acos(0.5 / d) + 2 * kPi;
  const double tb = std::atan2(6.0, -1.0) + std::acos(0.5 / d);
  const double expected = 2 * leg + 0.5 * (ta - tb);
  EXPECT_NEAR(expected, 12.826898, 1e-6);  // the arithmetic above
  const ReferencePath p = shortest_path(fs, a, b);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length_m, expected, 1e-9);
  expect_clear(p, kL, {}, 0.5, a, b);
}

TEST(FreeSpace, SquarePillarTwoTangentsTwoArcsAndTheTopFace) {
  // Room 20 x 10, pillar [9,11] x [4,6], r = 0.5, from (5,5) to (15,5). The path
  // (over or under, by symmetry) runs tangent from A to the circle about the
  // corner (9,6): leg sqrt(|A-c|^2 - r^2) = sqrt(17 - 0.25) = 4.092676; tangent
  // point at angle atan2(-1,-4) + 2pi - acos(0.5/sqrt 17) = 194.0362 - 83.0347 =
  // 111.0015 deg; arc from there to 90 deg = 21.0015 deg = 0.366546 rad (x 0.5);
  // then 2 m along y = 6.5; then the mirror image. Total 8.185353 + 0.366546 + 2
  // = 10.551898 m.
  const Ring room = rect(0, 0, 20, 10);
  const std::vector<Ring> obs = {rect(9, 4, 11, 6)};
  const FreeSpace fs = build_free_space(room, obs, 0.5);
  EXPECT_EQ(fs.corner_count(), 4u);
  const double d = std::sqrt(17.0);
  const double arc = std::atan2(-1.0, -4.0) + 2 * kPi - std::acos(0.5 / d) - kPi / 2;
  const double expected = 2 * std::sqrt(17.0 - 0.25) + 2 * 0.5 * arc + 2;
  EXPECT_NEAR(expected, 10.551898, 1e-6);
  const Vec2 a(5, 5), b(15, 5);
  const ReferencePath p = shortest_path(fs, a, b);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length_m, expected, 1e-9);
  expect_clear(p, room, obs, 0.5, a, b);
  // It passes the pillar 0.5 m off its face.
  double top = 0, bottom = 10;
  for (const auto& q : p.points) top = std::max(top, q.y()), bottom = std::min(bottom, q.y());
  EXPECT_TRUE(std::abs(top - 6.5) < 1e-3 || std::abs(bottom - 3.5) < 1e-3) << top << " " << bottom;
  // Reversed: the same length.
  EXPECT_NEAR(shortest_path(fs, b, a).length_m, expected, 1e-9);
}

// A dividing wall at x in [9.8, 10.2] across a 20 x 10 room, with a gap of
// width g centred on y = 5.
std::vector<Ring> wall_with_gap(double g) {
  return {rect(9.8, 0, 10.2, 5 - g / 2), rect(9.8, 5 + g / 2, 10.2, 10)};
}

TEST(FreeSpace, GapNarrowerThanTheDiscIsUnreachableWiderIsReachable) {
  const Ring room = rect(0, 0, 20, 10);
  const double r = 0.5;
  {
    const auto obs = wall_with_gap(2 * r - 0.01);
    const FreeSpace fs = build_free_space(room, obs, r);
    const ReferencePath p = shortest_path(fs, {5, 5}, {15, 5});
    EXPECT_FALSE(p.reachable);
    EXPECT_EQ(p.status, PathStatus::disconnected);
    EXPECT_TRUE(std::isinf(p.length_m));
    EXPECT_TRUE(p.points.empty());
    // Off-axis too.
    EXPECT_FALSE(shortest_path(fs, {2, 1}, {18, 9}).reachable);
  }
  {
    const auto obs = wall_with_gap(2 * r + 0.01);
    const FreeSpace fs = build_free_space(room, obs, r);
    const ReferencePath p = shortest_path(fs, {5, 5}, {15, 5});
    ASSERT_TRUE(p.reachable);
    EXPECT_NEAR(p.length_m, 10.0, 1e-12);  // straight through the middle
    expect_clear(p, room, obs, r, {5, 5}, {15, 5});
    const ReferencePath q = shortest_path(fs, {2, 1}, {18, 9});
    ASSERT_TRUE(q.reachable);
    EXPECT_GT(q.length_m, std::hypot(16.0, 8.0));
    expect_clear(q, room, obs, r, {2, 1}, {18, 9});
  }
  // The same gap admits a smaller robot.
  const FreeSpace small = build_free_space(room, wall_with_gap(0.99), 0.49);
  EXPECT_TRUE(shortest_path(small, {5, 5}, {15, 5}).reachable);
}

// A walled room [12,18]^2 (walls 0.2 thick) in a 20 x 20 hall; `door` opens
// the left wall between y = 14 and 15.5.
std::vector<Ring> room_walls(bool door) {
  std::vector<Ring> w = {rect(12, 12, 18, 12.2), rect(12, 17.8, 18, 18), rect(17.8, 12.2, 18, 17.8)};
  if (door) {
    w.push_back(rect(12, 12.2, 12.2, 14));
    w.push_back(rect(12, 15.5, 12.2, 17.8));
  } else {
    w.push_back(rect(12, 12.2, 12.2, 17.8));
  }
  return w;
}

TEST(FreeSpace, GoalInARoomWithoutDoorIsUnreachable) {
  const Ring hall = rect(0, 0, 20, 20);
  const double r = 0.3;
  const Vec2 start(3, 3), inside(15, 15);
  {
    const auto obs = room_walls(false);
    const FreeSpace fs = build_free_space(hall, obs, r);
    EXPECT_TRUE(fs.has_room(inside));
    const ReferencePath p = shortest_path(fs, start, inside);
    EXPECT_FALSE(p.reachable);
    EXPECT_EQ(p.status, PathStatus::disconnected);
    // Inside the room everything is reachable.
    const ReferencePath q = shortest_path(fs, {13, 13}, inside);
    ASSERT_TRUE(q.reachable);
    EXPECT_NEAR(q.length_m, std::sqrt(8.0), 1e-12);
  }
  {
    const auto obs = room_walls(true);
    const FreeSpace fs = build_free_space(hall, obs, r);
    const ReferencePath p = shortest_path(fs, start, inside);
    ASSERT_TRUE(p.reachable);
    EXPECT_GT(p.length_m, (inside - start).norm() + 0.1);  // it detours through the door
    expect_clear(p, hall, obs, r, start, inside);
  }
}

TEST(FreeSpace, EndsWithoutRoomForTheDiscAreBlocked) {
  const Ring room = rect(0, 0, 20, 10);
  const std::vector<Ring> obs = {rect(9, 4, 11, 6)};
  const FreeSpace fs = build_free_space(room, obs, 0.5);
  EXPECT_EQ(shortest_path(fs, {0.3, 5}, {15, 5}).status, PathStatus::start_blocked);    // 0.3 m from a wall
  EXPECT_EQ(shortest_path(fs, {10, 5}, {15, 5}).status, PathStatus::start_blocked);     // inside the pillar
  EXPECT_EQ(shortest_path(fs, {-5, 5}, {15, 5}).status, PathStatus::start_blocked);     // outside the room
  EXPECT_EQ(shortest_path(fs, {5, 5}, {11.2, 5}).status, PathStatus::goal_blocked);     // 0.2 m off the pillar
  EXPECT_EQ(shortest_path(fs, {5, 5}, {5, 9.6}).status, PathStatus::goal_blocked);      // 0.4 m off the wall
  EXPECT_EQ(shortest_path(fs, {5, 5}, {5, 9.5}).status, PathStatus::reachable);         // exactly r: room
  EXPECT_FALSE(shortest_path(fs, {5, 5}, {5, std::nan("")}).reachable);
  EXPECT_FALSE(fs.has_room({10, 5}));
  EXPECT_TRUE(fs.has_room({5, 5}));
  EXPECT_FALSE(FreeSpace().has_room({5, 5}));
  EXPECT_EQ(shortest_path(FreeSpace(), {5, 5}, {6, 6}).status, PathStatus::start_blocked);
}

TEST(FreeSpace, BadInputThrows) {
  EXPECT_THROW(build_free_space(rect(0, 0, 1, 1), {}, 0.0), deixis::Error);
  EXPECT_THROW(build_free_space(rect(0, 0, 1, 1), {}, -1.0), deixis::Error);
  EXPECT_THROW(build_free_space(rect(0, 0, 1, 1), {}, std::nan("")), deixis::Error);
  EXPECT_THROW(build_free_space({{0, 0}, {1, 0}}, {}, 0.1), deixis::Error);
  EXPECT_THROW(build_free_space({{0, 0}, {1, 0}, {0, std::nan("")}}, {}, 0.1), deixis::Error);
}

TEST(FreeSpace, OrientationOfTheInputRingsDoesNotMatter) {
  Ring room = rect(0, 0, 20, 10);
  Ring pillar = rect(9, 4, 11, 6);
  const double a = shortest_path(build_free_space(room, {pillar}, 0.5), {5, 5}, {15, 5}).length_m;
  std::reverse(room.begin(), room.end());
  std::reverse(pillar.begin(), pillar.end());
  const double b = shortest_path(build_free_space(room, {pillar}, 0.5), {5, 5}, {15, 5}).length_m;
  EXPECT_NEAR(a, b, 1e-12);
}

// ---- Cross-check against an independent brute-force method on random fields.

struct Rng {  // splitmix64; uniform doubles from the raw bits
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// Rotated rectangles, triangles and L-shapes (a concave corner) that keep
// apart from each other, inside [0,w] x [0,h] and out of `keep_out`.
std::vector<Ring> random_obstacles(Rng& rng, double w, double h, int n, Box keep_out = {0, 0, -1, -1}) {
  std::vector<Ring> out;
  std::vector<Box> boxes;
  if (keep_out.xmax >= keep_out.xmin) boxes.push_back(keep_out);
  auto rot = [](Vec2 c, double th, Vec2 q) -> Vec2 {
    return c + Vec2(q.x() * std::cos(th) - q.y() * std::sin(th), q.x() * std::sin(th) + q.y() * std::cos(th));
  };
  for (int tries = 0; static_cast<int>(out.size()) < n && tries < 1000; ++tries) {
    const Vec2 c(rng.uniform(1.5, w - 1.5), rng.uniform(1.5, h - 1.5));
    const double th = rng.uniform(0, 2 * kPi);
    Ring ring;
    const auto shape = rng.next() % 3;
    if (shape == 0) {
      const double a = rng.uniform(0.2, 1.2), b = rng.uniform(0.2, 1.2);
      for (Vec2 q : {Vec2(-a, -b), Vec2(a, -b), Vec2(a, b), Vec2(-a, b)}) ring.push_back(rot(c, th, q));
    } else if (shape == 1) {
      for (int k = 0; k < 3; ++k) {
        const double t = th + k * 2 * kPi / 3 + rng.uniform(-0.4, 0.4), rr = rng.uniform(0.3, 1.2);
        ring.push_back(c + rr * Vec2(std::cos(t), std::sin(t)));
      }
    } else {
      const double a = rng.uniform(0.6, 1.3), b = rng.uniform(0.6, 1.3), t = rng.uniform(0.2, 0.5);
      for (Vec2 q : {Vec2(-a, -b), Vec2(a, -b), Vec2(a, -b + t), Vec2(-a + t, -b + t), Vec2(-a + t, b), Vec2(-a, b)})
        ring.push_back(rot(c, th, q));
    }
    const Box b = bounding_box(ring);
    bool ok = b.xmin > 0.05 && b.ymin > 0.05 && b.xmax < w - 0.05 && b.ymax < h - 0.05;
    for (const auto& o : boxes)
      ok = ok && (b.xmin > o.xmax + 0.05 || o.xmin > b.xmax + 0.05 || b.ymin > o.ymax + 0.05 || o.ymin > b.ymax + 0.05);
    if (!ok) continue;
    boxes.push_back(b);
    out.push_back(std::move(ring));
  }
  return out;
}

// Brute force: a visibility graph over circumscribed N-gons (radius
// r / cos(pi/N)) about every ring vertex, legs checked against every wall.
// Every path it finds is collision-free, so it can only be longer than the
// true shortest; with N = 48 by at most about 1 / cos(pi/48) - 1 = 0.2%.
struct BruteForce {
  double r;
  WallIndex walls;
  std::vector<Vec2> nodes;
  std::vector<std::vector<std::pair<int, double>>> adj;

  BruteForce(const Ring& boundary, const std::vector<Ring>& obstacles, double radius)
      : r(radius), walls(index_of(boundary, obstacles)) {
    const int N = 48;
    const double R = r / std::cos(kPi / N) + 1e-7;
    auto add_ring = [&](const Ring& ring) {
      for (const auto& v : ring)
        for (int k = 0; k < N; ++k) {
          const Vec2 p = v + R * Vec2(std::cos(2 * kPi * k / N), std::sin(2 * kPi * k / N));
          if (point_in_ring(boundary, p.x(), p.y()) && walls.naive_nearest_distance(p.x(), p.y()) >= r)
            nodes.push_back(p);
        }
    };
    add_ring(boundary);
    for (const auto& o : obstacles) add_ring(o);
    adj.resize(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i)
      for (size_t j = i + 1; j < nodes.size(); ++j)
        if (clear(nodes[i], nodes[j])) {
          const double w = (nodes[i] - nodes[j]).norm();
          adj[i].push_back({static_cast<int>(j), w});
          adj[j].push_back({static_cast<int>(i), w});
        }
  }
  bool clear(Vec2 a, Vec2 b) const { return walls.naive_capsule_clearance(a.x(), a.y(), b.x(), b.y(), r) >= r - 1e-9; }

  double length(Vec2 s, Vec2 g) const {  // +inf when it finds no path
    if (clear(s, g)) return (s - g).norm();
    const size_t n = nodes.size();
    std::vector<double> dist(n, INFINITY), to_goal(n, INFINITY);
    for (size_t i = 0; i < n; ++i) {
      if (clear(s, nodes[i])) dist[i] = (s - nodes[i]).norm();
      if (clear(nodes[i], g)) to_goal[i] = (nodes[i] - g).norm();
    }
    std::vector<char> done(n, 0);
    double best = INFINITY;
    for (;;) {  // O(n^2) Dijkstra
      int u = -1;
      for (size_t i = 0; i < n; ++i)
        if (!done[i] && dist[i] < INFINITY && (u < 0 || dist[i] < dist[u])) u = static_cast<int>(i);
      if (u < 0 || dist[u] >= best) break;
      done[u] = 1;
      best = std::min(best, dist[u] + to_goal[u]);
      for (const auto& [v, w] : adj[u]) dist[v] = std::min(dist[v], dist[u] + w);
    }
    return best;
  }
};

TEST(FreeSpace, ArcCutByANearbyObstacleIsNotTaken) {
  // Pillar [-2,0]^2: from (1,-1) to (-1,1) the short way wraps its corner (0,0)
  // from 24 to 66 deg. A triangle's tip 0.95 m from that corner at 45 deg sits
  // less than r = 0.5 from the middle of that arc (0.45 m) though both tangent
  // points clear it: the disc has to go round the triangle or the pillar.
  const Ring room = rect(-6, -6, 6, 6);
  const Vec2 tip = 0.95 * Vec2(std::sqrt(0.5), std::sqrt(0.5));
  const std::vector<Ring> obs = {rect(-2, -2, 0, 0), {tip, tip + Vec2(1.5, 0.5), tip + Vec2(0.5, 1.5)}};
  const double r = 0.5;
  const FreeSpace fs = build_free_space(room, obs, r);
  const Vec2 a(1, -1), b(-1, 1);
  const ReferencePath p = shortest_path(fs, a, b);
  ASSERT_TRUE(p.reachable);
  expect_clear(p, room, obs, r, a, b);
  const BruteForce bf(room, obs, r);
  const double brute = bf.length(a, b);
  EXPECT_LE(p.length_m, brute + 1e-9);
  EXPECT_GE(p.length_m, brute / 1.0025 - 1e-9);
  // Without the triangle the arc is the way: 2 tangents of sqrt(2 - 0.25) + 0.5 * 41.4 deg.
  const ReferencePath free = shortest_path(build_free_space(room, {obs[0]}, r), a, b);
  const double arc = kPi / 2 - 2 * (std::acos(0.5 / std::sqrt(2.0)) - kPi / 4);
  EXPECT_NEAR(free.length_m, 2 * std::sqrt(1.75) + r * arc, 1e-9);
  EXPECT_GT(p.length_m, free.length_m + 0.1);
}

TEST(FreeSpace, AgreesWithBruteForceOnRandomFields) {
  Rng rng{12345};
  int compared = 0, detours = 0;
  for (int field = 0; field < 6; ++field) {
    const double w = 12, h = 9;
    // A room with a notch in its top wall: two reflex boundary corners.
    const Ring room = {{0, 0}, {w, 0}, {w, h}, {0.6 * w, h}, {0.6 * w, 0.7 * h}, {0.45 * w, 0.7 * h}, {0.45 * w, h}, {0, h}};
    const auto obs = random_obstacles(rng, w, h, 7, {0.45 * w, 0.7 * h, 0.6 * w, h});
    const double r = rng.uniform(0.15, 0.45);
    const FreeSpace fs = build_free_space(room, obs, r);
    const BruteForce bf(room, obs, r);
    std::vector<Vec2> ends;
    while (ends.size() < 8) {
      const Vec2 p(rng.uniform(0, w), rng.uniform(0, h));
      const bool room_for_disc = point_in_ring(room, p.x(), p.y()) && bf.walls.naive_nearest_distance(p.x(), p.y()) >= r &&
                                 [&] {
                                   for (const auto& o : obs)
                                     if (point_in_ring(o, p.x(), p.y())) return false;
                                   return true;
                                 }();
      EXPECT_EQ(fs.has_room(p), room_for_disc);
      if (room_for_disc) ends.push_back(p);
    }
    for (size_t i = 0; i + 1 < ends.size(); i += 2) {
      const Vec2 s = ends[i], g = ends[i + 1];
      const ReferencePath p = shortest_path(fs, s, g);
      const double brute = bf.length(s, g);
      SCOPED_TRACE(testing::Message() << "field " << field << " r " << r << " from (" << s.x() << "," << s.y()
                                      << ") to (" << g.x() << "," << g.y() << ")");
      if (std::isfinite(brute)) {
        ASSERT_TRUE(p.reachable);
        EXPECT_LE(p.length_m, brute + 1e-9);            // nothing shorter exists...
        EXPECT_GE(p.length_m, brute / 1.0025 - 1e-9);   // ...and the polygonal bound is tight
        ++compared;
      }
      if (p.reachable) {
        expect_clear(p, room, obs, r, s, g);
        EXPECT_GE(p.length_m, (g - s).norm() - 1e-12);
        if (p.length_m > (g - s).norm() + 1e-6) ++detours;
      }
      // One-to-many agrees with one-to-one.
      const auto many = shortest_paths(fs, s, {g, ends[(i + 2) % ends.size()], s});
      EXPECT_EQ(many[0].reachable, p.reachable);
      if (p.reachable) {
        EXPECT_NEAR(many[0].length_m, p.length_m, 1e-9);
      }
      EXPECT_NEAR(many[2].length_m, 0.0, 1e-12);
    }
  }
  EXPECT_GE(compared, 18);  // most pairs are comparable...
  EXPECT_GE(detours, 6);    // ...and many have to go around something
}

TEST(FreeSpace, ConcurrentQueriesAgree) {
  Rng rng{7};
  const Ring room = rect(0, 0, 12, 9);
  const auto obs = random_obstacles(rng, 12, 9, 10);
  const FreeSpace fs = build_free_space(room, obs, 0.3);
  std::vector<Vec2> goals;
  while (goals.size() < 12) {
    const Vec2 p(rng.uniform(0, 12), rng.uniform(0, 9));
    if (fs.has_room(p)) goals.push_back(p);
  }
  const auto expected = shortest_paths(fs, goals[0], goals);
  std::vector<std::vector<ReferencePath>> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { got[t] = shortest_paths(fs, goals[0], goals); });
  for (auto& th : threads) th.join();
  for (const auto& g : got) {
    ASSERT_EQ(g.size(), expected.size());
    for (size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(g[i].reachable, expected[i].reachable);
      EXPECT_EQ(g[i].points, expected[i].points);
    }
  }
}

TEST(FreeSpace, PathMatrixMatchesSingleQueries) {
  Rng rng{99};
  const Ring room = rect(0, 0, 12, 9);
  const auto obs = random_obstacles(rng, 12, 9, 10);
  const FreeSpace fs = build_free_space(room, obs, 0.35);
  std::vector<Vec2> starts, goals;
  while (starts.size() < 5) {
    const Vec2 p(rng.uniform(0, 12), rng.uniform(0, 9));
    if (fs.has_room(p)) starts.push_back(p);
  }
  while (goals.size() < 6) {
    const Vec2 p(rng.uniform(0, 12), rng.uniform(0, 9));
    if (fs.has_room(p)) goals.push_back(p);
  }
  starts.push_back({0.1, 0.1});  // no room
  goals.push_back({0.1, 0.1});
  goals.push_back(starts[0]);    // a goal at a start
  const auto m = path_matrix(fs, starts, goals);
  ASSERT_EQ(m.size(), starts.size());
  for (size_t s = 0; s < starts.size(); ++s) {
    ASSERT_EQ(m[s].size(), goals.size());
    for (size_t g = 0; g < goals.size(); ++g) {
      const ReferencePath one = shortest_path(fs, starts[s], goals[g]);
      EXPECT_EQ(m[s][g].status, one.status) << s << " " << g;
      if (one.reachable) {
        EXPECT_NEAR(m[s][g].length_m, one.length_m, 1e-9) << s << " " << g;
        expect_clear(m[s][g], room, obs, 0.35, starts[s], goals[g]);
      }
    }
  }
  EXPECT_EQ(m.back()[0].status, PathStatus::start_blocked);
  EXPECT_EQ(m[0][goals.size() - 2].status, PathStatus::goal_blocked);
  EXPECT_EQ(m[0].back().length_m, 0.0);
}

TEST(Spl, AndersonFormula) {
  EXPECT_DOUBLE_EQ(spl(true, 12.5, 12.5), 1.0);  // the path equals the reference
  EXPECT_DOUBLE_EQ(spl(false, 12.5, 12.5), 0.0);
  EXPECT_DOUBLE_EQ(spl(true, 10.0, 16.0), 10.0 / 16.0);
  EXPECT_DOUBLE_EQ(spl(true, 10.0, 9.0), 1.0);  // stopped inside the goal radius, short of the point
  EXPECT_DOUBLE_EQ(spl(false, INFINITY, 3.0), 0.0);  // unreachable goal, failed episode
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 2.0), 0.0);
  EXPECT_THROW(spl(true, INFINITY, 3.0), deixis::Error);
  EXPECT_THROW(spl(true, std::nan(""), 3.0), deixis::Error);
  EXPECT_THROW(spl(true, 3.0, -1.0), deixis::Error);
}

TEST(Spl, ExecutedReferencePathScoresOne) {
  const FreeSpace fs = build_free_space(kL, {}, 0.5);
  const ReferencePath p = shortest_path(fs, {8, 1}, {1, 8});
  ASSERT_TRUE(p.reachable);
  EXPECT_DOUBLE_EQ(spl(true, p.length_m, p.length_m), 1.0);
  // Driving its drawn polyline (a hair longer than the exact arcs) still scores ~1.
  EXPECT_NEAR(spl(true, p.length_m, polyline_length(p.points)), 1.0, 1e-4);
}

}  // namespace
}  // namespace deixis::geo
