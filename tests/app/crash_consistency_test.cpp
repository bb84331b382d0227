// Crash consistency at every write, through the real binary: `run`, `merge`
// and `report` are killed (SIGKILL) at each of their file-system writes in
// turn (write, pwrite, fsync, fdatasync, ftruncate, rename, unlink, link,
// mkdir, rmdir, open that creates: tests/support/fault_shim.cpp, loaded with
// LD_PRELOAD, counts them over all threads). After each kill: the database
// passes PRAGMA integrity_check, the same command again gives the
// uninterrupted result, nothing the killed process left lies beside it, and
// a report folder is the old report or the new one, never a mix.
// A tiny experiment (2 tasks, 1 repetition) keeps the writes few: about 80
// for run, 30 for report, 40 for merge (printed by each test).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTiny = R"(name: tiny
environments: [crisman1993_open_field]
primitive_sets: [approach_only]
starts: [origin]
goals: [at_target, red_flag]
robot: crisman1993
repetitions: 1
seed: 7
traces: 1
planner:
  max_commands: 2
  max_expansions: 20
)";

// deixis from the checkout (environment names resolve there), optionally
// under the shim: killed at its `kill_at`-th write, or counting them into `count_file`.
test::RunResult deixis(const std::vector<std::string>& args, long kill_at = 0, const std::string& count_file = "") {
  test::ChildOptions opt;
  opt.cwd = test::source_dir();
  if (kill_at > 0 || !count_file.empty()) opt.env["LD_PRELOAD"] = DEIXIS_FAULT_SHIM;
  if (kill_at > 0) opt.env["DEIXIS_FAULT_KILL_AT"] = std::to_string(kill_at);
  if (!count_file.empty()) opt.env["DEIXIS_FAULT_COUNT"] = count_file;
  return test::run_deixis_with(args, opt);
}

long counted_writes(const std::vector<std::string>& args, const std::string& dir) {
  const std::string f = dir + "/count";
  const auto r = deixis(args, 0, f);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const long n = std::atol(test::read_file(f).c_str());
  fs::remove(f);
  return n;
}

std::string integrity(const std::string& db) {
  sqlite3* h = nullptr;
  std::string r = "cannot open";
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      r = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_close(h);
  return r;
}

// "" when `db` holds exactly the results of `want` (every task, equal results), else the first difference.
std::string difference(const std::string& db, const std::vector<store::TaskRecord>& want) {
  const auto got = store::ResultStore::open_read_only(db, /*verify=*/true).tasks({.episodes = true, .traces = false});
  if (got.size() != want.size()) return std::to_string(got.size()) + " tasks, want " + std::to_string(want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i].status != store::TaskStatus::done) return got[i].task_id + " is not done";
    if (const auto d = store::result_difference(got[i], want[i])) return got[i].task_id + ": " + *d;
  }
  return "";
}

std::vector<store::TaskRecord> results_of(const std::string& db) {
  return store::ResultStore::open_read_only(db).tasks({.episodes = true, .traces = false});
}

class CrashConsistency : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("crash");
    exp_ = test::write_temp_file(dir_, "tiny.yaml", kTiny);
  }
  std::vector<std::string> run_args(const std::string& db, std::vector<std::string> extra = {}) const {
    std::vector<std::string> a{"run", exp_, "--db", db, "--threads", "1", "--progress", "none"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  // A folder for one kill, holding nothing yet.
  std::string fresh(const std::string& tag, long n) const {
    const std::string d = dir_ + "/" + tag + std::to_string(n);
    fs::create_directory(d);
    return d;
  }
  std::string dir_, exp_;
};

TEST_F(CrashConsistency, RunKilledAtEveryWriteResumesToTheUninterruptedResult) {
  const std::string full = dir_ + "/full.db";
  ASSERT_EQ(deixis(run_args(full)).exit_code, 0);
  const auto want = results_of(full);
  ASSERT_EQ(want.size(), 2u);
  const long writes = counted_writes(run_args(dir_ + "/counted.db"), dir_);
  ASSERT_GT(writes, 10);
  std::cout << "[ run: " << writes << " file-system writes, each one killed in turn ]\n";
  // The writer thread's batches follow the workers' timing, so under load a
  // run may make a few writes more or fewer than the counted one: a few
  // more kills are tried, and a run that finishes is checked the same way.
  long killed = 0;
  for (long n = 1; n <= writes + 4; ++n) {
    SCOPED_TRACE("killed at write " + std::to_string(n));
    const std::string d = fresh("run", n), db = d + "/t.db";
    const auto k = deixis(run_args(db), n);
    if (k.signal == SIGKILL) ++killed;
    else EXPECT_EQ(k.exit_code, 0) << k.err;  // fewer writes this time: it finished
    if (fs::exists(db)) EXPECT_EQ(integrity(db), "ok");
    const auto r = deixis(run_args(db));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("crashed"), std::string::npos) << r.err;
    // (before reading it here: a reader may leave an empty -wal and a -shm)
    EXPECT_EQ(test::folder_listing(d), std::vector<std::string>{"t.db"}) << "left beside the database";
    EXPECT_EQ(integrity(db), "ok");
    EXPECT_EQ(difference(db, want), "");
    fs::remove_all(d);
  }
  EXPECT_GE(killed * 4, writes * 3) << killed << " of " << writes << " kills landed";
}

// Into a new OUT (built under a temporary name, linked into place) and into
// an existing OUT holding one shard (one transaction).
TEST_F(CrashConsistency, MergeKilledAtEveryWriteLeavesOldOrNewAndCompletes) {
  const std::string full = dir_ + "/full.db", s0 = dir_ + "/s0.db", s1 = dir_ + "/s1.db";
  ASSERT_EQ(deixis(run_args(full)).exit_code, 0);
  ASSERT_EQ(deixis(run_args(s0, {"--shard", "0/2"})).exit_code, 0);
  ASSERT_EQ(deixis(run_args(s1, {"--shard", "1/2"})).exit_code, 0);
  const auto want = results_of(full), first = results_of(s0);
  for (const bool existing : {false, true}) {
    SCOPED_TRACE(existing ? "into an existing database" : "into a new database");
    auto args = [&](const std::string& out) {
      return existing ? std::vector<std::string>{"merge", out, s1} : std::vector<std::string>{"merge", out, s0, s1};
    };
    auto prepare = [&](const std::string& out) {
      if (existing) fs::copy_file(s0, out);
    };
    const std::string counted = dir_ + (existing ? "/counted-existing.db" : "/counted-new.db");
    prepare(counted);
    const long writes = counted_writes(args(counted), dir_);
    ASSERT_GT(writes, 3);
    std::cout << "[ merge " << (existing ? "into an existing database" : "into a new database") << ": " << writes
              << " file-system writes, each one killed in turn ]\n";
    long killed = 0;
    for (long n = 1; n <= writes + 1; ++n) {
      SCOPED_TRACE("killed at write " + std::to_string(n));
      const std::string d = fresh(existing ? "into" : "new", n), out = d + "/m.db";
      prepare(out);
      const auto k = deixis(args(out), n);
      if (k.signal == SIGKILL) ++killed;
      else EXPECT_EQ(k.exit_code, 0) << k.err;
      if (fs::exists(out)) {
        EXPECT_EQ(integrity(out), "ok");
        const auto old_or_new = difference(out, want);
        if (!old_or_new.empty()) {
          EXPECT_TRUE(existing) << "a new OUT appeared incomplete: " << old_or_new;
          EXPECT_EQ(difference(out, first), "") << "neither the old OUT nor the merged one";
        }
      }
      const auto r = deixis(args(out));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(test::folder_listing(d), std::vector<std::string>{"m.db"}) << "left beside the database";
      EXPECT_EQ(difference(out, want), "");
      fs::remove_all(d);
    }
    EXPECT_GE(killed * 4, writes * 3) << killed << " of " << writes << " kills landed";
  }
}

TEST_F(CrashConsistency, ReportKilledAtEveryWriteLeavesTheOldOrTheNewSet) {
  const std::string a = dir_ + "/a.db", b = dir_ + "/b.db";
  ASSERT_EQ(deixis(run_args(a)).exit_code, 0);
  ASSERT_EQ(deixis(run_args(b, {"--param", "robot.max_speed=1.5"})).exit_code, 0);
  ASSERT_EQ(deixis({"report", a, "--out", dir_ + "/old"}).exit_code, 0);
  ASSERT_EQ(deixis({"report", b, "--out", dir_ + "/new"}).exit_code, 0);
  auto contents = [](const std::string& folder) {
    std::map<std::string, std::string> c;
    for (const auto& f : test::folder_listing(folder)) c[f] = test::read_file(folder + "/" + f);
    return c;
  };
  const auto old_set = contents(dir_ + "/old"), new_set = contents(dir_ + "/new");
  ASSERT_EQ(old_set.size(), 6u);  // three CSVs, meta.json, index.html and one env-NAME.html
  ASSERT_NE(old_set, new_set);
  const long writes = counted_writes({"report", b, "--out", dir_ + "/counted"}, dir_);
  fs::remove_all(dir_ + "/counted");
  fs::copy(dir_ + "/old", dir_ + "/counted");
  const long over_old = counted_writes({"report", b, "--out", dir_ + "/counted"}, dir_);
  std::cout << "[ report: " << writes << " file-system writes into a new folder, " << over_old
            << " over an old report, each one killed in turn ]\n";
  for (const bool over : {false, true}) {
    long killed = 0;
    const long total = over ? over_old : writes;
    for (long n = 1; n <= total + 1; ++n) {
      SCOPED_TRACE(std::string(over ? "over an old report" : "into a new folder") + ", killed at write " +
                   std::to_string(n));
      const std::string d = fresh(over ? "over" : "into", n), out = d + "/rep";
      if (over) fs::copy(dir_ + "/old", out);
      const auto k = deixis({"report", b, "--out", out}, n);
      if (k.signal == SIGKILL) ++killed;
      else EXPECT_EQ(k.exit_code, 0) << k.err;
      const auto now = contents(out);
      EXPECT_TRUE(now == new_set || (over ? now == old_set : now.empty())) << "a mix of " << now.size() << " files";
      const auto r = deixis({"report", b, "--out", out});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(contents(out), new_set);
      for (const auto& f : test::folder_listing(d))
        EXPECT_TRUE(f == "rep" || f.rfind("rep/", 0) == 0) << f << " left beside the report";
      fs::remove_all(d);
    }
    EXPECT_GE(killed * 4, total * 3) << killed << " of " << total << " kills landed";
  }
}

}  // namespace
}  // namespace deixis
