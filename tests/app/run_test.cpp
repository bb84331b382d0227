// deixis run, the real binary, on experiments/smoke.yaml: the same episodes.csv
// whatever the thread count, the sharding, or a kill and resume; errors,
// crashes, signals and foreign databases end the way docs/experiments.md says.
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

namespace fs = std::filesystem;
using test::read_file;

using test::Child;
using Done = test::RunResult;

// deixis with extra environment variables (cluster and test-hook variables
// cleared), output to files, run from `cwd`.
Child spawn(const std::vector<std::string>& args, const std::map<std::string, std::string>& env = {},
            const std::string& cwd = test::source_dir()) {
  test::ChildOptions opt;
  opt.cwd = cwd;
  opt.env = env;
  return test::spawn_deixis(args, opt);
}

Done wait_for(const Child& c) { return test::wait_deixis(c); }

Done deixis(const std::vector<std::string>& args, const std::map<std::string, std::string>& env = {},
            const std::string& cwd = test::source_dir()) {
  return wait_for(spawn(args, env, cwd));
}

const std::string kSmoke = test::source_path("experiments/smoke.yaml");
constexpr int kSmokeTasks = 8;  // 2 environments x 1 start x 2 goals x 2 sets

// Tasks stored so far (0 while the file does not exist yet).
long long stored_tasks(const std::string& db) {
  try {
    if (!fs::exists(db)) return 0;
    return store::ResultStore::open_read_only(db).summary().tasks;
  } catch (const std::exception&) {
    return 0;  // being created
  }
}

class RunCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_dir_ = new std::string(test::temp_dir("run-base"));
    const std::string db = *base_dir_ + "/base.db";
    const auto r = deixis({"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none", "--summary-json",
                           *base_dir_ + "/summary.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    baseline_ = new std::string(report_of(db, *base_dir_ + "/report"));
    summary_ = new std::string(read_file(*base_dir_ + "/summary.json"));
    run_out_ = new std::string(r.out);
  }
  static void TearDownTestSuite() {
    delete base_dir_;
    delete baseline_;
    delete summary_;
    delete run_out_;
  }
  void SetUp() override {
    if (!baseline_ || baseline_->empty()) GTEST_SKIP() << "the baseline run failed";
    dir_ = test::temp_dir("run");
  }
  static std::string report_of(const std::string& db, const std::string& out) {
    const auto r = deixis({"report", db, "--out", out});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_file(out + "/episodes.csv");
  }
  std::string report(const std::string& db) { return report_of(db, dir_ + "/report-" + fs::path(db).stem().string()); }
  static std::vector<std::string> lines(const std::string& csv) {
    std::vector<std::string> out;
    std::istringstream in(csv);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // Waits (bounded, 5 minutes: a slow machine only makes it wait longer) until `db` holds at least `n` tasks.
  static bool wait_for_tasks(const std::string& db, long long n, pid_t pid) {
    for (int i = 0; i < 30000; ++i) {
      if (stored_tasks(db) >= n) return true;
      int status;
      if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended before
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  static std::string* base_dir_;
  static std::string* baseline_;
  static std::string* summary_;
  static std::string* run_out_;
  std::string dir_;
};
std::string* RunCommand::base_dir_ = nullptr;
std::string* RunCommand::baseline_ = nullptr;
std::string* RunCommand::summary_ = nullptr;
std::string* RunCommand::run_out_ = nullptr;

TEST_F(RunCommand, BaselineHasEveryEpisodeAndASummary) {
  const auto rows = lines(*baseline_);
  ASSERT_EQ(rows.size(), 1u + kSmokeTasks * 2);  // header + 2 repetitions per task
  EXPECT_EQ(rows[0].rfind("experiment,task_id,", 0), 0u);
  const auto j = nlohmann::json::parse(*summary_);
  for (const char* k : {"tasks", "episodes", "sim_steps", "wall_s", "steps_per_s", "planning_s", "execution_s", "storage_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["tasks"], kSmokeTasks);
  EXPECT_EQ(j["episodes"], kSmokeTasks * 2);
  EXPECT_GT(j["sim_steps"].get<double>(), 0);
  // The summary table: per environment and set, and the database path.
  EXPECT_NE(run_out_->find("crisman1993_open_field"), std::string::npos) << *run_out_;
  EXPECT_NE(run_out_->find("coverage"), std::string::npos);
  EXPECT_NE(run_out_->find("results: " + *base_dir_ + "/base.db"), std::string::npos);
}

// The summary counts budget_exhausted (unknown) pairs apart from no_plan and
// shows coverage as a range while any pair is unknown.
TEST_F(RunCommand, SummaryShowsUnknownPairsApartAndCoverageAsARange) {
  const std::string db = dir_ + "/unknown.db";
  fs::copy_file(*base_dir_ + "/base.db", db);
  {
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    const char* sql =
        "UPDATE tasks SET plan_status = 'budget_exhausted', plan_budget = 'max_expansions' WHERE task_id = (SELECT "
        "task_id FROM tasks WHERE environment = 'u_trap' AND primitive_set = 'paper' ORDER BY task_id LIMIT 1); "
        "UPDATE episodes SET outcome = 'budget_exhausted', success = 0 WHERE task_id IN (SELECT task_id FROM tasks "
        "WHERE plan_status = 'budget_exhausted');";
    EXPECT_EQ(sqlite3_exec(h, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(h);
    sqlite3_close(h);
  }
  const auto r = deixis({"run", kSmoke, "--db", db, "--threads", "1", "--progress", "none"});  // all stored: prints only
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string line;
  for (const auto& l : lines(r.out))
    if (l.rfind("u_trap ", 0) == 0 && l.find(" paper ") != std::string::npos) line = l;
  ASSERT_FALSE(line.empty()) << r.out;
  std::istringstream in(line);
  std::vector<std::string> f;
  for (std::string w; in >> w;) f.push_back(w);
  // environment set pairs reachable found no_plan budget unreachable existence success plan_ok coverage
  ASSERT_EQ(f.size(), 12u) << line;
  EXPECT_EQ(f[4], "1") << line;  // found
  EXPECT_EQ(f[5], "0") << line;  // no_plan: none proved
  EXPECT_EQ(f[6], "1") << line;  // budget_exhausted: its own count
  EXPECT_EQ(f[11], "50.0-100.0%") << line;
}

TEST_F(RunCommand, ThreadCountDoesNotChangeEpisodes) {
  const auto r = deixis({"run", kSmoke, "--db", dir_ + "/t1.db", "--threads", "1", "--progress", "log"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("deixis run:"), std::string::npos);  // log lines on a non-terminal
  EXPECT_EQ(report(dir_ + "/t1.db"), *baseline_);
}

TEST_F(RunCommand, TwoShardsMergedEqualOneRun) {
  for (int k = 0; k < 2; ++k) {
    const auto r = deixis({"run", kSmoke, "--db", dir_ + "/s" + std::to_string(k) + ".db", "--shard",
                           std::to_string(k) + "/2", "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // Each shard holds part of the tasks.
  EXPECT_LT(stored_tasks(dir_ + "/s0.db"), kSmokeTasks);
  EXPECT_EQ(stored_tasks(dir_ + "/s0.db") + stored_tasks(dir_ + "/s1.db"), kSmokeTasks);
  const auto m = deixis({"merge", dir_ + "/merged.db", dir_ + "/s0.db", dir_ + "/s1.db"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(report(dir_ + "/merged.db"), *baseline_);
}

TEST_F(RunCommand, ShardDefaultsFromSlurmVariables) {
  const auto r = deixis({"run", kSmoke, "--db", dir_ + "/s.db", "--progress", "none"},
                        {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("shard 1/2"), std::string::npos) << r.out;
  const auto bad = deixis({"run", kSmoke, "--db", dir_ + "/bad.db"},
                          {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "1"}});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("DEIXIS_SHARD_COUNT"), std::string::npos) << bad.err;
}

TEST_F(RunCommand, ABadShardIsAUsageErrorNamingTheFlag) {
  const auto r = deixis({"run", kSmoke, "--db", dir_ + "/s.db", "--progress", "none", "--shard", "2/2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("deixis: --shard: ", 0), 0u) << r.err;  // the CLI names its flag, the library does not
  EXPECT_EQ(r.err.find("--shard", 9), std::string::npos) << r.err;  // once
}

TEST_F(RunCommand, KilledPartwayAndResumedEqualsUninterrupted) {
  const std::string db = dir_ + "/killed.db";
  // Slow tasks down so that the kill lands mid-run.
  const auto c = spawn({"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none"},
                       {{"DEIXIS_TEST_TASK_DELAY_MS", "300"}});
  ASSERT_TRUE(wait_for_tasks(db, 1, c.pid)) << read_file(c.err_path);
  kill(c.pid, SIGKILL);
  const auto k = wait_for(c);
  EXPECT_EQ(k.signal, SIGKILL);
  const long long landed = stored_tasks(db);
  EXPECT_GE(landed, 1);
  EXPECT_LT(landed, kSmokeTasks);
  const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(landed) + " skipped"), std::string::npos) << r.out;
  EXPECT_EQ(report(db), *baseline_);
}

// One writer per database: runs started beside a live run (the same
// definition, --force, another --param) are refused at once, naming the
// holder, and write nothing; the first run's result equals an undisturbed one.
TEST_F(RunCommand, SecondWriterIsRefusedAndTheFirstRunsUndisturbed) {
  const std::string db = dir_ + "/shared.db";
  const auto first = spawn({"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none"},
                           {{"DEIXIS_TEST_TASK_DELAY_MS", "300"}});
  ASSERT_TRUE(wait_for_tasks(db, 1, first.pid)) << read_file(first.err_path);
  for (const auto& extra : std::vector<std::vector<std::string>>{
           {}, {"--force"}, {"--param", "robot.max_speed=1.0", "--force"}, {"--max-attempts", "1"}}) {
    std::vector<std::string> args{"run", kSmoke, "--db", db, "--progress", "none"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto second = deixis(args);
    EXPECT_EQ(second.exit_code, 1) << second.out << second.err;
    EXPECT_NE(second.err.find("another deixis is writing this database"), std::string::npos) << second.err;
    EXPECT_NE(second.err.find("pid " + std::to_string(first.pid)), std::string::npos) << second.err;
  }
  const auto r = wait_for(first);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(report(db), *baseline_);
  // The lock went with its holder: the next run resumes (everything is stored).
  const auto again = deixis({"run", kSmoke, "--db", db, "--progress", "none"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find(std::to_string(kSmokeTasks) + " skipped"), std::string::npos) << again.out;
}

TEST_F(RunCommand, SigtermSavesExitsNonZeroAndResumes) {
  const std::string db = dir_ + "/term.db";
  const auto c = spawn({"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none"},
                       {{"DEIXIS_TEST_TASK_DELAY_MS", "300"}});
  ASSERT_TRUE(wait_for_tasks(db, 1, c.pid)) << read_file(c.err_path);
  kill(c.pid, SIGTERM);
  const auto t = wait_for(c);
  EXPECT_EQ(t.exit_code, 128 + SIGTERM) << t.err;
  EXPECT_NE(t.err.find("interrupted"), std::string::npos) << t.err;
  const long long saved = stored_tasks(db);
  EXPECT_LT(saved, kSmokeTasks);
  const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(report(db), *baseline_);
}

TEST_F(RunCommand, SigintSavesExitsNonZeroAndResumes) {
  const std::string db = dir_ + "/int.db";
  const auto c = spawn({"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none"},
                       {{"DEIXIS_TEST_TASK_DELAY_MS", "300"}});
  ASSERT_TRUE(wait_for_tasks(db, 1, c.pid)) << read_file(c.err_path);
  const long long before = stored_tasks(db);
  kill(c.pid, SIGINT);
  const auto t = wait_for(c);
  EXPECT_EQ(t.exit_code, 128 + SIGINT) << t.err;
  EXPECT_NE(t.err.find("interrupted by signal 2"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("the same command resumes"), std::string::npos) << t.err;
  const long long saved = stored_tasks(db);
  EXPECT_GE(saved, before);  // nothing stored is lost; the tasks in flight were finished and saved
  EXPECT_LT(saved, kSmokeTasks);
  {
    const auto s = store::ResultStore::open_read_only(db, /*verify=*/true);
    bool interrupted = false;
    for (const auto& run : s.runs()) interrupted = interrupted || run.status == "interrupted";
    EXPECT_TRUE(interrupted) << "the run is recorded as interrupted";
    EXPECT_EQ(s.summary().started_unfinished, 0) << "a clean stop leaves no task marked started";
  }
  // Even with --max-attempts 1 no task is blamed for a clean stop.
  const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none", "--max-attempts", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(saved) + " skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 0 crashed"), std::string::npos) << r.out;
  EXPECT_EQ(report(db), *baseline_);
}

TEST_F(RunCommand, ATaskThatThrowsIsRecordedAsErrorAndTheOthersFinish) {
  const std::string db = dir_ + "/err.db";
  const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none"}, {{"DEIXIS_TEST_THROW_TASK", "u_trap"}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 failed"), std::string::npos) << r.out;
  const auto got = lines(report(db)), want = lines(*baseline_);
  ASSERT_EQ(got.size(), want.size());
  int errors = 0;
  for (size_t i = 1; i < got.size(); ++i) {
    if (got[i].find(",u_trap,") != std::string::npos) {
      ++errors;
      EXPECT_NE(got[i].find(",error,"), std::string::npos) << got[i];
      EXPECT_NE(got[i].find("throws on purpose"), std::string::npos) << got[i];
    } else {
      EXPECT_EQ(got[i], want[i]);  // the other tasks are untouched
    }
  }
  EXPECT_EQ(errors, 4 * 2);
}

TEST_F(RunCommand, ATaskThatCrashesIsRecordedAsCrashedAfterMaxAttempts) {
  const std::string db = dir_ + "/crash.db";
  const auto want = lines(*baseline_);
  const std::string victim = want[1].substr(want[1].find(',') + 1, 16);  // the first task's id
  const std::map<std::string, std::string> env{{"DEIXIS_TEST_CRASH_TASK", victim}};
  for (int attempt = 1; attempt <= 2; ++attempt) {
    const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none", "--max-attempts", "2"}, env);
    EXPECT_EQ(r.signal, SIGABRT) << "attempt " << attempt << ": " << r.err;
  }
  // The third run does not start it again: it records the crash and finishes the rest.
  const auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none", "--max-attempts", "2"}, env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 crashed"), std::string::npos) << r.out;
  const auto got = lines(report(db));
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 1; i < got.size(); ++i) {
    if (got[i].find(victim) != std::string::npos) EXPECT_NE(got[i].find(",crashed,"), std::string::npos) << got[i];
    else EXPECT_EQ(got[i], want[i]);
  }
}

TEST_F(RunCommand, ForeignAndCorruptFilesAreRefusedAndLeftAlone) {
  const std::string text = test::write_temp_file(dir_, "notes.db", "these are my notes, not a database\n");
  auto r = deixis({"run", kSmoke, "--db", text, "--progress", "none"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("notes.db"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(text), "these are my notes, not a database\n");

  std::string junk = std::string("SQLite format 3") + '\0' + std::string(4096, 'x');
  const std::string corrupt = test::write_temp_file(dir_, "corrupt.db", junk);
  r = deixis({"run", kSmoke, "--db", corrupt, "--progress", "none"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_file(corrupt), junk);

  r = deixis({"run", kSmoke, "--db", dir_ + "/no/such/folder/x.db", "--progress", "none"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/no"));
}

TEST_F(RunCommand, ADatabaseOfAnotherDefinitionNeedsForce) {
  const std::string db = dir_ + "/other.db";
  ASSERT_EQ(deixis({"run", kSmoke, "--db", db, "--progress", "none"}).exit_code, 0);
  auto r = deixis({"run", kSmoke, "--db", db, "--progress", "none", "--param", "robot.max_speed=2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(report(db), *baseline_);  // untouched
  r = deixis({"run", kSmoke, "--db", db, "--progress", "none", "--param", "robot.max_speed=2", "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(report(db), *baseline_);
}

TEST_F(RunCommand, ABadExperimentIsALocatedErrorAndWritesNothing) {
  const std::string exp = test::write_temp_file(
      dir_, "bad.yaml",
      "name: bad\nenvironments: [u_trap]\nprimitive_sets: [paper, teleport]\nsweep:\n  robot.max_speed: [1, .nan]\n");
  const auto r = deixis({"run", exp, "--db", dir_ + "/bad.db"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(exp + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("$.primitive_sets[1]: no primitive set named 'teleport'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(exp + ":5:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("$.sweep.robot.max_speed[1]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/bad.db"));
  const auto p = deixis({"run", kSmoke, "--db", dir_ + "/p.db", "--param", "robot.warp=9"});
  EXPECT_EQ(p.exit_code, 1);
  EXPECT_NE(p.err.find("--param: robot.warp: unknown robot parameter"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir_ + "/p.db"));
}

TEST_F(RunCommand, DefaultDatabaseGoesUnderResults) {
  const std::string exp = test::write_temp_file(
      dir_, "mine.yaml",
      "name: mine\nenvironments: [" + test::source_path("environments/u_trap.yaml") +
          "]\nprimitive_sets: [approach_only]\nstarts: [west]\ngoals: [behind_u]\nrepetitions: 1\n");
  const auto r = deixis({"run", exp, "--catalog", test::source_path("catalog"), "--progress", "none"}, {}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/results/mine.db"));
  EXPECT_NE(r.out.find("results: results/mine.db"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace deixis
