// deixis bench's workload and its figures: the generated fields keep one
// wall density at every size, and a run measures every figure the issue names
// (tests/app/bench_app_test.cpp drives the command).
// No assertion here depends on how fast the machine is.
#include "deixis/perf/bench.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "deixis/geometry/polygon.hpp"
#include "support/test_paths.hpp"
#include "deixis/world/world.hpp"

namespace deixis::perf {
namespace {

TEST(GeneratedField, SameWallDensityAtEverySize) {
  double density_100 = 0;
  for (const int walls : {100, 1000, 10000}) {
    const auto env = generated_field(walls);
    EXPECT_NEAR(static_cast<double>(env.wall_count()), walls, 4) << walls;
    const geo::Box b = geo::bounding_box(env.boundary);
    // Obstacles per square metre of the grid they sit on (the 2 m rim aside).
    const double inner = (b.width() - 4) * (b.height() - 4);
    const double density = env.obstacles.size() / inner;
    if (walls == 100) density_100 = density;
    EXPECT_NEAR(density / density_100, 1.0, 0.05) << walls;
    const world::World w(env);
    ASSERT_FALSE(env.starts.empty());
    for (const auto& s : env.starts) EXPECT_TRUE(w.in_free_space(s.at, 0.25)) << s.id;
    EXPECT_FALSE(env.landmarks.empty());
  }
}

TEST(RunBench, MeasuresEveryFigureOnASmallParallelSweep) {
  const std::string dir = test::temp_dir("bench");
  const std::string exp = test::write_temp_file(dir, "tiny.yaml",
                                                "name: tiny\nenvironments: [u_trap, snell_third_floor]\n"
                                                "primitive_sets: [approach_only]\nrepetitions: 1\nseed: 1\n"
                                                "planner: {max_commands: 2, max_expansions: 10}\n");
  BenchOptions opt;
  opt.repetitions = 2;
  opt.min_seconds = 0.001;
  opt.catalog_dir = test::source_path("catalog");
  opt.parallel_experiment = exp;
  opt.planning_experiment = exp;
  const auto r = run_bench(opt);
  for (const char* k : {"step_ns_100", "step_ns_10000", "naive_step_ns_10000", "sonar_ns_100", "sonar_ns_10000",
                        "los_ns_100", "los_ns_10000", "steps_per_s_catalog", "parallel_t1_s", "parallel_t2_s",
                        "parallel_efficiency_2", "parallel_busy_2", "step_ns_office", "step_ns_office_nominal",
                        "plan_steps_per_task_catalog", "exec_steps_per_task_catalog", "plan_over_exec_steps_catalog", "plan_wall_s_catalog"}) {
    ASSERT_TRUE(r.values.count(k)) << k;
    EXPECT_TRUE(std::isfinite(r.values.at(k)) && r.values.at(k) > 0) << k << " = " << r.values.at(k);
  }
}

}  // namespace
}  // namespace deixis::perf
