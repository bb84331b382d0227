// World queries (free space, sight lines, visible side), landmark motion, and
// validate() on environments built in code.
#include "deixis/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "deixis/world/validate.hpp"

namespace deixis::world {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// A 10 x 8 room; a box at [4, 6] x [3, 5]; a thin partition [7, 7.2] x [2, 8]
// reaching the north wall, with a poster on its west face at (7, 4).
Environment room() {
  Environment e;
  e.name = "room";
  e.boundary = rect(0, 0, 10, 8);
  e.obstacles = {{"box", rect(4, 3, 6, 5)}, {"partition", rect(7, 2, 7.2, 8)}};
  Landmark sign{"exit", "Exit sign", {2, 8}, -kPi / 2, {}};
  Landmark poster{"poster", "Poster", {7, 4}, kPi, {}};
  Landmark knob{"knob", "Doorknob", {6, 4}, std::nullopt, {}};
  e.landmarks = {sign, poster, knob};
  e.starts = {{"door", {1, 1}, 0.0}};
  e.goals = {{"corner", {9, 7}, 0.5}};
  return e;
}

TEST(World, WallSegments) {
  const auto segs = wall_segments(room());
  ASSERT_EQ(segs.size(), 12u);
  EXPECT_EQ(segs[0].ax, 0);
  EXPECT_EQ(segs[3].by, 0);  // the boundary closes
  EXPECT_EQ(segs[4].ax, 4);  // then the obstacles
  EXPECT_EQ(room().wall_count(), 12u);
}

TEST(World, InFreeSpace) {
  const World w(room());
  EXPECT_TRUE(w.in_free_space({1, 1}));
  EXPECT_TRUE(w.in_free_space({1, 1}, 0.99));
  EXPECT_TRUE(w.in_free_space({1, 1}, 1.0));  // exactly touching two walls counts as room
  EXPECT_FALSE(w.in_free_space({1, 1}, 1.01));
  EXPECT_FALSE(w.in_free_space({5, 4}));       // inside the box
  EXPECT_FALSE(w.in_free_space({7.1, 5}));     // inside the partition
  EXPECT_FALSE(w.in_free_space({11, 4}));      // outside the room
  EXPECT_FALSE(w.in_free_space({-0.5, 4}));
  EXPECT_FALSE(w.in_free_space({10, 4}));      // on the wall: no room at all
  EXPECT_FALSE(w.in_free_space({4, 4}));       // on the box face
  EXPECT_FALSE(w.in_free_space({6, 5}));       // on the box corner
  EXPECT_TRUE(w.in_free_space({5, 5.5}, 0.5));   // touching the box top
  EXPECT_FALSE(w.in_free_space({5, 5.5}, 0.51));
  EXPECT_TRUE(w.in_free_space({6.3, 5.4}, 0.5));   // 0.5 from the corner (6, 5)
  EXPECT_FALSE(w.in_free_space({6.3, 5.4}, 0.501));
  // Far from everything: clearance is checked beyond the index's default search reach.
  EXPECT_TRUE(w.in_free_space({2, 6}, 1.9));
  EXPECT_FALSE(w.in_free_space({2, 6}, 2.1));
}

TEST(World, InsideOrOnWalls) {
  const World w(room());
  EXPECT_TRUE(w.inside_or_on_walls({1, 1}));
  EXPECT_TRUE(w.inside_or_on_walls({10, 4}));   // on the boundary
  EXPECT_TRUE(w.inside_or_on_walls({0, 0}));    // on a boundary corner
  EXPECT_TRUE(w.inside_or_on_walls({4, 4}));    // on the box face
  EXPECT_TRUE(w.inside_or_on_walls({6, 5}));    // on the box corner
  EXPECT_TRUE(w.inside_or_on_walls({7, 4}));    // the poster, on the partition
  EXPECT_TRUE(w.inside_or_on_walls({10 + 5e-7, 4}));  // within the tolerance
  EXPECT_FALSE(w.inside_or_on_walls({10.01, 4}));
  EXPECT_FALSE(w.inside_or_on_walls({5, 4}));   // inside the box
  EXPECT_FALSE(w.inside_or_on_walls({4.01, 4}));
  EXPECT_FALSE(w.inside_or_on_walls({7.1, 4})); // inside the partition
  EXPECT_FALSE(w.inside_or_on_walls({-3, -3}));
}

TEST(World, LineOfSightHandComputed) {
  const World w(room());
  EXPECT_TRUE(w.line_of_sight({1, 1}, {3, 6}));
  EXPECT_FALSE(w.line_of_sight({1, 4}, {9, 4}));    // through the box
  // Grazing the box corner (4, 5): y = x + 1.
  EXPECT_TRUE(w.line_of_sight({1, 2}, {5.5, 6.5}));
  // Running along the box's top face y = 5.
  EXPECT_TRUE(w.line_of_sight({1, 5}, {6.9, 5}));
  // Corner to corner through the box: y = x - 1 via (4, 3) and (6, 5).
  EXPECT_FALSE(w.line_of_sight({2, 1}, {6.8, 5.8}));
  // Symmetric.
  EXPECT_EQ(w.line_of_sight({6.9, 5}, {1, 5}), true);
  EXPECT_EQ(w.line_of_sight({9, 4}, {1, 4}), false);
  EXPECT_TRUE(w.line_of_sight({3, 3}, {3, 3}));
}

TEST(World, LandmarkOnAWallSeenFromTheFrontNotFromBehind) {
  const World w(room());
  const Landmark& poster = *w.env().find_landmark("poster");  // on the partition's west face, facing west
  // From the front: clear, and on the side it faces.
  EXPECT_TRUE(w.line_of_sight({6.5, 7}, poster.at));
  EXPECT_TRUE(World::on_visible_side(poster, poster.at, {6.5, 7}));
  // From behind: the partition's far face blocks the view, and it faces away.
  EXPECT_FALSE(w.line_of_sight({9, 4}, poster.at));
  EXPECT_FALSE(w.line_of_sight({9, 6}, poster.at));
  EXPECT_FALSE(World::on_visible_side(poster, poster.at, {9, 4}));
  // From the front but the box is in the way.
  EXPECT_FALSE(w.line_of_sight({3, 4}, poster.at));
  // Seen along its own wall: still clear (it touches that wall), but edge-on.
  EXPECT_TRUE(w.line_of_sight({7, 1}, poster.at));
  EXPECT_FALSE(World::on_visible_side(poster, poster.at, {7, 1}));

  const Landmark& sign = *w.env().find_landmark("exit");  // on the north wall, facing south
  EXPECT_TRUE(w.line_of_sight({2, 1}, sign.at));
  EXPECT_TRUE(World::on_visible_side(sign, sign.at, {2, 1}));
  EXPECT_FALSE(World::on_visible_side(sign, sign.at, {2, 9}));
  EXPECT_FALSE(w.line_of_sight({8.5, 7}, sign.at));  // the partition is between

  // On an obstacle corner, without `facing`: visible wherever the sight line is clear.
  const Landmark& knob = *w.env().find_landmark("knob");
  EXPECT_TRUE(World::on_visible_side(knob, knob.at, {-100, 0}));
  EXPECT_TRUE(w.line_of_sight({6.5, 4}, knob.at));
  EXPECT_FALSE(w.line_of_sight({3, 4}, knob.at));  // through the box
}

// The World's index by id answers as Environment::find_landmark does: the
// same landmark (the first of a repeated id, which validate() refuses), and
// null for an id that is not there.
TEST(World, FindLandmarkByIdAnswersAsTheEnvironment) {
  Environment e = room();
  e.landmarks.push_back({"poster", "Second poster", {1, 2}, std::nullopt, {}});
  const World w(e);
  for (const auto& l : w.env().landmarks) EXPECT_EQ(w.find_landmark(l.id), w.env().find_landmark(l.id)) << l.id;
  ASSERT_NE(w.find_landmark("poster"), nullptr);
  EXPECT_EQ(w.find_landmark("poster")->label, "Poster");
  EXPECT_EQ(w.find_landmark("nothing"), nullptr);
  EXPECT_EQ(w.find_landmark(""), nullptr);
}

TEST(World, NonOccludingObstaclesBlockTheRobotNotTheView) {
  Environment e = room();
  e.obstacles[0].occludes = false;  // a low box
  const World w(e);
  EXPECT_TRUE(w.line_of_sight({1, 4}, {6.9, 4}));
  EXPECT_FALSE(w.in_free_space({5, 4}));
  EXPECT_FALSE(w.line_of_sight({1, 4}, {9, 4}));  // the partition still occludes
}

// --- landmark motion ---------------------------------------------------------------

TEST(LandmarkPosition, Static) {
  const Landmark l{"a", "", {3, 4}, std::nullopt, {}};
  EXPECT_EQ(landmark_position(l, 0), Vec2(3, 4));
  EXPECT_EQ(landmark_position(l, 100), Vec2(3, 4));
}

TEST(LandmarkPosition, Polyline) {
  Landmark l{"walker", "", {0, 0}, std::nullopt, {}};
  l.motion.kind = LandmarkMotion::Kind::polyline;
  l.motion.path = {{4, 0}, {4, 3}};
  l.motion.speed = 2;  // m/s: 4 m then 3 m, 3.5 s in all
  EXPECT_EQ(landmark_position(l, 0), Vec2(0, 0));
  EXPECT_EQ(landmark_position(l, -1), Vec2(0, 0));  // before the start: at the start
  EXPECT_TRUE(landmark_position(l, 1).isApprox(Vec2(2, 0)));
  EXPECT_TRUE(landmark_position(l, 2).isApprox(Vec2(4, 0)));  // the corner
  EXPECT_TRUE(landmark_position(l, 2.75).isApprox(Vec2(4, 1.5)));
  EXPECT_TRUE(landmark_position(l, 3.5).isApprox(Vec2(4, 3)));  // the end
  EXPECT_EQ(landmark_position(l, 10), Vec2(4, 3));               // stays there
  // A repeated point (zero-length leg) is skipped.
  l.motion.path = {{4, 0}, {4, 0}, {4, 3}};
  EXPECT_TRUE(landmark_position(l, 2.75).isApprox(Vec2(4, 1.5)));
}

TEST(LandmarkPosition, SpiralFromThePaper) {
  // The paper's moving target: from (10, 7) to (10.4, -4.75) about the origin.
  Landmark l{"target", "", {10, 7}, std::nullopt, {}};
  l.motion.kind = LandmarkMotion::Kind::spiral;
  l.motion.center = {0, 0};
  l.motion.end = {10.4, -4.75};
  l.motion.duration = 20;
  l.motion.clockwise = true;
  const double r0 = std::hypot(10, 7), r1 = std::hypot(10.4, -4.75);
  const double a0 = std::atan2(7, 10), a1 = std::atan2(-4.75, 10.4);
  EXPECT_TRUE(landmark_position(l, 0).isApprox(Vec2(10, 7), 1e-12));
  EXPECT_TRUE(landmark_position(l, 20).isApprox(Vec2(10.4, -4.75), 1e-12));
  EXPECT_TRUE(landmark_position(l, 99).isApprox(Vec2(10.4, -4.75), 1e-12));  // clamped
  EXPECT_TRUE(landmark_position(l, -5).isApprox(Vec2(10, 7), 1e-12));
  // Half way: the mean radius, half the (short, clockwise) sweep.
  const Vec2 mid = landmark_position(l, 10);
  EXPECT_NEAR(mid.norm(), 0.5 * (r0 + r1), 1e-9);
  EXPECT_NEAR(std::atan2(mid.y(), mid.x()), 0.5 * (a0 + a1), 1e-9);
  // A quarter: radius changes linearly in time.
  EXPECT_NEAR(landmark_position(l, 5).norm(), 0.75 * r0 + 0.25 * r1, 1e-9);

  // Counter-clockwise goes the long way round: half way is on the far side.
  l.motion.clockwise = false;
  const Vec2 ccw = landmark_position(l, 10);
  EXPECT_NEAR(ccw.norm(), 0.5 * (r0 + r1), 1e-9);
  const double sweep = a1 - a0 + 2 * kPi;
  EXPECT_NEAR(std::atan2(ccw.y(), ccw.x()), std::remainder(a0 + 0.5 * sweep, 2 * kPi), 1e-9);
  EXPECT_LT(ccw.x(), 0);
  EXPECT_TRUE(landmark_position(l, 20).isApprox(Vec2(10.4, -4.75), 1e-12));
}

TEST(LandmarkPosition, SpiralAboutAnOffCentre) {
  Landmark l{"c", "", {3, 1}, std::nullopt, {}};
  l.motion.kind = LandmarkMotion::Kind::spiral;
  l.motion.center = {1, 1};
  l.motion.end = {1, 5};  // radius 2 -> 4, a quarter turn counter-clockwise
  l.motion.duration = 4;
  l.motion.clockwise = false;
  const Vec2 mid = landmark_position(l, 2);
  EXPECT_NEAR((mid - Vec2(1, 1)).norm(), 3.0, 1e-12);
  EXPECT_TRUE(mid.isApprox(Vec2(1 + 3 * std::cos(kPi / 4), 1 + 3 * std::sin(kPi / 4)), 1e-12));
  // Clockwise: three quarters of a turn the other way.
  l.motion.clockwise = true;
  const Vec2 cw = landmark_position(l, 2);
  EXPECT_TRUE(cw.isApprox(Vec2(1 + 3 * std::cos(-3 * kPi / 4), 1 + 3 * std::sin(-3 * kPi / 4)), 1e-12));
}

// --- validate() on environments built in code ------------------------------------------

bool has(const Diagnostics& d, const std::string& path, const std::string& words) {
  for (const auto& p : d)
    if (p.path == path && p.message.find(words) != std::string::npos) return true;
  return false;
}

std::string all(const Diagnostics& d) { return join_lines(d); }

TEST(Validate, TheRoomIsValid) {
  const auto d = validate(room());
  EXPECT_TRUE(d.empty()) << all(d);
}

TEST(Validate, NonFiniteVerticesAreReportedBeforeAnyGeometry) {
  for (double bad : {kNaN, kInf, -kInf}) {
    Environment e = room();
    e.boundary[2].y() = bad;
    auto d = validate(e);
    EXPECT_TRUE(has(d, "$.boundary", "finite")) << all(d);
    e = room();
    e.obstacles[1].polygon[0].x() = bad;
    d = validate(e);
    EXPECT_TRUE(has(d, "$.obstacles[1].polygon", "finite")) << all(d);
    EXPECT_EQ(d.size(), 1u) << all(d);
  }
}

// Collinearity is judged off the line from the first vertex to the farthest
// (linear in the vertices): a fine polygon of many vertices passes, many
// vertices on one line fail, and the same with one moved off it passes.
TEST(Validate, CollinearityOfPolygonsWithManyVertices) {
  Environment e = room();
  const int n = 20000;
  std::vector<world::Vec2> circle, line;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.141592653589793 * i / n;
    circle.push_back({2.5 + 0.8 * std::cos(a), 5.5 + 0.8 * std::sin(a)});
    line.push_back({1 + 6.0 * i / n, 1 + 3.0 * i / n});
  }
  e.obstacles[0].polygon = circle;
  EXPECT_TRUE(validate(e).empty()) << all(validate(e));
  e.obstacles[0].polygon = line;
  EXPECT_TRUE(has(validate(e), "$.obstacles[0].polygon", "collinear")) << all(validate(e));
  line.front() = {1, 1.5};  // one vertex off the line: a thin sliver, not degenerate
  e.obstacles[0].polygon = line;
  for (const auto& d : validate(e)) EXPECT_EQ(d.message.find("collinear"), std::string::npos) << d.message;
}

TEST(Validate, BrokenPolygons) {
  Environment e = room();
  e.boundary = {{0, 0}, {10, 8}, {10, 0}, {0, 8}};
  auto d = validate(e);
  EXPECT_TRUE(has(d, "$.boundary", "self-intersecting")) << all(d);
  EXPECT_EQ(d.size(), 1u) << "placement is not checked against a broken boundary:\n" << all(d);

  e = room();
  e.obstacles[0].polygon = {{1, 1}, {2, 2}};
  d = validate(e);
  EXPECT_TRUE(has(d, "$.obstacles[0].polygon", "at least 3 vertices")) << all(d);

  e = room();
  e.obstacles[0].polygon = {{1, 1}, {2, 2}, {3, 3}};
  d = validate(e);
  EXPECT_TRUE(has(d, "$.obstacles[0].polygon", "collinear")) << all(d);

  e = room();
  e.obstacles[0].polygon = {{1, 1}, {2, 1}, {2, 1}, {1, 2}};
  d = validate(e);
  EXPECT_TRUE(has(d, "$.obstacles[0].polygon", "coincide")) << all(d);

  e = room();
  e.boundary = {{0, 0}, {2e9, 0}, {0, 1}};
  d = validate(e);
  EXPECT_TRUE(has(d, "$.boundary", "out of range")) << all(d);
}

TEST(Validate, ObstaclesMustStayInside) {
  Environment e = room();
  e.obstacles.push_back({"outside", rect(20, 20, 21, 21)});
  e.obstacles.push_back({"crossing", rect(9, 1, 11, 2)});
  e.obstacles.push_back({"against", rect(9, 0, 10, 1)});
  const auto d = validate(e);
  EXPECT_TRUE(has(d, "$.obstacles[2].polygon", "lies outside the boundary")) << all(d);
  EXPECT_TRUE(has(d, "$.obstacles[3].polygon", "crosses the boundary")) << all(d);
  EXPECT_EQ(d.size(), 2u) << all(d);
}

TEST(Validate, IdsNamesRadiiAndMotion) {
  Environment e = room();
  e.name = "";
  e.landmarks.push_back(e.landmarks[0]);
  e.starts.push_back({"", {2, 2}, 0});
  e.goals.push_back({"corner", {8, 1}, 0.0});
  e.goals.push_back({"far", {2, 2}, -1.0});
  Landmark moving{"moving", "", {1, 6}, std::nullopt, {}};
  moving.motion.kind = LandmarkMotion::Kind::polyline;
  moving.motion.speed = 0;
  e.landmarks.push_back(moving);
  Landmark spin{"spin", "", {1, 6}, std::nullopt, {}};
  spin.motion.kind = LandmarkMotion::Kind::spiral;
  spin.motion.duration = 0;
  e.landmarks.push_back(spin);
  const auto d = validate(e);
  EXPECT_TRUE(has(d, "$.name", "must not be empty")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[3].id", "duplicate landmark id 'exit'")) << all(d);
  EXPECT_TRUE(has(d, "$.starts[1].id", "must not be empty")) << all(d);
  EXPECT_TRUE(has(d, "$.goals[1].id", "duplicate goal id 'corner'")) << all(d);
  EXPECT_TRUE(has(d, "$.goals[1].radius", "at least 0.001 m")) << all(d);
  EXPECT_TRUE(has(d, "$.goals[2].radius", "at least 0.001 m")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[4].motion.speed", "> 0")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[4].motion.path", "at least one point")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[5].motion.duration_s", "> 0")) << all(d);
}

TEST(Validate, PlacementOfStartsGoalsLandmarks) {
  Environment e = room();
  e.starts = {{"ok", {1, 1}, 0}, {"in_box", {5, 4}, 0}, {"outside", {12, 1}, 0}, {"squeezed", {6.8, 4}, 0},
              {"on_wall", {0, 4}, 0}};
  e.goals = {{"ok", {9, 7}, 0.5}, {"in_partition", {7.1, 3}, 0.5}};
  e.landmarks.push_back({"inside", "", {5, 4}, std::nullopt, {}});
  e.landmarks.push_back({"outside", "", {-1, 4}, std::nullopt, {}});
  e.landmarks.push_back({"corner", "", {10, 8}, std::nullopt, {}});  // on a room corner: fine
  const auto d = validate(e);
  EXPECT_TRUE(has(d, "$.starts[1].at", "not in free space")) << all(d);
  EXPECT_TRUE(has(d, "$.starts[2].at", "not in free space")) << all(d);
  EXPECT_TRUE(has(d, "$.starts[3].at", "no room for the robot")) << all(d);  // 0.2 m from the partition
  EXPECT_TRUE(has(d, "$.starts[4].at", "not in free space")) << all(d);
  EXPECT_TRUE(has(d, "$.goals[1].at", "not in free space")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[3].at", "outside the free space")) << all(d);
  EXPECT_TRUE(has(d, "$.landmarks[4].at", "outside the free space")) << all(d);
  EXPECT_EQ(d.size(), 7u) << all(d);
  // A smaller robot fits where the nominal one does not.
  e.starts = {{"squeezed", {6.8, 4}, 0}};
  e.landmarks.resize(3);
  e.goals.resize(1);
  EXPECT_TRUE(validate(e, ValidationOptions{0.15}).empty()) << all(validate(e, ValidationOptions{0.15}));
}

TEST(Validate, MovingLandmarkMustStayInTheRoom) {
  Environment e = room();
  Landmark l{"walker", "", {1, 6}, std::nullopt, {}};
  l.motion.kind = LandmarkMotion::Kind::polyline;
  l.motion.path = {{3, 6}, {3, 7}};
  l.motion.speed = 0.5;
  e.landmarks.push_back(l);
  EXPECT_TRUE(validate(e).empty()) << all(validate(e));
  e.landmarks.back().motion.path = {{5, 6}, {5, 4}};  // walks into the box
  const auto d = validate(e);
  EXPECT_TRUE(has(d, "$.landmarks[3].motion", "leaves the free space")) << all(d);
}

}  // namespace
}  // namespace deixis::world
