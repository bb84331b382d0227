// Polygon measures and the exact-predicate validity checks (is_simple,
// self_intersections, ring_inside) against hand-made shapes.
#include "deixis/geometry/polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

namespace deixis::geo {
namespace {

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

TEST(Polygon, SignedAreaAndBoxes) {
  EXPECT_DOUBLE_EQ(signed_area(rect(0, 0, 4, 3)), 12.0);
  EXPECT_DOUBLE_EQ(signed_area(reversed(rect(0, 0, 4, 3))), -12.0);
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {4, 0}, {0, 3}}), 6.0);
  // L-shape: 4x4 minus 2x2.
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}), 12.0);
  const Box b = bounding_box(Ring{{1, -2}, {5, 3}, {-1, 0}});
  EXPECT_EQ(b.xmin, -1);
  EXPECT_EQ(b.ymin, -2);
  EXPECT_EQ(b.xmax, 5);
  EXPECT_EQ(b.ymax, 3);
  EXPECT_TRUE(b.contains(5, 3));
  EXPECT_FALSE(b.contains(5.01, 3));
  const Box sb = bounding_box(std::vector<Segment>{{0, 0, 1, 7}, {-3, 2, 2, 2}});
  EXPECT_EQ(sb.xmin, -3);
  EXPECT_EQ(sb.ymax, 7);
}

TEST(Polygon, PointInRingAndDistanceToBoundary) {
  const Ring l = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(point_in_ring(l, 1, 1));
  EXPECT_TRUE(point_in_ring(l, 1, 3));
  EXPECT_TRUE(point_in_ring(l, 3, 1));
  EXPECT_FALSE(point_in_ring(l, 3, 3));  // the missing quadrant
  EXPECT_FALSE(point_in_ring(l, -1, 1));
  EXPECT_FALSE(point_in_ring(l, 5, 5));
  // Same for the other orientation.
  EXPECT_TRUE(point_in_ring(reversed(l), 1, 3));
  EXPECT_FALSE(point_in_ring(reversed(l), 3, 3));
  // Ray through a vertex (y = 2 passes the reflex corner (2, 2) and (4, 2)).
  EXPECT_TRUE(point_in_ring(l, 1, 2));
  EXPECT_FALSE(point_in_ring(l, 5, 2));
  EXPECT_DOUBLE_EQ(distance_to_boundary(l, 1, 1), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_boundary(l, 3, 3), 1.0);  // to edge (4,2)-(2,2) and (2,2)-(2,4)
  EXPECT_DOUBLE_EQ(distance_to_boundary(l, 2, 2), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_boundary(l, 7, 6), 5.0);  // to the corner (4, 2); (2, 4) is sqrt(29) away
}

TEST(Polygon, AppendEdgesClosesTheRing) {
  std::vector<Segment> out;
  append_edges({{0, 0}, {1, 0}, {0, 1}}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].ax, 0);
  EXPECT_EQ(out[2].ay, 1);
  EXPECT_EQ(out[2].bx, 0);
  EXPECT_EQ(out[2].by, 0);
}

TEST(IsSimple, SimpleShapes) {
  EXPECT_TRUE(is_simple(rect(0, 0, 4, 3)));
  EXPECT_TRUE(is_simple(reversed(rect(0, 0, 4, 3))));
  EXPECT_TRUE(is_simple({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}));  // concave L
  EXPECT_TRUE(is_simple({{0, 0}, {4, 0}, {0, 3}}));
  // A vertex in the middle of a straight wall (a doorway jamb) is still simple.
  EXPECT_TRUE(is_simple({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}));
  // A comb: many reflex vertices.
  EXPECT_TRUE(is_simple({{0, 0}, {9, 0}, {9, 5}, {8, 5}, {8, 1}, {7, 1}, {7, 5}, {6, 5}, {6, 1}, {5, 1}, {5, 5}, {0, 5}}));
}

TEST(IsSimple, NonSimpleShapes) {
  EXPECT_FALSE(is_simple({{0, 0}, {4, 4}, {4, 0}, {0, 4}}));                  // bow-tie
  EXPECT_FALSE(is_simple({{0, 0}, {4, 0}, {2, 0}, {2, 3}}));                  // spike folding back
  EXPECT_FALSE(is_simple({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}));  // figure eight at a vertex
  EXPECT_FALSE(is_simple({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));          // vertex on another edge
  EXPECT_FALSE(is_simple({{0, 0}, {1, 0}}));                                  // too few
  EXPECT_FALSE(is_simple({}));
}

TEST(SelfIntersections, NamesTheEdges) {
  // Bow-tie: edge 0 (0-1) meets edge 2 (2-3).
  auto p = self_intersections({{0, 0}, {4, 4}, {4, 0}, {0, 4}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], std::make_pair(0, 2));
  // Spike: adjacent edges 0 and 1 overlap.
  p = self_intersections({{0, 0}, {4, 0}, {2, 0}, {2, 3}});
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  // Simple rings have none, including a straight-through middle vertex.
  EXPECT_TRUE(self_intersections(rect(0, 0, 4, 3)).empty());
  EXPECT_TRUE(self_intersections({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}).empty());
  // A star pentagram has 5 crossings; max_pairs caps the report.
  const Ring star = {{0, 3}, {2, -3}, {-3, 1}, {3, 1}, {-2, -3}};
  EXPECT_EQ(self_intersections(star, 100).size(), 5u);
  EXPECT_EQ(self_intersections(star, 2).size(), 2u);
}

TEST(RingInside, InsideTouchingAndOutside) {
  const Ring room = rect(0, 0, 10, 8);
  EXPECT_TRUE(ring_inside(room, rect(4, 3, 6, 5)));
  EXPECT_TRUE(ring_inside(room, reversed(rect(4, 3, 6, 5))));
  EXPECT_TRUE(ring_inside(room, rect(8, 5, 10, 6)));   // against the wall
  EXPECT_TRUE(ring_inside(room, rect(0, 0, 1, 1)));    // in the corner
  EXPECT_TRUE(ring_inside(room, rect(0, 0, 10, 1)));   // along a whole wall
  EXPECT_TRUE(ring_inside(room, room));                // the room itself, degenerate but closed
  EXPECT_FALSE(ring_inside(room, rect(20, 20, 22, 22)));  // far outside
  EXPECT_FALSE(ring_inside(room, rect(8, 3, 12, 4)));     // crossing a wall
  EXPECT_FALSE(ring_inside(room, rect(10, 3, 12, 4)));    // outside, touching the wall
  EXPECT_FALSE(ring_inside(room, rect(-1, -1, 11, 9)));   // around the room
  EXPECT_FALSE(ring_inside(room, {{5, 4}, {11, 4}, {5, 4.5}}));  // one vertex out
}

TEST(RingInside, ConcaveRooms) {
  const Ring l = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(ring_inside(l, rect(0.5, 0.5, 1.5, 3.5)));
  EXPECT_TRUE(ring_inside(l, rect(1, 1, 2, 2)));  // touching the reflex corner from inside
  // Every vertex inside the L, but an edge cuts across the missing quadrant.
  EXPECT_FALSE(ring_inside(l, {{3.5, 0.5}, {3.5, 1.5}, {1.5, 3.5}}));
  EXPECT_FALSE(ring_inside(l, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}));  // a vertex in the missing quadrant
  // Edge through the reflex vertex, inside on both sides: x + y = 4 through (2, 2).
  EXPECT_TRUE(ring_inside(l, {{1, 1}, {3, 1}, {1, 3}}));
}

TEST(RingInside, EdgeLeavingAndReturningThroughTwoWallVertices) {
  // A V-notch (4,4)-(5,3)-(6,4) cut up into the room: outside. The rectangle's
  // top edge y = 4 runs through both notch corners; the piece between them
  // (and the rectangle around (5, 3.5)) is outside. Edge midpoints are all inside.
  const Ring notched = {{0, 0}, {10, 0}, {10, 10}, {6, 10}, {6, 4}, {5, 3}, {4, 4}, {4, 10}, {0, 10}};
  EXPECT_FALSE(ring_inside(notched, {{0.5, 4}, {6, 4}, {6, 2}, {0.5, 2}}));
  EXPECT_FALSE(ring_inside(notched, {{0.5, 4}, {9, 4}, {9, 2}, {0.5, 2}}));
  // Below the notch it fits, also touching its tip.
  EXPECT_TRUE(ring_inside(notched, {{0.5, 3}, {9, 3}, {9, 2}, {0.5, 2}}));
  EXPECT_TRUE(ring_inside(notched, {{0.5, 2.5}, {9, 2.5}, {5, 3}}));
}

TEST(RingInside, SlantedWallContactSurvivesRounding) {
  // A triangle room with a slanted wall; an obstacle set against it with
  // vertices computed on the wall (not exactly representable).
  const Ring room = {{0, 0}, {10, 0}, {0, 7}};
  const double t0 = 0.3, t1 = 0.45;
  const Vec2 a(10 * (1 - t0), 7 * t0), b(10 * (1 - t1), 7 * t1);
  const Vec2 n(-0.7, -1.0);  // inward normal direction
  EXPECT_TRUE(ring_inside(room, {a, b, b + 0.5 * n, a + 0.5 * n}));
  EXPECT_TRUE(ring_inside(room, {a + 0.5 * n, b + 0.5 * n, b, a}));
  // Many placements along the wall: rounding puts some vertices a hair outside
  // and some edges across the wall by 1e-16; none may be rejected for it.
  int accepted = 0, total = 0;
  for (int i = 1; i < 40; ++i)
    for (int j = i + 1; j < 40; j += 3) {
      const double u0 = i / 41.0, u1 = j / 41.0;
      const Vec2 p(10 * (1 - u0), 7 * u0), q(10 * (1 - u1), 7 * u1);
      const Vec2 m = 0.2 * n.normalized();
      accepted += ring_inside(room, {p, q, q + m, p + m});
      ++total;
    }
  EXPECT_EQ(accepted, total);
  // But a genuine crossing of the slanted wall is still rejected.
  EXPECT_FALSE(ring_inside(room, {a - 0.01 * n, b - 0.01 * n, b + 0.5 * n, a + 0.5 * n}));
}

}  // namespace
}  // namespace deixis::geo
