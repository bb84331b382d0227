// `deixis compare` through the real binary on real sweeps of experiments/smoke.yaml:
// equal sets (exit 0), a degraded catalog (exit 1, the flipped pairs listed),
// mismatched experiments (a warning, only common scenarios), errors (exit 2),
// and the committed baseline (the CI gate, scripts/regression).
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

// One smoke sweep per test process (the runner is deterministic).
const std::string& smoke_db() {
  static const std::string path = [] {
    const auto dir = temp_dir("compare-smoke");
    const auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/smoke.db", "--threads", "2",
                               "--progress", "none"},
                              source_dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/smoke.db";
  }();
  return path;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

TEST(CompareApp, EqualSetsExitZero) {
  const auto dir = temp_dir("compare-equal");
  const auto r = run_deixis({"compare", smoke_db(), smoke_db(), "--html", dir + "/compare.html"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("verdict: no regression"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const auto html = read_file(dir + "/compare.html");
  EXPECT_NE(html.find("No regression"), std::string::npos);
}

// A no_plan pair (u_trap west -> behind_u, approach_only, made so in the
// CSV: the smoke sweep plans every pair) turned budget_exhausted: the
// knowledge changed, the coverage did not: exit 0, its own section.
TEST(CompareApp, NoPlanToBudgetExhaustedIsKnowledgeChangedNotARegression) {
  const auto dir = temp_dir("compare-knowledge");
  ASSERT_EQ(run_deixis({"report", smoke_db(), "--out", dir + "/base"}).exit_code, 0);
  std::string proved;  // base: the pair's rows as a proved no_plan
  {
    std::istringstream in(read_file(dir + "/base/episodes.csv"));
    for (std::string line; std::getline(in, line);) {
      if (line.find(",u_trap,") != std::string::npos && line.find(",west,behind_u,approach_only,") != std::string::npos) {
        const auto p = line.find(",1,reached,,done,found,");
        ASSERT_NE(p, std::string::npos) << line;
        line.replace(p, std::string(",1,reached,,done,found,").size(), ",0,no_plan,,done,no_plan,");
      }
      proved += line + "\n";
    }
  }
  write_temp_file(dir + "/base", "episodes.csv", proved);
  const auto unknown = replace_all(proved, ",no_plan,", ",budget_exhausted,");
  ASSERT_NE(unknown, proved) << "no no_plan pair to change";
  fs::create_directories(dir + "/current");
  write_temp_file(dir + "/current", "episodes.csv", unknown);
  fs::copy_file(dir + "/base/meta.json", dir + "/current/meta.json");
  const auto r = run_deixis({"compare", dir + "/base", dir + "/current", "--tolerance", "0", "--html", dir + "/c.html"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("knowledge changed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("u_trap: west -> behind_u [approach_only]: no_plan -> budget_exhausted"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("flipped from success to failure"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: no regression"), std::string::npos) << r.out;
  EXPECT_NE(read_file(dir + "/c.html").find("Knowledge changed (1)"), std::string::npos);
}

TEST(CompareApp, DegradedCatalogRegressesAndListsTheFlippedPairs) {
  // The same sweep with the "paper" set reduced to pass_left: without approach
  // the open field's pairs under "paper" fail.
  const auto dir = temp_dir("compare-degraded");
  fs::copy(source_path("catalog"), dir + "/catalog", fs::copy_options::recursive);
  const auto prims = read_file(dir + "/catalog/primitives.yaml");
  const auto reduced = replace_all(prims, "paper: [approach, pass_left, pass_right]", "paper: [pass_left]");
  ASSERT_NE(reduced, prims);
  write_temp_file(dir + "/catalog", "primitives.yaml", reduced);
  auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/degraded.db", "--catalog",
                       dir + "/catalog", "--threads", "2", "--progress", "none"},
                      source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The catalog changed, so the configuration did: an unpaired comparison, asked for.
  r = run_deixis({"compare", smoke_db(), dir + "/degraded.db", "--tolerance", "0.1", "--html", dir + "/c.html", "--unpaired"});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("experiment configs differ"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("primitive_sets.paper"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("pairs that flipped from success to failure"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crisman1993_open_field: origin -> at_target [paper]\n      BASE    reached x2"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("[approach_only]\n      BASE"), std::string::npos) << "the other set is unchanged\n" << r.out;
  EXPECT_NE(r.out.find("coverage dropped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: REGRESSION"), std::string::npos);
  const auto html = read_file(dir + "/c.html");
  EXPECT_NE(html.find("Regression"), std::string::npos);
  EXPECT_NE(html.find("at_target"), std::string::npos);
}

TEST(CompareApp, SweepParameterThatBreaksEverythingIsASignificantRegression) {
  // Landmarks beyond 0.5 m cannot be tracked: no plan anywhere, 6 executions lost (p = 1/64).
  const auto dir = temp_dir("compare-param");
  auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/blind.db", "--param",
                       "robot.tracking_range=0.5", "--threads", "2", "--progress", "none"},
                      source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"compare", smoke_db(), dir + "/blind.db", "--unpaired"});  // another configuration, asked for
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("dropped significantly"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crisman1993_open_field: origin -> at_target [approach_only]"), std::string::npos) << r.out;
}

// A gate that cannot be fooled: another experiment is refused unless
// --unpaired; BASE scenarios missing from CURRENT (a smaller or killed run)
// are a regression unless --allow-missing.
TEST(CompareApp, DifferentExperimentsAreRefusedAndMissingScenariosRegress) {
  const auto dir = temp_dir("compare-mismatch");
  auto smoke = read_file(source_path("experiments/smoke.yaml"));
  auto other = replace_all(replace_all(smoke, "name: smoke", "name: smoke_subset"), "goals: [at_target, red_flag, behind_u, shed_door]",
                           "goals: [at_target, shed_door]");
  ASSERT_NE(other, smoke);
  const auto exp = write_temp_file(dir, "subset.yaml", other);
  auto r = run_deixis({"run", exp, "--db", dir + "/subset.db", "--threads", "2", "--progress", "none"}, source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"compare", smoke_db(), dir + "/subset.db"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("different experiments (BASE is 'smoke', CURRENT is 'smoke_subset'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--unpaired"), std::string::npos) << r.err;
  r = run_deixis({"compare", smoke_db(), dir + "/subset.db", "--unpaired"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("8 episode(s) only in BASE"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("8 episode(s) of BASE are missing from CURRENT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: REGRESSION"), std::string::npos) << r.out;
  r = run_deixis({"compare", smoke_db(), dir + "/subset.db", "--unpaired", "--allow-missing"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("8 common episodes compared"), std::string::npos) << r.out;
  // The same experiment killed partway: no --unpaired needed, and still a regression.
  const auto killed = dir + "/killed.db";
  fs::copy_file(smoke_db(), killed);
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(killed.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "DELETE FROM tasks WHERE environment = 'u_trap'", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  r = run_deixis({"compare", smoke_db(), killed});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("missing from CURRENT"), std::string::npos) << r.out;
}

TEST(CompareApp, ErrorsExitTwo) {
  const auto dir = temp_dir("compare-errors");
  auto r = run_deixis({"compare", dir + "/missing.db", smoke_db()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.db: no such file"), std::string::npos) << r.err;
  const auto foreign = write_temp_file(dir, "foreign.db", std::string("SQLite format 3\0", 16) + std::string(2000, 'x'));
  r = run_deixis({"compare", smoke_db(), foreign});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_deixis({"compare", smoke_db(), smoke_db(), "--tolerance", "2"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CompareApp, CommittedBaselineMatchesTheCurrentCode) {
  // The CI gate: reports/baseline/smoke/episodes.csv (+ meta.json) against a fresh sweep.
  const auto base = source_path("reports/baseline/smoke/episodes.csv");
  ASSERT_TRUE(fs::exists(base));
  const auto r = run_deixis({"compare", base, smoke_db()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(CompareApp, RegressionScriptPasses) {
  const auto out = temp_dir("regression-script") + "/out.txt";
  const std::string cmd = "DEIXIS_BINARY='" + deixis_binary() + "' '" + source_path("scripts/regression") + "' >'" +
                          out + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_file(out);
  EXPECT_NE(read_file(out).find("regression: passed"), std::string::npos) << read_file(out);
}

}  // namespace
}  // namespace deixis::test
