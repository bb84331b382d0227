// Segment predicates and distances against hand-computed cases.
#include "deixis/geometry/primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace deixis::geo {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {ax, ay, bx, by}; }
bool cross(const Segment& p, const Segment& q) { return segments_cross(p.ax, p.ay, p.bx, p.by, q); }

TEST(DistPointSegment, HandComputed) {
  const Segment s = seg(0, 0, 4, 0);
  EXPECT_DOUBLE_EQ(dist2_point_segment(2, 3, s), 9.0);   // above the middle
  EXPECT_DOUBLE_EQ(dist2_point_segment(-3, 4, s), 25.0);  // beyond the a end: to (0, 0)
  EXPECT_DOUBLE_EQ(dist2_point_segment(7, -4, s), 25.0);  // beyond the b end: to (4, 0)
  EXPECT_DOUBLE_EQ(dist2_point_segment(1, 0, s), 0.0);    // on it
  EXPECT_DOUBLE_EQ(dist2_point_segment(3, 4, seg(0, 0, 0, 0)), 25.0);  // zero length: a point
  // Slanted: distance from (0, 2) to the line y = x is sqrt(2).
  EXPECT_NEAR(dist2_point_segment(0, 2, seg(-5, -5, 5, 5)), 2.0, 1e-12);
}

TEST(SegmentsCross, ProperCrossingOnly) {
  EXPECT_TRUE(cross(seg(0, 0, 2, 2), seg(0, 2, 2, 0)));    // an X
  EXPECT_FALSE(cross(seg(0, 0, 2, 2), seg(1, 1, 3, 0)));   // T: endpoint on the other
  EXPECT_FALSE(cross(seg(0, 0, 2, 0), seg(2, 0, 3, 5)));   // shared endpoint
  EXPECT_FALSE(cross(seg(0, 0, 4, 0), seg(1, 0, 3, 0)));   // collinear overlap
  EXPECT_FALSE(cross(seg(0, 0, 1, 0), seg(2, 0, 3, 0)));   // collinear apart
  EXPECT_FALSE(cross(seg(0, 0, 4, 0), seg(0, 1, 4, 1)));   // parallel
  EXPECT_FALSE(cross(seg(0, 0, 1, 1), seg(3, 0, 2, 5)));   // apart
  EXPECT_FALSE(cross(seg(0, 0, 4, 0), seg(2, 0, 2, 0)));   // zero-length wall on the line
  EXPECT_FALSE(cross(seg(1, 1, 1, 1), seg(0, 0, 2, 2)));   // zero-length sight line
  EXPECT_FALSE(cross(seg(0, 1, 2, 1), seg(1, 1, 1, 3)));   // wall ends on the line (grazing)
  EXPECT_TRUE(cross(seg(0, 1, 2, 1), seg(1, 0, 1, 3)));    // wall passes through
}

TEST(SegmentsIntersect, AnyCommonPoint) {
  EXPECT_TRUE(segments_intersect(seg(0, 0, 2, 2), seg(0, 2, 2, 0)));
  EXPECT_TRUE(segments_intersect(seg(0, 0, 2, 2), seg(1, 1, 3, 0)));   // T
  EXPECT_TRUE(segments_intersect(seg(0, 0, 2, 0), seg(2, 0, 3, 5)));   // shared endpoint
  EXPECT_TRUE(segments_intersect(seg(0, 0, 4, 0), seg(1, 0, 3, 0)));   // collinear, contained
  EXPECT_TRUE(segments_intersect(seg(0, 0, 4, 0), seg(3, 0, 6, 0)));   // collinear, overlapping
  EXPECT_TRUE(segments_intersect(seg(0, 0, 4, 0), seg(4, 0, 6, 0)));   // collinear, end to end
  EXPECT_FALSE(segments_intersect(seg(0, 0, 1, 0), seg(2, 0, 3, 0)));  // collinear apart
  EXPECT_FALSE(segments_intersect(seg(0, 0, 4, 0), seg(0, 1, 4, 1)));  // parallel
  EXPECT_FALSE(segments_intersect(seg(0, 0, 2, 2), seg(3, 0, 2.1, 0.95)));  // would meet if extended
  EXPECT_TRUE(segments_intersect(seg(2, 0, 2, 0), seg(0, 0, 4, 0)));   // point on segment
  EXPECT_FALSE(segments_intersect(seg(2, 1, 2, 1), seg(0, 0, 4, 0)));  // point off segment
  EXPECT_TRUE(segments_intersect(seg(2, 1, 2, 1), seg(2, 1, 2, 1)));   // same point
  EXPECT_FALSE(segments_intersect(seg(2, 1, 2, 1), seg(2, 1.5, 2, 1.5)));
  // Symmetric.
  EXPECT_EQ(segments_intersect(seg(1, 1, 3, 0), seg(0, 0, 2, 2)), true);
}

TEST(DistSegmentSegment, HandComputed) {
  EXPECT_EQ(dist2_segment_segment(seg(0, 0, 2, 2), seg(0, 2, 2, 0)), 0.0);
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 4, 0), seg(0, 3, 4, 3)), 9.0);    // parallel
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 1, 0), seg(4, 0, 6, 0)), 9.0);    // collinear apart
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 4, 0), seg(2, 1, 2, 5)), 1.0);    // T not touching
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 1, 0), seg(4, 4, 5, 9)), 25.0);   // end to end: (1,0)-(4,4)
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 0, 0), seg(3, -1, 3, 1)), 9.0);   // point to segment
  EXPECT_DOUBLE_EQ(dist2_segment_segment(seg(0, 0, 0, 0), seg(3, 4, 3, 4)), 25.0);   // point to point
  // Crossing lines that do not reach each other: (0,0)-(1,1) vs (3,0)-(2,0.9).
  EXPECT_NEAR(std::sqrt(dist2_segment_segment(seg(0, 0, 1, 1), seg(3, 0, 2, 0.9))), std::hypot(1.0, 0.1), 1e-12);
  // Symmetric.
  EXPECT_EQ(dist2_segment_segment(seg(0, 0, 1, 1), seg(3, 0, 2, 0.9)),
            dist2_segment_segment(seg(3, 0, 2, 0.9), seg(0, 0, 1, 1)));
}

}  // namespace
}  // namespace deixis::geo
