// WallIndex: hand-computed sight lines and clearances, and agreement with the
// brute-force naive_* references on many random queries over random fields of
// walls, for several cell sizes and degenerate inputs.
#include "deixis/geometry/wall_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "deixis/geometry/polygon.hpp"

namespace deixis::geo {
namespace {

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

std::vector<Segment> walls_of(const std::vector<Ring>& rings) {
  std::vector<Segment> w;
  for (const auto& r : rings) append_edges(r, w);
  return w;
}

// A 10 x 8 room with a 2 x 2 box at [2, 4] x [2, 4].
WallIndex room_with_box(double cell = 0.0) { return WallIndex(walls_of({rect(0, 0, 10, 8), rect(2, 2, 4, 4)}), cell); }

// Deterministic generator (splitmix64) with our own conversion to [0, 1).
struct Rng {
  std::uint64_t x;
  std::uint64_t next() {
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

// --- hand-computed sight lines ----------------------------------------------------

TEST(SegmentClear, HandComputedCasesAroundABox) {
  for (double cell : {0.0, 0.3, 1.0, 2.0, 50.0}) {
    SCOPED_TRACE(cell);
    const WallIndex w = room_with_box(cell);
    EXPECT_TRUE(w.segment_clear(1, 1, 9, 1));     // under the box
    EXPECT_FALSE(w.segment_clear(1, 3, 9, 3));    // through the box
    EXPECT_FALSE(w.segment_clear(3, 1, 3, 7));    // through the box, vertical
    EXPECT_FALSE(w.segment_clear(1, 1.5, 9, 4.5));  // slanted through it
    // Grazing a corner: x + y = 8 touches only (4, 4).
    EXPECT_TRUE(w.segment_clear(6, 2, 2, 6));
    // Running along a face (top, bottom, left), beyond both ends.
    EXPECT_TRUE(w.segment_clear(1, 4, 9, 4));
    EXPECT_TRUE(w.segment_clear(1, 2, 9, 2));
    EXPECT_TRUE(w.segment_clear(2, 1, 2, 7));
    // Along a face and stopping in its middle.
    EXPECT_TRUE(w.segment_clear(0.5, 4, 3, 4));
    // Ending on a face (a sign on it), from outside the box.
    EXPECT_TRUE(w.segment_clear(0.5, 3, 2, 3));
    EXPECT_TRUE(w.segment_clear(3, 7, 3, 4));
    // Zero length, and inside the box without leaving it.
    EXPECT_TRUE(w.segment_clear(1, 1, 1, 1));
    // Through the room's wall to outside.
    EXPECT_FALSE(w.segment_clear(9, 7, 11, 7.5));
    // Entirely outside the room.
    EXPECT_TRUE(w.segment_clear(-5, -5, -1, 20));
    EXPECT_TRUE(w.segment_clear(11, -1, 11, 9));
    // From far outside, through the box and the wall.
    EXPECT_FALSE(w.segment_clear(-100, 3, 100, 3));
  }
}

TEST(SegmentClear, ThroughABoxCornerToCornerIsBlocked) {
  // x + y = 6 passes corners (2, 4) and (4, 2) with the box interior between:
  // no wall is crossed properly, but the line goes through the solid box.
  for (double cell : {0.0, 0.3, 1.0, 50.0}) {
    SCOPED_TRACE(cell);
    const WallIndex w = room_with_box(cell);
    EXPECT_FALSE(w.segment_clear(0.5, 5.5, 5.5, 0.5));
    EXPECT_FALSE(w.naive_segment_clear(0.5, 5.5, 5.5, 0.5));
    // The main diagonal y = x through (2, 2) and (4, 4).
    EXPECT_FALSE(w.segment_clear(1, 1, 5, 5));
    // Entering at a corner and ending inside the box.
    EXPECT_FALSE(w.segment_clear(1, 1, 3, 3));
    // Out of the room through its corner (10, 8).
    EXPECT_FALSE(w.segment_clear(9, 7, 11, 9));
    // Grazing one corner stays visible: y = x + 2 touches only (2, 4), y = x - 2 only (4, 2).
    EXPECT_TRUE(w.segment_clear(1, 3, 5, 7));
    EXPECT_TRUE(w.segment_clear(3, 1, 7, 5));
  }
}

TEST(SegmentClear, NoSightThroughAZeroWidthGap) {
  // Two boxes touching at the corner (4, 4).
  const WallIndex w(walls_of({rect(0, 0, 10, 10), rect(2, 2, 4, 4), rect(4, 4, 6, 6)}));
  EXPECT_FALSE(w.segment_clear(1, 1, 7, 7));  // along both diagonals: through both boxes
  // Across, x + y = 8 only touches the shared corner, but there is no gap to
  // see through: any line beside it enters one box or the other.
  EXPECT_FALSE(w.segment_clear(1, 7, 7, 1));
  EXPECT_FALSE(w.naive_segment_clear(1, 7, 7, 1));
  // Likewise x = 4 runs along box 1's right face and box 2's left face.
  EXPECT_FALSE(w.segment_clear(4, 0.5, 4, 9.5));
  // Grazing both boxes from the same side is fine: y = x + 2 touches (2, 4) and (4, 6).
  EXPECT_TRUE(w.segment_clear(1, 3, 6, 8));
  EXPECT_TRUE(w.naive_segment_clear(1, 3, 6, 8));
}

// --- World-level facts at the index level: a disc touching a wall -----------------

TEST(Clearance, DiscTouchingAWall) {
  const WallIndex w = room_with_box();
  const double r = 0.5;
  // Centre 0.5 above the box's top face: touching.
  EXPECT_NEAR(w.capsule_clearance(3, 4.5, 3, 4.5, 1.0), r, 1e-9);
  EXPECT_NEAR(w.nearest_distance(3, 4.5), r, 1e-9);
  // Sliding along the face at that height.
  EXPECT_NEAR(w.capsule_clearance(0.6, 4.5, 9.0, 4.5, 1.0), r, 1e-9);
  // Touching a corner: (4.3, 4.4) is 0.5 from (4, 4).
  EXPECT_NEAR(w.capsule_clearance(4.3, 4.4, 4.3, 4.4, 1.0), r, 1e-9);
  EXPECT_NEAR(w.nearest_distance(4.3, 4.4), r, 1e-9);
  // Touching the room's wall from inside.
  EXPECT_NEAR(w.capsule_clearance(9.5, 6, 9.5, 7, 1.0), r, 1e-9);
  // Cap: nothing within 0.2 of (7, 6), so the cap comes back.
  EXPECT_DOUBLE_EQ(w.capsule_clearance(7, 6, 7, 6, 0.2), 0.2);
  EXPECT_NEAR(w.capsule_clearance(7, 6, 7, 6, 5.0), 2.0, 1e-12);  // to the top wall y = 8
  // Crossing a wall: zero.
  EXPECT_EQ(w.capsule_clearance(1, 3, 9, 3, 1.0), 0.0);
  EXPECT_EQ(w.nearest_distance(3, 2), 0.0);  // on the box
  // Range-limited nearest distance.
  EXPECT_NEAR(w.nearest_distance(7, 6, 2.5), 2.0, 1e-12);
  EXPECT_EQ(w.nearest_distance(7, 6, 1.5), std::numeric_limits<double>::infinity());
}

TEST(WallIndex, EmptyAndSingleWall) {
  const WallIndex none;
  EXPECT_TRUE(none.segment_clear(0, 0, 1, 1));
  EXPECT_EQ(none.nearest_distance(0, 0), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(none.capsule_clearance(0, 0, 1, 1, 0.7), 0.7);
  int n = 0;
  none.for_each_in_box({-1e9, -1e9, 1e9, 1e9}, [&](const Segment&) { ++n; });
  EXPECT_EQ(n, 0);

  const WallIndex one(std::vector<Segment>{{0, 0, 5, 0}});  // horizontal: zero-height bounds
  EXPECT_FALSE(one.segment_clear(2, -1, 2, 1));
  EXPECT_TRUE(one.segment_clear(6, -1, 6, 1));
  EXPECT_DOUBLE_EQ(one.nearest_distance(2, 3), 3.0);
  EXPECT_DOUBLE_EQ(one.nearest_distance(8, 4), 5.0);
  const WallIndex dot(std::vector<Segment>{{1, 1, 1, 1}});  // zero-length wall
  EXPECT_DOUBLE_EQ(dot.nearest_distance(4, 5), 5.0);
  EXPECT_TRUE(dot.segment_clear(0, 0, 2, 2));  // a point cannot be crossed properly
}

// --- random agreement with brute force -------------------------------------------

struct Field {
  std::vector<Segment> walls;
  Box area;  // where walls live; queries range wider
};

// Random walls in [0, 10]^2: general position, axis-aligned, zero-length,
// lattice-snapped (exact touches, shared endpoints, collinear overlaps), long ones.
Field random_field(Rng& rng, int n, bool snapped) {
  Field f{{}, {0, 0, 10, 10}};
  auto coord = [&] { return snapped ? 0.5 * rng.below(21) : rng.uniform(0, 10); };
  for (int i = 0; i < n; ++i) {
    const double ax = coord(), ay = coord();
    double bx, by;
    switch (rng.below(6)) {
      case 0: bx = coord(), by = ay; break;   // horizontal
      case 1: bx = ax, by = coord(); break;   // vertical
      case 2: bx = ax, by = ay; break;        // zero length
      case 3: bx = std::clamp(ax + rng.uniform(-1, 1), 0.0, 10.0), by = std::clamp(ay + rng.uniform(-1, 1), 0.0, 10.0); break;
      default: bx = coord(), by = coord(); break;
    }
    if (snapped && rng.below(4) == 0 && !f.walls.empty()) {
      // Start where an earlier wall ends (a polygon corner).
      const Segment& prev = f.walls[rng.below(static_cast<int>(f.walls.size()))];
      f.walls.push_back({prev.bx, prev.by, bx, by});
    } else {
      f.walls.push_back({ax, ay, bx, by});
    }
  }
  return f;
}

struct Query {
  double ax, ay, bx, by;
};

Query random_query(Rng& rng, bool snapped, double reach) {
  auto coord = [&] {
    if (snapped) return 0.5 * (rng.below(31) - 5);  // -2.5 .. 12.5 on the lattice
    return rng.uniform(-reach, 10 + reach);
  };
  Query q{coord(), coord(), 0, 0};
  switch (rng.below(5)) {
    case 0: q.bx = coord(), q.by = q.ay; break;
    case 1: q.bx = q.ax, q.by = coord(); break;
    case 2: q.bx = q.ax + rng.uniform(-0.5, 0.5), q.by = q.ay + rng.uniform(-0.5, 0.5); break;  // short
    default: q.bx = coord(), q.by = coord(); break;
  }
  return q;
}

class IndexVsBruteForce : public ::testing::TestWithParam<double> {};

TEST_P(IndexVsBruteForce, SegmentClear) {
  const double cell = GetParam();
  Rng rng{101};
  int blocked = 0, total = 0;
  for (int field = 0; field < 12; ++field) {
    const bool snapped = field % 2 == 1;
    const Field f = random_field(rng, 20 + 30 * field, snapped);
    const WallIndex w(f.walls, cell);
    for (int k = 0; k < 600; ++k) {
      const Query q = random_query(rng, snapped && k % 3 != 0, 5.0);
      const bool fast = w.segment_clear(q.ax, q.ay, q.bx, q.by);
      const bool slow = w.naive_segment_clear(q.ax, q.ay, q.bx, q.by);
      ASSERT_EQ(fast, slow) << "field " << field << " query (" << q.ax << "," << q.ay << ")-(" << q.bx << "," << q.by
                            << ") cell " << w.cell_size();
      blocked += !slow;
      ++total;
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(blocked, total / 10);
  EXPECT_LT(blocked, total * 9 / 10);
}

TEST_P(IndexVsBruteForce, NearestDistance) {
  const double cell = GetParam();
  Rng rng{202};
  for (int field = 0; field < 12; ++field) {
    const bool snapped = field % 2 == 1;
    const Field f = random_field(rng, 5 + 40 * field, snapped);
    const WallIndex w(f.walls, cell);
    for (int k = 0; k < 600; ++k) {
      const Query q = random_query(rng, snapped && k % 3 != 0, k % 5 == 0 ? 60.0 : 3.0);
      const double slow = w.naive_nearest_distance(q.ax, q.ay);
      ASSERT_EQ(w.nearest_distance(q.ax, q.ay), slow) << "field " << field << " at (" << q.ax << "," << q.ay << ")";
      const double range = rng.uniform(0, 4);
      const double ranged = w.nearest_distance(q.ax, q.ay, range);
      if (slow <= range) ASSERT_EQ(ranged, slow) << "range " << range;
      else ASSERT_EQ(ranged, std::numeric_limits<double>::infinity()) << "range " << range << " nearest " << slow;
    }
  }
}

TEST_P(IndexVsBruteForce, CapsuleClearance) {
  const double cell = GetParam();
  Rng rng{303};
  for (int field = 0; field < 12; ++field) {
    const bool snapped = field % 2 == 1;
    const Field f = random_field(rng, 10 + 35 * field, snapped);
    const WallIndex w(f.walls, cell);
    for (int k = 0; k < 600; ++k) {
      const Query q = random_query(rng, snapped && k % 3 != 0, 4.0);
      const double cap = k % 7 == 0 ? std::numeric_limits<double>::infinity() : rng.uniform(0, 3);
      ASSERT_EQ(w.capsule_clearance(q.ax, q.ay, q.bx, q.by, cap), w.naive_capsule_clearance(q.ax, q.ay, q.bx, q.by, cap))
          << "field " << field << " query (" << q.ax << "," << q.ay << ")-(" << q.bx << "," << q.by << ") cap " << cap;
    }
  }
}

TEST_P(IndexVsBruteForce, ForEachInBoxVisitsEachOverlappingWallOnce) {
  const double cell = GetParam();
  Rng rng{404};
  using Key = std::tuple<double, double, double, double>;
  for (int field = 0; field < 10; ++field) {
    const Field f = random_field(rng, 10 + 40 * field, field % 2 == 1);
    const WallIndex w(f.walls, cell);
    for (int k = 0; k < 300; ++k) {
      const double x0 = rng.uniform(-3, 13), y0 = rng.uniform(-3, 13);
      const Box q = k % 10 == 0 ? Box{-1e9, -1e9, 1e9, 1e9}
                                : Box{x0, y0, x0 + rng.uniform(0, k % 4 == 0 ? 12 : 2), y0 + rng.uniform(0, 2)};
      std::map<Key, int> want, got;
      for (const auto& s : f.walls)
        if (std::max(s.ax, s.bx) >= q.xmin && std::min(s.ax, s.bx) <= q.xmax && std::max(s.ay, s.by) >= q.ymin &&
            std::min(s.ay, s.by) <= q.ymax)
          ++want[{s.ax, s.ay, s.bx, s.by}];
      w.for_each_in_box(q, [&](const Segment& s) { ++got[{s.ax, s.ay, s.bx, s.by}]; });
      ASSERT_EQ(got, want) << "field " << field << " box [" << q.xmin << "," << q.xmax << "]x[" << q.ymin << ","
                           << q.ymax << "]";
    }
  }
}

// 0 = the automatic size; 0.05 = the finest automatic size, many cells per wall;
// 50 = one cell for everything.
INSTANTIATE_TEST_SUITE_P(CellSizes, IndexVsBruteForce, ::testing::Values(0.0, 0.05, 0.37, 1.0, 2.5, 50.0));

TEST(IndexVsBruteForce, LargeAndDenseField) {
  // A warehouse-like field: 3000 short walls over 200 x 100 m.
  Rng rng{505};
  std::vector<Segment> walls;
  for (int i = 0; i < 3000; ++i) {
    const double x = rng.uniform(0, 200), y = rng.uniform(0, 100);
    walls.push_back(rng.below(2) ? Segment{x, y, x + rng.uniform(0, 3), y} : Segment{x, y, x, y + rng.uniform(0, 3)});
  }
  const WallIndex w(walls);
  EXPECT_GT(w.cells_x() * w.cells_y(), 100);  // really a grid, not one cell
  for (int k = 0; k < 2000; ++k) {
    const double ax = rng.uniform(-10, 210), ay = rng.uniform(-10, 110);
    const double bx = ax + rng.uniform(-30, 30), by = ay + rng.uniform(-30, 30);
    ASSERT_EQ(w.segment_clear(ax, ay, bx, by), w.naive_segment_clear(ax, ay, bx, by)) << k;
    ASSERT_EQ(w.nearest_distance(ax, ay), w.naive_nearest_distance(ax, ay)) << k;
    ASSERT_EQ(w.capsule_clearance(ax, ay, bx, by, 1.0), w.naive_capsule_clearance(ax, ay, bx, by, 1.0)) << k;
  }
}

TEST(WallIndex, BoundsCoverEveryWall) {
  // The grid must contain every wall end, whatever the cell size.
  Rng rng{606};
  for (int t = 0; t < 200; ++t) {
    std::vector<Segment> walls;
    const double scale = std::pow(10.0, rng.uniform(-3, 4));
    const double ox = rng.uniform(-1e4, 1e4), oy = rng.uniform(-1e4, 1e4);
    for (int i = 0; i < 5; ++i)
      walls.push_back({ox + scale * rng.uniform(), oy + scale * rng.uniform(), ox + scale * rng.uniform(),
                       oy + scale * rng.uniform()});
    const WallIndex w(walls, t % 3 == 0 ? 0.0 : scale * rng.uniform(0.01, 2));
    const Box b = w.bounds();
    for (const auto& s : walls) {
      EXPECT_TRUE(b.contains(s.ax, s.ay) && b.contains(s.bx, s.by))
          << "wall end outside the grid [" << b.xmin << "," << b.xmax << "]x[" << b.ymin << "," << b.ymax << "]";
    }
  }
}

// LocalWalls: after a successful cover(), every wall within the radius is in
// the set, along a walk through random fields; the set is refreshed only
// when the walk leaves the margin; too many walls in reach is reported.
TEST(LocalWalls, HoldsEveryWallWithinReachAlongAWalk) {
  Rng rng{707};
  for (const bool snapped : {false, true}) {
    const Field f = random_field(rng, 300, snapped);
    const WallIndex index(f.walls, snapped ? 0.7 : 0.0);
    LocalWalls near;
    double x = 5, y = 5;
    const int steps = 600;
    for (int k = 0; k < steps; ++k) {
      x = std::clamp(x + rng.uniform(-0.3, 0.3), -1.0, 11.0);
      y = std::clamp(y + rng.uniform(-0.3, 0.3), -1.0, 11.0);
      const double r = k % 7 == 0 ? 1.5 : 3.0;
      ASSERT_TRUE(near.cover(index, x, y, r, 1.0)) << k;
      std::multiset<std::tuple<double, double, double, double>> held, needed;
      for (int j = 0; j < near.size(); ++j) held.insert({near.ax()[j], near.ay()[j], near.bx()[j], near.by()[j]});
      for (const auto& w : f.walls)
        if (dist2_point_segment(x, y, w) <= r * r) needed.insert({w.ax, w.ay, w.bx, w.by});
      for (const auto& w : needed) ASSERT_EQ(held.count(w), needed.count(w)) << "step " << k << ": a wall within reach is missing";
      EXPECT_LE(held.size(), f.walls.size());
    }
    EXPECT_GT(near.refreshes(), 1);
    EXPECT_LT(near.refreshes(), steps / 3);  // a cache: most steps reuse the set
  }
}

TEST(LocalWalls, TooManyWallsInReachIsReportedNotTruncated) {
  std::vector<Segment> walls;
  for (int i = 0; i < LocalWalls::kCapacity + 1; ++i) walls.push_back({0.001 * i, 0, 0.001 * i, 0.5});
  walls.push_back({50, 50, 51, 50});
  const WallIndex index(walls);
  LocalWalls near;
  EXPECT_FALSE(near.cover(index, 0.2, 0.2, 2.0, 1.0));
  EXPECT_FALSE(near.cover(index, 0.3, 0.2, 2.0, 1.0));  // still the same crowded set
  ASSERT_TRUE(near.cover(index, 50.5, 48, 3.0, 1.0));  // far from the crowd
  ASSERT_EQ(near.size(), 1);
  EXPECT_EQ(near.ax()[0], 50);
}

}  // namespace
}  // namespace deixis::geo
