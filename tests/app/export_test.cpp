// `deixis trace` and `deixis export` on a real sweep: a stored trace at full
// precision, NDJSON with typed values, OMPL logs (the round trip through
// OMPL's script is tests/export/ompl_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

// A small sweep that fails in several ways (noisy cameras and sonar, plans
// barely validated) with traces: failures, run once for the suite.
const char* kFailing = R"(name: fail_probe
environments: [living_room]
primitive_sets: [approach_only]
robot: crisman1993
repetitions: 6
seed: 3
traces: failures
params:
  robot.camera.pixel_noise: 6
  robot.sonar.noise_m: 0.3
planner:
  max_commands: 3
  max_expansions: 100
  validation_runs: 2
  min_success: 0.01
)";

const std::string& sweep_db() {
  static const std::string db = [] {
    const auto dir = temp_dir("export_app");
    const auto exp = write_temp_file(dir, "fail_probe.yaml", kFailing);
    const auto r = run_deixis({"run", exp, "--db", dir + "/s.db", "--threads", "2", "--progress", "none"}, source_dir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/s.db";
  }();
  return db;
}

TEST(TraceApp, ExportsAStoredTraceAtFullPrecision) {
  const auto store = store::ResultStore::open_read_only(sweep_db());
  const auto index = store.trace_index();
  ASSERT_FALSE(index.empty());
  const auto& [task, rep] = index.front();
  const auto r = run_deixis({"trace", sweep_db(), task, std::to_string(rep), "--csv"});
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
  EXPECT_EQ(run_deixis({"trace", sweep_db(), task.substr(0, 10), std::to_string(rep), "--csv"}).out, r.out);
  const auto missing = run_deixis({"trace", sweep_db(), task, "99", "--csv"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("has no stored trace"), std::string::npos) << missing.err;
}

TEST(TraceApp, FailuresPolicyKeepsAFailedRunOfEachOutcome) {
  const auto store = store::ResultStore::open_read_only(sweep_db());
  int failed = 0;
  store.for_each_task(
      [&](const store::TaskRecord& t) {
        std::set<std::string> outcomes, traced;
        for (const auto& e : t.episodes)
          if (t.plan.status == "found" && !e.success) outcomes.insert(e.outcome), ++failed;
        for (const auto& [rep, pts] : t.traces)
          for (const auto& e : t.episodes)
            if (e.repetition == rep && !e.success) traced.insert(e.outcome);
        EXPECT_EQ(traced, outcomes) << t.task_id;
      },
      {.episodes = true, .traces = true});
  EXPECT_GT(failed, 0) << "no executed failure in the sweep to look at";
}

TEST(ExportApp, NdjsonHasOneTypedObjectPerEpisode) {
  const auto dir = temp_dir("export_ndjson");
  const auto r = run_deixis({"export", sweep_db(), "--format", "ndjson", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(read_file(dir + "/episodes.ndjson"));
  std::string line;
  std::size_t n = 0, traced = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j["seed"].is_string());
    EXPECT_TRUE(j["success"].is_boolean());
    EXPECT_TRUE(j["traced"].is_boolean());
    traced += j["traced"].get<bool>();
    EXPECT_TRUE(j["sweep_point"].is_object());
    EXPECT_TRUE(j["path_length_m"].is_number() || j["path_length_m"].is_null());
    if (j["outcome"] == "unreachable") EXPECT_TRUE(j["reference_length_m"].is_null());
    ++n;
  }
  const auto store = store::ResultStore::open_read_only(sweep_db());
  EXPECT_EQ(static_cast<std::int64_t>(n), store.summary().episodes);
  EXPECT_EQ(static_cast<std::int64_t>(traced), store.summary().traces);
  std::istringstream tasks(read_file(dir + "/tasks.ndjson"));
  std::size_t nt = 0;
  while (std::getline(tasks, line)) {
    const auto j = nlohmann::json::parse(line);
    ++nt;
    // Which search the row is (store schema 4): every searched pair has one.
    const std::string search = j.at("plan_search");
    if (j["plan_status"] == "found") EXPECT_TRUE(search == "fewest_commands" || search == "greedy") << line;
    if (j["plan_status"] == "unreachable") EXPECT_EQ(search, "") << line;
  }
  EXPECT_EQ(static_cast<std::int64_t>(nt), store.summary().done);
}

TEST(ExportApp, OmplWritesOneLogPerPair) {
  const auto dir = temp_dir("export_ompl");
  const auto r = run_deixis({"export", sweep_db(), "--format", "ompl", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = folder_listing(dir);
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    EXPECT_EQ(std::filesystem::path(f).extension(), ".log") << f;
    const auto text = read_file(dir + "/" + f);
    EXPECT_EQ(text.rfind("deixis version ", 0), 0u);
    EXPECT_NE(text.find("\nExperiment "), std::string::npos);
    EXPECT_NE(text.find(" planners\napproach_only\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nExperiment living_room."), std::string::npos);
  }
}

}  // namespace
}  // namespace deixis::test
