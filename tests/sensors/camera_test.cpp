// Cameras: field of view, pixel quantization, noise, line of sight, facing,
// non-occluding obstacles.
#include <gtest/gtest.h>

#include <cmath>

#include "deixis/common/angles.hpp"
#include "deixis/common/rng.hpp"
#include "deixis/sensors/camera.hpp"
#include "deixis/sensors/sonar.hpp"
#include "deixis/world/world.hpp"

namespace deixis::sensors {
namespace {

robot::Camera cam512() {
  robot::Camera c;
  c.fov = deg2rad(80);
  c.pixels = 512;
  c.pixel_noise = 0.5;
  return c;
}
const double kFocal = 256.0 / std::tan(deg2rad(40));  // pixels: 305.09

TEST(Camera, FieldOfView) {
  const auto c = cam512();
  const CameraPose pose{0, 0, 0};
  auto at = [](double deg) { return world::Vec2(10 * std::cos(deg2rad(deg)), 10 * std::sin(deg2rad(deg))); };
  EXPECT_TRUE(observe(c, pose, at(0), nullptr).seen);
  EXPECT_TRUE(observe(c, pose, at(39.9), nullptr).seen);
  EXPECT_TRUE(observe(c, pose, at(-39.9), nullptr).seen);
  EXPECT_FALSE(observe(c, pose, at(40.1), nullptr).seen);
  EXPECT_FALSE(observe(c, pose, at(-40.1), nullptr).seen);
  EXPECT_FALSE(observe(c, pose, at(180), nullptr).seen);  // behind
  // The pose's axis rotates the field of view (world frame).
  const CameraPose turned{0, 0, deg2rad(90)};
  EXPECT_TRUE(observe(c, turned, at(120), nullptr).seen);
  EXPECT_FALSE(observe(c, turned, at(0), nullptr).seen);
}

TEST(Camera, QuantizedToWholePixels) {
  const auto c = cam512();
  const CameraPose pose{1, 2, deg2rad(30)};
  for (double off_deg : {0.0, 0.01, 0.07, 1.0, 10.0, -10.0, -23.4, 35.0}) {
    const double a = deg2rad(30 + off_deg);
    const world::Vec2 target(1 + 7 * std::cos(a), 2 + 7 * std::sin(a));
    const auto o = observe(c, pose, target, nullptr);
    ASSERT_TRUE(o.seen);
    const double u_true = kFocal * std::tan(deg2rad(off_deg));
    const double u = kFocal * std::tan(o.offset);
    EXPECT_NEAR(u, std::round(u_true), 1e-9) << off_deg;  // a whole pixel
    EXPECT_LE(std::abs(u - u_true), 0.5 + 1e-9);
  }
  // Hand-computed: 10 deg -> u = 305.09 tan 10 = 53.80 -> 54 px -> 10.037 deg.
  const auto o = observe(c, {0, 0, 0}, {10 * std::cos(deg2rad(10)), 10 * std::sin(deg2rad(10))}, nullptr);
  EXPECT_NEAR(rad2deg(o.offset), rad2deg(std::atan(54.0 / kFocal)), 1e-9);
  EXPECT_NEAR(rad2deg(o.offset), 10.037, 1e-3);
  // Below half a pixel off the axis reads exactly centred.
  const auto z = observe(c, {0, 0, 0}, {10, 10 * std::tan(0.4 / kFocal)}, nullptr);
  EXPECT_EQ(z.offset, 0.0);
}

TEST(Camera, NoiseIsZeroMeanAndDeterministic) {
  const auto c = cam512();
  const double off = deg2rad(5.3);
  const world::Vec2 target(10 * std::cos(off), 10 * std::sin(off));
  const double u_true = kFocal * std::tan(off);
  Rng rng(3);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const auto o = observe(c, {0, 0, 0}, target, &rng);
    ASSERT_TRUE(o.seen);
    const double u = kFocal * std::tan(o.offset);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Noise then rounding: unbiased to well under a pixel; spread of N(0, 0.5) plus rounding (~0.58 px).
  EXPECT_NEAR(mean, u_true, 0.02);
  EXPECT_GT(sd, 0.5);
  EXPECT_LT(sd, 0.65);
  Rng a(9), b(9);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(observe(c, {0, 0, 0}, target, &a).offset, observe(c, {0, 0, 0}, target, &b).offset);
}

world::Environment room() {
  world::Environment e;
  e.name = "camera_room";
  e.boundary = {{-10, -10}, {20, -10}, {20, 10}, {-10, 10}};
  world::Obstacle box;  // a solid block between x = 4 and 6
  box.id = "block";
  box.polygon = {{4, -1}, {6, -1}, {6, 1}, {4, 1}};
  e.obstacles.push_back(box);
  world::Obstacle low;  // a coffee table: stops the robot, not the view
  low.id = "table";
  low.occludes = false;
  low.polygon = {{4, 4}, {6, 4}, {6, 6}, {4, 6}};
  e.obstacles.push_back(low);
  world::Landmark front;  // a sign on the block's west face, facing west
  front.id = "sign";
  front.at = {4, 0};
  front.facing = kPi;
  e.landmarks.push_back(front);
  world::Landmark plain;  // the same spot without a facing
  plain.id = "mark";
  plain.at = {4, 0};
  e.landmarks.push_back(plain);
  world::Landmark beyond;  // beyond the coffee table
  beyond.id = "lamp";
  beyond.at = {10, 5};
  e.landmarks.push_back(beyond);
  world::Landmark placard;  // on the coffee table's south face, facing south
  placard.id = "placard";
  placard.at = {5, 4};
  placard.facing = -kPi / 2;
  e.landmarks.push_back(placard);
  world::Landmark wall_sign;  // on the north boundary wall, facing south
  wall_sign.id = "poster";
  wall_sign.at = {0, 10};
  wall_sign.facing = -kPi / 2;
  e.landmarks.push_back(wall_sign);
  return e;
}

TEST(CameraSight, BlockedByAnObstacle) {
  const world::World w(room());
  const auto& lamp = *w.env().find_landmark("lamp");
  // From (10, -5): clear. From (0, -3) the line y = -3 + 0.8 x meets the
  // block's west face x = 4 at y = 0.2: hidden. Straight through the block: hidden.
  EXPECT_TRUE(landmark_in_sight(w, lamp, lamp.at, {10, -5}, 15));
  EXPECT_FALSE(landmark_in_sight(w, lamp, lamp.at, {0, -3}, 15));
  EXPECT_FALSE(w.line_of_sight({0, 0}, {10, 0}));
  EXPECT_TRUE(w.line_of_sight({0, 2}, {10, 2}));
  // Tracking range.
  EXPECT_FALSE(landmark_in_sight(w, lamp, lamp.at, {10, -5}, 9.9));
}

TEST(CameraSight, LandmarkOnItsOwnWall) {
  const world::World w(room());
  const auto& sign = *w.env().find_landmark("sign");
  const auto& mark = *w.env().find_landmark("mark");
  // From the front (west): seen, although the sign touches the block's face.
  EXPECT_TRUE(landmark_in_sight(w, sign, sign.at, {0, 0}, 15));
  EXPECT_TRUE(landmark_in_sight(w, sign, sign.at, {1, -3}, 15));
  // From behind (east), with or without a facing: the block itself hides it.
  EXPECT_FALSE(landmark_in_sight(w, mark, mark.at, {10, 0}, 15));
  EXPECT_FALSE(landmark_in_sight(w, sign, sign.at, {10, 0}, 15));
  // A placard on the coffee table's south face (the table does not occlude):
  // the walls never hide it, so its facing alone decides.
  const auto& placard = *w.env().find_landmark("placard");
  EXPECT_TRUE(landmark_in_sight(w, placard, placard.at, {5, 2}, 15));
  EXPECT_TRUE(w.line_of_sight({5, 8}, placard.at));
  EXPECT_FALSE(landmark_in_sight(w, placard, placard.at, {5, 8}, 15));
  EXPECT_FALSE(landmark_in_sight(w, placard, placard.at, {8, 4.5}, 15));  // just behind its plane
  EXPECT_TRUE(landmark_in_sight(w, placard, placard.at, {8, 3.5}, 15));   // just in front
  // A poster on the boundary wall, facing into the room.
  const auto& poster = *w.env().find_landmark("poster");
  EXPECT_TRUE(landmark_in_sight(w, poster, poster.at, {0, 5}, 15));
  EXPECT_TRUE(landmark_in_sight(w, poster, poster.at, {-8, 9}, 15));
  EXPECT_FALSE(landmark_in_sight(w, poster, poster.at, {0, 11}, 15));  // outside, behind it
}

TEST(CameraSight, NonOccludingObstacleDoesNotBlockSightButBlocksSonar) {
  const world::World w(room());
  const auto& lamp = *w.env().find_landmark("lamp");
  // (0, 5) -> (10, 5) passes over the coffee table at y = 5.
  EXPECT_TRUE(landmark_in_sight(w, lamp, lamp.at, {0, 5}, 15));
  EXPECT_TRUE(w.line_of_sight({0, 5}, {10, 5}));
  // The sonar still sees the table: 2 m ahead of a robot at (2, 5).
  robot::Sonar cfg;
  cfg.noise = 0;
  const SonarRing ring(cfg);
  SonarScan s;
  ring.scan(w.walls(), 2, 5, 0, s);
  EXPECT_NEAR(s.range[0], 2.0, 1e-9);
}

}  // namespace
}  // namespace deixis::sensors
