// Issue 8, item 2: every class of bad experiment, through the real binary.
// Each must be an error naming FILE:LINE:COL and the key path, exit 1, and
// write nothing: no database (given with --db or the default results/NAME.db),
// no results folder, nothing beside the experiment file. `validate` gives the
// same located line. (The loader's own unit tests: tests/experiment.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

const std::string kUTrap = source_path("environments/u_trap.yaml");
const std::string kCatalog = source_path("catalog");

// Lines 1-4 of every case; a case adds lines or replaces one of them.
std::vector<std::string> base_lines() {
  return {"name: bad", "environments: [" + kUTrap + "]", "primitive_sets: [paper]", "repetitions: 1"};
}

struct BadCase {
  std::string name;
  std::vector<std::pair<int, std::string>> replace;  // (1-based line, text)
  std::vector<std::string> extra;                    // appended after line 4
  int line;                                          // where the error is
  std::string token;                                 // its column: the last occurrence of this on that line
  std::string path;                                  // the key path
  std::string words;                                 // part of the message
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

class BadExperiment : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadExperiment, IsALocatedErrorExitOneAndWritesNothing) {
  const BadCase& c = GetParam();
  auto lines = base_lines();
  for (const auto& [n, text] : c.replace) lines.at(n - 1) = text;
  for (const auto& x : c.extra) lines.push_back(x);
  const std::string text = joined(lines);
  const std::string edir = temp_dir("bad-exp");
  const std::string exp = write_temp_file(edir, "exp.yaml", text);
  ASSERT_GE(c.line, 1);
  ASSERT_LE(c.line, static_cast<int>(lines.size()));
  const auto col = lines[c.line - 1].rfind(c.token);
  ASSERT_NE(col, std::string::npos) << "test bug: '" << c.token << "' is not on line " << c.line;
  const std::string want = exp + ":" + std::to_string(c.line) + ":" + std::to_string(col + 1) + ": " + c.path + ": ";

  auto expect_located = [&](const RunResult& r, const char* what) {
    EXPECT_EQ(r.signal, 0) << what << ": killed by signal " << r.signal;
    EXPECT_EQ(r.exit_code, 1) << what << "\n" << r.err;
    std::istringstream in(r.err);
    bool found = false;
    for (std::string l; std::getline(in, l);)
      found = found || (l.rfind(want, 0) == 0 && l.find(c.words) != std::string::npos);
    EXPECT_TRUE(found) << what << ": want a line starting with\n  " << want << "\nholding '" << c.words
                       << "'; stderr:\n" << r.err << "\nexperiment:\n" << text;
  };

  // The default database: results/bad.db under the working folder.
  const std::string work = temp_dir("bad-exp-cwd");
  auto r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--progress", "none"}, in_dir(work));
  expect_located(r, "run");
  EXPECT_TRUE(folder_listing(work).empty()) << "run wrote into its working folder:\n" << joined(folder_listing(work));
  // An explicit database.
  r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--db", work + "/x.db", "--progress", "none"}, in_dir(work));
  expect_located(r, "run --db");
  EXPECT_TRUE(folder_listing(work).empty()) << joined(folder_listing(work));
  // A dry run checks the same way.
  r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--dry-run"}, in_dir(work));
  expect_located(r, "run --dry-run");
  // validate: the same located problem.
  r = run_deixis_with({"validate", exp, "--catalog", kCatalog}, in_dir(work));
  expect_located(r, "validate");
  EXPECT_TRUE(folder_listing(work).empty()) << joined(folder_listing(work));
  EXPECT_EQ(folder_listing(edir), std::vector<std::string>{"exp.yaml"});
  EXPECT_FALSE(fs::exists(fs::path(edir).parent_path() / "evil.db"));
}

const std::vector<BadCase> kCases = {
    // unknown names
    {"UnknownPrimitiveSet", {{3, "primitive_sets: [paper, teleport]"}}, {}, 3, "teleport", "$.primitive_sets[1]",
     "no primitive set named 'teleport'"},
    {"UnknownRobot", {}, {"robot: crisman1994"}, 5, "crisman1994", "$.robot", "no robot named 'crisman1994'"},
    {"MissingRobotFile", {}, {"robot: /nonexistent/robot.yaml"}, 5, "/nonexistent", "$.robot", "does not exist"},
    {"UnknownEnvironment", {{2, "environments: [" + kUTrap + ", atlantis]"}}, {}, 2, "atlantis", "$.environments[1]",
     "no environment named 'atlantis'"},
    {"MissingEnvironmentFile", {{2, "environments: [/nonexistent/room.yaml]"}}, {}, 2, "/nonexistent",
     "$.environments[0]", "does not exist"},
    {"InvalidEnvironment", {{2, "environments: [" + source_path("tests/data/envs/bad/bow_tie.yaml") + "]"}}, {}, 2,
     source_path("tests/data/envs/bad/bow_tie.yaml"), "$.environments[0]", "is invalid"},
    {"GlobMatchingNothing", {{2, "environments: [" + kUTrap + ", \"nothere/*.yaml\"]"}}, {}, 2, "\"nothere",
     "$.environments[1]", "matches no file"},
    {"UnknownSweepParameterPath", {}, {"sweep:", "  robot.warp: [1, 2]"}, 6, "[1, 2]", "$.sweep.robot.warp",
     "unknown robot parameter"},
    {"UnknownPrimitiveInParameterPath", {}, {"sweep:", "  primitives.teleport.timeout_s: [5]"}, 6, "[5]",
     "$.sweep.primitives.teleport.timeout_s", "teleport"},
    {"UnknownFixedParameterPath", {}, {"params:", "  primitives.approach.stop: 1"}, 6, "1",
     "$.params.primitives.approach.stop", "unknown primitive parameter"},
    {"UnknownStartId", {}, {"starts: [west, nowhere]"}, 5, "nowhere", "$.starts[1]", "start 'nowhere'"},
    {"UnknownGoalId", {}, {"goals: [behind_u, moon]"}, 5, "moon", "$.goals[1]", "goal 'moon'"},
    // sweep values
    {"SweepValueOfTheWrongType", {}, {"sweep:", "  robot.max_speed: [1, fast]"}, 6, "fast",
     "$.sweep.robot.max_speed[1]", "expected a number"},
    {"SweepValueQuotedNumber", {}, {"sweep:", "  robot.max_speed: [1, \"2\"]"}, 6, "\"2\"",
     "$.sweep.robot.max_speed[1]", "quoted string"},
    {"SweepValuesNotAList", {}, {"sweep:", "  robot.max_speed: 2"}, 6, "2", "$.sweep.robot.max_speed",
     "expected a list"},
    {"SweepValueNaN", {}, {"sweep:", "  robot.max_speed: [1, .nan]"}, 6, ".nan", "$.sweep.robot.max_speed[1]",
     "not a finite number"},
    {"SweepValueInfinite", {}, {"sweep:", "  robot.max_speed: [.inf]"}, 6, ".inf", "$.sweep.robot.max_speed[0]",
     "not a finite number"},
    {"SweepValueOutOfRange", {}, {"sweep:", "  robot.max_speed: [1, -2]"}, 6, "-2", "$.sweep.robot.max_speed[1]",
     "max_speed"},
    {"SweepValueOutOfRangeForAPrimitive", {}, {"sweep:", "  primitives.approach.timeout_s: [0]"}, 6, "0",
     "$.sweep.primitives.approach.timeout_s[0]", "timeout_s"},
    {"SweepValueListedTwice", {}, {"sweep:", "  robot.max_speed: [1, 2, 1]"}, 6, "1", "$.sweep.robot.max_speed[2]",
     "listed twice"},
    {"SweptRadiusLeavesNoRoomInAnEnvironment", {}, {"sweep:", "  robot.radius: [0.25, 3]"}, 2, kUTrap,
     "$.environments[0]", "no room for this experiment's robot"},
    // empty selections
    {"EmptySweep", {}, {"sweep: {}"}, 5, "{}", "$.sweep", "the sweep is empty"},
    {"EmptySweepValues", {}, {"sweep:", "  robot.max_speed: []"}, 6, "[]", "$.sweep.robot.max_speed",
     "at least one value"},
    {"EmptyEnvironments", {{2, "environments: []"}}, {}, 2, "[]", "$.environments", "at least one"},
    {"EmptyPrimitiveSets", {{3, "primitive_sets: []"}}, {}, 3, "[]", "$.primitive_sets", "at least one"},
    {"EmptyStarts", {}, {"starts: []"}, 5, "[]", "$.starts", "selects nothing"},
    // counts and budgets
    {"ZeroRepetitions", {{4, "repetitions: 0"}}, {}, 4, "0", "$.repetitions", "between 1 and"},
    {"FractionalRepetitions", {{4, "repetitions: 1.5"}}, {}, 4, "1.5", "$.repetitions", "whole number"},
    {"ZeroExpansionBudget", {}, {"planner:", "  max_expansions: 0"}, 6, "0", "$.planner.max_expansions", "between 1 and"},
    {"ZeroStepBudget", {}, {"episode:", "  max_steps: 0"}, 6, "0", "$.episode.max_steps", "between 1 and"},
    {"NaNTimeBudget", {}, {"episode:", "  max_time_s: .nan"}, 6, ".nan", "$.episode.max_time_s", "not a finite number"},
    // structure
    {"UnknownKey", {}, {"repetition: 4"}, 5, "repetition", "$.repetition", "did you mean 'repetitions'"},
    {"UnsafeExperimentName", {{1, "name: ../evil"}}, {}, 1, "../evil", "$.name", "not a valid experiment name"},
};

INSTANTIATE_TEST_SUITE_P(Cases, BadExperiment, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

// --param comes from the command line, which has no line: the message names
// it. An unknown path or a value the parameter refuses is bad input (exit 1);
// text that is not KEY=NUMBER is a usage error (exit 2).
TEST(BadExperimentParam, BadCommandLineParametersWriteNothing) {
  const std::string work = temp_dir("bad-exp-cwd");
  const std::string exp = write_temp_file(temp_dir("bad-exp"), "exp.yaml", joined(base_lines()));
  for (const char* p : {"robot.warp=9", "robot.max_speed=-1", "primitives.approach.timeout_s=0"}) {
    const auto r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--param", p, "--progress", "none"}, in_dir(work));
    EXPECT_EQ(r.exit_code, 1) << p << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("--param: " + std::string(p).substr(0, std::string(p).find('=')) + ": ", 0), 0u)
        << p << "\n" << r.err;
    EXPECT_TRUE(folder_listing(work).empty()) << p << "\n" << joined(folder_listing(work));
  }
  for (const char* p : {"robot.max_speed=nan", "robot.max_speed=fast", "robot.max_speed"}) {
    const auto r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--param", p, "--progress", "none"}, in_dir(work));
    EXPECT_EQ(r.exit_code, 2) << p << "\n" << r.err;
    EXPECT_NE(r.err.find("robot.max_speed"), std::string::npos) << p << "\n" << r.err;
    EXPECT_TRUE(folder_listing(work).empty()) << p << "\n" << joined(folder_listing(work));
  }
}

// Every problem of a file is reported, not only the first.
TEST(BadExperimentParam, SeveralProblemsAreAllReported) {
  const std::string work = temp_dir("bad-exp-cwd");
  const std::string exp =
      write_temp_file(temp_dir("bad-exp"), "exp.yaml",
                      "name: bad\nenvironments: [" + kUTrap + ", atlantis]\nprimitive_sets: [teleport]\nrepetitions: 0\n"
                      "sweep:\n  robot.max_speed: [.nan]\n");
  const auto r = run_deixis_with({"run", exp, "--catalog", kCatalog, "--progress", "none"}, in_dir(work));
  EXPECT_EQ(r.exit_code, 1);
  for (const char* k : {":2:", ":3:", ":4:", ":6:"}) EXPECT_NE(r.err.find(exp + k), std::string::npos) << k << "\n" << r.err;
  EXPECT_TRUE(folder_listing(work).empty());
}

}  // namespace
}  // namespace deixis::test
