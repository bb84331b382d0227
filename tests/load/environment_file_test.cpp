// check_environment_text: the environment loader in-process, every bad-input
// class with its exact position and key path, and what a good file becomes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "deixis/load/environment_file.hpp"
#include "yaml_reader.hpp"
#include "support/test_paths.hpp"

namespace deixis::load {
namespace {

constexpr double kPi = std::numbers::pi;

EnvironmentCheck check(const std::string& text, const world::ValidationOptions& opt = {}) {
  return check_environment_text(text, "t.yaml", opt);
}

std::string all(const Diagnostics& d) { return join_lines(d); }

// Exactly one problem at line:col with this key path, holding every word.
void expect_problem(const EnvironmentCheck& c, int line, int col, const std::string& path,
                    const std::vector<std::string>& words) {
  int n = 0;
  for (const auto& p : c.problems) {
    if (p.path != path) continue;
    ++n;
    EXPECT_EQ(p.file, "t.yaml");
    EXPECT_EQ(p.line, line) << p.str();
    EXPECT_EQ(p.column, col) << p.str();
    for (const auto& w : words) EXPECT_NE(p.message.find(w), std::string::npos) << "'" << w << "' missing: " << p.str();
  }
  EXPECT_EQ(n, 1) << "want one problem at " << path << ", got:\n" << all(c.problems);
}

void expect_invalid(const EnvironmentCheck& c, size_t problems) {
  EXPECT_FALSE(c.env.has_value());
  EXPECT_EQ(c.problems.size(), problems) << all(c.problems);
}

const std::string kRoom = "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n";
const std::string kStartsGoals =
    "starts:\n"
    "  - id: s1\n"
    "    at: [1, 1]\n"
    "goals:\n"
    "  - id: g1\n"
    "    at: [9, 7]\n";

// --- what a good file becomes ----------------------------------------------------

TEST(EnvironmentText, GoodFileIsReadWithUnitsConverted) {
  const auto c = check(
      "name: room\n"
      "description: A room\n" +
      kRoom +
      "obstacles:\n"
      "  - id: box\n"
      "    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]\n"
      "landmarks:\n"
      "  - id: sign\n"
      "    label: Exit sign\n"
      "    at: [5, 8]\n"
      "    facing: 270\n"
      "  - id: knob\n"
      "    at: [6, 4]\n"
      "starts:\n"
      "  - {id: a, at: [1, 1], heading: 90}\n"
      "  - {id: b, at: [2, 1], heading: -90}\n"
      "  - {id: c, at: [3, 1], heading: 540}\n"
      "  - {id: d, at: [4, 1]}\n"
      "goals:\n"
      "  - {id: g1, at: [9, 7], radius: 0.75}\n"
      "  - {id: g2, at: [8, 7]}\n");
  ASSERT_TRUE(c.env) << all(c.problems);
  EXPECT_TRUE(c.problems.empty());
  const auto& e = *c.env;
  EXPECT_EQ(e.name, "room");
  EXPECT_EQ(e.description, "A room");
  ASSERT_EQ(e.boundary.size(), 4u);
  EXPECT_EQ(e.boundary[2], world::Vec2(10, 8));
  ASSERT_EQ(e.obstacles.size(), 1u);
  EXPECT_EQ(e.obstacles[0].id, "box");
  ASSERT_EQ(e.landmarks.size(), 2u);
  EXPECT_EQ(e.landmarks[0].label, "Exit sign");
  EXPECT_EQ(e.landmarks[1].label, "knob");  // label defaults to the id
  ASSERT_TRUE(e.landmarks[0].facing);
  EXPECT_NEAR(*e.landmarks[0].facing, -kPi / 2, 1e-12);  // 270 deg, wrapped to (-pi, pi]
  EXPECT_FALSE(e.landmarks[1].facing);
  EXPECT_EQ(e.landmarks[1].motion.kind, world::LandmarkMotion::Kind::none);
  ASSERT_EQ(e.starts.size(), 4u);
  EXPECT_NEAR(e.starts[0].heading, kPi / 2, 1e-12);
  EXPECT_NEAR(e.starts[1].heading, -kPi / 2, 1e-12);
  EXPECT_NEAR(e.starts[2].heading, kPi, 1e-12);  // 540 deg = 180 deg
  EXPECT_EQ(e.starts[3].heading, 0.0);
  EXPECT_EQ(e.goals[0].radius, 0.75);
  EXPECT_EQ(e.goals[1].radius, 0.5);  // documented default
  EXPECT_EQ(e.wall_count(), 8u);
}

TEST(EnvironmentText, NameDefaultsToTheFileStem) {
  const auto c = check_environment_text(kRoom + kStartsGoals, "some/dir/lounge.yaml");
  ASSERT_TRUE(c.env) << all(c.problems);
  EXPECT_EQ(c.env->name, "lounge");
}

TEST(EnvironmentText, ClosedRingsAreAcceptedAndOpened) {
  const auto c = check(
      "boundary: [[0, 0], [10, 0], [10, 8], [0, 8], [0, 0]]\n"
      "obstacles:\n"
      "  - polygon: [[4, 3], [6, 3], [5, 5], [4, 3]]\n" +
      kStartsGoals);
  ASSERT_TRUE(c.env) << all(c.problems);
  EXPECT_EQ(c.env->boundary.size(), 4u);
  EXPECT_EQ(c.env->obstacles[0].polygon.size(), 3u);
  EXPECT_EQ(c.env->obstacles[0].id, "obstacle_0");  // obstacle ids are optional
  EXPECT_EQ(c.env->wall_count(), 7u);
}

TEST(EnvironmentText, WindowsLineEndingsAndByteOrderMarkAreAccepted) {
  std::string crlf;
  for (char ch : kRoom + kStartsGoals) {
    if (ch == '\n') crlf += '\r';
    crlf += ch;
  }
  auto c = check(crlf);
  EXPECT_TRUE(c.env) << all(c.problems);
  c = check("\xEF\xBB\xBF" + kRoom + kStartsGoals);
  EXPECT_TRUE(c.env) << all(c.problems);
}

TEST(EnvironmentText, ClockwiseAndCounterClockwiseRingsAreBothAccepted) {
  const auto c = check("boundary: [[0, 0], [0, 8], [10, 8], [10, 0]]\n"
                       "obstacles:\n"
                       "  - polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]\n"
                       "  - polygon: [[7, 3], [7, 5], [8, 5], [8, 3]]\n" +
                       kStartsGoals);
  EXPECT_TRUE(c.env) << all(c.problems);
}

// --- motion -----------------------------------------------------------------------

std::string with_landmark(const std::string& landmark_lines) {
  return "boundary: [[-15, -15], [20, -15], [20, 15], [-15, 15]]\nlandmarks:\n" + landmark_lines + kStartsGoals;
}

TEST(EnvironmentText, PolylineMotion) {
  const auto c = with_landmark("  - id: walker\n"
                               "    at: [10, 7]\n"
                               "    motion: {type: polyline, path: [[12, 7], [12, 2]], speed: 0.5}\n");
  const auto r = check(c);
  ASSERT_TRUE(r.env) << all(r.problems);
  const auto& m = r.env->landmarks[0].motion;
  EXPECT_EQ(m.kind, world::LandmarkMotion::Kind::polyline);
  ASSERT_EQ(m.path.size(), 2u);
  EXPECT_EQ(m.path[1], world::Vec2(12, 2));
  EXPECT_EQ(m.speed, 0.5);
}

TEST(EnvironmentText, SpiralMotion) {
  const auto r = check(with_landmark("  - id: circler\n"
                                     "    at: [10, 7]\n"
                                     "    motion:\n"
                                     "      type: spiral\n"
                                     "      center: [0, 0]\n"
                                     "      end: [10.4, -4.75]\n"
                                     "      duration_s: 30\n"
                                     "      direction: ccw\n"));
  ASSERT_TRUE(r.env) << all(r.problems);
  const auto& m = r.env->landmarks[0].motion;
  EXPECT_EQ(m.kind, world::LandmarkMotion::Kind::spiral);
  EXPECT_EQ(m.center, world::Vec2(0, 0));
  EXPECT_EQ(m.end, world::Vec2(10.4, -4.75));
  EXPECT_EQ(m.duration, 30.0);
  EXPECT_FALSE(m.clockwise);
  // direction defaults to clockwise
  const auto d = check(with_landmark("  - id: circler\n"
                                     "    at: [10, 7]\n"
                                     "    motion: {type: spiral, center: [0, 0], end: [10.4, -4.75], duration_s: 30}\n"));
  ASSERT_TRUE(d.env) << all(d.problems);
  EXPECT_TRUE(d.env->landmarks[0].motion.clockwise);
}

TEST(EnvironmentText, MotionErrors) {
  auto r = check(with_landmark("  - id: w\n"
                               "    at: [10, 7]\n"
                               "    motion:\n"
                               "      type: zigzag\n"));
  expect_invalid(r, 1);
  expect_problem(r, 6, 13, "$.landmarks[0].motion.type", {"unknown motion type 'zigzag'", "polyline, spiral"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion:\n"
                          "      path: [[12, 7]]\n"));
  expect_invalid(r, 1);
  expect_problem(r, 6, 7, "$.landmarks[0].motion.type", {"missing required key 'type'"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion:\n"
                          "      type: polyline\n"
                          "      path: [[12, 7]]\n"));
  expect_invalid(r, 1);
  expect_problem(r, 6, 7, "$.landmarks[0].motion.speed", {"missing required key 'speed'"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion:\n"
                          "      type: polyline\n"
                          "      path: []\n"
                          "      speed: 0\n"));
  expect_invalid(r, 2);
  expect_problem(r, 7, 13, "$.landmarks[0].motion.path", {"at least one point"});
  expect_problem(r, 8, 14, "$.landmarks[0].motion.speed", {"> 0"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion: {type: spiral, center: [0, 0], end: [1, 1], duraton_s: 3, direction: left}\n"));
  expect_invalid(r, 3);
  expect_problem(r, 5, 13, "$.landmarks[0].motion.duration_s", {"missing required key 'duration_s'"});
  expect_problem(r, 5, 57, "$.landmarks[0].motion.duraton_s", {"did you mean 'duration_s'"});
  expect_problem(r, 5, 82, "$.landmarks[0].motion.direction", {"cw or ccw", "'left'"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion: {type: spiral, center: [0, 0], end: [1, 1], duration_s: 0}\n"));
  expect_invalid(r, 1);
  expect_problem(r, 5, 69, "$.landmarks[0].motion.duration_s", {"> 0"});

  r = check(with_landmark("  - id: w\n"
                          "    at: [10, 7]\n"
                          "    motion: [polyline]\n"));
  expect_invalid(r, 1);
  expect_problem(r, 5, 13, "$.landmarks[0].motion", {"expected a mapping", "a list"});
}

TEST(EnvironmentText, MotionMustStayInsideTheEnvironment) {
  const auto r = check(with_landmark("  - id: w\n"
                                     "    at: [10, 7]\n"
                                     "    motion: {type: polyline, path: [[30, 7]], speed: 1}\n"));
  expect_invalid(r, 1);
  // Sampled every 0.1 s: the first sample outside is at x = 20.1.
  expect_problem(r, 5, 13, "$.landmarks[0].motion", {"leaves the free space", "(20.10, 7.00)"});
}

// --- the bad-input classes ----------------------------------------------------------

TEST(EnvironmentText, MalformedYaml) {
  const auto r = check("boundary: [[0, 0], [10, 0]\nstarts: []\n");
  expect_invalid(r, 1);
  expect_problem(r, 2, 1, "$", {"malformed YAML"});
}

TEST(EnvironmentText, TabsInIndentation) {
  const auto r = check(kRoom + "starts:\n\t- id: s1\n");
  expect_invalid(r, 1);
  expect_problem(r, 3, 1, "$", {"tab character"});
}

TEST(EnvironmentText, TabsInsideValuesAreFine) {
  const auto r = check("description:\ta\ttabbed text\n" + kRoom + kStartsGoals);
  EXPECT_TRUE(r.env) << all(r.problems);
}

TEST(EnvironmentText, EmptyAndCommentOnlyAndNonMapTexts) {
  auto r = check("");
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$", {"empty"});
  r = check("  \n\n");
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$", {"empty"});
  r = check("# only a comment\n");
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$", {"empty"});
  r = check("- a\n- b\n");
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$", {"expected a mapping at the top level", "a list"});
  r = check("just a string\n");
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$", {"expected a mapping"});
  r = check(std::string("name: a\0b\n", 10));
  expect_invalid(r, 1);
  expect_problem(r, 1, 8, "$", {"NUL"});
}

TEST(EnvironmentText, OneDocumentPerFile) {
  auto r = check(kRoom + kStartsGoals + "---\nname: second\n");
  expect_invalid(r, 1);
  expect_problem(r, 9, 1, "$", {"second YAML document"});
  // A leading or trailing document marker alone is fine.
  r = check("---\n" + kRoom + kStartsGoals + "---\n");
  EXPECT_TRUE(r.env) << all(r.problems);
}

TEST(EnvironmentText, StringsMustBeValidUtf8) {
  auto r = check("name: caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\x9A\x80\n" + kRoom + kStartsGoals);  // é, an arrow, a rocket
  ASSERT_TRUE(r.env) << all(r.problems);
  for (const std::string bad : {"\xFF\xFE", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "a\x80" "b"}) {
    r = check("name: x" + bad + "y\n" + kRoom + kStartsGoals);
    expect_invalid(r, 1);
    expect_problem(r, 1, 7, "$.name", {"not valid UTF-8"});
  }
}

TEST(EnvironmentText, NonStringKeysDoNotHideOtherProblems) {
  const auto r = check("? [a, b]\n: 1\n" + kRoom + "starts:\n  - {id: s, at: [-1, 1]}\ngoals: []\n");
  expect_invalid(r, 2);
  expect_problem(r, 1, 3, "$", {"keys must be plain strings"});
  expect_problem(r, 5, 17, "$.starts[0].at", {"not in free space"});
}

TEST(EnvironmentText, UnknownKeysWithDidYouMean) {
  const auto r = check(kRoom +
                       "obstacels: []\n"
                       "landmarks:\n"
                       "  - {id: a, at: [5, 8], facign: 90}\n"
                       "zzz_custom: 1\n" +
                       kStartsGoals);
  expect_invalid(r, 3);
  expect_problem(r, 2, 1, "$.obstacels", {"unknown key 'obstacels'", "did you mean 'obstacles'"});
  expect_problem(r, 4, 25, "$.landmarks[0].facign", {"did you mean 'facing'"});
  // Nothing close: list the known keys instead.
  expect_problem(r, 5, 1, "$.zzz_custom", {"known keys:", "boundary", "obstacles"});
}

TEST(EnvironmentText, DuplicateKeys) {
  const auto r = check(kRoom + "name: a\nname: b\n" +
                       "starts:\n  - {id: s1, at: [1, 1], id: s2}\n"
                       "goals:\n  - id: g1\n    at: [9, 7]\n");
  expect_invalid(r, 2);
  expect_problem(r, 3, 1, "$.name", {"duplicate key 'name'"});
  expect_problem(r, 5, 26, "$.starts[0].id", {"duplicate key 'id'"});
}

TEST(EnvironmentText, MissingRequiredKeysAreReportedAtTheParentMap) {
  auto r = check("name: x\n");
  expect_invalid(r, 3);
  expect_problem(r, 1, 1, "$.boundary", {"missing required key 'boundary'"});
  expect_problem(r, 1, 1, "$.starts", {"missing required key 'starts'"});
  expect_problem(r, 1, 1, "$.goals", {"missing required key 'goals'"});

  r = check(kRoom + "starts:\n  - heading: 0\ngoals:\n  - id: g1\n    at: [9, 7]\n");
  expect_invalid(r, 2);
  expect_problem(r, 3, 5, "$.starts[0].id", {"missing required key 'id'"});
  expect_problem(r, 3, 5, "$.starts[0].at", {"missing required key 'at'"});

  // A key with no value counts as missing, reported at the key.
  r = check("boundary:\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 1, "$.boundary", {"has no value"});
}

TEST(EnvironmentText, WrongTypes) {
  const auto r = check("name: [a]\n"
                       "boundary: {x: 1}\n"
                       "obstacles: 3\n"
                       "starts:\n"
                       "  - id: s1\n"
                       "    at: [1, \"1\"]\n"
                       "    heading: '90'\n"
                       "goals:\n"
                       "  - id: g1\n"
                       "    at: [9, 7, 1]\n"
                       "    radius: abc\n");
  expect_invalid(r, 7);
  expect_problem(r, 1, 7, "$.name", {"expected a string", "a list"});
  expect_problem(r, 2, 11, "$.boundary", {"expected a polygon", "a mapping"});
  expect_problem(r, 3, 12, "$.obstacles", {"expected a list", "'3'"});
  expect_problem(r, 6, 13, "$.starts[0].at[1]", {"quoted string \"1\""});
  expect_problem(r, 7, 14, "$.starts[0].heading", {"quoted string \"90\""});
  expect_problem(r, 10, 9, "$.goals[0].at", {"expected a point [x, y]", "3 items"});
  expect_problem(r, 11, 13, "$.goals[0].radius", {"expected a number", "'abc'"});
}

TEST(EnvironmentText, NonFiniteNumbers) {
  for (const std::string bad : {".nan", ".NaN", ".inf", "-.inf", "+.inf", ".Inf", "1e999", "-1e999", "nan", "inf"}) {
    const auto r = check("boundary: [[0, 0], [" + bad + ", 0], [10, 8], [0, 8]]\n" + kStartsGoals);
    expect_invalid(r, 1);
    expect_problem(r, 1, 21, "$.boundary[1][0]", {"'" + bad + "'", "not a finite number"});
  }
}

TEST(EnvironmentText, FewerThanThreeVertices) {
  auto r = check("boundary: [[0, 0], [10, 0]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 11, "$.boundary", {"at least 3 vertices", "got 2"});
  r = check("boundary: []\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 11, "$.boundary", {"got 0"});
  // A closed "triangle" of two distinct points has coincident vertices.
  r = check("boundary: [[0, 0], [10, 0], [0, 0]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 11, "$.boundary", {"coincide"});
}

TEST(EnvironmentText, ZeroAreaAndCollinear) {
  auto r = check(kRoom + "obstacles:\n  - polygon: [[2, 2], [4, 3], [6, 4], [8, 5]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 3, 14, "$.obstacles[0].polygon", {"zero area", "collinear"});
  // A spike: an edge that folds back on its predecessor.
  r = check(kRoom + "obstacles:\n  - polygon: [[2, 2], [6, 2], [4, 2], [4, 4]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 3, 14, "$.obstacles[0].polygon", {"self-intersecting"});
  r = check(kRoom + "obstacles:\n  - polygon: [[2, 2], [2, 2], [4, 3], [3, 5]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 3, 14, "$.obstacles[0].polygon", {"vertices 0 and 1 coincide"});
}

TEST(EnvironmentText, SelfIntersecting) {
  auto r = check("boundary: [[0, 0], [10, 8], [10, 0], [0, 8]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 11, "$.boundary", {"self-intersecting", "edge 0 (0-1) meets edge 2 (2-3)"});
  // A figure eight touching itself at one vertex.
  r = check(kRoom + "obstacles:\n  - polygon: [[2, 2], [4, 2], [3, 3], [4, 4], [2, 4], [3, 3]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 3, 14, "$.obstacles[0].polygon", {"self-intersecting"});
}

TEST(EnvironmentText, ObstacleOutsideOrCrossingTheBoundary) {
  const auto r = check(kRoom +
                       "obstacles:\n"
                       "  - id: far\n"
                       "    polygon: [[20, 20], [22, 20], [22, 22]]\n"
                       "  - id: through\n"
                       "    polygon: [[8, 3], [12, 3], [12, 4], [8, 4]]\n"
                       "  - id: against\n"
                       "    polygon: [[8, 5], [10, 5], [10, 6], [8, 6]]\n"
                       "  - id: in_corner\n"
                       "    polygon: [[0, 0], [1, 0], [0, 1]]\n"
                       "  - id: around\n"
                       "    polygon: [[-1, -1], [11, -1], [11, 9], [-1, 9]]\n" +
                       kStartsGoals);
  expect_invalid(r, 3);
  expect_problem(r, 4, 14, "$.obstacles[0].polygon", {"'far'", "lies outside the boundary"});
  expect_problem(r, 6, 14, "$.obstacles[1].polygon", {"'through'", "crosses the boundary"});
  expect_problem(r, 12, 14, "$.obstacles[4].polygon", {"'around'", "the boundary"});
}

TEST(EnvironmentText, ObstacleReachingOutThroughTwoBoundaryVertices) {
  // The room has a V-shaped notch (4,4)-(5,3)-(6,4) cut up into it from the top
  // (the notch is outside). The rectangle's top edge runs along y = 4 through
  // both notch corners, so its part around (5, 3.5) is outside the room, yet
  // no edge crosses a wall properly, all vertices are inside or on the
  // boundary and every edge midpoint is inside.
  const auto r = check("boundary: [[0, 0], [10, 0], [10, 10], [6, 10], [6, 4], [5, 3], [4, 4], [4, 10], [0, 10]]\n"
                       "obstacles:\n"
                       "  - id: sneaky\n"
                       "    polygon: [[0.5, 4], [6, 4], [6, 2], [0.5, 2]]\n" +
                       kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 4, 14, "$.obstacles[0].polygon", {"'sneaky'", "crosses the boundary"});
}

TEST(EnvironmentText, DuplicateIdsPerKind) {
  const auto r = check(kRoom +
                       "obstacles:\n"
                       "  - {id: x, polygon: [[1, 3], [2, 3], [2, 4]]}\n"
                       "  - {id: x, polygon: [[3, 3], [4, 3], [4, 4]]}\n"
                       "landmarks:\n"
                       "  - {id: x, at: [5, 8]}\n"
                       "starts:\n"
                       "  - {id: x, at: [1, 1]}\n"
                       "  - {id: x, at: [2, 1]}\n"
                       "  - {id: x, at: [3, 1]}\n"
                       "goals:\n"
                       "  - {id: g, at: [9, 7]}\n"
                       "  - {id: g, at: [8, 7]}\n");
  // The same id in different kinds is fine; within a kind it is not.
  expect_invalid(r, 4);
  expect_problem(r, 4, 10, "$.obstacles[1].id", {"duplicate obstacle id 'x'"});
  expect_problem(r, 9, 10, "$.starts[1].id", {"duplicate start id 'x'"});
  expect_problem(r, 10, 10, "$.starts[2].id", {"duplicate start id 'x'"});
  expect_problem(r, 13, 10, "$.goals[1].id", {"duplicate goal id 'g'"});
}

TEST(EnvironmentText, PlacementOutsideFreeSpace) {
  const auto r = check(kRoom +
                       "obstacles:\n"
                       "  - polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]\n"
                       "landmarks:\n"
                       "  - {id: wall, at: [10, 4]}\n"
                       "  - {id: corner, at: [0, 0]}\n"
                       "  - {id: face, at: [5, 3]}\n"
                       "  - {id: vertex, at: [6, 5]}\n"
                       "  - {id: out, at: [10.01, 4]}\n"
                       "  - {id: in, at: [5, 4.99]}\n"
                       "starts:\n"
                       "  - {id: out, at: [11, 1]}\n"
                       "  - {id: in, at: [5, 4]}\n"
                       "  - {id: ok, at: [1, 1]}\n"
                       "goals:\n"
                       "  - {id: on_wall, at: [10, 7]}\n"
                       "  - {id: ok, at: [9, 7]}\n");
  expect_invalid(r, 5);
  expect_problem(r, 9, 19, "$.landmarks[4].at", {"'out'", "outside the free space"});
  expect_problem(r, 10, 18, "$.landmarks[5].at", {"'in'", "outside the free space"});
  expect_problem(r, 12, 19, "$.starts[0].at", {"'out'", "not in free space"});
  expect_problem(r, 13, 18, "$.starts[1].at", {"'in'", "not in free space"});
  expect_problem(r, 16, 23, "$.goals[0].at", {"'on_wall'", "not in free space"});
}

TEST(EnvironmentText, RoomForTheRobotUsesTheGivenRadius) {
  const std::string t = kRoom + "starts:\n  - {id: s, at: [0.4, 4]}\ngoals:\n  - {id: g, at: [9, 7]}\n";
  EXPECT_TRUE(check(t).env) << all(check(t).problems);  // nominal radius 0.25 m
  const auto r = check(t, world::ValidationOptions{0.5});
  expect_invalid(r, 1);
  expect_problem(r, 3, 17, "$.starts[0].at", {"no room for the robot", "0.400 m", "0.5 m"});
}

TEST(EnvironmentText, GoalRadiusMustBePositive) {
  const auto r = check(kRoom + "starts:\n  - {id: s, at: [1, 1]}\ngoals:\n"
                               "  - {id: a, at: [5, 5], radius: 0}\n"
                               "  - {id: b, at: [6, 5], radius: -2}\n"
                               "  - {id: c, at: [7, 5], radius: 1e-3}\n");
  expect_invalid(r, 2);
  expect_problem(r, 5, 33, "$.goals[0].radius", {"must be > 0"});
  expect_problem(r, 6, 33, "$.goals[1].radius", {"must be > 0", "-2"});
}

TEST(EnvironmentText, PathologicalNestingIsAnError) {
  auto r = check("boundary: " + std::string(100000, '[') + "\n");
  expect_invalid(r, 1);
  expect_problem(r, 1, 75, "$", {"nesting too deep"});
  std::string t;
  for (int i = 0; i < 450; ++i) t += std::string(i, ' ') + "k:\n";
  r = check(t);
  expect_invalid(r, 1);
  expect_problem(r, 401, 401, "$", {"nesting too deep"});
  t = "boundary:\n";
  for (int i = 0; i < 5000; ++i) t += "- ";
  r = check(t + "x\n");
  expect_invalid(r, 1);
  expect_problem(r, 2, 401, "$", {"nesting too deep"});
  // Brackets inside quotes or comments are not nesting.
  r = check("description: \"" + std::string(100, '[') + "\" # " + std::string(100, '{') + "\n" + kRoom + kStartsGoals);
  EXPECT_TRUE(r.env) << all(r.problems);
}

TEST(EnvironmentText, OneProblemPerLineInFileOrderAndNoFollowOnNoise) {
  // A broken obstacle polygon must not also produce "landmark outside" noise,
  // and a start whose position failed to read must not be checked for room.
  const auto r = check(kRoom +
                       "obstacles:\n"
                       "  - polygon: [[3, 3], [6, 6], [6, 3], [3, 6]]\n"
                       "landmarks:\n"
                       "  - {id: l, at: [4.5, 4.5], facing: up}\n"
                       "starts:\n"
                       "  - {id: s, at: [x, 1]}\n"
                       "goals:\n"
                       "  - {id: g, at: [9, 7], radius: -1}\n");
  expect_invalid(r, 4);
  ASSERT_EQ(r.problems.size(), 4u);
  EXPECT_EQ(r.problems[0].path, "$.obstacles[0].polygon");
  EXPECT_EQ(r.problems[1].path, "$.landmarks[0].facing");
  EXPECT_EQ(r.problems[2].path, "$.starts[0].at[0]");
  EXPECT_EQ(r.problems[3].path, "$.goals[0].radius");
  for (size_t i = 1; i < r.problems.size(); ++i) EXPECT_LT(r.problems[i - 1].line, r.problems[i].line);
}

TEST(EnvironmentText, AbsurdCoordinatesAreRejectedClearly) {
  const auto r = check("boundary: [[0, 0], [1e300, 0], [1e300, 1e300], [0, 1e300]]\n" + kStartsGoals);
  expect_invalid(r, 1);
  expect_problem(r, 1, 11, "$.boundary", {"within"});
}

TEST(EnvironmentText, RandomCorruptionNeverCrashesAndEveryProblemIsLocated) {
  const std::string good = test::read_file(test::source_path("tests/data/envs/good/minimal.yaml")) +
                           "  - id: g2\n    at: [8, 6]\n";
  ASSERT_FALSE(good.empty());
  std::uint64_t x = 12345;
  auto next = [&] {  // splitmix64
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::string junk = "[]{}:,-?&*!|>'\"%@`#\t\n \r0123456789.e-+nanif\\x";
  int valid = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string t = good;
    const int edits = 1 + static_cast<int>(next() % 4);
    for (int m = 0; m < edits; ++m) {
      const size_t at = next() % t.size();
      switch (next() % 3) {
        case 0: t[at] = junk[next() % junk.size()]; break;
        case 1: t.insert(at, 1, junk[next() % junk.size()]); break;
        default: t.erase(at, 1 + next() % 8); break;
      }
      if (t.empty()) t = "x";
    }
    const auto r = check(t);
    if (r.env) {
      ++valid;
      EXPECT_TRUE(r.problems.empty());
    } else {
      ASSERT_FALSE(r.problems.empty()) << t;
    }
    for (const auto& p : r.problems) {
      EXPECT_GT(p.line, 0) << p.str() << "\n--- text:\n" << t;
      EXPECT_GT(p.column, 0) << p.str();
      EXPECT_EQ(p.path.rfind("$", 0), 0u) << p.str();
      EXPECT_FALSE(p.message.empty());
    }
  }
  EXPECT_GT(valid, 0);  // the corruption is not so heavy that nothing survives
}

// --- the strict scalar readers --------------------------------------------------------

TEST(YamlReader, ReadNumberAcceptsFiniteNumbersOnly) {
  using namespace detail;
  auto num = [](const std::string& s) {
    Ctx ctx("n.yaml");
    const YAML::Node n = YAML::Load("v: " + s)["v"];
    return read_number(ctx, n, "$.v");
  };
  EXPECT_EQ(num("1"), 1.0);
  EXPECT_EQ(num("-2.5"), -2.5);
  EXPECT_EQ(num("1e3"), 1000.0);
  EXPECT_EQ(num(".5"), 0.5);
  EXPECT_EQ(num("+3"), 3.0);
  for (const std::string bad : {"\"1\"", "'1'", "abc", "1.2.3", "1,5", "[1]", "{a: 1}", "~", ".nan", "-.INF", "1e400",
                                "0x1p99999", "1 2", "true"})
    EXPECT_FALSE(num(bad).has_value()) << bad;
}

TEST(YamlReader, EditDistance) {
  EXPECT_EQ(detail::edit_distance("obstacels", "obstacles"), 2u);
  EXPECT_EQ(detail::edit_distance("", "abc"), 3u);
  EXPECT_EQ(detail::edit_distance("heading", "heading"), 0u);
  EXPECT_EQ(detail::edit_distance("radius", "radii"), 2u);
}

}  // namespace
}  // namespace deixis::load
