// What the loader fuzzer (fuzz/loaders_fuzz.cpp) found, each kept fixed on the
// real loaders: the input, from tests/data/fuzz/ where it is a file, must end
// in one clear, located problem from every loader (docs/fuzzing.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "deixis/load/any_file.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "support/test_paths.hpp"

namespace deixis::load {
namespace {

struct Answer {
  const char* loader;
  bool ok;
  Diagnostics problems;
};

ExperimentOptions checkout() {
  ExperimentOptions opt;
  opt.catalog_dir = test::source_path("catalog");
  opt.environments_dir = test::source_path("environments");
  return opt;
}

// The file through every loader, as `deixis validate` and `deixis run` read it.
std::vector<Answer> every_loader(const std::string& file) {
  std::vector<Answer> out;
  auto e = check_environment_file(file);
  out.push_back({"environment", e.env.has_value(), e.problems});
  auto r = check_robot_file(file);
  out.push_back({"robot", r.robot.has_value(), r.problems});
  auto c = check_primitive_catalog_file(file);
  out.push_back({"primitive catalog", c.catalog.has_value(), c.problems});
  auto x = check_experiment_file(file, checkout());
  out.push_back({"experiment", x.spec.has_value(), x.problems});
  auto a = check_any_file(file, checkout().catalog_dir, checkout().environments_dir);
  out.push_back({"any", a.ok, a.problems});
  return out;
}

// Exactly one problem, at line:col of file, about the whole file ($), holding every word.
void expect_one_problem(const std::vector<Answer>& answers, const std::string& file, int line, int col,
                        const std::vector<std::string>& words) {
  for (const auto& a : answers) {
    SCOPED_TRACE(a.loader);
    EXPECT_FALSE(a.ok);
    ASSERT_EQ(a.problems.size(), 1u) << join_lines(a.problems);
    const auto& p = a.problems[0];
    EXPECT_EQ(p.file, file);
    EXPECT_EQ(p.line, line) << p.str();
    EXPECT_EQ(p.column, col) << p.str();
    EXPECT_EQ(p.path, "$") << p.str();
    for (const auto& w : words) EXPECT_NE(p.message.find(w), std::string::npos) << "'" << w << "' missing: " << p.str();
  }
}

// --- the YAML parser -------------------------------------------------------------

// Was: a hang, growing without bound (yaml-cpp 0.7's LoadAll never consumed the ',').
TEST(FuzzFindings, StrayCommaWhereADocumentStartsIsAnError) {
  const auto file = test::source_path("tests/data/fuzz/stray_comma.yaml");
  expect_one_problem(every_loader(file), file, 3, 1, {"malformed YAML", "unexpected ','"});
}

TEST(FuzzFindings, StrayCommaAfterADocumentIsAnError) {
  for (const std::string text : {"[1, 2]\n,\n", "a: 1\n...\n,\n", "&x ,\n", "boundary: []\n---\n,\n"}) {
    SCOPED_TRACE(text);
    const auto c = check_environment_text(text, "t.yaml");
    EXPECT_FALSE(c.env);
    ASSERT_EQ(c.problems.size(), 1u) << join_lines(c.problems);
    EXPECT_NE(c.problems[0].message.find("unexpected ','"), std::string::npos) << c.problems[0].str();
  }
}

// The bounded document loop keeps LoadAll's rules: one document, '---' markers alone are fine.
TEST(FuzzFindings, DocumentMarkersKeepTheirMeaning) {
  const std::string env = "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\nstarts: [{id: s, at: [1, 1]}]\ngoals: [{id: g, at: [9, 7]}]\n";
  EXPECT_TRUE(check_environment_text("---\n" + env + "...\n---\n", "t.yaml").env);
  const auto two = check_environment_text(env + "---\n---\nname: second\n", "t.yaml");
  ASSERT_EQ(two.problems.size(), 1u) << join_lines(two.problems);
  EXPECT_EQ(two.problems[0].line, 6);
  EXPECT_NE(two.problems[0].message.find("second YAML document"), std::string::npos);
}

// --- aliases ---------------------------------------------------------------------

// Was: stack overflow (SIGSEGV) in the robot loader, which recursed through the cycle.
TEST(FuzzFindings, AliasInsideTheNodeItNamesIsAnError) {
  const auto file = test::source_path("tests/data/fuzz/alias_cycle.yaml");
  expect_one_problem(every_loader(file), file, 3, 4, {"alias inside the node it names"});
}

// Was: a hang (2^24 leaves walked, each an "unknown robot parameter" with a suggestion).
TEST(FuzzFindings, AliasesThatExpandExponentiallyAreAnError) {
  const auto file = test::source_path("tests/data/fuzz/alias_laughs.yaml");
  const auto answers = every_loader(file);
  ASSERT_FALSE(answers[0].problems.empty());
  const auto& p = answers[0].problems[0];
  expect_one_problem(answers, file, p.line, p.column, {"aliases expand this file to more than 100000 nodes"});
  EXPECT_GE(p.line, 3) << p.str();  // at one of the aliased maps, not at the top
}

// The same bound keeps an environment that repeats one big polygon by alias from
// validating it thousands of times (quadratic in the file's size).
TEST(FuzzFindings, AliasRepeatingABigPolygonIsAnError) {
  std::string ring = "[";
  for (int i = 0; i < 500; ++i) ring += "[" + std::to_string(1 + i * 0.01) + ", 1], ";
  ring += "[5, 4], [1, 4]]";
  std::string text = "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\nobstacles:\n  - {id: o0, polygon: &big " + ring + "}\n";
  for (int i = 1; i < 2000; ++i) text += "  - {id: o" + std::to_string(i) + ", polygon: *big}\n";
  text += "starts: [{id: s, at: [0.5, 7]}]\ngoals: [{id: g, at: [9, 7]}]\n";
  const auto c = check_environment_text(text, "t.yaml");
  EXPECT_FALSE(c.env);
  ASSERT_EQ(c.problems.size(), 1u) << join_lines(c.problems);
  EXPECT_NE(c.problems[0].message.find("aliases expand this file"), std::string::npos) << c.problems[0].str();
}

// Anchors and aliases used as intended still load.
TEST(FuzzFindings, ModestAliasesStillLoad) {
  const auto c = check_environment_text(
      "boundary: &room [[0, 0], [10, 0], [10, 8], [0, 8]]\n"
      "landmarks:\n"
      "  - {id: lamp, at: &corner [9, 7]}\n"
      "starts: [{id: s, at: [1, 1]}]\n"
      "goals: [{id: g, at: *corner}, {id: h, at: *corner, radius: 2}]\n",
      "t.yaml");
  ASSERT_TRUE(c.env) << join_lines(c.problems);
  EXPECT_EQ(c.env->goals[0].at, c.env->landmarks[0].at);
  EXPECT_EQ(c.env->goals[1].radius, 2.0);
}

// --- the experiment's size --------------------------------------------------------

// Was: the loader expanded every task to check there was one (12.7 GB and more
// than 5 minutes for a 10 kB file of 56 million tasks); now the tasks are counted.
TEST(FuzzFindings, ExperimentOfMillionsOfTasksIsAnErrorBeforeExpanding) {
  const auto file = test::source_path("tests/data/fuzz/huge_sweep.yaml");
  const auto c = check_experiment_file(file, checkout());
  EXPECT_FALSE(c.spec);
  ASSERT_EQ(c.problems.size(), 1u) << join_lines(c.problems);
  const auto& p = c.problems[0];
  EXPECT_EQ(p.file, file);
  EXPECT_EQ(p.line, 5) << p.str();
  EXPECT_EQ(p.path, "$") << p.str();
  for (const std::string w : {"2160000 tasks", "10000 sweep points", "72 start-goal pairs", "3 primitive sets",
                              "more than 1000000"})
    EXPECT_NE(p.message.find(w), std::string::npos) << "'" << w << "' missing: " << p.str();
}

// The count honours starts: and goals: as the expansion does: the same grid over
// one pair and one set is 10000 tasks, and loads.
TEST(FuzzFindings, TaskCountFollowsTheSelectedPairs) {
  std::string text = test::read_file(test::source_path("tests/data/fuzz/huge_sweep.yaml"));
  text.replace(text.find("environments: ["), std::string("environments: [living_room, office_suite, planetary_rock_field]").size(),
               "environments: [living_room]");
  text.replace(text.find("primitive_sets: ["), std::string("primitive_sets: [approach_only, paper, full]").size(),
               "primitive_sets: [approach_only]");
  const auto env = check_environment_file(test::source_path("environments/living_room.yaml"));
  ASSERT_TRUE(env.env);
  text += "starts: [" + env.env->starts[0].id + "]\ngoals: [" + env.env->goals[0].id + "]\n";
  const auto c = check_experiment_text(text, "t.yaml", checkout());
  ASSERT_TRUE(c.spec) << join_lines(c.problems);
  EXPECT_EQ(c.spec->sweep.size(), 2u);
}

}  // namespace
}  // namespace deixis::load
