// The tasks and episodes columns are declared once (store/columns.cpp): the
// table in a real file, the INSERT and the SELECT all follow that list; every
// field survives the file; older and newer schemas are treated as documented.
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "store_impl.hpp"
#include "support/test_paths.hpp"

namespace deixis::store {
namespace {

namespace fs = std::filesystem;
using test::sample_meta;
using test::sample_task;
using test::TaskSpec;

std::vector<std::string> table_columns(const std::string& path, const std::string& table) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  const std::string sql = "SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid";
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK);
  std::vector<std::string> out;
  while (sqlite3_step(s) == SQLITE_ROW) out.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

void exec(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  EXPECT_EQ(rc, SQLITE_OK) << (err ? err : "") << "\n" << sql;
  sqlite3_free(err);
  sqlite3_close(db);
}

TEST(StoreColumns, TheTablesInAFileAreTheColumnLists) {
  const auto dir = test::temp_dir("columns");
  const std::string path = dir + "/r.db";
  { ResultStore::open(path, sample_meta()).write_tasks({sample_task()}); }
  std::vector<std::string> tasks, episodes;
  for (const auto& c : detail::task_columns()) tasks.emplace_back(c.name);
  for (const auto& c : detail::episode_columns()) episodes.emplace_back(c.name);
  EXPECT_EQ(table_columns(path, "tasks"), tasks);
  EXPECT_EQ(table_columns(path, "episodes"), episodes);
  // One bind per column: the INSERT's last parameter is the list's length.
  const std::string ins = detail::insert_task_sql();
  EXPECT_NE(ins.find("?" + std::to_string(tasks.size()) + ")"), std::string::npos) << ins;
  EXPECT_EQ(ins.find("?" + std::to_string(tasks.size() + 1)), std::string::npos) << ins;
  const std::string ep = detail::insert_episode_sql();
  EXPECT_NE(ep.find("?" + std::to_string(episodes.size()) + ")"), std::string::npos) << ep;
  // Every schema-2 figure is there by the name the CSV report uses.
  for (const char* c : {"plan_budget", "plan_best_distance_m", "plan_max_commands", "plan_candidates", "plan_rollouts",
                        "plan_rollout_steps", "plan_validation_runs", "plan_validation_successes", "plan_success_lb",
                        "plan_accepted"})
    EXPECT_NE(std::find(tasks.begin(), tasks.end(), c), tasks.end()) << c;
  // The view shows the plan's standing next to each episode.
  const auto view = table_columns(path, "episodes_full");
  for (const char* c : {"plan_status", "plan_budget", "plan_accepted", "plan_success_lb", "outcome"})
    EXPECT_NE(std::find(view.begin(), view.end(), c), view.end()) << c;
}

// Every field, each a value no other field has and no default, through the file.
TEST(StoreColumns, EveryTaskAndEpisodeFieldRoundTripsThroughTheFile) {
  const auto dir = test::temp_dir("columns");
  TaskRecord t = sample_task({.plan_status = "budget_exhausted"});
  t.error = "e";
  t.attempts = 3;
  auto& p = t.plan;
  p.detail = "ran out";
  p.commands = R"([{"primitive":"approach","landmark":"x"}])";
  p.words = "approach x";
  p.n_commands = 11;
  p.reference_length_m = 12.5;
  p.nominal_path_length_m = 13.25;
  p.expansions = 14;
  p.sim_steps = 15;
  p.cache_hits = 16;
  p.cache_misses = 17;
  p.plan_wall_s = 18.5;
  p.budget = "max_plan_steps";
  p.best_distance_m = 19.75;
  p.max_commands = 20;
  p.candidates = 21;
  p.rollouts = 22;
  p.rollout_steps = 23;
  p.validation_runs = 24;
  p.validation_successes = 25;
  p.success_lb = 0.2625;
  p.accepted = true;
  p.search = "greedy";
  t.wall_s = 27.5;
  auto& e = t.episodes[1];
  e.commands_issued = 31;
  e.commands_completed = 32;
  e.steps = 33;
  e.outcome = "budget_exhausted";
  {
    auto s = ResultStore::open(dir + "/r.db", sample_meta());
    s.mark_started({t.task_id});
    s.mark_started({t.task_id});  // 2 < the record's 3: the record wins
    ASSERT_EQ(s.write_tasks({t}), 1u);
  }
  const auto back = ResultStore::open_read_only(dir + "/r.db").task(t.task_id);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->task_id, t.task_id);
  EXPECT_EQ(back->key, t.key);
  EXPECT_EQ(back->status, t.status);
  EXPECT_EQ(back->error, "e");
  EXPECT_EQ(back->attempts, 3);
  const auto& q = back->plan;
  EXPECT_EQ(q.status, "budget_exhausted");
  EXPECT_EQ(q.detail, p.detail);
  EXPECT_EQ(q.commands, p.commands);
  EXPECT_EQ(q.words, p.words);
  EXPECT_EQ(q.n_commands, 11);
  EXPECT_EQ(q.reference_length_m, 12.5);
  EXPECT_EQ(q.nominal_path_length_m, 13.25);
  EXPECT_EQ(q.expansions, 14u);
  EXPECT_EQ(q.sim_steps, 15u);
  EXPECT_EQ(q.cache_hits, 16u);
  EXPECT_EQ(q.cache_misses, 17u);
  EXPECT_EQ(q.plan_wall_s, 18.5);
  EXPECT_EQ(q.budget, "max_plan_steps");
  EXPECT_EQ(q.best_distance_m, 19.75);
  EXPECT_EQ(q.max_commands, 20);
  EXPECT_EQ(q.candidates, 21);
  EXPECT_EQ(q.rollouts, 22u);
  EXPECT_EQ(q.rollout_steps, 23u);
  EXPECT_EQ(q.validation_runs, 24);
  EXPECT_EQ(q.validation_successes, 25);
  EXPECT_EQ(q.success_lb, 0.2625);
  EXPECT_TRUE(q.accepted);
  EXPECT_EQ(q.search, "greedy");
  EXPECT_EQ(back->wall_s, 27.5);
  ASSERT_EQ(back->episodes.size(), t.episodes.size());
  const auto& f = back->episodes[1];
  EXPECT_EQ(f.repetition, e.repetition);
  EXPECT_EQ(f.seed, e.seed);
  EXPECT_EQ(f.success, e.success);
  EXPECT_EQ(f.outcome, "budget_exhausted");
  EXPECT_EQ(f.detail, e.detail);
  EXPECT_EQ(f.commands_issued, 31);
  EXPECT_EQ(f.commands_completed, 32);
  EXPECT_EQ(f.path_length_m, e.path_length_m);
  EXPECT_EQ(f.reference_length_m, e.reference_length_m);
  EXPECT_EQ(f.spl, e.spl);
  EXPECT_EQ(f.sim_time_s, e.sim_time_s);
  EXPECT_EQ(f.min_clearance_m, e.min_clearance_m);
  EXPECT_EQ(f.steps, 33u);
  EXPECT_EQ(f.final_x, e.final_x);
  EXPECT_EQ(f.final_y, e.final_y);
  // Schema 3: the structured failure, and undefined (NaN) as NULL and back.
  const auto& g = back->episodes[2];
  EXPECT_EQ(g.failed_command, 1);
  EXPECT_EQ(g.failed_primitive, "go_between");
  EXPECT_EQ(g.failure_x, t.episodes[2].failure_x);
  EXPECT_EQ(g.failure_y, t.episodes[2].failure_y);
  EXPECT_EQ(g.goal_distance_m, t.episodes[2].goal_distance_m);
  EXPECT_EQ(back->episodes[0].failed_command, -1);
  EXPECT_EQ(back->episodes[0].failed_primitive, "");
  EXPECT_TRUE(std::isnan(back->episodes[0].failure_x));
  EXPECT_EQ(back->episodes[0].goal_distance_m, 0.3);
  // merge carries every column too.
  const auto merged = dir + "/m.db";
  merge_databases(merged, {dir + "/r.db"});
  const auto m = ResultStore::open_read_only(merged).task(t.task_id);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->plan.budget, "max_plan_steps");
  EXPECT_EQ(m->plan.rollout_steps, 23u);
  EXPECT_EQ(m->plan.success_lb, 0.2625);
  EXPECT_TRUE(m->plan.accepted);
  EXPECT_EQ(result_difference(*m, *back), std::nullopt);
}

TEST(StoreColumns, MergeRefusesDuplicatesThatDisagreeOnAValidationResult) {
  const auto dir = test::temp_dir("columns");
  const auto a = sample_task();
  auto b = a;
  b.plan.validation_successes = a.plan.validation_successes - 1;
  ResultStore::open(dir + "/a.db", sample_meta()).write_tasks({a});
  ResultStore::open(dir + "/b.db", sample_meta()).write_tasks({b});
  try {
    merge_databases(dir + "/m.db", {dir + "/a.db", dir + "/b.db"});
    FAIL() << "merged";
  } catch (const MergeConflict& e) {
    EXPECT_NE(std::string(e.what()).find("plan validation successes"), std::string::npos) << e.what();
  }
  // Costs may differ between two computations of one task.
  auto c = a;
  c.plan.rollouts += 5;
  c.plan.candidates += 1;
  EXPECT_EQ(result_difference(a, c), std::nullopt);
}

// A schema-1 file (before the trusted-catalog columns), made from a new one.
std::string schema1_file(const std::string& dir, const TaskRecord& t) {
  const std::string path = dir + "/old.db";
  ResultStore::open(path, sample_meta()).write_tasks({t});
  exec(path,
       "PRAGMA journal_mode = DELETE; DROP VIEW episodes_full; "
       "ALTER TABLE tasks DROP COLUMN plan_budget; ALTER TABLE tasks DROP COLUMN plan_best_distance_m; "
       "ALTER TABLE tasks DROP COLUMN plan_max_commands; ALTER TABLE tasks DROP COLUMN plan_candidates; "
       "ALTER TABLE tasks DROP COLUMN plan_rollouts; ALTER TABLE tasks DROP COLUMN plan_rollout_steps; "
       "ALTER TABLE tasks DROP COLUMN plan_validation_runs; ALTER TABLE tasks DROP COLUMN plan_validation_successes; "
       "ALTER TABLE tasks DROP COLUMN plan_success_lb; ALTER TABLE tasks DROP COLUMN plan_accepted; "
       "PRAGMA user_version = 1; PRAGMA journal_mode = WAL;");
  return path;
}

TEST(StoreColumns, AnOlderSchemaIsReadWithDefaultsButNeverWritten) {
  const auto dir = test::temp_dir("columns");
  const auto t = sample_task();
  const auto path = schema1_file(dir, t);
  ASSERT_EQ(table_columns(path, "tasks").size(), detail::task_columns().size() - 10);
  const std::string before = test::read_file(path);
  try {
    ResultStore::open(path, sample_meta());
    FAIL() << "opened an older schema for writing";
  } catch (const StoreError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("older deixis (schema 1"), std::string::npos) << m;
  }
  EXPECT_EQ(test::read_file(path), before);
  {  // force (deixis run --force) discards its results, as for another definition: a new file in its place
    const auto copy = dir + "/forced.db";
    std::filesystem::copy_file(path, copy);
    auto forced = ResultStore::open(copy, sample_meta(), true);
    EXPECT_EQ(table_columns(copy, "tasks").size(), detail::task_columns().size());
    EXPECT_FALSE(forced.task(t.task_id));
  }
  const auto back = ResultStore::open_read_only(path, true).task(t.task_id);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->plan.status, t.plan.status);
  EXPECT_EQ(back->plan.expansions, t.plan.expansions);
  EXPECT_EQ(back->episodes.size(), t.episodes.size());
  const PlanInfo defaults;
  EXPECT_EQ(back->plan.budget, defaults.budget);
  EXPECT_EQ(back->plan.best_distance_m, defaults.best_distance_m);
  EXPECT_EQ(back->plan.validation_runs, defaults.validation_runs);
  EXPECT_EQ(back->plan.success_lb, defaults.success_lb);
  EXPECT_EQ(back->plan.accepted, defaults.accepted);
  // merge into a new file is the way forward: it is written in the current schema.
  merge_databases(dir + "/new.db", {path});
  EXPECT_EQ(table_columns(dir + "/new.db", "tasks").size(), detail::task_columns().size());
  auto s = ResultStore::open(dir + "/new.db", sample_meta());
  EXPECT_EQ(s.task(t.task_id)->plan.success_lb, defaults.success_lb);
}

TEST(StoreColumns, ANewerSchemaIsRefusedUntouched) {
  const auto dir = test::temp_dir("columns");
  const std::string path = dir + "/new.db";
  ResultStore::open(path, sample_meta()).write_tasks({sample_task()});
  exec(path, ("PRAGMA user_version = " + std::to_string(detail::kSchemaVersion + 1)).c_str());
  const std::string before = test::read_file(path);
  EXPECT_THROW(ResultStore::open(path, sample_meta()), NotADeixisDatabase);
  EXPECT_THROW(ResultStore::open_read_only(path), NotADeixisDatabase);
  EXPECT_EQ(test::read_file(path), before);
}

}  // namespace
}  // namespace deixis::store

namespace deixis::store {
namespace {

// A schema-2 file (before the structured failures), made from a new one: read
// with defaults (an executed failure's final position as its failure point),
// never written; merge copies it into schema 3.
TEST(StoreColumns, ASchema2FileReadsFailuresAsDefaults) {
  const auto dir = test::temp_dir("columns");
  const std::string path = dir + "/v2.db";
  const auto t = sample_task();  // repetition 2 is a collision
  ResultStore::open(path, sample_meta()).write_tasks({t});
  exec(path,
       "PRAGMA journal_mode = DELETE; DROP VIEW episodes_full; "
       "ALTER TABLE episodes DROP COLUMN failed_command; ALTER TABLE episodes DROP COLUMN failed_primitive; "
       "ALTER TABLE episodes DROP COLUMN failure_x; ALTER TABLE episodes DROP COLUMN failure_y; "
       "ALTER TABLE episodes DROP COLUMN goal_distance_m; PRAGMA user_version = 2; PRAGMA journal_mode = WAL;");
  const std::string before = test::read_file(path);
  EXPECT_THROW(ResultStore::open(path, sample_meta()), StoreError);
  EXPECT_EQ(test::read_file(path), before);
  const auto back = ResultStore::open_read_only(path, true).task(t.task_id);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->episodes.size(), 3u);
  EXPECT_EQ(back->episodes[2].failed_command, -1);
  EXPECT_EQ(back->episodes[2].failed_primitive, "");
  EXPECT_EQ(back->episodes[2].failure_x, t.episodes[2].final_x);
  EXPECT_EQ(back->episodes[2].failure_y, t.episodes[2].final_y);
  EXPECT_TRUE(std::isnan(back->episodes[2].goal_distance_m));
  EXPECT_TRUE(std::isnan(back->episodes[0].failure_x));  // a success has no failure point
  merge_databases(dir + "/v3.db", {path});
  EXPECT_EQ(table_columns(dir + "/v3.db", "episodes").size(), detail::episode_columns().size());
  EXPECT_EQ(ResultStore::open_read_only(dir + "/v3.db").task(t.task_id)->episodes[2].failure_x, t.episodes[2].final_x);
}

// A schema-3 file has no plan_search: its searches were all fewest-commands
// ones, but it says nothing, so the field reads "" (not recorded).
TEST(StoreColumns, ASchema3FileReadsPlanSearchAsNotRecorded) {
  const auto dir = test::temp_dir("columns");
  const std::string path = dir + "/v3.db";
  auto t = sample_task();
  t.plan.search = "greedy";
  ResultStore::open(path, sample_meta()).write_tasks({t});
  exec(path,
       "PRAGMA journal_mode = DELETE; DROP VIEW episodes_full; ALTER TABLE tasks DROP COLUMN plan_search; "
       "PRAGMA user_version = 3; PRAGMA journal_mode = WAL;");
  EXPECT_THROW(ResultStore::open(path, sample_meta()), StoreError);
  const auto back = ResultStore::open_read_only(path, true).task(t.task_id);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->plan.search, "");
  EXPECT_EQ(back->plan.status, t.plan.status);
  merge_databases(dir + "/v4.db", {path});
  EXPECT_EQ(table_columns(dir + "/v4.db", "tasks").size(), detail::task_columns().size());
  EXPECT_EQ(ResultStore::open_read_only(dir + "/v4.db").task(t.task_id)->plan.search, "");
}

}  // namespace
}  // namespace deixis::store
