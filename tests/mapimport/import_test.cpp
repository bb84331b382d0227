// The importers on maps these tests write in each format, with exact expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/mapimport/import.hpp"
#include "deixis/mapimport/landmarks.hpp"
#include "deixis/world/validate.hpp"
#include "support/map_files.hpp"
#include "support/test_paths.hpp"

namespace deixis::mapimport {
namespace {

using test::write_temp_file;
using namespace test::maps;

// ---- Moving AI

TEST(MovingAi, BlockedCellsAndCellSize) {
  const auto f = movingai("rect.map", {"......", ".@@...", ".TT...", "......"});
  MovingAiOptions o;
  o.cell_size_m = 2;
  const auto im = import_movingai(f, o);
  EXPECT_EQ(im.env.boundary, rect(0, 0, 12, 8));
  ASSERT_EQ(im.env.obstacles.size(), 1u);
  EXPECT_EQ(im.env.obstacles[0].polygon, rect(2, 2, 6, 6));  // rows 1-2 from the top are y 2..6
  EXPECT_EQ(im.env.name, "rect");
}

TEST(MovingAi, SwampAndGroundAreFree) {
  const auto im = import_movingai(movingai("swamp.map", {"SG.", "...", "..W"}), {});
  ASSERT_EQ(im.env.obstacles.size(), 0u);  // the water cell on the edge merges with the boundary
  EXPECT_EQ(im.env.boundary.size(), 6u);
}

TEST(MovingAi, BadInputIsLocated) {
  const auto f = movingai("bad.map", {"....", "..x.", "...."});
  EXPECT_EQ(error_of([&] { read_movingai_map(f, 1); }), f + ":6:3: unknown terrain 'x' (free: . G S; blocked: @ O T W)");
  const auto g = write_temp_file(dir(), "short.map", "type octile\nheight 3\nwidth 4\nmap\n....\n...\n....\n");
  EXPECT_EQ(error_of([&] { read_movingai_map(g, 1); }), g + ":6:4: row 1 has 3 cells, the header says width 4");
  const auto s = write_temp_file(dir(), "bad.scen", "version 1\n0\tm.map\t4\t3\t1\t1\tx\t2\t1\n");
  EXPECT_EQ(error_of([&] { read_movingai_scen(s); }), s + ":2:17: goal_x must be a whole number >= 0, got 'x'");
  const auto full = movingai("full.map", {"@@", "@T"});
  EXPECT_EQ(error_of([&] { import_movingai(full, {}); }), full + ": the map has no free cell");
}

std::string scen_line(int bucket, const std::string& map, int w, int h, int sx, int sy, int gx, int gy) {
  return std::to_string(bucket) + "\t" + map + "\t" + std::to_string(w) + "\t" + std::to_string(h) + "\t" +
         std::to_string(sx) + "\t" + std::to_string(sy) + "\t" + std::to_string(gx) + "\t" + std::to_string(gy) +
         "\t1.0\n";
}

TEST(MovingAi, ScenarioInAnOpenGridHasTheStraightLineAsReference) {
  const auto f = movingai("open.map", std::vector<std::string>(10, std::string(20, '.')));
  const auto s = write_temp_file(dir(), "open.scen", "version 1\n" + scen_line(0, "open.map", 20, 10, 1, 1, 15, 7));
  MovingAiOptions o;
  o.scen_path = s;
  const auto im = import_movingai(f, o);
  ASSERT_EQ(im.env.starts.size(), 1u);
  EXPECT_EQ(im.env.starts[0].id, "s1");
  EXPECT_EQ(im.env.goals[0].id, "g1");
  EXPECT_EQ(im.env.starts[0].at, geo::Vec2(1.5, 8.5));  // cells count from the top-left
  EXPECT_EQ(im.env.goals[0].at, geo::Vec2(15.5, 2.5));
  const auto fs = geo::build_free_space(im.env.boundary, {}, 0.25);
  const auto p = geo::shortest_path(fs, im.env.starts[0].at, im.env.goals[0].at);
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length_m, std::hypot(14.0, 6.0), 1e-9);
}

TEST(MovingAi, OneCellCorridorFitsANarrowerRobotOnly) {
  const auto f = movingai("corridor.map", {"@@@@@@@@@@@@@@@@@",
                                           "@.....@@@@@.....@",
                                           "@.....@@@@@.....@",
                                           "@...........@...@",
                                           "@.....@@@@@.....@",
                                           "@.....@@@@@.....@",
                                           "@@@@@@@@@@@@@@@@@"});
  // Row 3: the corridor is 1 cell high between the rooms (columns 6..10).
  const auto s = write_temp_file(dir(), "corridor.scen", "version 1\n" + scen_line(3, "corridor.map", 17, 7, 3, 3, 14, 3));
  MovingAiOptions o;
  o.scen_path = s;
  const auto im = import_movingai(f, o);
  std::vector<geo::Ring> obstacles;
  for (const auto& ob : im.env.obstacles) obstacles.push_back(ob.polygon);
  auto path = [&](double r) {
    return geo::shortest_path(geo::build_free_space(im.env.boundary, obstacles, r), im.env.starts[0].at, im.env.goals[0].at);
  };
  EXPECT_TRUE(path(0.45).reachable);  // 0.9 m wide in a 1 m corridor
  const auto wide = path(0.55);       // 1.1 m wide
  EXPECT_FALSE(wide.reachable);
  EXPECT_EQ(wide.status, geo::PathStatus::disconnected);
}

TEST(MovingAi, PairsAreSpreadOverTheBuckets) {
  std::vector<Scenario> s;
  for (int i = 0; i < 30; ++i) {
    Scenario x;
    x.k = i + 1;
    x.bucket = i / 10;
    s.push_back(x);
  }
  const auto kept = spread_over_buckets(s, 3);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].bucket, 0);
  EXPECT_EQ(kept[1].bucket, 1);
  EXPECT_EQ(kept[2].bucket, 2);
  EXPECT_EQ(spread_over_buckets(s, 3)[1].k, kept[1].k);  // deterministic
  EXPECT_EQ(spread_over_buckets(s, 0).size(), 30u);
}

// ---- HouseExpo

TEST(HouseExpo, OutlineAndRooms) {
  const auto f = write_temp_file(dir(), "house.json", R"({"id": "h1", "room_num": 2,
    "bbox": {"min": [0, 0], "max": [10, 6]},
    "verts": [[0, 0], [5, 0], [10, 0], [10, 6], [4, 6], [4, 3], [0, 3], [0, 0]],
    "room_category": {"kitchen": [[0, 0, 4, 3]], "bedroom": [[4, 0, 10, 6]]}})");
  const auto im = import_houseexpo(f, {});
  EXPECT_EQ(im.env.boundary, (geo::Ring{{0, 0}, {10, 0}, {10, 6}, {4, 6}, {4, 3}, {0, 3}}));
  ASSERT_EQ(im.env.starts.size(), 2u);
  EXPECT_EQ(im.env.starts[0].id, "bedroom_1");
  EXPECT_EQ(im.env.starts[0].at, geo::Vec2(7, 3));
  EXPECT_EQ(im.env.goals[1].id, "kitchen_1");
  EXPECT_EQ(im.env.goals[1].at, geo::Vec2(2, 1.5));
  EXPECT_EQ(im.env.description, "HouseExpo house h1");
}

TEST(HouseExpo, BadJsonIsLocated) {
  const auto f = write_temp_file(dir(), "bad.json", "{\"verts\": [[0, 0],\n [1, 0], [1, 1]]],\n}");
  EXPECT_EQ(error_of([&] { import_houseexpo(f, {}); }).rfind(f + ":2:17: not valid JSON", 0), 0u)
      << error_of([&] { import_houseexpo(f, {}); });
  const auto g = write_temp_file(dir(), "cross.json", "{\"verts\": [[0, 0], [1, 1], [1, 0], [0, 1]]}");
  EXPECT_EQ(error_of([&] { import_houseexpo(g, {}); }), g + ":1:2: 'verts' is not a simple polygon (its edges cross)");
}

// ---- Landmarks and sampling

world::Environment two_rooms() {
  // Two 6 x 4 m rooms, a 0.2 m wall at x 6..6.2 with a 1 m door at y 1.5..2.5.
  world::Environment e;
  e.name = "two_rooms";
  e.boundary = {{0, 0}, {6, 0}, {6, 1.5}, {6.2, 1.5}, {6.2, 0}, {12.2, 0}, {12.2, 4}, {6.2, 4}, {6.2, 2.5}, {6, 2.5}, {6, 4}, {0, 4}};
  return e;
}

TEST(Landmarks, DoorJambsSignsAndCorners) {
  const auto env = two_rooms();
  const auto lm = auto_landmarks(env, {});
  std::map<std::string, const world::Landmark*> by;
  for (const auto& l : lm) by[l.id] = &l;
  // Both faces of the doorway: jambs at (6, 1.5)/(6, 2.5) facing west, (6.2, ...) facing east.
  std::string ids;
  for (const auto& l : lm) ids += l.id + " ";
  ASSERT_TRUE(by.count("jamb_1a") && by.count("jamb_1b") && by.count("jamb_2a") && by.count("jamb_2b")) << ids;
  std::vector<geo::Vec2> jambs;
  for (const char* id : {"jamb_1a", "jamb_1b", "jamb_2a", "jamb_2b"}) jambs.push_back(by[id]->at);
  for (geo::Vec2 want : {geo::Vec2(6, 1.5), geo::Vec2(6, 2.5), geo::Vec2(6.2, 1.5), geo::Vec2(6.2, 2.5)})
    EXPECT_NE(std::find(jambs.begin(), jambs.end(), want), jambs.end()) << want.transpose();
  // Signs: the 6 m long walls (south and north of each room) and the 4 m end walls are below the 5 m spacing.
  int signs = 0;
  for (const auto& l : lm)
    if (l.id.rfind("sign_", 0) == 0) {
      ++signs;
      EXPECT_TRUE(l.at.y() == 0 || l.at.y() == 4) << l.at.transpose();
      EXPECT_NEAR(std::abs(std::sin(*l.facing)), 1.0, 1e-12);  // facing into the room, perpendicular to the wall
    }
  EXPECT_EQ(signs, 4);
  // The boundary has no other convex corner: no corner_ landmark.
  for (const auto& l : lm) EXPECT_NE(l.id.rfind("corner_", 0), 0u) << l.id;
  world::Environment with = env;
  with.landmarks = lm;
  EXPECT_TRUE(world::validate(with).empty());
}

TEST(Landmarks, ConvexObstacleCornersFaceOutward) {
  world::Environment e;
  e.name = "box";
  e.boundary = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  e.obstacles.push_back({"b", {{4, 4}, {6, 4}, {6, 6}, {4, 6}}, true});
  LandmarkOptions o;
  o.signs = false;
  const auto lm = auto_landmarks(e, o);
  ASSERT_EQ(lm.size(), 4u);
  EXPECT_EQ(lm[0].at, geo::Vec2(4, 4));
  EXPECT_NEAR(*lm[0].facing, -0.75 * M_PI, 1e-12);  // south-west, away from the box
}

TEST(Sampling, DeterministicFromTheSeedAndClearOfWalls) {
  auto env = two_rooms();
  SampleOptions o;
  o.starts = 5;
  o.goals = 3;
  o.seed = 42;
  auto a = env, b = env, c = env;
  sample_starts_goals(a, o);
  sample_starts_goals(b, o);
  o.seed = 43;
  sample_starts_goals(c, o);
  ASSERT_EQ(a.starts.size(), 5u);
  ASSERT_EQ(a.goals.size(), 3u);
  EXPECT_EQ(a.starts[4].id, "s5");
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(a.starts[i].at, b.starts[i].at);
  EXPECT_NE(a.starts[0].at, c.starts[0].at);
  EXPECT_TRUE(world::validate(a).empty());
}

TEST(Sampling, StartsWithoutRoomAreDropped) {
  auto env = two_rooms();
  env.starts.push_back({"tight", {0.1, 2}, 0});
  env.goals.push_back({"fine", {3, 2}, 0.5});
  const auto notes = drop_unfit(env, 0.25);
  EXPECT_TRUE(env.starts.empty());
  EXPECT_EQ(env.goals.size(), 1u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("Dropped start tight"), std::string::npos);
}

}  // namespace
}  // namespace deixis::mapimport
