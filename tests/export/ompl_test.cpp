// The OMPL round trip: deixis export --format ompl writes benchmark logs that
// OMPL's own ompl_benchmark_statistics loads into its SQLite database, with
// one experiment per pair, one planner per primitive set, one run per
// execution and our values in the run columns.
#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deixis/export/ompl.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::exports {
namespace {

namespace fs = std::filesystem;
using test::sample_meta;
using test::sample_task;

// OMPL's script: ompl-demos installs it as ompl_benchmark_statistics (scripts/install-deps --with ompl).
std::string ompl_script() {
  for (const char* p : {"/usr/bin/ompl_benchmark_statistics", "/usr/local/bin/ompl_benchmark_statistics",
                        "/usr/share/ompl/demos/ompl_benchmark_statistics.py"})
    if (fs::exists(p)) return p;
  return "";
}

using Rows = std::vector<std::vector<std::string>>;
Rows query(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sqlite3_errmsg(h) << "\n" << sql;
  Rows out;
  while (s && sqlite3_step(s) == SQLITE_ROW) {
    std::vector<std::string> r;
    for (int i = 0; i < sqlite3_column_count(s); ++i) {
      const auto* t = sqlite3_column_text(s, i);
      r.emplace_back(t ? reinterpret_cast<const char*>(t) : "NULL");
    }
    out.push_back(r);
  }
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

TEST(OmplExport, OmplsOwnScriptLoadsTheLogs) {
  const std::string script = ompl_script();
  if (script.empty()) GTEST_SKIP() << "ompl_benchmark_statistics is not installed (Debian package ompl-demos: "
                                      "scripts/install-deps --with ompl)";
  const auto dir = test::temp_dir("ompl");
  auto a = sample_task({.set = "paper"});                       // 2 of 3 reached, 1 collision
  auto b = sample_task({.set = "full", .successes = 3});        // same pair, another set
  auto c = sample_task({.goal = "far", .set = "paper", .plan_status = "unreachable", .successes = 0});
  for (auto& e : c.episodes) e.outcome = "unreachable", e.failed_command = -1, e.failure_x = e.failure_y = NAN;
  {
    auto s = store::ResultStore::open(dir + "/r.db", sample_meta("unit", R"({"seed": 7, "repetitions": 3,
        "episode": {"max_time_s": 900, "max_steps": 200000}, "primitive_sets": {"paper": ["approach", "pass_left"],
        "full": ["approach", "pass_left", "go_between"]}, "planner": {"max_expansions": 60}})"));
    s.write_tasks({a, b, c});
  }
  const auto db = store::ResultStore::open_read_only(dir + "/r.db");
  const auto logs = ompl_logs(db);
  ASSERT_EQ(logs.size(), 2u);  // two pairs: door->chair, door->far
  fs::create_directories(dir + "/logs");
  std::string args;
  for (const auto& [name, text] : logs) {
    std::ofstream(dir + "/logs/" + name) << text;
    args += " '" + dir + "/logs/" + name + "'";
  }
  const std::string out_db = dir + "/benchmark.db";
  const std::string cmd = "cd '" + dir + "' && python3 '" + script + "' -d '" + out_db + "'" + args + " > script.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << test::read_file(dir + "/script.log");

  // Experiments: one per pair, named by environment, start and goal, with their identity as properties.
  const auto exps = query(out_db, "SELECT name, environment, start, goal, runcount, seed FROM experiments ORDER BY name");
  ASSERT_EQ(exps.size(), 2u);
  EXPECT_EQ(exps[0], (std::vector<std::string>{"room.door.chair", "room", "door", "chair", "3", "7"}));
  EXPECT_EQ(exps[1][0], "room.door.far");
  // Planners: one per primitive set.
  const auto planners = query(out_db, "SELECT DISTINCT name FROM plannerConfigs ORDER BY name");
  EXPECT_EQ(planners, (Rows{{"full"}, {"paper"}}));
  // Runs: one per execution, with success, time, lengths, SPL, clearance and planning figures.
  const auto runs = query(out_db,
                          "SELECT p.name, r.repetition, r.solved, r.time, r.solution_length, r.spl, "
                          "r.solution_clearance, r.plan_expansions, r.plan_found, r.reference_length, r.seed, "
                          "r.failed_primitive, e.description FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                          "JOIN experiments x ON x.id = r.experimentid JOIN enums e ON e.name = 'outcome' AND "
                          "e.value = r.outcome WHERE x.name = 'room.door.chair' ORDER BY p.name, r.repetition");
  ASSERT_EQ(runs.size(), 6u);
  const auto& paper2 = runs[5];  // paper, repetition 2: the collision
  EXPECT_EQ(paper2[0], "paper");
  EXPECT_EQ(paper2[1], "2");
  EXPECT_EQ(paper2[2], "0");
  EXPECT_DOUBLE_EQ(std::stod(paper2[3]), a.episodes[2].sim_time_s);
  EXPECT_DOUBLE_EQ(std::stod(paper2[4]), a.episodes[2].path_length_m);
  EXPECT_DOUBLE_EQ(std::stod(paper2[5]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(paper2[6]), a.episodes[2].min_clearance_m);
  EXPECT_EQ(paper2[7], std::to_string(a.plan.expansions));
  EXPECT_EQ(paper2[8], "1");
  EXPECT_DOUBLE_EQ(std::stod(paper2[9]), 5.25);
  EXPECT_EQ(paper2[10], std::to_string(a.episodes[2].seed));  // every digit: stored as text
  EXPECT_EQ(paper2[11], "go_between");
  EXPECT_EQ(paper2[12], "collision");
  EXPECT_EQ(runs[3][2], "1");  // paper repetition 0 reached
  EXPECT_DOUBLE_EQ(std::stod(runs[3][5]), a.episodes[0].spl);
  // The unreachable pair: runs that never executed have no length or clearance (NULL, not 0).
  const auto never = query(out_db,
                           "SELECT r.solved, r.solution_length, r.solution_clearance, r.reference_length FROM runs r "
                           "JOIN experiments x ON x.id = r.experimentid WHERE x.name = 'room.door.far'");
  ASSERT_EQ(never.size(), 3u);
  EXPECT_EQ(never[0], (std::vector<std::string>{"0", "NULL", "NULL", "NULL"}));
}

}  // namespace
}  // namespace deixis::exports
