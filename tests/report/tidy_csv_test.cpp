// The tables as pandas or R read them: numeric columns parse as numbers,
// an empty cell means undefined, a swept parameter is a numeric column, seeds
// are quoted text.
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "deixis/report/csv_report.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::report {
namespace {

using test::sample_meta;
using test::sample_task;
using test::TaskSpec;

// The table as records (column name -> cell), as a data-frame reader sees it.
std::vector<std::map<std::string, std::string>> frame(const std::string& csv) {
  const auto rows = test::parse_csv(csv);
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].size(), rows[0].size());
    std::map<std::string, std::string> r;
    for (std::size_t j = 0; j < rows[0].size() && j < rows[i].size(); ++j) r[rows[0][j]] = rows[i][j];
    out.push_back(r);
  }
  return out;
}

// A cell of a numeric column: empty (NA) or a whole number text (what
// pandas' float parser accepts; "nan" or "-1" for undefined would not do).
bool numeric_or_empty(const std::string& s) {
  if (s.empty()) return true;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

const char* kNumeric[] = {"repetition", "n_commands", "commands_issued", "commands_completed", "path_length_m",
                          "reference_length_m", "spl", "sim_time_s", "min_clearance_m", "steps", "final_x", "final_y",
                          "failed_command", "failure_x", "failure_y", "goal_distance_m"};

TEST(TidyCsv, UndefinedIsEmptyAndNumbersParse) {
  const auto dir = test::temp_dir("tidy");
  auto found = sample_task();
  found.traces.push_back({2, {{0.5, 1, 2, 3, 4, 5, 6, 7, 8}}});  // the collision keeps its trace
  auto unreachable = sample_task({.goal = "far", .plan_status = "unreachable", .successes = 0});
  for (auto& e : unreachable.episodes) {  // as the executor stores an unplanned repetition
    e.outcome = "unreachable", e.path_length_m = 0, e.min_clearance_m = 0, e.commands_completed = 0;
    e.failed_command = -1, e.failed_primitive.clear(), e.failure_x = e.failure_y = NAN, e.goal_distance_m = NAN;
  }
  {
    auto s = store::ResultStore::open(dir + "/r.db", sample_meta());
    s.write_tasks({found, unreachable});
  }
  const auto db = store::ResultStore::open_read_only(dir + "/r.db");
  const auto files = csv_files(db);
  const auto episodes = frame(files[0].second);
  ASSERT_EQ(episodes.size(), 6u);
  for (const auto& r : episodes)
    for (const char* c : kNumeric) EXPECT_TRUE(numeric_or_empty(r.at(c))) << c << " = '" << r.at(c) << "'";
  // Rows are in identity order: the found pair's goal "chair" before "far".
  const auto& ok = episodes[0];
  const auto& collided = episodes[2];
  const auto& never = episodes[3];
  EXPECT_EQ(ok.at("failed_command"), "");
  EXPECT_EQ(ok.at("failed_primitive"), "");
  EXPECT_EQ(ok.at("failure_x"), "");
  EXPECT_EQ(collided.at("failed_command"), "1");
  EXPECT_EQ(collided.at("failed_primitive"), "go_between");
  EXPECT_EQ(std::stod(collided.at("failure_x")), found.episodes[2].final_x);
  EXPECT_EQ(std::stod(collided.at("goal_distance_m")), found.episodes[2].goal_distance_m);
  EXPECT_NE(collided.at("min_clearance_m"), "");  // executed: its clearance is a value
  EXPECT_EQ(collided.at("traced"), "1");
  EXPECT_EQ(ok.at("traced"), "0");
  EXPECT_EQ(never.at("reference_length_m"), "");  // -1 in the store: undefined
  EXPECT_EQ(never.at("path_length_m"), "");       // never executed
  EXPECT_EQ(never.at("min_clearance_m"), "");
  EXPECT_EQ(never.at("goal_distance_m"), "");
  // Seeds: quoted in the file (text for R/Excel), every digit kept.
  EXPECT_NE(files[0].second.find("\"" + std::to_string(found.episodes[0].seed) + "\""), std::string::npos);
  EXPECT_EQ(ok.at("seed"), std::to_string(found.episodes[0].seed));

  const auto tasks = frame(files[1].second);
  ASSERT_EQ(tasks.size(), 2u);
  for (const char* c : {"reference_length_m", "nominal_path_length_m", "plan_best_distance_m", "plan_success_lb",
                        "expansions", "sim_steps", "plan_rollouts", "plan_wall_s", "attempts", "wall_s"})
    for (const auto& r : tasks) EXPECT_TRUE(numeric_or_empty(r.at(c))) << c << " = '" << r.at(c) << "'";
  EXPECT_EQ(tasks[1].at("reference_length_m"), "");
  EXPECT_EQ(tasks[1].at("plan_success_lb"), "");
  EXPECT_EQ(tasks[1].at("nominal_path_length_m"), "");  // no plan, no nominal path
  EXPECT_EQ(tasks[0].at("attempts"), "1");
  EXPECT_EQ(std::stod(tasks[0].at("wall_s")), found.wall_s);
}

TEST(TidyCsv, OneNumericColumnPerSweptParameter) {
  const auto dir = test::temp_dir("tidy");
  std::vector<store::TaskRecord> tasks;
  for (const char* p : {R"({"robot.max_speed":10.0,"robot.radius":0.25})", R"({"robot.max_speed":3.0,"robot.radius":0.25})",
                        R"({"robot.max_speed":30.0,"robot.radius":0.5})"})
    tasks.push_back(sample_task({.sweep = p}));
  {
    auto s = store::ResultStore::open(dir + "/r.db", sample_meta());
    s.write_tasks(tasks);
  }
  const auto db = store::ResultStore::open_read_only(dir + "/r.db");
  EXPECT_EQ(sweep_paths(db), (std::vector<std::string>{"robot.max_speed", "robot.radius"}));
  const auto files = csv_files(db);
  for (const auto& file : {files[0].second, files[1].second}) {
    std::multiset<double> speeds;
    for (const auto& r : frame(file)) {
      ASSERT_TRUE(r.count("robot.max_speed") && r.count("robot.radius"));
      EXPECT_TRUE(r.count("sweep_point"));  // the point's id stays
      speeds.insert(std::stod(r.at("robot.max_speed")));
      EXPECT_TRUE(r.at("robot.radius") == "0.25" || r.at("robot.radius") == "0.5") << r.at("robot.radius");
    }
    // Numbers, not text: 3 < 10 < 30 (as JSON text "10.0" sorts before "3.0").
    EXPECT_EQ(*speeds.begin(), 3.0);
    EXPECT_EQ(*speeds.rbegin(), 30.0);
  }
}

}  // namespace
}  // namespace deixis::report
