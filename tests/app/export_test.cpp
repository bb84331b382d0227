// `deixis trace` and `deixis export` on a real sweep: a stored trace at full
// precision, NDJSON with typed values, OMPL logs (the round trip through
// OMPL's script is tests/export/ompl_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "store/result_store.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

// The smoke sweep with traces: failures, run once for the suite.
const std::string& smoke_db() {
  static const std::string db = [] {
    const auto dir = temp_dir("export_app");
    std::string text = read_file(source_path("experiments/smoke.yaml"));
    text.replace(text.find("traces: 1"), 9, "traces: failures");
    const auto exp = write_temp_file(dir, "smoke_failures.yaml", text);
    const auto r = run_deixis({"run", exp, "--db", dir + "/s.db", "--threads", "2", "--progress", "none"}, source_dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/s.db";
  }();
  return db;
}

TEST(TraceApp, ExportsAStoredTraceAtFullPrecision) {
  const auto store = store::ResultStore::open_read_only(smoke_db());
  const auto index = store.trace_index();
  ASSERT_FALSE(index.empty());
  const auto& [task, rep] = index.front();
  const auto r = run_deixis({"trace", smoke_db(), task, std::to_string(rep), "--csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv(r.out);
  const auto pts = *store.trace(task, rep);
  ASSERT_EQ(rows.size(), pts.size() + 1);
  EXPECT_EQ(rows[0][0], "t");
  EXPECT_EQ(rows[0].back(), "command_index");
  for (std::size_t i = 0; i < pts.size(); ++i) {  // the stored doubles, bit for bit
    EXPECT_EQ(std::strtod(rows[i + 1][1].c_str(), nullptr), pts[i].x);
    EXPECT_EQ(std::strtod(rows[i + 1][2].c_str(), nullptr), pts[i].y);
  }
  // A unique prefix of the id will do; a repetition without a trace is named.
  EXPECT_EQ(run_deixis({"trace", smoke_db(), task.substr(0, 10), std::to_string(rep), "--csv"}).out, r.out);
  const auto missing = run_deixis({"trace", smoke_db(), task, "99", "--csv"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("has no stored trace"), std::string::npos) << missing.err;
}

TEST(TraceApp, FailuresPolicyKeepsAFailedRunsTrace) {
  const auto store = store::ResultStore::open_read_only(smoke_db());
  int failed_with_trace = 0;
  store.for_each_task(
      [&](const store::TaskRecord& t) {
        for (const auto& [rep, pts] : t.traces)
          for (const auto& e : t.episodes)
            if (e.repetition == rep && !e.success) ++failed_with_trace;
      },
      {.episodes = true, .traces = true});
  EXPECT_GT(failed_with_trace, 0);
}

TEST(ExportApp, NdjsonHasOneTypedObjectPerEpisode) {
  const auto dir = temp_dir("export_ndjson");
  const auto r = run_deixis({"export", smoke_db(), "--format", "ndjson", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(read_file(dir + "/episodes.ndjson"));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j["seed"].is_string());
    EXPECT_TRUE(j["success"].is_boolean());
    EXPECT_TRUE(j["sweep_point"].is_object());
    EXPECT_TRUE(j["path_length_m"].is_number() || j["path_length_m"].is_null());
    if (j["outcome"] == "unreachable") EXPECT_TRUE(j["reference_length_m"].is_null());
    ++n;
  }
  const auto store = store::ResultStore::open_read_only(smoke_db());
  EXPECT_EQ(static_cast<std::int64_t>(n), store.summary().episodes);
  EXPECT_TRUE(std::filesystem::exists(dir + "/tasks.ndjson"));
}

TEST(ExportApp, OmplWritesOneLogPerPair) {
  const auto dir = temp_dir("export_ompl");
  const auto r = run_deixis({"export", smoke_db(), "--format", "ompl", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = folder_listing(dir);
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    EXPECT_EQ(std::filesystem::path(f).extension(), ".log") << f;
    const auto text = read_file(dir + "/" + f);
    EXPECT_EQ(text.rfind("deixis version ", 0), 0u);
    EXPECT_NE(text.find("\nExperiment "), std::string::npos);
    EXPECT_NE(text.find(" planners\napproach_only\n"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace deixis::test
