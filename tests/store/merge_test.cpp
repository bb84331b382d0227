// Merging shard databases: union, duplicates, conflicts, experiment identity,
// and never touching a foreign or half-built output.
#include <filesystem>

#include <gtest/gtest.h>

#include "deixis/common/error.hpp"
#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::store {
namespace {

namespace fs = std::filesystem;
using test::sample_meta;
using test::sample_task;

std::string make_db(const std::string& path, const std::vector<TaskRecord>& tasks,
                    const ExperimentMeta& meta = sample_meta()) {
  auto s = ResultStore::open(path, meta);
  s.begin_run(R"({"shard":")" + fs::path(path).stem().string() + R"("})");
  s.put_environment("room", "00000000000000e1", "name: room\n");
  s.write_tasks(tasks);
  s.end_run("finished");
  return path;
}

std::vector<std::string> ids(const ResultStore& s) {
  std::vector<std::string> out;
  for (const auto& t : s.tasks()) out.push_back(t.task_id);
  return out;
}

TEST(ResultDifference, IgnoresWallClockAndSchedulingButNotResults) {
  const auto a = sample_task();
  auto b = a;
  b.wall_s = 99;
  b.plan.plan_wall_s = 42;
  b.attempts = 3;
  b.plan.cache_hits = 1000;
  b.plan.sim_steps = 1;
  b.plan.expansions = 2;
  b.traces.push_back({0, {}});
  EXPECT_EQ(result_difference(a, b), std::nullopt);
  b.episodes[1].path_length_m += 1e-12;
  const auto d = result_difference(a, b);
  ASSERT_TRUE(d);
  EXPECT_NE(d->find("episode 1 path length"), std::string::npos) << *d;
  auto c = a;
  c.episodes[2].outcome = "timeout";
  EXPECT_NE(result_difference(a, c)->find("outcome"), std::string::npos);
  auto e = a;
  e.episodes.pop_back();
  EXPECT_NE(result_difference(a, e)->find("episode count"), std::string::npos);
}

TEST(Merge, DisjointShardsGiveTheUnion) {
  const auto dir = test::temp_dir("merge");
  const auto a = sample_task({.start = "a"}), b = sample_task({.start = "b"}), c = sample_task({.start = "c"});
  auto with_trace = c;
  with_trace.traces.push_back({1, {{0.5, 1, 2, 3, 4, 5, 6, 7, 8}}});
  make_db(dir + "/s0.db", {a, with_trace});
  make_db(dir + "/s1.db", {b});
  const auto stats = merge_databases(dir + "/all.db", {dir + "/s0.db", dir + "/s1.db"});
  EXPECT_TRUE(stats.created);
  EXPECT_EQ(stats.tasks_added, 3u);
  EXPECT_EQ(stats.tasks_duplicate, 0u);
  EXPECT_EQ(stats.episodes_added, 9u);
  auto all = ResultStore::open_read_only(dir + "/all.db", true);
  auto one = ResultStore::open(dir + "/one.db", sample_meta());
  one.write_tasks({b, a, with_trace});
  EXPECT_EQ(ids(all), ids(one));
  for (const auto& t : one.tasks({.episodes = true}))
    EXPECT_EQ(result_difference(*all.task(t.task_id), t), std::nullopt);
  EXPECT_EQ(all.trace(c.task_id, 1)->size(), 1u);
  EXPECT_EQ(all.meta().config_hash, one.meta().config_hash);
  EXPECT_EQ(all.environments().size(), 1u);
  EXPECT_EQ(all.runs().size(), 2u);
  for (const auto& f : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_EQ(f.path().filename().string().rfind(".", 0), std::string::npos) << f.path();
}

TEST(Merge, AnEqualDuplicateIsKeptOnce) {
  const auto dir = test::temp_dir("merge");
  const auto a = sample_task({.start = "a"}), b = sample_task({.start = "b"});
  auto a_again = a;
  a_again.wall_s = 7.5;  // recomputed elsewhere: other wall time, same results
  a_again.attempts = 2;
  make_db(dir + "/s0.db", {a});
  make_db(dir + "/s1.db", {a_again, b});
  const auto stats = merge_databases(dir + "/all.db", {dir + "/s0.db", dir + "/s1.db"});
  EXPECT_EQ(stats.tasks_added, 2u);
  EXPECT_EQ(stats.tasks_duplicate, 1u);
  auto all = ResultStore::open_read_only(dir + "/all.db");
  EXPECT_EQ(all.summary().tasks, 2);
  EXPECT_EQ(all.summary().episodes, 6);
  EXPECT_EQ(all.task(a.task_id)->wall_s, a.wall_s);  // the first input's copy
}

TEST(Merge, ADisagreeingDuplicateIsRefusedAndNothingIsWritten) {
  const auto dir = test::temp_dir("merge");
  const auto a = sample_task({.start = "a"});
  auto a_other = a;
  a_other.episodes[0].success = false;
  a_other.episodes[0].outcome = "target_lost";
  make_db(dir + "/s0.db", {a, sample_task({.start = "b"})});
  make_db(dir + "/s1.db", {a_other});
  try {
    merge_databases(dir + "/all.db", {dir + "/s0.db", dir + "/s1.db"});
    FAIL() << "expected MergeConflict";
  } catch (const MergeConflict& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(a.task_id), std::string::npos) << m;
    EXPECT_NE(m.find("start a"), std::string::npos) << m;
    EXPECT_NE(m.find("s0.db"), std::string::npos) << m;
    EXPECT_NE(m.find("s1.db"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(dir + "/all.db"));
  for (const auto& f : fs::directory_iterator(dir))
    EXPECT_EQ(f.path().filename().string().rfind(".", 0), std::string::npos) << f.path();

  // Into an existing OUT: the transaction rolls back, OUT keeps what it had.
  make_db(dir + "/out.db", {sample_task({.start = "z"})});
  EXPECT_THROW(merge_databases(dir + "/out.db", {dir + "/s0.db", dir + "/s1.db"}), MergeConflict);
  EXPECT_EQ(ResultStore::open_read_only(dir + "/out.db").summary().tasks, 1);
  // A conflict with what OUT already holds names OUT.
  try {
    merge_databases(dir + "/s1.db", {dir + "/s0.db"});
    FAIL() << "expected MergeConflict";
  } catch (const MergeConflict& e) {
    EXPECT_NE(std::string(e.what()).find("already there"), std::string::npos) << e.what();
  }
}

TEST(Merge, IntoAnExistingDatabaseOfTheSameExperiment) {
  const auto dir = test::temp_dir("merge");
  const auto a = sample_task({.start = "a"}), b = sample_task({.start = "b"});
  make_db(dir + "/out.db", {a});
  make_db(dir + "/s1.db", {a, b});
  const auto stats = merge_databases(dir + "/out.db", {dir + "/s1.db"});
  EXPECT_FALSE(stats.created);
  EXPECT_EQ(stats.tasks_added, 1u);
  EXPECT_EQ(stats.tasks_duplicate, 1u);
  EXPECT_EQ(ResultStore::open_read_only(dir + "/out.db").summary().tasks, 2);
  EXPECT_THROW(merge_databases(dir + "/out.db", {dir + "/out.db"}), deixis::Error);
}

TEST(Merge, DifferentExperimentsAreRefused) {
  const auto dir = test::temp_dir("merge");
  make_db(dir + "/s0.db", {sample_task()});
  make_db(dir + "/s1.db", {sample_task({.start = "b"})}, sample_meta("unit", R"({"repetitions": 5})"));
  try {
    merge_databases(dir + "/all.db", {dir + "/s0.db", dir + "/s1.db"});
    FAIL() << "expected ExperimentMismatch";
  } catch (const ExperimentMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("s1.db"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/all.db"));
  // OUT of another experiment is refused too, and unchanged.
  const std::string before = test::read_file(dir + "/s1.db");
  EXPECT_THROW(merge_databases(dir + "/s1.db", {dir + "/s0.db"}), ExperimentMismatch);
  EXPECT_EQ(test::read_file(dir + "/s1.db"), before);
}

TEST(Merge, AForeignOutputFileIsNeverOverwritten) {
  const auto dir = test::temp_dir("merge");
  make_db(dir + "/s0.db", {sample_task()});
  const auto out = test::write_temp_file(dir, "precious.db", "my thesis, do not delete\n");
  EXPECT_THROW(merge_databases(out, {dir + "/s0.db"}), NotADeixisDatabase);
  EXPECT_EQ(test::read_file(out), "my thesis, do not delete\n");
  const auto bad_in = test::write_temp_file(dir, "notes.txt", "not a db");
  EXPECT_THROW(merge_databases(dir + "/all.db", {dir + "/s0.db", bad_in}), NotADeixisDatabase);
  EXPECT_FALSE(fs::exists(dir + "/all.db"));
}

}  // namespace
}  // namespace deixis::store
