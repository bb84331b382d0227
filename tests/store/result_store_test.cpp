// The results store against real SQLite files: round trips, atomic batches,
// resume bookkeeping, refusal of foreign files, experiment identity, faults.
#include <sqlite3.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::store {
namespace {

namespace fs = std::filesystem;
using test::sample_meta;
using test::sample_task;
using test::TaskSpec;

std::string bytes_of(const std::string& path) { return test::read_file(path); }

std::vector<TracePoint> sample_trace(int n) {
  std::vector<TracePoint> out;
  for (int i = 0; i < n; ++i)
    out.push_back({0.1 * i, 1.0 + 0.01 * i, -2.0 + 0.02 * i, 0.5 * i, -10.0 + i, 3.25, -3.25, 0.75, i / 10});
  return out;
}

std::string new_db(const std::string& dir, const std::vector<TaskRecord>& tasks, const std::string& name = "r.db") {
  const std::string path = dir + "/" + name;
  auto s = ResultStore::open(path, sample_meta());
  s.write_tasks(tasks);
  return path;
}

TEST(ResultStore, RoundTripKeepsEveryField) {
  const auto dir = test::temp_dir("store");
  auto t = sample_task();
  t.key.environment = "living room, \"big\"\nsecond line";  // untrusted names go through bound parameters
  t.key.sweep_point = R"({"robot.joints.head_pan.rate":10})";
  t.status = TaskStatus::done;
  t.episodes[0].seed = 0xfedcba9876543210ULL;  // above 2^63
  t.episodes[1].spl = std::numeric_limits<double>::quiet_NaN();
  t.episodes[2].min_clearance_m = std::numeric_limits<double>::infinity();
  t.episodes[2].path_length_m = 0.1 + 0.2;  // not representable in short decimal: bits must survive
  t.traces.push_back({1, sample_trace(50)});
  t.traces.push_back({0, sample_trace(3)});
  auto err = sample_task({.start = "window"});
  err.status = TaskStatus::error;
  err.error = "boom: 'quoted'; DROP TABLE tasks; --";
  err.episodes.clear();
  {
    auto s = ResultStore::open(dir + "/r.db", sample_meta());
    EXPECT_EQ(s.write_tasks({t, err}), 2u);
  }
  auto s = ResultStore::open_read_only(dir + "/r.db", true);
  const auto back = s.task(t.task_id, {.episodes = true, .traces = true});
  ASSERT_TRUE(back);
  EXPECT_EQ(result_difference(*back, t), std::nullopt);
  EXPECT_EQ(back->key, t.key);
  EXPECT_EQ(back->episodes[0].seed, 0xfedcba9876543210ULL);
  EXPECT_TRUE(std::isnan(back->episodes[1].spl));
  EXPECT_TRUE(std::isinf(back->episodes[2].min_clearance_m));
  EXPECT_EQ(back->episodes[2].path_length_m, 0.1 + 0.2);
  EXPECT_EQ(back->wall_s, t.wall_s);
  EXPECT_EQ(back->attempts, 1);
  EXPECT_EQ(back->plan.expansions, 17u);
  EXPECT_EQ(back->plan.cache_misses, 4u);
  EXPECT_EQ(back->plan.plan_wall_s, 0.125);
  // Traces: sorted by repetition, full precision.
  ASSERT_EQ(back->traces.size(), 2u);
  EXPECT_EQ(back->traces[0].first, 0);
  ASSERT_EQ(back->traces[1].second.size(), 50u);
  const auto& p = back->traces[1].second[37];
  const auto q = sample_trace(50)[37];
  EXPECT_EQ(p.t, q.t);
  EXPECT_EQ(p.y, q.y);
  EXPECT_EQ(p.command_index, q.command_index);
  EXPECT_EQ(s.trace(t.task_id, 1)->size(), 50u);
  EXPECT_FALSE(s.trace(t.task_id, 2));
  EXPECT_EQ(s.trace_index(), (std::vector<std::pair<std::string, int>>{{t.task_id, 0}, {t.task_id, 1}}));
  const auto e = s.task(err.task_id);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->status, TaskStatus::error);
  EXPECT_EQ(e->error, err.error);
  EXPECT_TRUE(e->episodes.empty());
  const auto sum = s.summary();
  EXPECT_EQ(sum.tasks, 2);
  EXPECT_EQ(sum.done, 1);
  EXPECT_EQ(sum.error, 1);
  EXPECT_EQ(sum.episodes, 3);
  EXPECT_EQ(sum.successes, 2);
  EXPECT_EQ(sum.traces, 2);
}

// Traces keep full precision: a 12 m path near x = 1e9 m (which the
// validator accepts) is still 12 m of distinct points, bit for bit.
TEST(ResultStore, TracesKeepFullPrecisionFarFromTheOrigin) {
  const auto dir = test::temp_dir("store");
  auto t = sample_task();
  std::vector<TracePoint> far;
  for (int i = 0; i < 121; ++i)
    far.push_back({0.1 * i, 1e9 + 0.1 * i, -1e9 + 0.05 * i, 0.1 + i, -30.5, 12.25, -12.25, 1.0 / 3.0, i / 10});
  t.traces = {{0, far}};
  {
    auto s = ResultStore::open(dir + "/far.db", sample_meta());
    s.write_tasks({t});
  }
  const auto back = ResultStore::open_read_only(dir + "/far.db").trace(t.task_id, 0);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), far.size());
  for (std::size_t i = 0; i < far.size(); ++i) {
    EXPECT_EQ((*back)[i].x, far[i].x) << i;
    EXPECT_EQ((*back)[i].y, far[i].y) << i;
    EXPECT_EQ((*back)[i].speed, far[i].speed) << i;
    EXPECT_EQ((*back)[i].command_index, far[i].command_index) << i;
  }
}

TEST(ResultStore, FileHeaderCarriesApplicationIdAndWal) {
  const auto dir = test::temp_dir("store");
  const auto path = new_db(dir, {sample_task()});
  const std::string h = bytes_of(path).substr(0, 100);
  ASSERT_EQ(h.substr(0, 15), "SQLite format 3");
  EXPECT_EQ(h.substr(68, 4), "DEIX");        // PRAGMA application_id
  EXPECT_EQ(static_cast<int>(h[63]), 4);      // PRAGMA user_version (schema 4)
  EXPECT_EQ(static_cast<int>(h[18]), 2);      // WAL
  EXPECT_FALSE(fs::exists(path + "-wal"));    // checkpointed on close
  for (const auto& f : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_EQ(f.path().filename(), "r.db");
}

TEST(ResultStore, ABatchLandsWholeOrNotAtAll) {
  const auto dir = test::temp_dir("store");
  auto s = ResultStore::open(dir + "/r.db", sample_meta());
  auto good1 = sample_task({.start = "a"});
  auto good2 = sample_task({.start = "c"});
  good2.traces.push_back({0, sample_trace(10)});
  auto bad = sample_task({.start = "b"});
  bad.episodes[2].repetition = 1;  // a repeated repetition breaks the primary key mid-batch
  try {
    s.write_tasks({good1, bad, good2});
    FAIL() << "expected a StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("constraint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir + "/r.db"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(s.finished_task_ids().empty());
  const auto sum = s.summary();
  EXPECT_EQ(sum.tasks, 0);
  EXPECT_EQ(sum.episodes, 0);
  EXPECT_EQ(sum.traces, 0);
  // The store stays usable: the same batch without the bad task lands whole.
  EXPECT_EQ(s.write_tasks({good1, good2}), 2u);
  EXPECT_EQ(s.summary().episodes, 6);
  auto other = ResultStore::open_read_only(dir + "/r.db");
  EXPECT_EQ(other.finished_task_ids().size(), 2u);
}

TEST(ResultStore, ReopenResumesWithFinishedTasksAndAttempts) {
  const auto dir = test::temp_dir("store");
  const auto path = dir + "/r.db";
  const auto a = sample_task({.start = "a"}), b = sample_task({.start = "b"}), c = sample_task({.start = "c"});
  {
    auto s = ResultStore::open(path, sample_meta());
    const auto run = s.begin_run(R"({"shard":"0/1","threads":2})");
    EXPECT_GT(run, 0);
    s.mark_started({a.task_id, b.task_id, c.task_id});
    s.write_tasks({a});
    // killed here: b and c were started, not finished
  }
  {
    auto s = ResultStore::open(path, sample_meta());
    EXPECT_EQ(s.finished_task_ids(), (std::unordered_set<std::string>{a.task_id}));
    EXPECT_EQ(s.unfinished_attempts(), (std::unordered_map<std::string, int>{{b.task_id, 1}, {c.task_id, 1}}));
    s.begin_run();
    s.mark_started({b.task_id});
    EXPECT_EQ(s.attempts(b.task_id), 2);
    EXPECT_EQ(s.attempts("never"), 0);
    auto rb = b;
    rb.attempts = 1;
    EXPECT_EQ(s.write_tasks({rb, a}), 1u);  // a is already stored: skipped
    EXPECT_EQ(s.attempts(b.task_id), 2);      // max of the record and the started count
    EXPECT_EQ(s.task(b.task_id)->attempts, 2);
    EXPECT_EQ(s.unfinished_attempts(), (std::unordered_map<std::string, int>{{c.task_id, 1}}));
    s.end_run("finished");
    EXPECT_EQ(s.summary().started_unfinished, 1);
  }
  auto s = ResultStore::open_read_only(path);
  const auto runs = s.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].details_json, R"({"shard":"0/1","threads":2})");
  EXPECT_EQ(runs[0].tasks_written, 1);
  EXPECT_EQ(runs[0].status, "running");  // never ended: the kill shows
  EXPECT_EQ(runs[0].ended_utc, "");
  EXPECT_EQ(runs[1].status, "finished");
  EXPECT_EQ(runs[1].tasks_written, 1);
  EXPECT_FALSE(runs[1].ended_utc.empty());
}

TEST(ResultStore, StreamsInTaskIdentityOrderWhateverTheWriteOrder) {
  const auto dir = test::temp_dir("store");
  std::vector<TaskRecord> tasks;
  for (const char* env : {"b_env", "a_env"})
    for (const char* start : {"s2", "s1"})
      for (const char* set : {"paper", "approach_only"}) tasks.push_back(sample_task({env, start, "g", set}));
  auto reversed_reps = tasks[0];
  std::reverse(reversed_reps.episodes.begin(), reversed_reps.episodes.end());
  tasks[0] = reversed_reps;
  auto s = ResultStore::open(dir + "/r.db", sample_meta());
  s.write_tasks({tasks.begin(), tasks.begin() + 3});
  s.write_tasks({tasks.begin() + 3, tasks.end()});
  std::vector<std::string> order;
  int last_rep = -1;
  std::string last_task;
  s.for_each_episode([&](const TaskRecord& t, const EpisodeRow& e) {
    if (t.task_id != last_task) {
      order.push_back(t.key.environment + "/" + t.key.start + "/" + t.key.primitive_set);
      last_task = t.task_id;
      last_rep = -1;
    }
    EXPECT_GT(e.repetition, last_rep);
    last_rep = e.repetition;
    EXPECT_TRUE(t.episodes.empty());
    EXPECT_TRUE(s.task(t.task_id).has_value());  // the callback may read the store
  });
  EXPECT_EQ(order, (std::vector<std::string>{"a_env/s1/approach_only", "a_env/s1/paper", "a_env/s2/approach_only",
                                             "a_env/s2/paper", "b_env/s1/approach_only", "b_env/s1/paper",
                                             "b_env/s2/approach_only", "b_env/s2/paper"}));
}

TEST(ResultStore, EnvironmentsAreKeptWithTheirText) {
  const auto dir = test::temp_dir("store");
  {
    auto s = ResultStore::open(dir + "/r.db", sample_meta());
    s.put_environment("room", "aa", "name: room\nboundary: [[0,0],[1,0],[1,1]]\n");
    s.put_environment("room", "aa", "ignored: same name and hash\n");
    s.put_environment("room", "bb", "name: room  # edited\n");
    s.put_environment("hall", "cc", "name: hall\n");
  }
  const auto envs = ResultStore::open_read_only(dir + "/r.db").environments();
  ASSERT_EQ(envs.size(), 3u);
  EXPECT_EQ(envs[0].name, "hall");
  EXPECT_EQ(envs[1].yaml, "name: room\nboundary: [[0,0],[1,0],[1,1]]\n");
  EXPECT_EQ(envs[2].file_hash, "bb");
}

TEST(ResultStore, MetaIsCanonicalAndRecordsTheBuild) {
  const auto dir = test::temp_dir("store");
  {
    auto s = ResultStore::open(dir + "/r.db", sample_meta("unit", R"({ "b": [1, 2.5], "a": {"y": 1, "x": "z"} })"));
    EXPECT_EQ(s.meta().config_json, R"({"a":{"x":"z","y":1},"b":[1,2.5]})");
    EXPECT_EQ(s.meta().config_hash.size(), 16u);
    EXPECT_FALSE(s.meta().code_version.empty());
    EXPECT_FALSE(s.meta().host.empty());
    EXPECT_EQ(s.meta().created_utc.size(), 20u);  // 2024-01-02T03:04:05Z
  }
  // The same config written differently is the same experiment.
  EXPECT_NO_THROW(ResultStore::open(dir + "/r.db", sample_meta("unit", R"({"a":{"x":"z","y":1},"b":[1,2.5]})")));
}

TEST(ResultStore, DifferentExperimentIsRefusedUnlessForced) {
  const auto dir = test::temp_dir("store");
  const auto path = new_db(dir, {sample_task()});
  const std::string before = bytes_of(path);
  for (const auto& other : {sample_meta("unit", R"({"repetitions": 4})"), sample_meta("other")}) {
    try {
      ResultStore::open(path, other);
      FAIL() << "expected ExperimentMismatch";
    } catch (const ExperimentMismatch& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find("different experiment"), std::string::npos) << m;
    }
    EXPECT_EQ(bytes_of(path), before);
  }
  {
    auto s = ResultStore::open(path, sample_meta("other"), /*force=*/true);
    EXPECT_EQ(s.meta().name, "other");
    EXPECT_TRUE(s.finished_task_ids().empty());  // the old definition's results are gone
    EXPECT_EQ(s.summary().episodes, 0);
  }
  EXPECT_EQ(ResultStore::open_read_only(path).meta().name, "other");
  EXPECT_THROW(ResultStore::open(path, sample_meta()), ExperimentMismatch);
}

// Each foreign or damaged file: refused by both opens, with a clear message, and not changed.
struct Foreign {
  std::string what;
  std::string expect;  // in the message
};

void expect_refused(const std::string& path, const std::string& expect) {
  const std::string before = bytes_of(path);
  for (int mode = 0; mode < 3; ++mode) {
    try {
      if (mode == 0) ResultStore::open(path, sample_meta());
      if (mode == 1) ResultStore::open(path, sample_meta(), /*force=*/true);
      if (mode == 2) ResultStore::open_read_only(path, true);
      ADD_FAILURE() << path << " was accepted (mode " << mode << ")";
    } catch (const NotADeixisDatabase& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(expect), std::string::npos) << m;
    }
    EXPECT_EQ(bytes_of(path), before) << "mode " << mode;
  }
}

TEST(ResultStore, ForeignFilesAreRefusedAndLeftUnchanged) {
  const auto dir = test::temp_dir("store");
  // A text file.
  const auto text = test::write_temp_file(dir, "notes.db", "name,value\nthis is,not a database\n");
  expect_refused(text, "not an SQLite file");
  // An empty file.
  const auto empty = test::write_temp_file(dir, "empty.db", "");
  expect_refused(empty, "empty file");
  // Random bytes.
  std::mt19937_64 gen(42);
  std::string noise(8192, '\0');
  for (auto& c : noise) c = static_cast<char>(gen());
  const auto random = test::write_temp_file(dir, "random.db", noise);
  expect_refused(random, "not an SQLite file");
  // An SQLite database of another application.
  const auto other = dir + "/other.db";
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE tasks (x); INSERT INTO tasks VALUES (1);", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  expect_refused(other, "not a deixis results database (application_id 0x00000000");
  // A deixis database cut short.
  std::vector<TaskRecord> many;
  for (int i = 0; i < 60; ++i) {
    auto t = sample_task({.start = "s" + std::to_string(i)});
    t.traces.push_back({0, sample_trace(200)});
    many.push_back(t);
  }
  const auto whole = new_db(dir, many, "whole.db");
  const std::string full = bytes_of(whole);
  ASSERT_GT(full.size(), 100000u);
  const auto truncated = test::write_temp_file(dir, "truncated.db", full.substr(0, full.size() / 2));
  expect_refused(truncated, "truncated");
  const auto stub = test::write_temp_file(dir, "stub.db", full.substr(0, 60));
  expect_refused(stub, "not an SQLite file");
  // A deixis database with garbage in the middle (same size, header intact).
  std::string damaged = full;
  for (std::size_t i = full.size() / 3; i < full.size() / 3 + 20000; ++i) damaged[i] = static_cast<char>(gen());
  const auto corrupt = test::write_temp_file(dir, "corrupt.db", damaged);
  expect_refused(corrupt, "corrupt");
  // No SQLite side files appeared next to the foreign ones.
  for (const auto* p : {&text, &random, &other, &truncated})
    EXPECT_FALSE(fs::exists(*p + "-wal") || fs::exists(*p + "-journal")) << *p;
}

TEST(ResultStore, PathProblemsAreNamedClearly) {
  const auto dir = test::temp_dir("store");
  auto message = [](auto&& fn) -> std::string {
    try {
      fn();
    } catch (const StoreError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message([&] { ResultStore::open(dir + "/missing/r.db", sample_meta()); }).find("does not exist"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  fs::create_directory(dir + "/folder.db");
  EXPECT_NE(message([&] { ResultStore::open(dir + "/folder.db", sample_meta()); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(message([&] { ResultStore::open_read_only(dir + "/folder.db"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(message([&] { ResultStore::open_read_only(dir + "/none.db"); }).find("no such file"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/none.db"));
}

TEST(ResultStore, AReaderSeesCommittedTasksWhileTheWriterIsOpen) {
  const auto dir = test::temp_dir("store");
  auto w = ResultStore::open(dir + "/r.db", sample_meta());
  w.write_tasks({sample_task({.start = "a"})});
  auto r = ResultStore::open_read_only(dir + "/r.db");
  EXPECT_EQ(r.finished_task_ids().size(), 1u);
  w.write_tasks({sample_task({.start = "b"})});
  EXPECT_EQ(r.finished_task_ids().size(), 2u);
  EXPECT_THROW(r.write_tasks({sample_task()}), std::logic_error);
}

// A small tmpfs for disk-full and read-only file systems; tests skip where mounting is not allowed.
class Tmpfs {
 public:
  explicit Tmpfs(const std::string& size) : dir_(test::temp_dir("tmpfs")) {
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool make_read_only() {
    return ::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

TEST(ResultStore, DiskFullIsAClearErrorAndLosesNoCommittedTask) {
  Tmpfs fsys("320k");
  if (!fsys.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const std::string path = fsys.dir() + "/r.db";
  std::size_t committed = 0;
  std::string message;
  {
    auto s = ResultStore::open(path, sample_meta());
    for (int i = 0; i < 200 && message.empty(); ++i) {
      auto t = sample_task({.start = "s" + std::to_string(i)});
      t.traces.push_back({0, sample_trace(1000)});  // 36 kB per task
      try {
        s.write_tasks({t});
        ++committed;
      } catch (const StoreError& e) {
        message = e.what();
      }
    }
  }
  ASSERT_FALSE(message.empty()) << "the disk never filled";
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("full"), std::string::npos) << message;
  EXPECT_GT(committed, 0u);
  auto r = ResultStore::open_read_only(path, true);
  EXPECT_EQ(r.finished_task_ids().size(), committed);
  EXPECT_EQ(r.summary().episodes, static_cast<std::int64_t>(3 * committed));
}

TEST(ResultStore, ReadOnlyFileSystemRefusesWritingButAllowsReading) {
  Tmpfs fsys("1m");
  if (!fsys.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const std::string path = new_db(fsys.dir(), {sample_task()});
  ASSERT_TRUE(fsys.make_read_only());
  try {
    ResultStore::open(path, sample_meta());
    FAIL() << "opened a database on a read-only file system for writing";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
  }
  try {
    ResultStore::open(fsys.dir() + "/new.db", sample_meta());
    FAIL() << "created a database on a read-only file system";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
  }
  auto r = ResultStore::open_read_only(path);
  EXPECT_EQ(r.finished_task_ids().size(), 1u);
  EXPECT_EQ(r.summary().episodes, 3);
}

}  // namespace
}  // namespace deixis::store
