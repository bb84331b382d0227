// Results pinned, as Box2D's test_determinism pins EXPECTED_HASH: the episodes
// of the smoke sweep (experiments/smoke.yaml) hash to one committed digest at
// 1, 2 and 4 threads. Any change of results, intended or not, shows up here
// and must be a deliberate edit of kExpectedDigest (and of the regression
// baseline, scripts/regression --update), said in the commit message.
#include <gtest/gtest.h>

#include <string>

#include "deixis/common/hash.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/run/runner.hpp"
#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

// Update deliberately, never to make a red test green without knowing why.
constexpr const char* kExpectedDigest = "5291c9603cc40194";

std::string digest_of(const store::ResultStore& db) {
  StableHasher h;
  h.add(std::string_view("deixis.determinism.v1"));
  db.for_each_task([&](const store::TaskRecord& r) {  // in the store's stable order
    h.add(r.task_id).add(r.plan.status).add(r.plan.commands);
    for (const auto& e : r.episodes) {
      h.add(static_cast<std::uint64_t>(e.repetition)).add(e.seed).add(static_cast<std::uint64_t>(e.success));
      h.add(e.outcome).add(e.path_length_m).add(e.sim_time_s).add(e.min_clearance_m).add(e.steps);
      h.add(e.final_x).add(e.final_y);
    }
  });
  return hex64(h.digest());
}

TEST(Determinism, SmokeSweepDigestIsPinnedAtEveryThreadCount) {
  load::ExperimentOptions opt;
  opt.catalog_dir = test::source_path("catalog");
  opt.environments_dir = test::source_path("environments");
  auto c = load::check_experiment_file(test::source_path("experiments/smoke.yaml"), opt);
  ASSERT_TRUE(c.spec);
  const auto& spec = *c.spec;
  const auto points = experiment::sweep_points(spec);
  const auto tasks = experiment::expand(spec, points);
  const std::string dir = test::temp_dir("determinism");
  for (int threads : {1, 2, 4}) {
    store::ExperimentMeta meta;
    meta.name = spec.name;
    meta.config_json = experiment::config_json(spec);
    auto db = store::ResultStore::open(dir + "/t" + std::to_string(threads) + ".db", meta);
    run::Executor ex(spec, points);
    run::RunOptions o;
    o.threads = threads;
    const auto s = run::run_tasks(spec, points, tasks, tasks.size(), ex, db, o, nullptr);
    ASSERT_EQ(s.done, tasks.size());
    EXPECT_EQ(digest_of(db), kExpectedDigest) << "at " << threads << " threads";
  }
}

}  // namespace
}  // namespace deixis
