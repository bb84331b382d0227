// `deixis validate` on fixture files: the real binary, its exit status and its
// located messages (FILE:LINE:COL: $.path: message), one test per bad-input class.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

const std::string kEnvs = "tests/data/envs";

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Located problem lines only (not the "N file(s) checked" summary).
std::vector<std::string> problem_lines(const RunResult& r) {
  std::vector<std::string> out;
  for (auto& l : lines_of(r.err))
    if (l.find("file(s) checked") == std::string::npos) out.push_back(l);
  return out;
}

// Runs validate from the fixture folder, so messages name files as `bad/x.yaml`.
RunResult validate(const std::vector<std::string>& files) {
  std::vector<std::string> args{"validate"};
  args.insert(args.end(), files.begin(), files.end());
  return run_deixis(args, source_path(kEnvs));
}

// Exactly one stderr line starts with `prefix`, and it holds every keyword.
void expect_problem(const RunResult& r, const std::string& prefix, const std::vector<std::string>& words) {
  const auto lines = problem_lines(r);
  const auto n = std::count_if(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; });
  EXPECT_EQ(n, 1) << "want one line starting with: " << prefix << "\nstderr:\n" << r.err;
  for (const auto& l : lines) {
    if (l.rfind(prefix, 0) != 0) continue;
    for (const auto& w : words) EXPECT_NE(l.find(w), std::string::npos) << "'" << w << "' missing from: " << l;
  }
}

void expect_invalid(const RunResult& r, size_t problems) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\nstderr:\n" << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(problem_lines(r).size(), problems) << r.err;
}

TEST(Validate, GoodFilesExitZeroWithSummaryTable) {
  const auto r = validate({"good/minimal.yaml", "good/moving_target.yaml", "good/script_label.yaml"});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(problem_lines(r).empty()) << r.err;
  EXPECT_NE(r.out.find("environment"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("minimal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("moving_target"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 file(s) checked, 0 invalid"), std::string::npos) << r.out;
}

TEST(Validate, MalformedYaml) {
  const auto r = validate({"bad/malformed.yaml"});
  expect_invalid(r, 1);
  // The unclosed `[` of line 2 is detected where the next block starts.
  expect_problem(r, "bad/malformed.yaml:3:1: $: ", {"malformed YAML", "flow"});
}

TEST(Validate, TabInIndentation) {
  const auto r = validate({"bad/tabs.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/tabs.yaml:4:1: $: ", {"tab", "indentation"});
}

TEST(Validate, EmptyFile) {
  auto r = validate({"bad/empty.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/empty.yaml:1:1: $: ", {"empty"});
  r = validate({"bad/comments_only.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/comments_only.yaml:1:1: $: ", {"empty"});
}

TEST(Validate, MissingFile) {
  const auto r = validate({"bad/no_such_file.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/no_such_file.yaml:1:1: $: ", {"no such file"});
}

TEST(Validate, DirectoryInsteadOfFile) {
  const auto r = validate({"bad"});
  expect_invalid(r, 1);
  expect_problem(r, "bad:1:1: $: ", {"directory"});
}

TEST(Validate, UnknownKeyWithDidYouMean) {
  const auto r = validate({"bad/unknown_key.yaml"});
  expect_invalid(r, 2);
  expect_problem(r, "bad/unknown_key.yaml:3:1: $.obstacels: ", {"unknown key 'obstacels'", "did you mean 'obstacles'"});
  expect_problem(r, "bad/unknown_key.yaml:9:5: $.starts[0].headng: ", {"unknown key 'headng'", "did you mean 'heading'"});
}

TEST(Validate, DuplicateMapKeys) {
  const auto r = validate({"bad/duplicate_keys.yaml"});
  expect_invalid(r, 3);
  expect_problem(r, "bad/duplicate_keys.yaml:6:5: $.starts[0].at: ", {"duplicate key 'at'"});
  expect_problem(r, "bad/duplicate_keys.yaml:8:39: $.goals[0].radius: ", {"duplicate key 'radius'"});
  expect_problem(r, "bad/duplicate_keys.yaml:9:1: $.boundary: ", {"duplicate key 'boundary'"});
}

TEST(Validate, MissingRequiredKeysAtTheParentMap) {
  const auto r = validate({"bad/missing_keys.yaml"});
  expect_invalid(r, 5);
  expect_problem(r, "bad/missing_keys.yaml:1:1: $.goals: ", {"missing required key 'goals'"});
  expect_problem(r, "bad/missing_keys.yaml:4:5: $.obstacles[0].polygon: ", {"missing required key 'polygon'"});
  expect_problem(r, "bad/missing_keys.yaml:6:5: $.landmarks[0].id: ", {"missing required key 'id'"});
  expect_problem(r, "bad/missing_keys.yaml:6:5: $.landmarks[0].at: ", {"missing required key 'at'"});
  expect_problem(r, "bad/missing_keys.yaml:8:5: $.starts[0].at: ", {"missing required key 'at'"});
}

TEST(Validate, WrongTypes) {
  const auto r = validate({"bad/wrong_types.yaml"});
  expect_invalid(r, 4);
  expect_problem(r, "bad/wrong_types.yaml:2:21: $.boundary[1][0]: ", {"expected a number", "'ten'"});
  expect_problem(r, "bad/wrong_types.yaml:4:3: $.obstacles: ", {"expected a list", "mapping"});
  expect_problem(r, "bad/wrong_types.yaml:8:13: $.starts[0].at[1]: ", {"expected a number", "quoted string \"1\""});
  expect_problem(r, "bad/wrong_types.yaml:12:13: $.goals[0].radius: ", {"expected a number", "mapping"});
}

TEST(Validate, NonFiniteNumbers) {
  const auto r = validate({"bad/non_finite.yaml"});
  expect_invalid(r, 4);
  expect_problem(r, "bad/non_finite.yaml:2:21: $.boundary[1][0]: ", {"'.nan'", "not a finite number"});
  expect_problem(r, "bad/non_finite.yaml:5:10: $.landmarks[0].at[0]: ", {"'.inf'", "not a finite number"});
  expect_problem(r, "bad/non_finite.yaml:8:10: $.starts[0].at[0]: ", {"'-.inf'", "not a finite number"});
  expect_problem(r, "bad/non_finite.yaml:12:13: $.goals[0].radius: ", {"'1e999'", "not a finite number"});
}

TEST(Validate, FewerThanThreeVertices) {
  const auto r = validate({"bad/too_few_vertices.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/too_few_vertices.yaml:5:14: $.obstacles[0].polygon: ", {"at least 3 vertices", "got 2"});
}

TEST(Validate, ZeroAreaCollinear) {
  const auto r = validate({"bad/zero_area.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/zero_area.yaml:5:14: $.obstacles[0].polygon: ", {"zero area", "collinear"});
}

TEST(Validate, SelfIntersectingBowTie) {
  const auto r = validate({"bad/bow_tie.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/bow_tie.yaml:5:14: $.obstacles[0].polygon: ", {"self-intersecting", "edge 0", "edge 2"});
}

TEST(Validate, ObstacleOutsideTheBoundary) {
  const auto r = validate({"bad/obstacle_outside.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/obstacle_outside.yaml:5:14: $.obstacles[0].polygon: ", {"in_the_car_park", "outside the boundary"});
}

TEST(Validate, ObstacleCrossingTheBoundary) {
  // The second obstacle stands against the wall (touching): that is fine.
  const auto r = validate({"bad/obstacle_crossing.yaml"});
  expect_invalid(r, 1);
  expect_problem(r, "bad/obstacle_crossing.yaml:5:14: $.obstacles[0].polygon: ", {"through_the_wall", "crosses the boundary"});
}

TEST(Validate, DuplicateIds) {
  const auto r = validate({"bad/duplicate_ids.yaml"});
  expect_invalid(r, 2);
  expect_problem(r, "bad/duplicate_ids.yaml:6:9: $.landmarks[1].id: ", {"duplicate landmark id 'sign'"});
  expect_problem(r, "bad/duplicate_ids.yaml:11:9: $.starts[1].id: ", {"duplicate start id 's1'"});
}

TEST(Validate, StartGoalLandmarkOutsideFreeSpace) {
  // `on_the_wall` sits on the boundary at (10, 4): accepted, so not reported.
  const auto r = validate({"bad/outside_free_space.yaml"});
  expect_invalid(r, 4);
  expect_problem(r, "bad/outside_free_space.yaml:10:9: $.landmarks[1].at: ", {"in_the_garden", "outside the free space"});
  expect_problem(r, "bad/outside_free_space.yaml:12:9: $.landmarks[2].at: ", {"inside_the_box", "outside the free space"});
  expect_problem(r, "bad/outside_free_space.yaml:15:9: $.starts[0].at: ", {"outdoors", "not in free space"});
  expect_problem(r, "bad/outside_free_space.yaml:18:9: $.goals[0].at: ", {"in_box", "not in free space"});
  EXPECT_EQ(r.err.find("on_the_wall"), std::string::npos) << r.err;
}

TEST(Validate, LandmarksOnWallsAndObstacleEdgesAreAccepted) {
  // good/minimal.yaml has landmarks on the boundary, an obstacle corner and an obstacle face.
  const auto r = validate({"good/minimal.yaml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(problem_lines(r).empty()) << r.err;
}

TEST(Validate, StartWithNoRoomForTheRobot) {
  const auto r = validate({"bad/no_room.yaml"});
  expect_invalid(r, 2);
  expect_problem(r, "bad/no_room.yaml:5:9: $.starts[0].at: ", {"wedged", "no room for the robot", "0.100"});
  expect_problem(r, "bad/no_room.yaml:10:9: $.goals[1].at: ", {"tight", "no room for the robot"});
}

TEST(Validate, NegativeOrZeroGoalRadius) {
  const auto r = validate({"bad/bad_radius.yaml"});
  expect_invalid(r, 2);
  expect_problem(r, "bad/bad_radius.yaml:9:13: $.goals[0].radius: ", {"must be at least 0.001 m", "got 0"});
  expect_problem(r, "bad/bad_radius.yaml:12:13: $.goals[1].radius: ", {"must be at least 0.001 m", "got -0.5"});
}

TEST(Validate, SeveralProblemsAreAllReportedInFileOrder) {
  const auto r = validate({"bad/several_problems.yaml"});
  expect_invalid(r, 4);
  const auto lines = problem_lines(r);
  ASSERT_EQ(lines.size(), 4u) << r.err;
  EXPECT_EQ(lines[0].rfind("bad/several_problems.yaml:5:14: $.obstacles[0].polygon: polygon is self-intersecting", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("bad/several_problems.yaml:9:13: $.landmarks[0].facing: expected a number", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("bad/several_problems.yaml:13:5: $.starts[0].colour: unknown key 'colour'", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("bad/several_problems.yaml:17:13: $.goals[0].radius: radius must be at least 0.001 m", 0), 0u) << lines[3];
}

TEST(Validate, SeveralFilesReportEachAndCountTheInvalid) {
  const auto r = validate({"good/minimal.yaml", "bad/bow_tie.yaml", "bad/no_such_file.yaml"});
  expect_invalid(r, 2);
  expect_problem(r, "bad/bow_tie.yaml:5:14: ", {"self-intersecting"});
  expect_problem(r, "bad/no_such_file.yaml:1:1: ", {"no such file"});
  EXPECT_NE(r.err.find("3 file(s) checked, 2 invalid"), std::string::npos) << r.err;
}

// --- pathological input: an error, never a crash -------------------------------

std::string deep_file(const std::string& name, const std::string& text) {
  static const std::string dir = temp_dir("validate-deep");
  return write_temp_file(dir, name, text);
}

TEST(Validate, DeepFlowNestingIsAnErrorNotACrash) {
  const std::string f = deep_file("deep_flow.yaml", "boundary: " + std::string(100000, '[') + "\n");
  const auto r = run_deixis({"validate", f});
  expect_invalid(r, 1);
  // 64 levels are allowed; the 65th `[` (column 11 + 64) is reported.
  expect_problem(r, f + ":1:75: $: ", {"nesting too deep"});
}

TEST(Validate, DeepFlowMappingNestingIsAnErrorNotACrash) {
  std::string t = "boundary: ";
  for (int i = 0; i < 100000; ++i) t += "{a: ";
  const std::string f = deep_file("deep_braces.yaml", t + "\n");
  const auto r = run_deixis({"validate", f});
  expect_invalid(r, 1);
  expect_problem(r, f + ":1:", {"$: nesting too deep"});
}

TEST(Validate, DeepBlockNestingIsAnErrorNotACrash) {
  std::string t;
  for (int i = 0; i < 1000; ++i) t += std::string(i, ' ') + "k" + std::to_string(i) + ":\n";
  const std::string f = deep_file("deep_block.yaml", t);
  const auto r = run_deixis({"validate", f});
  expect_invalid(r, 1);
  // Line 401 is the first one indented more than 400 columns.
  expect_problem(r, f + ":401:401: $: ", {"nesting too deep"});
}

TEST(Validate, DeepCompactSequenceNestingIsAnErrorNotACrash) {
  // `- - - - x` nests block sequences on a single line.
  std::string t = "boundary:\n";
  for (int i = 0; i < 100000; ++i) t += "- ";
  const std::string f = deep_file("deep_dashes.yaml", t + "x\n");
  const auto r = run_deixis({"validate", f});
  expect_invalid(r, 1);
  expect_problem(r, f + ":2:", {"$: nesting too deep"});
}

TEST(Validate, ModerateNestingIsReadNormally) {
  // 60 levels of flow nesting are below the limit: a normal type error, not "too deep".
  const std::string f = deep_file("nested60.yaml", "name: n\nboundary: " + std::string(60, '[') + std::string(60, ']') +
                                                       "\nstarts: []\ngoals: []\n");
  const auto r = run_deixis({"validate", f});
  expect_invalid(r, 1);
  expect_problem(r, f + ":2:12: $.boundary[0]: ", {"expected a point"});
  EXPECT_EQ(r.err.find("too deep"), std::string::npos) << r.err;
}

TEST(Validate, TruncatedAndCorruptedFilesNeverCrash) {
  // Every prefix cut of a valid file, and a few byte flips, give exit 0 or 1 with located lines.
  const std::string good = read_file(source_path(kEnvs + "/good/minimal.yaml"));
  ASSERT_FALSE(good.empty());
  const std::string dir = temp_dir("validate-cut");
  std::vector<std::string> files;
  for (size_t cut = 0; cut < good.size(); cut += 7) files.push_back(write_temp_file(dir, "cut" + std::to_string(cut) + ".yaml", good.substr(0, cut)));
  std::uint64_t x = 0x9E3779B97F4A7C15ull;  // splitmix64: deterministic flips
  auto next = [&] {
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::string junk = "[]{}:,-?&*!|>'\"%@`#\t\n 0.9e-+nan";
  for (int k = 0; k < 60; ++k) {
    std::string t = good;
    for (int m = 0; m < 3; ++m) t[next() % t.size()] = junk[next() % junk.size()];
    files.push_back(write_temp_file(dir, "flip" + std::to_string(k) + ".yaml", t));
  }
  std::vector<std::string> args{"validate", "--quiet"};
  args.insert(args.end(), files.begin(), files.end());
  const auto r = run_deixis(args);
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << "\n" << r.err;
  for (const auto& l : problem_lines(r)) {
    if (l.empty()) continue;
    EXPECT_EQ(l.rfind(dir, 0), 0u) << "not a located problem line: " << l;
    EXPECT_NE(l.find(": $"), std::string::npos) << "no key path: " << l;
  }
}

// --- usage errors: exit 2 -------------------------------------------------------

TEST(Validate, NoFilesIsAUsageError) {
  const auto r = run_deixis({"validate"});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(r.err.empty());
}

TEST(Validate, UnknownOptionIsAUsageError) {
  const auto r = validate({"--frobnicate", "good/minimal.yaml"});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

TEST(Validate, NoOrUnknownSubcommandIsAUsageError) {
  EXPECT_EQ(run_deixis({}).exit_code, 2);
  EXPECT_EQ(run_deixis({"valdiate", "x.yaml"}).exit_code, 2);
}

// --- the catalog -----------------------------------------------------------------

TEST(Validate, EveryCatalogEnvironmentIsValid) {
  std::vector<std::string> files;
  const fs::path dir = source_path("environments");
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") files.push_back("environments/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "environments/ holds no *.yaml: the catalog is missing";
  EXPECT_GE(files.size(), 8u) << "issue 2 asks for at least 8 environments";
  std::vector<std::string> args{"validate"};
  args.insert(args.end(), files.begin(), files.end());
  const auto r = run_deixis(args, source_dir());
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const auto& f : files) {
    const std::string stem = fs::path(f).stem().string();
    EXPECT_NE(r.out.find(stem), std::string::npos) << stem << " missing from the summary:\n" << r.out;
  }
}

// --- Release build: validation happens before CGAL ------------------------------

TEST(ReleaseBuild, NanVertexAndBowTieGiveErrorsNotSignals) {
#ifndef NDEBUG
  std::fprintf(stderr, "note: this is not a Release build; CGAL's own checks are active\n");
#endif
  auto r = validate({"bad/nan_vertex.yaml"});
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << (r.signal == SIGFPE ? " (SIGFPE)" : "");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expect_problem(r, "bad/nan_vertex.yaml:2:34: $.boundary[2][1]: ", {"'.NaN'", "not a finite number"});

  r = validate({"bad/bow_tie_boundary.yaml"});
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expect_problem(r, "bad/bow_tie_boundary.yaml:2:11: $.boundary: ", {"self-intersecting"});
}

}  // namespace
}  // namespace deixis::test
