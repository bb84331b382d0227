// Hostile files through the real binary: inputs that are not regular files
// are refused at once (/dev/zero would never end, a FIFO would block its
// reader), and a tampered store is an error, not a crash.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis {
namespace {

// Runs deixis; a run still going after `limit` is killed and reported as hung
// (a guard against a blocked reader, not a speed check).
test::RunResult run_or_kill(const std::vector<std::string>& args, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto c = test::spawn_deixis(args);
  const auto until = std::chrono::steady_clock::now() + limit;
  for (;;) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == c.pid) break;
    if (std::chrono::steady_clock::now() > until) {
      kill(c.pid, SIGKILL);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return test::wait_deixis(c);
}

TEST(HostileFiles, DevicesAndFifosAreRefusedAtOnce) {
  const auto dir = test::temp_dir("hostile-files");
  const std::string fifo = dir + "/pipe.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string says;
  };
  for (const auto& c : std::vector<Case>{
           {{"validate", "/dev/zero"}, 1, "/dev/zero:1:1: $: is a character device, not a regular file"},
           {{"validate", fifo}, 1, "pipe.yaml:1:1: $: is a FIFO (named pipe), not a regular file"},
           {{"run", fifo, "--db", dir + "/r.db"}, 1, "is a FIFO (named pipe), not a regular file"},
           {{"report", fifo, "--out", dir + "/rep"}, 1, "is a FIFO (named pipe), not a regular file"},
           {{"compare", fifo, fifo}, 2, "is a FIFO (named pipe), not a regular file"},
           {{"compare", "/dev/zero", "/dev/zero"}, 2, "is a character device, not a regular file"}}) {
    const auto r = run_or_kill(c.args);
    EXPECT_EQ(r.signal, 0) << c.args[0] << " " << c.args[1] << ": hung and was killed";
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args[0] << " " << c.args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args[0] << " " << c.args[1] << ": " << r.err;
  }
  EXPECT_FALSE(test::folder_listing(dir).empty());  // only the FIFO: nothing was written
  for (const auto& f : test::folder_listing(dir)) EXPECT_EQ(f, "pipe.yaml");
}

// A renamed column (a tampered or foreign store) is a clear error naming the
// table and column in run, report and compare, never a crash; nothing is left beside it.
TEST(HostileFiles, RenamedColumnIsAnErrorNamingItNotACrash) {
  const auto dir = test::temp_dir("tampered");
  const std::string db = dir + "/s.db";
  const auto smoke = test::source_path("experiments/smoke.yaml");
  ASSERT_EQ(test::run_deixis({"run", smoke, "--db", db, "--progress", "none"}, test::source_dir()).exit_code, 0);
  {
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(h, "ALTER TABLE episodes RENAME COLUMN path_length_m TO plm", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
  }
  const std::string says = "table 'episodes' has no column 'path_length_m'";
  for (const auto& args : std::vector<std::vector<std::string>>{{"report", db, "--out", dir + "/rep"},
                                                                {"compare", db, db},
                                                                {"run", smoke, "--db", db, "--progress", "none"}}) {
    const auto r = run_or_kill(args);
    EXPECT_EQ(r.signal, 0) << args[0] << ": crashed or hung";
    EXPECT_EQ(r.exit_code, args[0] == "compare" ? 2 : 1) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args[0] << ": " << r.err;
  }
  for (const auto& f : test::folder_listing(dir)) EXPECT_TRUE(f == "s.db" || f == "s.db.lock") << f << " left behind";
}

void sql(const std::string& db, const std::string& statements) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(h, statements.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(h);
}

// Every value read is checked for its type and range: a tampered value is
// an error naming the table and column (and the value), never read as 0.
TEST(HostileFiles, TamperedValuesAreClearErrorsNamingTableAndColumn) {
  const auto dir = test::temp_dir("tampered-values");
  const std::string good = dir + "/good.db";
  const auto smoke = test::source_path("experiments/smoke.yaml");
  ASSERT_EQ(test::run_deixis({"run", smoke, "--db", good, "--progress", "none"}, test::source_dir()).exit_code, 0);
  const std::string one_episode = " WHERE task_id = (SELECT MIN(task_id) FROM episodes) AND repetition = 0";
  const std::string one_task = " WHERE task_id = (SELECT MIN(task_id) FROM tasks)";
  struct Case {
    std::string name, tamper, says;
  };
  int i = 0;
  for (const auto& c : std::vector<Case>{
           {"text in an integer column", "UPDATE episodes SET steps = 'abc'" + one_episode,
            "table 'episodes', column 'steps': 'abc' is not a whole number"},
           {"text in a real column", "UPDATE episodes SET path_length_m = 'far'" + one_episode,
            "table 'episodes', column 'path_length_m': 'far' is not a number"},
           {"a negative count", "UPDATE tasks SET plan_expansions = -3" + one_task,
            "table 'tasks', column 'plan_expansions': '-3' is invalid"},
           {"a count past 32 bits", "UPDATE tasks SET plan_n_commands = 9000000000" + one_task,
            "table 'tasks', column 'plan_n_commands': '9000000000' is invalid"},
           {"a negative seed", "UPDATE episodes SET seed = '-1'" + one_episode,
            "table 'episodes', column 'seed': '-1' is invalid"},
           {"an unknown status", "PRAGMA ignore_check_constraints = 1; UPDATE tasks SET status = 'fine'" + one_task,
            "table 'tasks', column 'status': 'fine' is invalid"},
           {"a success of 7", "PRAGMA ignore_check_constraints = 1; UPDATE episodes SET success = 7" + one_episode,
            "table 'episodes', column 'success': '7' is invalid"},
           {"config that is not JSON", "UPDATE experiment SET config_json = '{not json'",
            "table 'experiment', column 'config_json': '{not json' is not valid JSON"},
           {"config edited", "UPDATE experiment SET config_json = '{}'",
            "table 'experiment', column 'config_json': '{}' does not match the config_hash"},
           {"run details that are not JSON", "UPDATE runs SET details_json = '{oops'",
            "table 'runs', column 'details_json': '{oops' is not valid JSON"}}) {
    SCOPED_TRACE(c.name);
    const std::string db = dir + "/t" + std::to_string(++i) + ".db";
    std::filesystem::copy_file(good, db);
    sql(db, c.tamper);
    const auto r = run_or_kill({"report", db, "--out", dir + "/rep" + std::to_string(i)});
    EXPECT_EQ(r.signal, 0) << r.err;
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(db + ": " + c.says), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/rep" + std::to_string(i)));
  }
  // run and compare read the same way.
  const std::string db = dir + "/t1.db";
  auto r = run_or_kill({"compare", good, db});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("table 'episodes', column 'steps'"), std::string::npos) << r.err;
  r = run_or_kill({"run", smoke, "--db", dir + "/t8.db", "--progress", "none"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("table 'experiment', column 'config_json'"), std::string::npos) << r.err;
}

// A database another build wrote is resumed after a warning that says so.
TEST(HostileFiles, ADatabaseOfAnotherBuildIsResumedAfterAWarning) {
  const auto dir = test::temp_dir("other-build");
  const std::string db = dir + "/s.db";
  const auto smoke = test::source_path("experiments/smoke.yaml");
  ASSERT_EQ(test::run_deixis({"run", smoke, "--db", db, "--progress", "none"}, test::source_dir()).exit_code, 0);
  sql(db, "UPDATE experiment SET code_version = 'v0.0-old'; UPDATE runs SET code_version = 'v0.0-old'");
  const auto r = test::run_deixis({"run", smoke, "--db", db, "--progress", "none"}, test::source_dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + db + " holds results written by another build of deixis (v0.0-old; this is "),
            std::string::npos)
      << r.err;
  const auto again = test::run_deixis({"run", smoke, "--db", dir + "/fresh.db", "--progress", "none"}, test::source_dir());
  EXPECT_EQ(again.err.find("warning"), std::string::npos) << again.err;
}

// The report folder is one set: a report killed at any of its renames leaves
// the old report or the new one in DIR, never a mix, and the next report
// clears what the killed one left beside it (strace injects the SIGKILL).
TEST(HostileFiles, ReportKilledAtEveryRenameLeavesTheOldOrTheNewSet) {
  ASSERT_EQ(std::system("strace -o /dev/null true >/dev/null 2>&1"), 0)
      << "strace is not installed: run scripts/install-deps --with faults";
  const auto dir = test::temp_dir("report-kill");
  const auto smoke = test::source_path("experiments/smoke.yaml");
  ASSERT_EQ(test::run_deixis({"run", smoke, "--db", dir + "/a.db", "--progress", "none"}, test::source_dir()).exit_code, 0);
  ASSERT_EQ(test::run_deixis({"run", smoke, "--db", dir + "/b.db", "--progress", "none", "--param", "robot.max_speed=1.5"},
                             test::source_dir()).exit_code, 0);
  const std::vector<std::string> names{"coverage.csv", "episodes.csv", "index.html", "meta.json", "tasks.csv"};
  auto contents = [&](const std::string& folder) {
    std::vector<std::string> c;
    for (const auto& n : names) c.push_back(test::read_file(folder + "/" + n));
    return c;
  };
  ASSERT_EQ(test::run_deixis({"report", dir + "/a.db", "--out", dir + "/old"}).exit_code, 0);
  ASSERT_EQ(test::run_deixis({"report", dir + "/b.db", "--out", dir + "/new"}).exit_code, 0);
  const auto old_set = contents(dir + "/old"), new_set = contents(dir + "/new");
  int killed = 0;
  for (int when = 1; when <= 6; ++when) {
    const std::string out = dir + "/r" + std::to_string(when);
    ASSERT_EQ(test::run_deixis({"report", dir + "/a.db", "--out", out}).exit_code, 0);
    const std::string cmd = "strace -f -o /dev/null -e inject=rename,renameat,renameat2:signal=SIGKILL:when=" +
                            std::to_string(when) + " '" + test::deixis_binary() + "' report '" + dir + "/b.db' --out '" +
                            out + "' >/dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    killed += rc != 0;
    const auto now = contents(out);
    EXPECT_TRUE(now == old_set || now == new_set) << "a mix after a kill at rename " << when;
    // The next report finishes and removes what the killed one left beside the folder.
    ASSERT_EQ(test::run_deixis({"report", dir + "/b.db", "--out", out}).exit_code, 0);
    EXPECT_EQ(contents(out), new_set);
    for (const auto& f : test::folder_listing(dir))
      EXPECT_EQ(f.find(".r" + std::to_string(when) + "."), std::string::npos) << f << " left behind";
  }
  EXPECT_GT(killed, 0) << "no rename was ever interrupted: the test tested nothing";
}

}  // namespace
}  // namespace deixis
