// `deixis draw ENV.yaml --out FILE.svg`: the real binary writes a drawing a person can look at.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Draw, WritesBoundaryObstaclesLandmarksStartsGoals) {
  const std::string out = temp_dir("draw") + "/minimal.svg";
  const auto r = run_deixis({"draw", source_path("tests/data/envs/good/minimal.yaml"), "--out", out});
  ASSERT_EQ(r.signal, 0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out));
  const std::string svg = read_file(out);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"boundary\""), 1u);
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 1u);
  EXPECT_EQ(count(svg, "class=\"landmark\""), 3u);
  EXPECT_EQ(count(svg, "class=\"start\""), 1u);
  EXPECT_EQ(count(svg, "class=\"goal\""), 1u);
  EXPECT_NE(svg.find(">Exit sign on the north wall<"), std::string::npos) << "landmark label text missing";
  EXPECT_NE(svg.find("<title>minimal</title>"), std::string::npos);
  // Default width 900 px, 24 px margins: 85.2 px/m, so the 10 x 8 m room is 900 x 729.6 px,
  // y flipped (world y = 0 is at the bottom).
  EXPECT_NE(svg.find("viewBox=\"0 0 900 730\""), std::string::npos) << svg.substr(0, 300);
  EXPECT_NE(svg.find("points=\"24.00,705.60 876.00,705.60 876.00,24.00 24.00,24.00\""), std::string::npos)
      << svg.substr(0, 600);
}

TEST(Draw, MovingLandmarkTrackIsDrawn) {
  const std::string out = temp_dir("draw") + "/moving.svg";
  const auto r = run_deixis({"draw", source_path("tests/data/envs/good/moving_target.yaml"), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(read_file(out), "class=\"landmark-motion\""), 2u);
}

TEST(Draw, LabelsAreXmlEscaped) {
  const std::string out = temp_dir("draw") + "/script.svg";
  const auto r = run_deixis({"draw", source_path("tests/data/envs/good/script_label.yaml"), "--out", out});
  ASSERT_EQ(r.signal, 0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = read_file(out);
  EXPECT_EQ(svg.find("<script"), std::string::npos) << "unescaped label in SVG";
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("Television &amp; &quot;remote&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("Television & "), std::string::npos);
}

TEST(Draw, InvalidEnvironmentIsReportedAndNothingIsWritten) {
  const std::string out = temp_dir("draw") + "/bad.svg";
  const auto r = run_deixis({"draw", "bad/bow_tie.yaml", "--out", out}, source_path("tests/data/envs"));
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad/bow_tie.yaml:5:14: $.obstacles[0].polygon: polygon is self-intersecting"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Draw, UnwritableOutputIsAnErrorNotACrash) {
  const std::string out = temp_dir("draw") + "/no/such/folder/x.svg";
  const auto r = run_deixis({"draw", source_path("tests/data/envs/good/minimal.yaml"), "--out", out});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST(Draw, MissingOutIsAUsageError) {
  const auto r = run_deixis({"draw", source_path("tests/data/envs/good/minimal.yaml")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
}  // namespace deixis::test
