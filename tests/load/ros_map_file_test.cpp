// The ROS map_server files (YAML and image, read by load) through the importer, and the
// environment writer: maps these tests write, with exact expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/load/ros_map_file.hpp"
#include "deixis/mapimport/import.hpp"
#include "deixis/mapimport/landmarks.hpp"
#include "support/map_files.hpp"
#include "support/test_paths.hpp"

namespace deixis::mapimport {
namespace {

using test::write_temp_file;
using namespace test::maps;

// ---- ROS map_server

std::string pgm(const std::string& name, int w, int h, const std::vector<int>& px) {
  std::string s = "P5\n# test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int v : px) s += static_cast<char>(v);
  return write_temp_file(dir(), name, s);
}

std::string ros_yaml(const std::string& name, const std::string& image, const std::string& extra) {
  return write_temp_file(dir(), name, "image: " + image + "\n" + extra);
}

// 4 x 3 pixels: white (free) but one black pixel (occupied) at column 1 of the top row, one grey (205,
// map_saver's unknown) at column 3 of the bottom row.
std::vector<int> sample_pixels() { return {254, 0, 254, 254, 254, 254, 254, 254, 254, 254, 254, 205}; }

Imported ros(const std::string& yaml, RosOptions o = {}) { return import_ros(load::read_ros_map_yaml(yaml), o); }

TEST(Ros, ImageRowsRunDownFromTheOriginAtTheLowerLeftPixel) {
  pgm("s.pgm", 4, 3, sample_pixels());
  const auto im = ros(ros_yaml("s.yaml", "s.pgm", "resolution: 0.5\norigin: [-1, 2, 0]\nnegate: 0\n"
                                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  // The occupied top-row pixel is on the map's edge, as is the unknown one: both merge with the boundary.
  EXPECT_TRUE(im.env.obstacles.empty());
  EXPECT_EQ(im.env.boundary, (geo::Ring{{-1, 2}, {0.5, 2}, {0.5, 2.5}, {1, 2.5}, {1, 3.5}, {0, 3.5}, {0, 3}, {-0.5, 3},
                                        {-0.5, 3.5}, {-1, 3.5}}));
}

TEST(Ros, ResolutionAndOriginPlaceTheObstacle) {
  // 5 x 4 pixels, the occupied one inside at column 2, row 1 from the top.
  std::vector<int> px(20, 254);
  px[1 * 5 + 2] = 0;
  pgm("o.pgm", 5, 4, px);
  const auto a = ros(ros_yaml("o1.yaml", "o.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  const auto b = ros(ros_yaml("o2.yaml", "o.pgm", "resolution: 0.1\norigin: [3, -4, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  ASSERT_EQ(a.env.obstacles.size(), 1u);
  EXPECT_EQ(a.env.obstacles[0].polygon, rect(2, 2, 3, 3));
  ASSERT_EQ(b.env.obstacles.size(), 1u);
  const geo::Ring want = rect(3.2, -3.8, 3.3, -3.7);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR((b.env.obstacles[0].polygon[i] - want[i]).norm(), 0, 1e-12);
}

TEST(Ros, YawTurnsTheMapAboutTheOrigin) {
  std::vector<int> px(20, 254);
  px[1 * 5 + 2] = 0;
  pgm("yaw.pgm", 5, 4, px);
  const auto im = ros(ros_yaml("yaw.yaml", "yaw.pgm", "resolution: 1\norigin: [1, 1, 1.5707963267948966]\nnegate: 0\n"
                                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  ASSERT_EQ(im.env.obstacles.size(), 1u);
  // Cell x 2..3, y 2..3 in the map's frame; a quarter turn about (1, 1): x -2..-1, y 3..4.
  const geo::Ring want = {{-1, 3}, {-1, 4}, {-2, 4}, {-2, 3}};
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR((im.env.obstacles[0].polygon[i] - want[i]).norm(), 0, 1e-12);
}

TEST(Ros, NegateSwapsFreeAndOccupied) {
  std::vector<int> px(20, 1);  // dark: free only with negate 1
  px[1 * 5 + 2] = 254;
  pgm("n.pgm", 5, 4, px);
  const auto im = ros(ros_yaml("n.yaml", "n.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  ASSERT_EQ(im.env.obstacles.size(), 1u);
  EXPECT_EQ(im.env.obstacles[0].polygon, rect(2, 2, 3, 3));
  // Without negate the dark pixels block and the one light pixel is the free space.
  const auto plain = ros(ros_yaml("n0.yaml", "n.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(plain.env.boundary, rect(2, 2, 3, 3));
  EXPECT_TRUE(plain.env.obstacles.empty());
}

TEST(Ros, ThresholdsDecideFreeUnknownAndOccupied) {
  std::vector<int> px(20, 254);
  px[1 * 5 + 2] = 200;  // p = 0.216: unknown (blocked) at free_thresh 0.196, free at 0.25
  pgm("t.pgm", 5, 4, px);
  const auto a = ros(ros_yaml("t1.yaml", "t.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  const auto b = ros(ros_yaml("t2.yaml", "t.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n"));
  EXPECT_EQ(a.env.obstacles.size(), 1u);
  EXPECT_EQ(b.env.obstacles.size(), 0u);
  // occupied_thresh: p = 0.216 is occupied at 0.2, but occupied and unknown both block.
  const auto c = ros(ros_yaml("t3.yaml", "t.pgm", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.1\n"));
  EXPECT_EQ(c.env.obstacles.size(), 1u);
}

// A PNG by hand: stored (uncompressed) deflate blocks, so the test needs no zlib.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
std::string png_gray(int w, int h, const std::vector<int>& px) {
  std::string raw;
  for (int r = 0; r < h; ++r) {
    raw += '\0';  // filter: none
    for (int c = 0; c < w; ++c) raw += static_cast<char>(px[static_cast<size_t>(r * w + c)]);
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char x : raw) a = (a + x) % 65521, b = (b + a) % 65521;
  std::string z = "\x78\x01";
  z += '\x01';  // final stored block
  const auto n = static_cast<std::uint16_t>(raw.size());
  z += static_cast<char>(n & 0xff), z += static_cast<char>(n >> 8);
  z += static_cast<char>(~n & 0xff), z += static_cast<char>((~n >> 8) & 0xff);
  z += raw + be32((b << 16) | a);
  const std::string ihdr = be32(static_cast<std::uint32_t>(w)) + be32(static_cast<std::uint32_t>(h)) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

TEST(Ros, PngGivesTheSameAsPgm) {
  std::vector<int> px(20, 254);
  px[1 * 5 + 2] = 0;
  write_temp_file(dir(), "o.png", png_gray(5, 4, px));
  const auto im = ros(ros_yaml("png.yaml", "o.png", "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"));
  ASSERT_EQ(im.env.obstacles.size(), 1u);
  EXPECT_EQ(im.env.obstacles[0].polygon, rect(2, 2, 3, 3));
}

TEST(Ros, BadYamlIsLocated) {
  const auto y = ros_yaml("bad.yaml", "o.pgm", "resolution: 1\norigin: [0, 0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string e = error_of([&] { load::read_ros_map_yaml(y); });
  EXPECT_NE(e.find(y + ":3:9: $.origin: expected the pose [x, y, yaw]"), std::string::npos) << e;
  EXPECT_NE(e.find(y + ":4:9: $.negate: negate must be 0 or 1, got 2"), std::string::npos) << e;
  write_temp_file(dir(), "trunc.pgm", "P5\n4 3\n255\nab");
  EXPECT_NE(error_of([&] { read_image(dir() + "/trunc.pgm"); }).find("the PGM data is truncated"), std::string::npos);
}

TEST(Ros, SpecksAndGapsAreOptions) {
  // 10 x 6: a single noisy pixel, and two walls 1 pixel apart.
  std::vector<int> px(60, 254);
  px[1 * 10 + 1] = 0;
  for (int r = 2; r < 6; ++r) px[static_cast<size_t>(r * 10 + 4)] = 0, px[static_cast<size_t>(r * 10 + 6)] = 0;
  pgm("noisy.pgm", 10, 6, px);
  const auto y = ros_yaml("noisy.yaml", "noisy.pgm", "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto plain = ros(y);
  EXPECT_EQ(plain.env.obstacles.size(), 1u);  // the speck; the walls reach the edge
  RosOptions o;
  o.min_speck_area_m2 = 0.02;
  o.close_gaps_m = 0.2;
  const auto clean = ros(y, o);
  EXPECT_EQ(clean.env.obstacles.size(), 0u);
  // The gap between the walls is closed: one wall 3 pixels wide, from x 0.4 to 0.7.
  bool found = false;
  for (const auto& p : clean.env.boundary) found = found || std::abs(p.x() - 0.7) < 1e-12;
  EXPECT_TRUE(found) << load::environment_yaml(clean.env);
}

// ---- The writer: what it writes reads back as the same environment.

TEST(Writer, RoundTrip) {
  auto env = import_movingai(movingai("rt.map", {"@@@@@@@@", "@......@", "@..@...@", "@......@", "@@@@@@@@"}), {}).env;
  env.landmarks = auto_landmarks(env, {});
  env.starts.push_back({"s", {1.5, 1.5}, 0.3});
  env.goals.push_back({"g_\"quoted\"", {5.5, 2.5}, 0.6});  // ids are one word (no space): world::validate
  env.obstacles[0].occludes = false;
  const std::string text = load::environment_yaml(env, {"Generated by a test", "two\nlines"});
  EXPECT_EQ(text.rfind("# Generated by a test\n# two\n# lines\n", 0), 0u);
  const auto c = load::check_environment_text(text, "rt.yaml");
  ASSERT_TRUE(c.env) << (c.problems.empty() ? "" : c.problems[0].str());
  EXPECT_EQ(c.env->boundary, env.boundary);
  ASSERT_EQ(c.env->obstacles.size(), 1u);
  EXPECT_EQ(c.env->obstacles[0].polygon, env.obstacles[0].polygon);
  EXPECT_FALSE(c.env->obstacles[0].occludes);
  ASSERT_EQ(c.env->landmarks.size(), env.landmarks.size());
  for (size_t i = 0; i < env.landmarks.size(); ++i) {
    EXPECT_EQ(c.env->landmarks[i].at, env.landmarks[i].at);
    EXPECT_NEAR(*c.env->landmarks[i].facing, *env.landmarks[i].facing, 1e-6);
  }
  EXPECT_EQ(c.env->goals[0].id, "g_\"quoted\"");
  EXPECT_NEAR(c.env->starts[0].heading, 0.3, 1e-6);
}

}  // namespace
}  // namespace deixis::mapimport
