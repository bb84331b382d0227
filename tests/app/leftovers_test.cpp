// What killed writers leave beside a file (hidden temporaries named with
// their PID) is removed by the next run, merge or report of that file when
// the PID is gone; a live PID's temporary is kept (it may be writing).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis {
namespace {

namespace fs = std::filesystem;

// A PID no process has: a child that exited and was reaped.
std::string dead_pid() {
  const pid_t p = fork();
  if (p == 0) _exit(0);
  int status = 0;
  waitpid(p, &status, 0);
  return std::to_string(p);
}

bool has(const std::vector<std::string>& v, const std::string& f) { return std::find(v.begin(), v.end(), f) != v.end(); }

TEST(Leftovers, StaleTemporariesOfDeadWritersAreRemovedByTheNextWriter) {
  const auto dir = test::temp_dir("leftovers");
  const auto smoke = test::source_path("experiments/smoke.yaml");
  const std::string dead = dead_pid(), live = std::to_string(getppid());  // our parent outlives this test
  auto plant = [&](const std::string& name) { test::write_temp_file(dir, name, "left by a killed process"); };
  const std::vector<std::string> stale{".s.db.creating." + dead, ".s.db.creating." + dead + "-journal",
                                       ".s.db.merging." + dead, ".s.db.merging." + dead + "-wal",
                                       ".s.db.merging." + dead + "-shm"};
  for (const auto& f : stale) plant(f);
  plant(".s.db.creating." + live);
  plant(".other.db.creating." + dead);  // another database's: not this writer's business
  auto r = test::run_deixis({"run", smoke, "--db", dir + "/s.db", "--progress", "none"}, test::source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(dir + "/s.db: removed 5 temporary file(s)"), std::string::npos) << r.err;
  auto now = test::folder_listing(dir);
  for (const auto& f : stale) EXPECT_FALSE(has(now, f)) << f;
  EXPECT_TRUE(has(now, ".s.db.creating." + live));
  EXPECT_TRUE(has(now, ".other.db.creating." + dead));

  // merge into a new OUT, with a dead merge's temporary and its -wal/-shm beside it.
  for (const char* side : {"", "-wal", "-shm"}) plant(".m.db.merging." + dead + side);
  r = test::run_deixis({"merge", dir + "/m.db", dir + "/s.db"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(dir + "/m.db: removed 3 temporary file(s)"), std::string::npos) << r.err;
  now = test::folder_listing(dir);
  for (const char* side : {"", "-wal", "-shm"}) EXPECT_FALSE(has(now, ".m.db.merging." + dead + side));

  // report: a staging folder beside DIR, and (DIR holding a folder: written
  // file by file) a file's temporary inside it.
  const std::string rep = dir + "/rep";
  fs::create_directories(rep + "/notes");
  plant("rep/.episodes.csv.tmp." + dead);
  plant("rep/.episodes.csv.tmp." + live);
  fs::create_directory(dir + "/.rep.staging." + dead);
  plant(".rep.staging." + dead + "/index.html");
  r = test::run_deixis({"report", dir + "/s.db", "--out", rep});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  now = test::folder_listing(dir);
  EXPECT_FALSE(has(now, "rep/.episodes.csv.tmp." + dead));
  EXPECT_TRUE(has(now, "rep/.episodes.csv.tmp." + live));
  EXPECT_FALSE(has(now, ".rep.staging." + dead));
  EXPECT_TRUE(has(now, "rep/episodes.csv"));
}

}  // namespace
}  // namespace deixis
