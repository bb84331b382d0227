// `deixis report DB --out DIR` (the CSV part): the real binary on hand-built
// stores; identical bytes for equal result sets, no partial output on errors.
#include <filesystem>

#include <gtest/gtest.h>

#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

std::vector<store::TaskRecord> some_tasks() {
  std::vector<store::TaskRecord> out;
  for (const char* env : {"kitchen", "hall, \"east\""})
    for (const char* set : {"paper", "approach_only"})
      for (const char* start : {"s1", "s2"}) out.push_back(sample_task({.environment = env, .start = start, .set = set}));
  return out;
}

std::string db_with(const std::string& path, std::vector<store::TaskRecord> tasks, bool reversed = false) {
  if (reversed) std::reverse(tasks.begin(), tasks.end());
  auto s = store::ResultStore::open(path, sample_meta());
  for (const auto& t : tasks) s.write_tasks({t});
  return path;
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(dir)) out.push_back(f.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The CSV files are there and no temporary is left (other files, e.g. index.html, may be too).
void expect_report_files(const std::string& dir) {
  const auto names = names_in(dir);
  for (const char* f : {"coverage.csv", "episodes.csv", "tasks.csv"})
    EXPECT_NE(std::find(names.begin(), names.end(), f), names.end()) << f;
  for (const auto& n : names) EXPECT_NE(n.front(), '.') << n;
}

TEST(ReportCsv, WritesTheTablesAndPrintsTheirPaths) {
  const auto dir = temp_dir("report-app");
  const auto db = db_with(dir + "/r.db", some_tasks());
  const auto out = dir + "/reports/today";  // created, parents too
  const auto r = run_deixis({"report", db, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_report_files(out);
  for (const char* f : {"episodes.csv", "coverage.csv", "tasks.csv"})
    EXPECT_NE(r.out.find(out + "/" + f + "\n"), std::string::npos) << r.out;
  const auto episodes = read_file(out + "/episodes.csv");
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 1 + 8 * 3);
  EXPECT_NE(episodes.find("\"hall, \"\"east\"\"\""), std::string::npos);
  const auto coverage = read_file(out + "/coverage.csv");
  EXPECT_NE(coverage.find("unit,kitchen,paper,{},2,2,2,2,6,4,"), std::string::npos) << coverage;
}

TEST(ReportCsv, EqualResultSetsGiveByteIdenticalFiles) {
  const auto dir = temp_dir("report-app");
  const auto a = db_with(dir + "/a.db", some_tasks());
  const auto b = db_with(dir + "/b.db", some_tasks(), /*reversed=*/true);
  ASSERT_EQ(run_deixis({"report", a, "--out", dir + "/ra"}).exit_code, 0);
  ASSERT_EQ(run_deixis({"report", b, "--out", dir + "/rb"}).exit_code, 0);
  for (const char* f : {"episodes.csv", "coverage.csv", "tasks.csv"}) {
    EXPECT_FALSE(read_file(dir + "/ra/" + f).empty()) << f;
    EXPECT_EQ(read_file(dir + "/ra/" + f), read_file(dir + "/rb/" + f)) << f;
  }
}

TEST(ReportCsv, FailuresLeaveNoPartialReport) {
  const auto dir = temp_dir("report-app");
  const auto db = db_with(dir + "/r.db", some_tasks());
  // DIR is a file: refused, the file kept.
  const auto file = write_temp_file(dir, "not_a_dir", "keep me\n");
  auto r = run_deixis({"report", db, "--out", file});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(file), "keep me\n");
  // A foreign database: refused, nothing created.
  const auto foreign = write_temp_file(dir, "foreign.db", "id,name\n1,x\n");
  r = run_deixis({"report", foreign, "--out", dir + "/new"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a deixis results database"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/new"));
  // A failing report over an old one leaves the old files as they were.
  ASSERT_EQ(run_deixis({"report", db, "--out", dir + "/old"}).exit_code, 0);
  const auto before = read_file(dir + "/old/episodes.csv");
  r = run_deixis({"report", dir + "/missing.db", "--out", dir + "/old"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.db: no such file"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir + "/old/episodes.csv"), before);
  expect_report_files(dir + "/old");
  // Usage.
  EXPECT_EQ(run_deixis({"report", db}).exit_code, 2);
}

}  // namespace
}  // namespace deixis::test
