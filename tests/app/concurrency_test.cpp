// Several runs on one database, started at staggered moments (together,
// while the first one writes, after it finished) with --force, --param and
// --max-attempts variations: each ends in a clear refusal or a result
// identical to a single run's; no task is `crashed`; the `runs` table
// records the runs that wrote. One writer at a time (the flock on DB.lock)
// is what makes this hold (docs/reliability.md).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

namespace fs = std::filesystem;

const std::string kSmoke = test::source_path("experiments/smoke.yaml");
constexpr int kSmokeTasks = 8;
const std::vector<std::string> kOtherDefinition{"--param", "robot.max_speed=1.0"};

std::vector<std::string> run_args(const std::string& db, const std::vector<std::string>& extra) {
  std::vector<std::string> a{"run", kSmoke, "--db", db, "--threads", "2", "--progress", "none"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

test::Child start(const std::string& db, const std::vector<std::string>& extra) {
  test::ChildOptions opt;
  opt.cwd = test::source_dir();
  opt.env["DEIXIS_TEST_TASK_DELAY_MS"] = "200";  // slow tasks: the later runs start while it writes
  return test::spawn_deixis(run_args(db, extra), opt);
}

long long stored_tasks(const std::string& db) {
  try {
    return fs::exists(db) ? store::ResultStore::open_read_only(db).summary().tasks : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

bool exited(pid_t pid) {
  siginfo_t info{};
  return waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

// When a later run starts, relative to the first one.
enum class Moment { together, first_task_stored, half_stored, first_finished };

void wait_until(Moment m, const std::string& db, pid_t first) {
  for (int i = 0; i < 30000; ++i) {  // bounded (5 minutes); a slow machine only waits longer
    switch (m) {
      case Moment::together: return;
      case Moment::first_task_stored:
        if (exited(first) || stored_tasks(db) >= 1) return;
        break;
      case Moment::half_stored:
        if (exited(first) || stored_tasks(db) >= kSmokeTasks / 2) return;
        break;
      case Moment::first_finished:
        if (exited(first)) return;
        break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

struct Later {
  Moment when;
  std::vector<std::string> extra;  // options of this run
};

class Concurrency : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::temp_dir("concurrency"));
    for (const bool other : {false, true}) {
      const std::string db = *dir_ + (other ? "/other.db" : "/single.db");
      const auto r = test::run_deixis(run_args(db, other ? kOtherDefinition : std::vector<std::string>{}),
                                      test::source_dir());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      (*single_)[store::ResultStore::open_read_only(db).meta().config_hash] = episodes(db, db + ".report");
    }
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string episodes(const std::string& db, const std::string& out) {
    const auto r = test::run_deixis({"report", db, "--out", out});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return test::read_file(out + "/episodes.csv");
  }

  // The first run (plain) and the later ones; then the checks.
  void scenario(const std::string& name, const std::vector<Later>& later) {
    SCOPED_TRACE(name);
    const std::string folder = *dir_ + "/" + name;
    fs::create_directory(folder);
    const std::string db = folder + "/shared.db";
    struct Started {
      test::Child child;
      std::vector<std::string> extra;
    };
    std::vector<Started> runs{{start(db, {}), {}}};
    for (const auto& l : later) {
      wait_until(l.when, db, runs.front().child.pid);
      runs.push_back({start(db, l.extra), l.extra});
    }
    std::set<long> wrote;  // PIDs of the runs that ended well
    std::map<long, bool> other_definition;
    for (const auto& r : runs) {
      const auto done = test::wait_deixis(r.child);
      EXPECT_EQ(done.signal, 0) << done.err;
      const bool other = r.extra.size() >= 2 && r.extra[0] == "--param";
      other_definition[r.child.pid] = other;
      if (done.exit_code == 0) {
        wrote.insert(r.child.pid);
        EXPECT_NE(done.out.find(" 0 crashed"), std::string::npos) << done.out;
        continue;
      }
      EXPECT_EQ(done.exit_code, 1) << done.out << done.err;
      const bool refused = done.err.find("another deixis is writing this database") != std::string::npos ||
                           done.err.find("holds results of a different experiment definition") != std::string::npos;
      EXPECT_TRUE(refused) << "not a clear refusal: " << done.err;
    }
    ASSERT_FALSE(wrote.empty()) << "every run was refused";
    std::cout << "[ " << name << ": " << wrote.size() << " of " << runs.size() << " runs ended well, the others were refused ]\n";
    // Nothing beside the database (no lock file, no temporary). This test's
    // own probes are readers, which may leave an empty -wal and a -shm when
    // one opened the file just after the last writer closed it.
    for (const auto& f : test::folder_listing(folder)) {
      if (f == "shared.db" || f == "shared.db-shm") continue;
      EXPECT_TRUE(f == "shared.db-wal" && fs::file_size(folder + "/" + f) == 0) << f << " left beside the database";
    }
    const auto s = store::ResultStore::open_read_only(db, /*verify=*/true);
    const auto sum = s.summary();
    EXPECT_EQ(sum.tasks, kSmokeTasks);
    EXPECT_EQ(sum.done, kSmokeTasks);
    EXPECT_EQ(sum.crashed, 0);
    EXPECT_EQ(sum.started_unfinished, 0);
    // The result is a single run's, of the definition the database holds.
    const auto want = single_->find(s.meta().config_hash);
    ASSERT_NE(want, single_->end()) << "a definition no run asked for";
    EXPECT_EQ(episodes(db, folder + "/report"), want->second);
    // Every recorded run ended well, once each, and together they wrote every task.
    std::int64_t written = 0;
    std::set<long> recorded;
    for (const auto& run : s.runs()) {
      EXPECT_EQ(run.status, "finished");
      const long pid = nlohmann::json::parse(run.details_json).at("pid").get<long>();
      EXPECT_TRUE(wrote.count(pid)) << "a run recorded that did not write: pid " << pid;
      EXPECT_TRUE(recorded.insert(pid).second) << "pid " << pid << " recorded twice";
      written += run.tasks_written;
    }
    EXPECT_EQ(written, kSmokeTasks);
    // Runs of one definition only: every run that ended well is recorded.
    bool mixed = false;
    for (const long pid : wrote) mixed = mixed || other_definition[pid] != other_definition[*wrote.begin()];
    if (!mixed) EXPECT_EQ(recorded, wrote);
  }

  static std::string* dir_;
  static std::map<std::string, std::string>* single_;  // config hash -> episodes.csv of a single run
};
std::string* Concurrency::dir_ = nullptr;
std::map<std::string, std::string>* Concurrency::single_ = new std::map<std::string, std::string>;

TEST_F(Concurrency, TwoRunsOnOneDatabaseEndInARefusalOrASingleRunsResult) {
  std::vector<std::string> force_other{"--force"};
  force_other.insert(force_other.end(), kOtherDefinition.begin(), kOtherDefinition.end());
  scenario("together-force-param", {{Moment::together, force_other}});
  scenario("midway-force", {{Moment::first_task_stored, {"--force"}}});
  scenario("midway-force-param", {{Moment::half_stored, force_other}});
  scenario("after-plain", {{Moment::first_finished, {}}});
}

TEST_F(Concurrency, FiveRunsOnOneDatabaseEndInARefusalOrASingleRunsResult) {
  std::vector<std::string> force_other{"--force"};
  force_other.insert(force_other.end(), kOtherDefinition.begin(), kOtherDefinition.end());
  scenario("five", {{Moment::together, {"--force"}},
                    {Moment::first_task_stored, force_other},
                    {Moment::half_stored, {"--max-attempts", "1"}},
                    {Moment::first_finished, {}}});
}

}  // namespace
}  // namespace deixis
