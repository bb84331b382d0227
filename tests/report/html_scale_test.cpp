// The report of an overnight sweep: 200 environments and 100,000 episodes,
// written synthetically through the store's API, still gives pages that a
// browser opens: the index and every environment's page stay under 5 MB
// (docs/reports.md gives the drawing times measured in Chromium).
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "deixis/report/html_report.hpp"
#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

constexpr int kEnvironments = 200, kStarts = 5, kGoals = 5, kRepetitions = 10;
const std::vector<std::string> kSets = {"approach_only", "paper"};

// A 20 m x 14 m room with a pillar, landmarks on the walls, starts on the left and goals on the right.
std::string room_yaml(int e) {
  std::string y = fmt::format("name: hall_{:03d}\nboundary: [[0, 0], [20, 0], [20, 14], [0, 14]]\nobstacles:\n"
                              "  - id: pillar\n    polygon: [[9, 6], [11, 6], [11, 8], [9, 8]]\nlandmarks:\n",
                              e);
  for (int k = 0; k < 8; ++k)
    y += fmt::format("  - id: sign_{}\n    label: Sign {} on the wall\n    at: [{}, 14]\n    facing: 270\n", k, k, 2 + 2 * k);
  y += "starts:\n";
  for (int s = 0; s < kStarts; ++s) y += fmt::format("  - id: s{}\n    at: [1.5, {}]\n    heading: 0\n", s, 1.5 + 2.5 * s);
  y += "goals:\n";
  for (int g = 0; g < kGoals; ++g) y += fmt::format("  - id: g{}\n    at: [18.5, {}]\n    radius: 0.6\n", g, 1.5 + 2.5 * g);
  return y;
}

store::TaskRecord task(int e, int s, int g, const std::string& set) {
  const int salt = e * 131 + s * 17 + g * 7 + static_cast<int>(set.size());
  const std::string status = salt % 23 == 0 ? "no_plan" : salt % 29 == 0 ? "unreachable" : "found";
  auto t = sample_task({.environment = fmt::format("hall_{:03d}", e), .start = fmt::format("s{}", s),
                        .goal = fmt::format("g{}", g), .set = set, .plan_status = status, .repetitions = kRepetitions,
                        .successes = status == "found" ? kRepetitions - salt % 4 : 0});
  t.plan.commands = R"([{"primitive":"approach","landmark":"sign_2"},{"primitive":"approach","landmark":"sign_5"}])";
  t.plan.reference_length_m = 17.0;
  for (auto& r : t.episodes) {
    if (status != "found") r.outcome = status;
    r.final_x = r.success ? 18.3 : 12.0;
    r.final_y = 1.5 + 2.5 * g;
    r.path_length_m = 18.0 + 0.1 * r.repetition;
  }
  // Repetition 0 keeps a trace of 400 samples (40 s at 0.1 s), more than a page shows.
  if (status == "found") {
    std::vector<store::TracePoint> pts;
    for (int i = 0; i < 400; ++i) {
      const double u = i / 399.0;
      pts.push_back({0.1 * i, 1.5 + 17 * u, 1.5 + 2.5 * s + (2.5 * (g - s)) * u, 0, 5 * std::sin(u * 6), 10 - 20 * u,
                     -10 + 20 * u, 1.2, i < 200 ? 0 : 1});
    }
    t.traces.emplace_back(0, std::move(pts));
  }
  return t;
}

TEST(HtmlReportScale, TwoHundredEnvironmentsAndAHundredThousandEpisodesGivePagesUnderFiveMegabytes) {
  const auto dir = temp_dir("html-scale");
  const std::string path = dir + "/sweep.db";
  std::int64_t episodes = 0;
  {
    auto db = store::ResultStore::open(
        path, sample_meta("overnight", R"({"repetitions": 10, "seed": 7, "robot": {"name": "crisman1993"},)"
                                       R"( "primitive_sets": {"approach_only": ["approach"], "paper": ["approach", "pass_left", "pass_right"]}})"));
    std::vector<store::TaskRecord> batch;
    for (int e = 0; e < kEnvironments; ++e) {
      db.put_environment(fmt::format("hall_{:03d}", e), "00000000000000e1", room_yaml(e));
      for (int s = 0; s < kStarts; ++s)
        for (int g = 0; g < kGoals; ++g)
          for (const auto& set : kSets) batch.push_back(task(e, s, g, set));
      if (e % 25 == 24) {  // few transactions: the store's writes are what takes time here
        for (const auto& t : batch) episodes += static_cast<std::int64_t>(t.episodes.size());
        db.write_tasks(batch);
        batch.clear();
      }
    }
  }
  ASSERT_EQ(episodes, 100000);
  const auto db = store::ResultStore::open_read_only(path);
  const auto pages = report::html_pages(db);
  ASSERT_EQ(pages.size(), 1u + kEnvironments);
  EXPECT_EQ(pages.front().file, "index.html");
  std::size_t largest = 0;
  for (const auto& p : pages) {
    EXPECT_LT(p.html.size(), 5u << 20) << p.file << " is " << p.html.size() << " bytes";
    largest = std::max(largest, p.html.size());
    if (p.file == "index.html") continue;
    // Every page links back; its traces are thinned for display (400 stored samples, fewer shown).
    EXPECT_NE(p.html.find("href=\"index.html\""), std::string::npos) << p.file;
    EXPECT_NE(p.html.find("\"stored_points\":400"), std::string::npos) << p.file;
  }
  std::printf("index.html: %zu bytes; largest page: %zu bytes\n", pages.front().html.size(), largest);
  // DEIXIS_SCALE_PAGES=DIR keeps the index and the first environment's page there, to time them in a browser.
  if (const char* keep = std::getenv("DEIXIS_SCALE_PAGES")) {
    write_temp_file(keep, "index.html", pages[0].html);
    write_temp_file(keep, pages[1].file, pages[1].html);
  }
  EXPECT_NE(pages.front().html.find("href=\"env-hall_199.html\""), std::string::npos);
}

}  // namespace
}  // namespace deixis::test
