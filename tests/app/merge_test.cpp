// `deixis merge` on hand-built shard databases: the real binary, its exit
// status, its messages, and what OUT holds afterwards.
#include <filesystem>

#include <gtest/gtest.h>

#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

std::string shard(const std::string& path, const std::vector<store::TaskRecord>& tasks,
                  const store::ExperimentMeta& meta = sample_meta()) {
  auto s = store::ResultStore::open(path, meta);
  s.write_tasks(tasks);
  return path;
}

bool has_hidden_files(const std::string& dir) {
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().rfind(".", 0) == 0) return true;
  return false;
}

TEST(MergeCommand, UsageErrorsExitTwo) {
  EXPECT_EQ(run_deixis({"merge"}).exit_code, 2);
  EXPECT_EQ(run_deixis({"merge", "out.db"}).exit_code, 2);
  const auto dir = temp_dir("merge-app");
  const auto a = shard(dir + "/a.db", {sample_task()});
  const auto r = run_deixis({"merge", a, a});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("both the output and an input"), std::string::npos) << r.err;
}

TEST(MergeCommand, TwoShardsGiveTheSameReportAsOneDatabase) {
  const auto dir = temp_dir("merge-app");
  std::vector<store::TaskRecord> all;
  for (const char* start : {"a", "b", "c", "d", "e"}) all.push_back(sample_task({.start = start}));
  shard(dir + "/s0.db", {all[0], all[2], all[4]});
  shard(dir + "/s1.db", {all[1], all[3]});
  shard(dir + "/one.db", all);
  const auto m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/s1.db"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("5 task(s) added"), std::string::npos) << m.out;
  EXPECT_FALSE(has_hidden_files(dir));
  ASSERT_EQ(run_deixis({"report", dir + "/all.db", "--out", dir + "/r_all"}).exit_code, 0);
  ASSERT_EQ(run_deixis({"report", dir + "/one.db", "--out", dir + "/r_one"}).exit_code, 0);
  for (const char* f : {"episodes.csv", "coverage.csv", "tasks.csv"})
    EXPECT_EQ(read_file(dir + "/r_all/" + f), read_file(dir + "/r_one/" + f)) << f;
}

// Shards written by different builds merge, with a warning naming the builds.
TEST(MergeCommand, ShardsOfDifferentBuildsMergeWithAWarning) {
  const auto dir = temp_dir("merge-app");
  auto meta = sample_meta();
  meta.code_version = "0.9.0 (abc1234)";
  shard(dir + "/s0.db", {sample_task({.start = "a"})}, meta);
  meta.code_version = "0.9.1 (def5678)";
  shard(dir + "/s1.db", {sample_task({.start = "b"})}, meta);
  const auto m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/s1.db"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("warning: " + dir + "/all.db now holds results written by 2 builds of deixis (0.9.0 (abc1234), "
                       "0.9.1 (def5678))"),
            std::string::npos)
      << m.err;
  shard(dir + "/t0.db", {sample_task({.start = "a"})}, meta);
  shard(dir + "/t1.db", {sample_task({.start = "b"})}, meta);
  const auto same = run_deixis({"merge", dir + "/same.db", dir + "/t0.db", dir + "/t1.db"});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.err.find("warning"), std::string::npos) << same.err;
}

TEST(MergeCommand, AnOverlappingEqualTaskIsKeptOnce) {
  const auto dir = temp_dir("merge-app");
  const auto a = sample_task({.start = "a"});
  auto a_again = a;
  a_again.wall_s = 123;
  shard(dir + "/s0.db", {a});
  shard(dir + "/s1.db", {a_again, sample_task({.start = "b"})});
  const auto m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/s1.db"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("1 already present"), std::string::npos) << m.out;
  const auto s = store::ResultStore::open_read_only(dir + "/all.db");
  EXPECT_EQ(s.summary().tasks, 2);
  EXPECT_EQ(s.summary().episodes, 6);
}

TEST(MergeCommand, ADisagreeingDuplicateIsRefusedNamingTheTask) {
  const auto dir = temp_dir("merge-app");
  const auto a = sample_task({.start = "a"});
  auto a_other = a;
  a_other.episodes[1].final_x += 0.5;
  shard(dir + "/s0.db", {a});
  shard(dir + "/s1.db", {a_other});
  const auto m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/s1.db"});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.err.find(a.task_id), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("episode 1 final x"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(dir + "/all.db"));
  EXPECT_FALSE(has_hidden_files(dir));
}

TEST(MergeCommand, DifferentExperimentsAndForeignFilesAreRefused) {
  const auto dir = temp_dir("merge-app");
  shard(dir + "/s0.db", {sample_task()});
  shard(dir + "/s1.db", {sample_task({.start = "b"})}, sample_meta("unit", R"({"repetitions": 10})"));
  auto m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/s1.db"});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.err.find("only shards of one experiment"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(dir + "/all.db"));

  const auto precious = write_temp_file(dir, "precious.db", "results of last year, by hand\n");
  m = run_deixis({"merge", precious, dir + "/s0.db"});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.err.find("not a deixis results database"), std::string::npos) << m.err;
  EXPECT_EQ(read_file(precious), "results of last year, by hand\n");

  m = run_deixis({"merge", dir + "/all.db", dir + "/s0.db", dir + "/missing.db"});
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.err.find("missing.db: no such file"), std::string::npos) << m.err;
}

}  // namespace
}  // namespace deixis::test
