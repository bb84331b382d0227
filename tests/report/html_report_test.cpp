// The HTML page of a hand-built result set: self-contained, every YAML name
// escaped (an environment whose label is <script>...</script>), the data block
// valid JSON that no label can close, maps and traces drawn from the store.
#include "deixis/report/html_report.hpp"

#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deixis/common/hash.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

store::TaskRecord hostile_task(const std::string& set, int successes) {
  auto t = sample_task({.environment = "script_label", .start = "s1", .goal = "g1", .set = set, .successes = successes});
  t.plan.commands = R"([{"primitive":"approach","landmark":"poster"},{"primitive":"approach","landmark":"tv"}])";
  t.plan.words = "approach <script>alert(1)</script>, then approach Television & \"remote\"";
  t.episodes[2].detail = "lost </script><b>bold</b>";
  std::vector<store::TracePoint> pts;
  for (int i = 0; i <= 50; ++i)
    pts.push_back({0.1 * i, 1 + 0.15 * i, 1 + 0.1 * i, 30.0, 5.0 - 0.1 * i, 10.0 - 0.2 * i, -10.0 + 0.2 * i, 1.0, i < 25 ? 0 : 1});
  t.traces.emplace_back(0, pts);
  return t;
}

std::string hostile_db(const std::string& dir) {
  const std::string path = dir + "/hostile.db";
  auto s = store::ResultStore::open(path, sample_meta("unit <b>x</b>"));
  const std::string yaml = read_file(source_path("tests/data/envs/good/script_label.yaml"));
  s.put_environment("script_label", "00000000000000e1", yaml);
  s.write_tasks({hostile_task("paper", 3), hostile_task("approach_only", 0)});
  return path;
}

nlohmann::json data_block(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"deixis-data\">";
  const auto a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

// The pages by file name.
std::map<std::string, std::string> pages(const store::ResultStore& db, const report::HtmlReportOptions& opt = {}) {
  std::map<std::string, std::string> out;
  for (auto& p : report::html_pages(db, opt)) out[p.file] = std::move(p.html);
  return out;
}

TEST(HtmlReport, EscapesEveryNameAndLabel) {
  const auto dir = temp_dir("html-report");
  const auto db = store::ResultStore::open_read_only(hostile_db(dir));
  const auto all = pages(db);
  ASSERT_EQ(all.size(), 2u);
  const std::string& index = all.at("index.html");
  for (const auto& [file, page] : all) {
    EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos) << file;
    EXPECT_EQ(page.find("<b>bold</b>"), std::string::npos) << file;
    EXPECT_EQ(page.find("<b>x</b>"), std::string::npos) << file;
    EXPECT_EQ(count(page, "</script"), 6u) << file;
  }
  const std::string& html = all.at("env-script_label.html");
  EXPECT_NE(index.find("href=\"env-script_label.html\""), std::string::npos) << "the index links the page";
  EXPECT_EQ(html.find("<script>alert(1)"), std::string::npos);
  EXPECT_EQ(html.find("<b>bold</b>"), std::string::npos);
  EXPECT_EQ(html.find("<b>x</b>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);  // the map's label, as text
  EXPECT_NE(html.find("Television &amp; &quot;remote&quot;"), std::string::npos);
  // Exactly our six script elements end: the console-error counter, the data
  // block and four scripts (the embedded libraries cannot contain "</script").
  EXPECT_EQ(count(html, "</script"), 6u);
  EXPECT_EQ(count(html, "<script type=\"application/json\""), 1u);
  const auto data = data_block(html);
  bool found = false;
  const auto idata = data_block(index);
  for (const auto& l : idata["landmark_use"])
    found = found || l["label"].get<std::string>().starts_with("<script>alert(1)</script>");
  EXPECT_TRUE(found) << "the label reaches the charts as plain text";
  EXPECT_EQ(data["tasks"][0]["episodes"][2]["detail"], "lost </script><b>bold</b>");
}

TEST(HtmlReport, SelfContainedWithMapsTracesAndCharts) {
  const auto dir = temp_dir("html-report");
  const auto db = store::ResultStore::open_read_only(hostile_db(dir));
  const auto all = pages(db);
  const std::string& html = all.at("env-script_label.html");
  const std::string& index = all.at("index.html");
  // Nothing to fetch: no external URL in a src or href attribute.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(html.find("sourceMappingURL"), std::string::npos);
  EXPECT_NE(html.find("vegaEmbed"), std::string::npos);
  EXPECT_EQ(count(html, "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"deixis-map\""), 1u);
  EXPECT_NE(html.find("<g class=\"trace t0\">"), std::string::npos);
  EXPECT_NE(html.find("<g class=\"trace t1\">"), std::string::npos);
  EXPECT_NE(html.find("class=\"command-start\""), std::string::npos);
  EXPECT_NE(index.find("id=\"chart-summary\""), std::string::npos);
  EXPECT_NE(html.find("id=\"chart-cameras\""), std::string::npos);
  const auto data = data_block(html);
  ASSERT_EQ(data["traces"].size(), 2u);
  EXPECT_EQ(data["traces"][0]["t"].size(), 51u);
  EXPECT_EQ(data["sets"], nlohmann::json({"approach_only", "paper"}));
  // Each run carries the command that replays it; its seed is text (64 bits).
  EXPECT_NE(data["tasks"][0]["replay"].get<std::string>().find("deixis episode --env environments/script_label.yaml --start s1"),
            std::string::npos);
  EXPECT_TRUE(data["tasks"][0]["episodes"][0]["seed"].is_string());
  // The traced repetition 0 of approach_only failed: the map marks where it ended.
  EXPECT_NE(html.find("class=\"failure-point\""), std::string::npos);
  // Both plans go through both landmarks: each is indispensable for the pair.
  EXPECT_NE(index.find("id=\"landmark-dependence\""), std::string::npos);
  const auto idata = data_block(index);
  // Coverage matches csv_report: paper 3/3 covered, approach_only 0/3 not.
  int rows = 0;
  for (const auto& r : idata["coverage"])
    if (r["metric"] == "coverage") {
      ++rows;
      EXPECT_EQ(r["value"].get<double>(), r["set"] == "paper" ? 1.0 : 0.0);
    }
  EXPECT_EQ(rows, 2);
}

TEST(HtmlReport, ThinsLongTracesAndLimitsTheirNumber) {
  const auto dir = temp_dir("html-report");
  const auto db = store::ResultStore::open_read_only(hostile_db(dir));
  report::HtmlReportOptions opt;
  opt.max_traces = 1;
  opt.max_series_points = 10;
  const auto data = data_block(pages(db, opt).at("env-script_label.html"));
  ASSERT_EQ(data["traces"].size(), 1u);
  EXPECT_EQ(data["traces"][0]["t"].size(), 10u);
  EXPECT_DOUBLE_EQ(data["traces"][0]["t"].back().get<double>(), 5.0);  // the end is kept
}

TEST(HtmlReport, EmptyResultSetAndMissingEnvironmentFile) {
  const auto dir = temp_dir("html-report");
  {
    auto s = store::ResultStore::open(dir + "/empty.db", sample_meta());
  }
  const auto empty = pages(store::ResultStore::open_read_only(dir + "/empty.db"));
  ASSERT_EQ(empty.size(), 1u) << "no environment, no environment page";
  EXPECT_EQ(data_block(empty.at("index.html"))["coverage"].size(), 0u);
  {
    auto s = store::ResultStore::open(dir + "/nofile.db", sample_meta());
    s.write_tasks({sample_task()});  // environment "room" has no stored file
  }
  const std::string h = pages(store::ResultStore::open_read_only(dir + "/nofile.db")).at("env-room.html");
  EXPECT_NE(h.find("No environment file stored for this environment: no map."), std::string::npos);
  EXPECT_NE(h.find("data-task=\"0\""), std::string::npos) << "the matrix is there without the map";
}

TEST(HtmlReport, MetaJsonDescribesTheResultSet) {
  const auto dir = temp_dir("html-report");
  const auto db = store::ResultStore::open_read_only(hostile_db(dir));
  const auto m = report::meta_json(db);
  EXPECT_EQ(m["experiment"], "unit <b>x</b>");
  EXPECT_EQ(m["config_hash"], db.meta().config_hash);
  EXPECT_EQ(m["config"]["seed"], 7);
  EXPECT_EQ(m["environments"][0]["name"], "script_label");
  EXPECT_EQ(m["summary"]["episodes"], 6);
}

// Unknown (budget exhausted) and proved-none (no_plan) pairs look different,
// the summary shows the three measures, planning costs are charted and every
// two sets are compared on paired executions.
// A found plan never accepted from a search the candidate cap cut short:
// the pair is unknown in coverage while its plan fails, and its cell says why.
TEST(HtmlReport, AnUnacceptedPlanOfACutSearchIsUnknown) {
  const auto dir = temp_dir("html-report");
  const std::string path = dir + "/cut.db";
  {
    auto s = store::ResultStore::open(path, sample_meta());
    s.put_environment("script_label", "00000000000000e1", read_file(source_path("tests/data/envs/good/script_label.yaml")));
    auto ok = sample_task({.environment = "script_label", .start = "s1", .goal = "g1", .successes = 3});
    auto cut = sample_task({.environment = "script_label", .start = "s2", .goal = "g1", .successes = 0});
    cut.plan.accepted = false;
    cut.plan.budget = "max_validated";
    s.write_tasks({ok, cut});
  }
  const auto db = store::ResultStore::open_read_only(path);
  const auto all = pages(db);
  const std::string& html = all.at("env-script_label.html");
  EXPECT_NE(all.at("index.html").find("<b class=\"coverage\">50–100%</b>"), std::string::npos);
  // Each cell's title is on the page as often (the grid and the failure table):
  // the cut pair's says why, and both pairs' show their plan ...
  const auto cut_titles = count(html, "never accepted, and the search stopped at planner.max_validated candidates first");
  EXPECT_GE(cut_titles, 1u);
  EXPECT_EQ(count(html, "plan (2 commands): "), 2 * cut_titles);
  EXPECT_EQ(html.find("no plan: found"), std::string::npos);  // ... and neither calls it none
  EXPECT_EQ(count(html, "class=\"cell unknown\""), 1u);  // which set the pair needs: unknown, not none
  // Its cell in the start x goal matrix is marked unknown too; the covered pair's is not.
  EXPECT_EQ(count(html, "class=\"cell cut\""), 1u);
  EXPECT_NE(html.find(">0/3 ?</td>"), std::string::npos);
  EXPECT_NE(html.find(">3/3</td>"), std::string::npos);
}

TEST(HtmlReport, UnknownPairsTheThreeMeasuresCostsAndThePairedComparison) {
  const auto dir = temp_dir("html-report");
  const std::string path = dir + "/m.db";
  {
    auto s = store::ResultStore::open(path, sample_meta());
    s.put_environment("script_label", "00000000000000e1", read_file(source_path("tests/data/envs/good/script_label.yaml")));
    std::vector<store::TaskRecord> t;
    // paper: s1 found 3/3; s2 found 0/3; s3 budget exhausted. approach_only: s1 found 1/3; s2 no_plan; s3 no_plan.
    auto add = [&](const std::string& set, const std::string& start, const std::string& status, int successes) {
      auto r = sample_task({.environment = "script_label", .start = start, .goal = "g1", .set = set,
                            .plan_status = status, .successes = successes});
      for (auto& e : r.episodes)
        if (status != "found") e.outcome = status;
      r.plan.expansions = 100 + successes;
      r.plan.rollouts = 7;
      t.push_back(r);
    };
    add("paper", "s1", "found", 3);
    add("paper", "s2", "found", 0);
    add("paper", "s3", "budget_exhausted", 0);
    add("approach_only", "s1", "found", 1);
    add("approach_only", "s2", "no_plan", 0);
    add("approach_only", "s3", "no_plan", 0);
    s.write_tasks(t);
  }
  const auto db = store::ResultStore::open_read_only(path);
  const auto all = pages(db);
  const std::string& html = all.at("env-script_label.html");
  const std::string& index = all.at("index.html");
  // The cells: one unknown, two proved none, each with its own class; both in the legend.
  EXPECT_EQ(count(html, "class=\"cell budget\""), 1u);
  EXPECT_EQ(count(html, "class=\"cell noplan\""), 2u);
  EXPECT_NE(html.find("<span class=\"cell-key budget\">unknown</span> not known"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"cell-key noplan\">no plan</span> proved"), std::string::npos);
  // paper: coverage 1 of 3 reachable, 1 unknown: 33-67%; existence 2/3; found plans 3 of 6 executions.
  EXPECT_NE(index.find("<b class=\"coverage\">33–67%</b>"), std::string::npos);
  EXPECT_NE(index.find("<span class=\"existence\">exists 67%</span>"), std::string::npos);
  EXPECT_NE(index.find("<span class=\"plan-success\">success 50%</span>"), std::string::npos);
  // approach_only has no unknown pair: one number.
  EXPECT_NE(index.find("<b class=\"coverage\">0%</b>"), std::string::npos);
  // Which set each pair needs: s3 is covered by neither set and unknown under paper.
  EXPECT_EQ(count(html, "class=\"cell unknown\""), 1u);
  // The costs chart and its data: boxes over the 3 reachable done tasks per set.
  EXPECT_NE(index.find("id=\"chart-costs\""), std::string::npos);
  const auto data = data_block(index);
  int cost_boxes = 0;
  for (const auto& b : data["boxes"])
    if (b["measure"] == "expansions (nodes)" && b["env"] == "(all environments)") {
      ++cost_boxes;
      EXPECT_EQ(b["n"], 3);
    }
  EXPECT_EQ(cost_boxes, 2);
  // The failure table: every class shown, runs and pairs apart; pairs that never ran have no runs.
  const auto f = html.find("<section id=\"failures\">");
  ASSERT_NE(f, std::string::npos);
  const std::string fail = html.substr(f, html.find("</section>", f) - f);
  for (const char* c : {"collision", "target_lost", "missed_goal", "no_plan", "budget_exhausted", "unreachable"})
    EXPECT_NE(fail.find(std::string("data-class=\"") + c + "\""), std::string::npos) << c;
  // collision: approach_only s1 2 runs, paper s2 3 runs; no_plan: approach_only s2, s3 (never executed).
  EXPECT_NE(fail.find("<td class=\"n\">2 · 1</td><td class=\"n\">3 · 1</td><td class=\"n\">5 · 2</td>"), std::string::npos) << fail;
  EXPECT_NE(fail.find("<td class=\"n\">– · 2</td><td class=\"n\">– · 0</td><td class=\"n\">– · 2</td>"), std::string::npos) << fail;
  // Paired comparison: approach_only vs paper over 3 pairs x 3 repetitions.
  // Discordant: s1 reps 1, 2 (paper only); none the other way. p = 2 * (1/2)^2 = 0.5.
  const auto a = index.find("<section id=\"paired\">");
  ASSERT_NE(a, std::string::npos);
  const std::string sec = index.substr(a, index.find("</section>", a) - a);
  EXPECT_NE(sec.find("approach_only</td>"), std::string::npos);
  EXPECT_NE(sec.find("<td class=\"n\">9</td><td class=\"n\">1</td><td class=\"n discordant\">0</td>"
                     "<td class=\"n discordant\">2</td><td class=\"n\">6</td><td class=\"n mcnemar-p\">0.5</td>"),
            std::string::npos)
      << sec;
}

}  // namespace
}  // namespace deixis::test
