// compare on hand-built result sets: matching by scenario identity, the
// McNemar rule and --tolerance, warnings on mismatched sets, and reading an
// episodes.csv (RFC 4180 quoting) exactly as the database it came from.
#include "deixis/report/compare.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "deixis/report/csv_report.hpp"
#include "deixis/report/html_report.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

using report::ResultSet;
using report::ScenarioEpisode;

// `pairs` pairs of `reps` repetitions; the first `successes` of each succeed.
ResultSet result_set(int pairs, int reps, int successes, const std::string& experiment = "e") {
  ResultSet rs;
  rs.source = experiment;
  rs.kind = "database";
  rs.experiment = experiment;
  rs.config_hash = "c1";
  rs.config_json = R"({"repetitions":2})";
  for (int p = 0; p < pairs; ++p)
    for (int r = 0; r < reps; ++r) {
      ScenarioEpisode e;
      e.environment = "room";
      e.env_hash = "h";
      e.start = "s" + std::to_string(p);
      e.goal = "g";
      e.primitive_set = "paper";
      e.sweep_point = "{}";
      e.repetition = r;
      e.success = r < successes;
      e.outcome = e.success ? "reached" : "collision";
      e.detail = e.success ? "" : "hit the sofa";
      e.task_status = "done";
      e.plan_status = "found";
      e.commands = "approach:tv";
      rs.episodes.push_back(e);
    }
  return rs;
}

TEST(Compare, EqualSetsDoNotRegress) {
  const auto a = result_set(4, 3, 2);
  const auto r = report::compare(a, a);
  EXPECT_FALSE(r.regressed);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.common_episodes, 12);
  EXPECT_TRUE(r.lost.empty());
  ASSERT_EQ(r.groups.size(), 2u);  // room x paper, and the overall row
  EXPECT_EQ(r.groups.back().environment, "(all)");
  EXPECT_DOUBLE_EQ(r.groups[0].base.coverage, 1.0);
}

TEST(Compare, SignificantDropRegressesAndListsTheFlippedPairs) {
  const auto base = result_set(3, 2, 2), cur = result_set(3, 2, 0);  // 6 executions lost: p = 1/64
  const auto r = report::compare(base, cur);
  EXPECT_TRUE(r.regressed);
  EXPECT_EQ(r.groups[0].episodes.lost, 6);
  EXPECT_NEAR(r.groups[0].episodes.p_drop, 1.0 / 64, 1e-12);
  ASSERT_EQ(r.lost.size(), 3u);
  EXPECT_EQ(r.lost[0].base_outcomes, "reached x2");
  EXPECT_EQ(r.lost[0].current_outcomes, "collision x2");
  EXPECT_EQ(r.lost[0].failure_reason, "collision: hit the sofa");
  const auto text = report::compare_text(r);
  EXPECT_NE(text.find("pairs that flipped from success to failure (3)"), std::string::npos) << text;
  EXPECT_NE(text.find("REGRESSION"), std::string::npos);
}

TEST(Compare, SmallDropIsNotSignificantButToleranceCatchesIt) {
  const auto base = result_set(3, 2, 2);
  auto cur = base;
  cur.episodes[0].success = false;  // one execution lost: p = 0.5
  cur.episodes[0].outcome = "timeout";
  EXPECT_FALSE(report::compare(base, cur).regressed);
  report::CompareOptions strict;
  strict.tolerance = 0.1;  // 1 of 6 = 16.7 points
  EXPECT_TRUE(report::compare(base, cur, strict).regressed);
  report::CompareOptions loose;
  loose.tolerance = 0.4;  // the pair (1 of 2 reached) is no longer covered: coverage drops 33.3 points
  EXPECT_FALSE(report::compare(base, cur, loose).regressed);
}

TEST(Compare, GainsAreNotARegression) {
  const auto r = report::compare(result_set(3, 2, 0), result_set(3, 2, 2));
  EXPECT_FALSE(r.regressed);
  EXPECT_EQ(r.gained.size(), 3u);
}

TEST(Compare, MismatchedSetsWarnAndCompareOnlyCommonScenarios) {
  auto base = result_set(4, 2, 2, "smoke");
  auto cur = result_set(2, 2, 2, "other");  // s0, s1 only
  cur.config_hash = "c2";
  cur.config_json = R"({"repetitions":3})";
  for (auto& e : cur.episodes) e.env_hash = "h2";
  // Refused by default: another experiment.
  try {
    report::compare(base, cur);
    ADD_FAILURE() << "compared two different experiments";
  } catch (const report::DifferentExperiments& e) {
    EXPECT_NE(std::string(e.what()).find("BASE is 'smoke', CURRENT is 'other'"), std::string::npos) << e.what();
  }
  report::CompareOptions unpaired;
  unpaired.unpaired = true;
  unpaired.allow_missing = true;
  const auto r = report::compare(base, cur, unpaired);
  EXPECT_EQ(r.common_episodes, 4);
  EXPECT_EQ(r.only_base, 4);
  EXPECT_EQ(r.only_current, 0);
  std::string all;
  for (const auto& w : r.warnings) all += w + "\n";
  EXPECT_NE(all.find("different experiments"), std::string::npos) << all;
  EXPECT_NE(all.find("configs differ"), std::string::npos) << all;
  EXPECT_NE(all.find("repetitions: 2 -> 3"), std::string::npos) << all;
  EXPECT_NE(all.find("environment file 'room' differs"), std::string::npos) << all;
  EXPECT_NE(all.find("4 episode(s) only in BASE"), std::string::npos) << all;
  EXPECT_FALSE(r.regressed);  // missing allowed
  unpaired.allow_missing = false;
  const auto strict = report::compare(base, cur, unpaired);
  EXPECT_TRUE(strict.regressed);
  EXPECT_NE(strict.missing.find("4 episode(s) of BASE are missing"), std::string::npos) << strict.missing;
  // Only the configuration differs: refused too.
  auto same_name = cur;
  same_name.experiment = base.experiment;
  EXPECT_THROW(report::compare(base, same_name), report::DifferentExperiments);
}

// no_plan (proved none) <-> budget_exhausted (unknown) is a change of what is
// known, listed apart; a plan lost to the budget is a coverage loss.
TEST(Compare, NoPlanVersusBudgetExhaustedIsKnowledgeNotARegression) {
  auto base = result_set(8, 2, 2), cur = base;
  auto set_status = [](ResultSet& rs, const std::string& start, const std::string& status) {
    for (auto& e : rs.episodes)
      if (e.start == start) {
        e.plan_status = status;
        e.success = status == "found" && e.success;
        e.outcome = status == "found" ? e.outcome : status;
        e.commands = status == "found" ? e.commands : "";
      }
  };
  // s0..s5: no_plan in BASE, budget_exhausted in CURRENT (and s6 back the other way).
  for (int p = 0; p < 6; ++p) {
    set_status(base, "s" + std::to_string(p), "no_plan");
    set_status(cur, "s" + std::to_string(p), "budget_exhausted");
  }
  set_status(base, "s6", "budget_exhausted");
  set_status(cur, "s6", "no_plan");
  const auto r = report::compare(base, cur);
  EXPECT_FALSE(r.regressed) << r.groups.back().why;
  ASSERT_EQ(r.knowledge.size(), 7u);
  EXPECT_EQ(r.knowledge[0].base_plan_status, "no_plan");
  EXPECT_EQ(r.knowledge[0].current_plan_status, "budget_exhausted");
  EXPECT_EQ(r.knowledge[6].start, "s6");
  EXPECT_EQ(r.knowledge[6].current_plan_status, "no_plan");
  EXPECT_TRUE(r.lost.empty());
  EXPECT_TRUE(r.gained.empty());
  const auto& all = r.groups.back();
  EXPECT_EQ(all.pairs.lost + all.pairs.gained, 0);
  EXPECT_DOUBLE_EQ(all.base.coverage, all.current.coverage);  // covered / reachable on both sides
  EXPECT_EQ(all.current.budget_exhausted_pairs, 6);
  const auto text = report::compare_text(r);
  EXPECT_NE(text.find("knowledge changed"), std::string::npos) << text;
  EXPECT_NE(text.find("room: s0 -> g [paper]: no_plan -> budget_exhausted"), std::string::npos) << text;
  const auto html = report::compare_html(r);
  EXPECT_NE(html.find("<h2 id=\"knowledge\">Knowledge changed (7)</h2>"), std::string::npos);

  // Found plans that became budget_exhausted are lost coverage, not knowledge.
  auto worse = result_set(8, 2, 2);
  for (int p = 0; p < 6; ++p) set_status(worse, "s" + std::to_string(p), "budget_exhausted");
  const auto w = report::compare(result_set(8, 2, 2), worse);
  EXPECT_TRUE(w.regressed);
  EXPECT_TRUE(w.knowledge.empty());
  EXPECT_EQ(w.lost.size(), 6u);
}

TEST(Compare, NothingInCommonIsAnError) {
  auto cur = result_set(2, 2, 2);
  for (auto& e : cur.episodes) e.environment = "elsewhere";
  EXPECT_THROW(report::compare(result_set(2, 2, 2), cur), report::CompareError);
}

TEST(Compare, HtmlEscapesNames) {
  auto base = result_set(3, 2, 2), cur = result_set(3, 2, 0);
  for (auto* s : {&base, &cur})
    for (auto& e : s->episodes) e.environment = "<script>alert(1)</script>";
  const auto html = report::compare_html(report::compare(base, cur));
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
}

TEST(LoadResultSet, EpisodesCsvReadsBackTheDatabaseExactly) {
  const auto dir = temp_dir("compare-csv");
  const std::string db_path = dir + "/r.db";
  {
    auto s = store::ResultStore::open(db_path, sample_meta());
    std::vector<store::TaskRecord> tasks;
    for (const char* env : {"kitchen", "hall, \"east\"\nwing"})
      for (const char* start : {"s1", "s,2"}) {
        auto t = sample_task({.environment = env, .start = start});
        t.episodes[2].detail = "hit \"sofa\", then\r\nstopped";
        tasks.push_back(t);
      }
    s.write_tasks(tasks);
  }
  const auto db = store::ResultStore::open_read_only(db_path);
  {
    std::ofstream o(dir + "/episodes.csv", std::ios::binary);
    report::write_episodes_csv(db, o);
    std::ofstream m(dir + "/meta.json", std::ios::binary);
    m << report::meta_json(db).dump(2);
  }
  const auto from_db = report::load_result_set(db_path);
  const auto from_csv = report::load_result_set(dir + "/episodes.csv");
  const auto from_dir = report::load_result_set(dir);
  EXPECT_EQ(from_csv.kind, "episodes.csv");
  EXPECT_EQ(from_csv.config_hash, from_db.config_hash);
  ASSERT_EQ(from_csv.episodes.size(), from_db.episodes.size());
  EXPECT_EQ(from_dir.episodes.size(), from_db.episodes.size());
  for (std::size_t i = 0; i < from_db.episodes.size(); ++i) {
    const auto &a = from_db.episodes[i], &b = from_csv.episodes[i];
    EXPECT_EQ(a.environment, b.environment);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.detail, b.detail);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.repetition, b.repetition);
    EXPECT_EQ(a.commands, b.commands);
  }
  const auto r = report::compare(from_csv, from_db);
  EXPECT_FALSE(r.regressed);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_EQ(r.common_episodes, 12);
}

TEST(LoadResultSet, RefusesWhatItCannotRead) {
  const auto dir = temp_dir("compare-bad");
  EXPECT_THROW(report::load_result_set(dir + "/missing.db"), report::CompareError);
  EXPECT_THROW(report::load_result_set(dir), report::CompareError);  // a folder without episodes.csv
  write_temp_file(dir, "notes.txt", "hello");
  EXPECT_THROW(report::load_result_set(dir + "/notes.txt"), report::CompareError);
  write_temp_file(dir, "bad.csv", "experiment,environment\nx,y\n");
  EXPECT_THROW(report::load_result_set(dir + "/bad.csv"), report::CompareError);
  write_temp_file(dir, "open.csv", "a,\"unterminated\n");
  EXPECT_THROW(report::load_result_set(dir + "/open.csv"), report::CompareError);
  write_temp_file(dir, "foreign.db", std::string("SQLite format 3\0", 16) + std::string(4080, '\0'));
  EXPECT_THROW(report::load_result_set(dir + "/foreign.db"), report::CompareError);
}

}  // namespace
}  // namespace deixis::test
