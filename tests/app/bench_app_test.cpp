// `deixis bench --json` through the real binary: one JSON object with the
// figures the issue names. Nothing here depends on the machine's speed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"

namespace deixis {
namespace {

TEST(BenchCommand, JsonHoldsTheNamedFigures) {
  const auto r = test::run_deixis({"bench", "--json", "--repetitions", "1", "--min-seconds", "0.001", "--no-parallel",
                                   "--no-planning"},
                                  test::source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"step_ns_100", "step_ns_10000", "naive_step_ns_10000", "sonar_ns_100", "sonar_ns_10000",
                        "los_ns_100", "los_ns_10000", "steps_per_s_catalog", "step_ns_office"})
    EXPECT_TRUE(j.contains(k) && j[k].is_number()) << k;
  EXPECT_FALSE(j.contains("parallel_efficiency_2"));  // --no-parallel
  EXPECT_FALSE(j.contains("plan_steps_per_task_catalog"));  // --no-planning
  EXPECT_TRUE(j["notes"].is_array());
}

}  // namespace
}  // namespace deixis
