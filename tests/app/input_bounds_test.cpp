// Bounds and words at the edges of the input formats and options (issue 19's
// nits), through the real binary: each is refused with a plain message at
// its place, or accepted and written safely.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

using test::run_deixis;

bool has_line(const std::string& err, const std::string& prefix, const std::string& words) {
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(prefix, 0) == 0 && l.find(words) != std::string::npos) return true;
  return false;
}

// An open field with one landmark; `extra` is appended (more landmarks, starts, goals).
std::string field(const std::string& label, const std::string& goal_radius = "1.5") {
  return "name: field\n"
         "boundary: [[-10, -10], [25, -10], [25, 20], [-10, 20]]\n"
         "landmarks:\n"
         "  - {id: target, label: \"" + label + "\", at: [10, 7]}\n"
         "  - {id: post, at: [10, -5]}\n"
         "starts:\n"
         "  - {id: origin, at: [0, 0], heading: 0}\n"
         "goals:\n"
         "  - {id: at_target, at: [10, 7], radius: " + goal_radius + "}\n";
}

std::string experiment_on(const std::string& env, const std::string& extra = "") {
  return "name: bounds\nenvironments: [" + env + "]\nprimitive_sets: [approach_only]\nrobot: crisman1993\n"
         "repetitions: 1\nseed: 7\nplanner: {max_commands: 1, max_expansions: 10}\n" + extra;
}

TEST(InputBounds, IdsMustBeWordsOfTheCommandsGrammar) {
  const auto dir = test::temp_dir("bounds-ids");
  const auto f = test::write_temp_file(dir, "ids.yaml",
                                       "name: ids\n"                                               // 1
                                       "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n"            // 2
                                       "landmarks:\n"                                              // 3
                                       "  - {id: \"a;approach:b\", at: [5, 8]}\n"                  // 4
                                       "  - {id: \"jamb:1\", at: [10, 4]}\n"                       // 5
                                       "  - {id: \"tv set\", at: [0, 4]}\n"                        // 6
                                       "starts:\n"                                                 // 7
                                       "  - {id: \"s;1\", at: [1, 1]}\n"                           // 8
                                       "goals:\n"                                                  // 9
                                       "  - {id: \"g+2\", at: [9, 7]}\n"                           // 10
                                       "  - {id: \"far away\", at: [8, 7]}\n");                    // 11
  const auto r = run_deixis({"validate", f});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":4:", "$.landmarks[0].id: landmark id must not contain ';'")) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":5:", "$.landmarks[1].id: landmark id must not contain ':'")) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":6:", "$.landmarks[2].id: landmark id must not contain a space")) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":8:", "$.starts[0].id: start id must not contain ';'")) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":10:", "$.goals[0].id: goal id must not contain '+'")) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":11:", "$.goals[1].id: goal id must not contain a space")) << r.err;
}

TEST(InputBounds, AGoalRadiusBelowAMillimetreIsRefusedWithItsUnit) {
  const auto dir = test::temp_dir("bounds-radius");
  const auto f = test::write_temp_file(dir, "tiny_goal.yaml", field("Target", "1e-300"));
  const auto r = run_deixis({"validate", f});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has_line(r.err, f + ":9:", "$.goals[0].radius: radius must be at least 0.001 m, got 1e-300 m")) << r.err;
  const auto ok = test::write_temp_file(dir, "mm_goal.yaml", field("Target", "0.001"));
  EXPECT_EQ(run_deixis({"validate", ok}).exit_code, 0);
}

TEST(InputBounds, GoBetweenOneLandmarkAndItselfIsRefused) {
  const auto dir = test::temp_dir("bounds-between");
  const auto f = test::write_temp_file(dir, "field.yaml", field("Target"));
  const auto r = run_deixis({"episode", "--env", f, "--start", "origin", "--commands", "go_between:target+target"},
                           test::source_dir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("go_between takes 2 different landmarks, got 'target' twice"), std::string::npos) << r.err;
  const auto two = run_deixis({"episode", "--env", f, "--start", "origin", "--commands", "go_between:target+post"},
                             test::source_dir());
  EXPECT_NE(two.exit_code, 2) << two.err;  // runs (exit 1 is the episode's failure, not a refusal)
  EXPECT_EQ(two.err.find("different landmarks"), std::string::npos) << two.err;
}

TEST(InputBounds, ASeedPastItsBoundIsOutOfRangeNotAFraction) {
  const auto dir = test::temp_dir("bounds-seed");
  const std::string env = test::source_path("tests/data/sim/empty_field.yaml");
  for (const auto& [seed, says] : std::vector<std::pair<std::string, std::string>>{
           {"9000000000000001", "$.seed: must be between 0 and 9000000000000000, got 9000000000000001"},
           {"99999999999999999999", "$.seed: '99999999999999999999' is out of range"},
           {"1e17", "$.seed: '1e17' is out of range"},
           {"7.5", "$.seed: expected a whole number, got '7.5'"}}) {
    std::string text = experiment_on(env);
    text.replace(text.find("seed: 7"), 7, "seed: " + seed);
    const auto f = test::write_temp_file(dir, "e.yaml", text);
    const auto r = run_deixis({"validate", f}, test::source_dir());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << seed << ": " << r.err;
  }
  std::string text = experiment_on(env);
  text.replace(text.find("seed: 7"), 7, "seed: 9000000000000000");
  EXPECT_EQ(run_deixis({"validate", test::write_temp_file(dir, "e.yaml", text)}, test::source_dir()).exit_code, 0);
}

TEST(InputBounds, MaxAttemptsZeroIsAPlainUsageError) {
  const auto r = run_deixis({"run", test::source_path("experiments/smoke.yaml"), "--max-attempts", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--max-attempts: must be a whole number of at least 1"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("1797"), std::string::npos) << r.err;
}

// More threads than the machine gives: the threads used are recorded, and said.
TEST(InputBounds, ThreadsBeyondTheMachineAreRecordedAsUsed) {
  const auto dir = test::temp_dir("bounds-threads");
  const std::string db = dir + "/t.db";
  const auto r = run_deixis({"run", test::source_path("experiments/smoke.yaml"), "--db", db, "--threads", "100000",
                             "--progress", "none", "--summary-json", dir + "/s.json"},
                            test::source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int used = nlohmann::json::parse(test::read_file(dir + "/s.json")).at("threads").get<int>();
  EXPECT_GE(used, 1);
  EXPECT_LT(used, 100000);
  EXPECT_NE(r.err.find("--threads 100000: using " + std::to_string(used)), std::string::npos) << r.err;
  const auto runs = store::ResultStore::open_read_only(db).runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(runs[0].details_json).at("threads").get<int>(), used);
}

// Labels may hold line breaks, CR included; every CSV cell that holds one is
// quoted, and records end in LF (docs/reports.md).
TEST(InputBounds, ALabelWithACarriageReturnIsAcceptedAndWrittenSafely) {
  const auto dir = test::temp_dir("bounds-label");
  const auto env = test::write_temp_file(dir, "field.yaml", field("Target\\r\\nsign"));
  const auto v = run_deixis({"validate", env});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const auto exp = test::write_temp_file(dir, "e.yaml", experiment_on(env));
  ASSERT_EQ(run_deixis({"run", exp, "--db", dir + "/l.db", "--progress", "none"}, test::source_dir()).exit_code, 0);
  ASSERT_EQ(run_deixis({"report", dir + "/l.db", "--out", dir + "/rep"}).exit_code, 0);
  const std::string tasks = test::read_file(dir + "/rep/tasks.csv");
  EXPECT_NE(tasks.find("Target\r\nsign"), std::string::npos);
  for (const char* name : {"tasks.csv", "episodes.csv", "coverage.csv"}) {
    const std::string text = test::read_file(dir + "/rep/" + name);
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '"') quoted = !quoted;  // "" inside a quoted field toggles twice
      if (!quoted) EXPECT_NE(text[i], '\r') << name << ": a CR outside a quoted field at byte " << i;
    }
    const auto rows = test::parse_csv(text);
    ASSERT_GE(rows.size(), 2u) << name;
    for (const auto& row : rows) EXPECT_EQ(row.size(), rows.front().size()) << name;
  }
  bool found = false;
  for (const auto& row : test::parse_csv(tasks))
    for (const auto& cell : row) found = found || cell.find("Target\r\nsign") != std::string::npos;
  EXPECT_TRUE(found) << "the label reads back whole from its cell";
}

TEST(InputBounds, TheEpisodeCountHasASaneBoundThatCanBeRaised) {
  const auto dir = test::temp_dir("bounds-episodes");
  const std::string all = "environments/*.yaml";
  // Every environment's pairs, 100,000 repetitions: more than 10,000,000 episodes.
  std::string text = experiment_on(all);
  text.replace(text.find("repetitions: 1"), 14, "repetitions: 100000");
  const auto big = test::write_temp_file(dir, "big.yaml", text);
  auto r = run_deixis({"run", big, "--dry-run"}, test::source_dir());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(has_line(r.err, big + ":1:1: $: the experiment has ", "repetitions), more than the bound of 10000000: "
                                                                    "set max_episodes higher in the experiment"))
      << r.err;
  const auto raised = test::write_temp_file(dir, "raised.yaml", text + "max_episodes: 1000000000\n");
  r = run_deixis({"run", raised, "--dry-run"}, test::source_dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"run", big, "--dry-run", "--max-episodes", "1000000000"}, test::source_dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A bound given with the command applies to a small experiment too.
  r = run_deixis({"run", test::source_path("experiments/smoke.yaml"), "--dry-run", "--max-episodes", "10"},
                 test::source_dir());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the experiment has 16 episodes (8 tasks x 2 repetitions), more than the bound of 10 given "
                       "with the command"),
            std::string::npos)
      << r.err;
  r = run_deixis({"run", big, "--dry-run", "--max-episodes", "0"}, test::source_dir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
}  // namespace deixis
