// The landmark advisor on an environment with a known gap: the east room's
// only landmark was removed, so its goal is uncovered; the advisor must put a
// landmark in that room and the confirmation must cover the pairs again.
#include <gtest/gtest.h>

#include <filesystem>

#include "deixis/advise/advise.hpp"
#include "deixis/common/error.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/run/executor.hpp"
#include "support/test_paths.hpp"

namespace deixis::advise {
namespace {

struct Sweep {
  experiment::Spec spec;
  std::vector<store::TaskRecord> records;
};

// The sweep as `deixis run` would store it (one executor, every task).
Sweep run_gap_sweep() {
  load::ExperimentOptions lo;
  lo.catalog_dir = test::source_path("catalog");
  const std::string cwd = std::filesystem::current_path();
  std::filesystem::current_path(test::source_dir());  // the experiment names its environment from the checkout
  Sweep s{load::load_experiment("tests/data/advise/advise_gap.yaml", lo), {}};
  std::filesystem::current_path(cwd);
  const auto points = experiment::sweep_points(s.spec);
  run::Executor ex(s.spec, points);
  for (const auto& t : experiment::expand(s.spec, points)) s.records.push_back(ex.run(t));
  return s;
}

TEST(Advise, ProposesALandmarkInTheRoomThatLostItsOnlyOne) {
  const auto sweep = run_gap_sweep();
  // The gap as the sweep sees it: the east goal is covered from nowhere.
  for (const auto& r : sweep.records)
    if (r.key.goal == "east_goal") {
      int ok = 0;
      for (const auto& e : r.episodes) ok += e.success;
      EXPECT_LE(2 * ok, static_cast<int>(r.episodes.size())) << r.key.start << " " << r.key.primitive_set;
    }
  Options opt;
  opt.add = 1;
  const auto rep = advise(sweep.spec, 0, sweep.records, opt);
  ASSERT_EQ(rep.proposals.size(), 1u);
  const auto& l = rep.proposals[0].landmark;
  EXPECT_GT(l.at.x(), 5.2 - 1e-9) << l.id;  // in the east room (x 5.2 to 10.2)
  EXPECT_LT(l.at.x(), 10.2 + 1e-9) << l.id;
  EXPECT_EQ(l.id.rfind("add_", 0), 0u);
  EXPECT_GE(rep.proposals[0].predicted, 2);
  EXPECT_GE(rep.confirmed, rep.proposals[0].confirmed);
  EXPECT_EQ(rep.regressions, 0);
  // The pairs from the east room to its goal are covered again, for both sets, in the confirmation run.
  int east = 0;
  for (const auto& p : rep.pairs)
    if (p.pair.start == "east_start" && p.pair.goal == "east_goal") {
      ++east;
      EXPECT_FALSE(p.covered_before);
      EXPECT_TRUE(p.covered_after) << p.pair.primitive_set << ": " << p.after;
      EXPECT_EQ(p.addition, l.id);
    }
  EXPECT_EQ(east, 2);
  EXPECT_GT(rep.evaluations, 0);
  EXPECT_GT(rep.replans, 0);
  EXPECT_GT(rep.rerun, 0);
  EXPECT_EQ(rep.env.landmarks.size(), sweep.spec.environments[0].landmarks.size() + 1);

  // The files: an environment deixis validate accepts, the tables, the map.
  const std::string dir = test::temp_dir("advise");
  const auto files = write_report(rep, dir, {"test"});
  ASSERT_EQ(files.size(), 4u);
  const auto c = load::check_environment_file(dir + "/two_rooms_gap.yaml");
  ASSERT_TRUE(c.env);
  EXPECT_TRUE(c.env->find_landmark(l.id));
  EXPECT_NE(test::read_file(dir + "/two_rooms_gap-advice.csv").find("east_start,east_goal,approach_only"), std::string::npos);
  EXPECT_NE(test::read_file(dir + "/two_rooms_gap-advice.svg").find("proposal"), std::string::npos);
}

TEST(Advise, RefusesRecordsOfAnotherFile) {
  auto sweep = run_gap_sweep();
  sweep.records[0].key.env_hash = "0000000000000000";
  EXPECT_THROW(advise(sweep.spec, 0, sweep.records, {}), Error);
}

}  // namespace
}  // namespace deixis::advise
