// Generated families: deterministic bytes per identity, valid files, parameters
// that change what they say, and the grid formats round-tripping through the importers.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "deixis/common/error.hpp"
#include "deixis/generate/generate.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/mapimport/import.hpp"
#include "support/fixtures.hpp"

namespace deixis::generate {
namespace {

std::string text_of(const Generated& g) { return test::environment_text(g.env, header_lines(g)); }

TEST(Generate, SameIdentityGivesTheSameBytesAndSeedsDiffer) {
  for (const auto& f : families()) {
    const std::string a = text_of(generate(f.name, 7));
    EXPECT_EQ(a, text_of(generate(f.name, 7))) << f.name;
    EXPECT_NE(a, text_of(generate(f.name, 8))) << f.name;
  }
}

TEST(Generate, EveryFamilyValidatesOverSeeds) {
  for (const auto& f : families())
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const auto g = generate(f.name, seed);
      std::string why;
      const auto c = test::read_environment_text(text_of(g), g.env.name + ".yaml", &why);
      ASSERT_TRUE(c) << f.name << " seed " << seed << ":\n" << why;
      EXPECT_EQ(c->name, g.env.name);
      EXPECT_FALSE(g.env.starts.empty()) << f.name;
      EXPECT_FALSE(g.env.goals.empty()) << f.name;
      EXPECT_FALSE(g.env.landmarks.empty()) << f.name;
      EXPECT_NE(text_of(g).find("Identity: family " + f.name), std::string::npos);
    }
}

TEST(Generate, ExtremeParametersStillValidate) {
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> cases = {
      {"office", {{"sides", 1}, {"rooms_per_side", 9}, {"room_width_m", 2.5}, {"room_jitter_m", 3}, {"door_width_m", 1.6}}},
      {"office", {{"corridor_width_m", 1.2}, {"wall_m", 0.5}, {"posters_per_room", 2}, {"pairs", 0}}},
      {"home", {{"rooms", 12}, {"min_room_m", 2.0}, {"width_m", 20}, {"extra_doors", 1}}},
      {"home", {{"rooms", 1}, {"width_m", 6}, {"depth_m", 5}}},
      {"maze", {{"rows", 2}, {"cols", 9}, {"cell_m", 1.2}, {"wall_m", 0.5}, {"loops", 1}}},
      {"warehouse", {{"cols", 1}, {"rows", 1}, {"margin_m", 3}, {"aisle_m", 1.2}}},
      {"rocks", {{"width_m", 8}, {"depth_m", 8}, {"rocks", 40}, {"rock_min_m", 0.1}, {"rock_max_m", 0.3}, {"gap_m", 0.6}}},
  };
  for (const auto& [family, params] : cases)
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const auto g = generate(family, seed, params);
      std::string why;
      const auto c = test::read_environment_text(text_of(g), g.env.name + ".yaml", &why);
      EXPECT_TRUE(c) << family << " seed " << seed << ":\n" << why;
    }
}

TEST(Generate, ParametersChangeWhatTheySay) {
  // All rooms as starts (pairs 0): rooms_per_side x sides rooms, plus the corridor's start.
  EXPECT_EQ(generate("office", 1, {{"rooms_per_side", 3}, {"sides", 2}, {"pairs", 0}}).env.starts.size(), 3u * 2 + 1);
  EXPECT_EQ(generate("office", 1, {{"rooms_per_side", 5}, {"sides", 1}, {"pairs", 0}}).env.starts.size(), 5u + 1);
  EXPECT_EQ(generate("office", 1, {{"pairs", 2}}).env.goals.size(), 2u);
  const auto wide = geo::bounding_box(generate("office", 1, {{"corridor_width_m", 4}}).env.boundary);
  const auto narrow = geo::bounding_box(generate("office", 1, {{"corridor_width_m", 2}}).env.boundary);
  EXPECT_NEAR(wide.height() - narrow.height(), 2.0, 1e-9);
  EXPECT_EQ(generate("home", 2, {{"rooms", 5}, {"pairs", 0}}).env.starts.size(), 5u);
  const auto maze = geo::bounding_box(generate("maze", 3, {{"rows", 4}, {"cols", 7}, {"cell_m", 2}, {"wall_m", 0.2}}).env.boundary);
  EXPECT_NEAR(maze.width(), 7 * 2.2 - 0.2, 1e-9);  // the free region: the outer wall is the boundary
  EXPECT_NEAR(maze.height(), 4 * 2.2 - 0.2, 1e-9);
  EXPECT_EQ(generate("warehouse", 4, {{"cols", 5}, {"rows", 3}, {"missing_fraction", 0}}).env.obstacles.size(), 15u);
  EXPECT_EQ(generate("rocks", 5, {{"rocks", 7}}).env.obstacles.size(), 7u);
  int low = 0;
  for (const auto& o : generate("rocks", 5, {{"rocks", 20}, {"low_fraction", 1}}).env.obstacles) low += !o.occludes;
  EXPECT_EQ(low, 20);
}

TEST(Generate, NamesSayTheIdentity) {
  EXPECT_EQ(generate("maze", 12).env.name, "maze_12");
  const auto a = generate("maze", 12, {{"rows", 4}}).env.name, b = generate("maze", 12, {{"rows", 5}}).env.name;
  EXPECT_NE(a, b);
  EXPECT_EQ(a.rfind("maze_p", 0), 0u);
  EXPECT_EQ(generate("maze", 12, {{"rows", 6}}).env.name, "maze_12");  // the default, given: the same identity
}

TEST(Generate, BadFamiliesAndParametersAreRefused) {
  EXPECT_THROW(generate("castle", 1), Error);
  EXPECT_THROW(generate("maze", 1, {{"rooms", 3}}), Error);
  EXPECT_THROW(generate("maze", 1, {{"rows", 1000}}), Error);
  EXPECT_THROW(generate("maze", 1, {{"rows", 2.5}}), Error);
  EXPECT_THROW(generate("rocks", 1, {{"rock_min_m", 2}, {"rock_max_m", 1}}), Error);
}

TEST(Generate, GridFormatsRoundTripThroughTheImporters) {
  const auto g = generate("maze", 2, {{"rows", 3}, {"cols", 4}});
  const auto grid = rasterize(g.env, 0.1);
  // The maze is drawn on a 0.1 m lattice: the raster is exact, so the import has the same free area.
  std::vector<std::string> lines;
  {
    const std::string t = movingai_map_text(grid);
    size_t b = 0;
    while (b < t.size()) {
      const size_t e = t.find('\n', b);
      lines.push_back(t.substr(b, e - b));
      b = e + 1;
    }
  }
  const auto back = mapimport::parse_movingai_map(lines, "maze.map", 0.1);
  EXPECT_EQ(back.width, grid.width);
  EXPECT_EQ(back.blocked, grid.blocked);
  const auto img = mapimport::decode_image("maze.pgm", pgm_bytes(grid));
  mapimport::RosMapSpec spec;
  spec.resolution = 0.1;
  EXPECT_EQ(mapimport::ros_grid(spec, img).blocked, grid.blocked);

  for (const std::string format : {"movingai", "ros"}) {
    const auto im = through_format(g, format, 0.1);
    EXPECT_EQ(im.env.name, g.env.name + "_" + format);
    std::string why;
    const auto c = test::read_environment_text(text_of(im), im.env.name + ".yaml", &why);
    ASSERT_TRUE(c) << format << ":\n" << why;
    EXPECT_FALSE(im.env.starts.empty());
    EXPECT_FALSE(im.env.landmarks.empty());
    EXPECT_NEAR(std::abs(geo::signed_area(im.env.boundary)), std::abs(geo::signed_area(g.env.boundary)), 1e-6) << format;
  }
  // Moving AI scenarios carry the generated pairs: start k with goal k.
  EXPECT_EQ(through_format(g, "movingai", 0.1).env.starts.size(), g.env.starts.size());
}

}  // namespace
}  // namespace deixis::generate
