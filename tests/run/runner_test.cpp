// The executor and the parallel runner against a real results store: errors
// stay inside their task, stop + resume equals an uninterrupted run, thread
// counts do not change results, and tasks that kill the process are recorded
// as crashed after a bounded number of attempts.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "deixis/common/error.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/run/runner.hpp"
#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

const char* kRoom = R"(name: room
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
obstacles:
  - id: box
    polygon: [[4, 3], [6, 3], [6, 5], [4, 5]]
landmarks:
  - {id: exit_sign, label: Exit sign, at: [5, 8], facing: 270}
  - {id: box_corner, at: [6, 5]}
  - {id: box_face, at: [4, 4]}
  - {id: lamp, at: [9.5, 0.5]}
starts:
  - {id: door, at: [1, 1], heading: 90}
  - {id: window, at: [9, 4], heading: 180}
goals:
  - {id: corner, at: [8.5, 6.5], radius: 0.75}
  - {id: desk, at: [1.5, 6.5], radius: 0.75}
)";
const char* kHall = R"(name: hall
boundary: [[0, 0], [12, 0], [12, 4], [0, 4]]
landmarks:
  - {id: far_door, at: [12, 2], facing: 180}
  - {id: poster, at: [6, 4], facing: 270}
starts:
  - {id: west, at: [1, 2], heading: 0}
goals:
  - {id: east, at: [10.5, 2], radius: 0.75}
  - {id: middle, at: [6, 2.5], radius: 0.75}
)";

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("runner");
    std::filesystem::create_directories(dir_ + "/envs");
    test::write_temp_file(dir_ + "/envs", "room.yaml", kRoom);
    test::write_temp_file(dir_ + "/envs", "hall.yaml", kHall);
    load::ExperimentOptions opt;
    opt.catalog_dir = test::source_path("catalog");
    opt.environments_dir = dir_ + "/envs";
    const std::string f = test::write_temp_file(dir_, "exp.yaml",
                                                "name: unit\nenvironments: [room, hall]\n"
                                                "primitive_sets: [approach_only, paper]\nrepetitions: 2\nseed: 3\n"
                                                "planner: {max_commands: 2, max_expansions: 30}\n");
    auto c = load::check_experiment_file(f, opt);
    ASSERT_TRUE(c.spec) << join_lines(c.problems);
    spec_ = *c.spec;
    points_ = experiment::sweep_points(spec_);
    tasks_ = experiment::expand(spec_, points_);
    ASSERT_EQ(tasks_.size(), 12u);
  }
  store::ResultStore open(const std::string& name) {
    store::ExperimentMeta meta;
    meta.name = spec_.name;
    meta.config_json = experiment::config_json(spec_);
    return store::ResultStore::open(dir_ + "/" + name, meta);
  }
  run::RunSummary run(store::ResultStore& db, run::TaskRunner& r, int threads, const std::atomic<int>* stop = nullptr,
                      const std::vector<experiment::Task>* tasks = nullptr) {
    run::RunOptions o;
    o.threads = threads;
    const auto& ts = tasks ? *tasks : tasks_;
    return run::run_tasks(spec_, points_, ts, ts.size(), r, db, o, stop);
  }
  static std::map<std::string, store::TaskRecord> records(const store::ResultStore& db) {
    std::map<std::string, store::TaskRecord> out;
    db.for_each_task([&](const store::TaskRecord& r) { out[r.task_id] = r; });
    return out;
  }
  static void expect_same(const store::ResultStore& a, const store::ResultStore& b) {
    const auto ra = records(a), rb = records(b);
    ASSERT_EQ(ra.size(), rb.size());
    for (const auto& [id, r] : ra) {
      auto it = rb.find(id);
      ASSERT_NE(it, rb.end()) << id;
      const auto diff = store::result_difference(r, it->second);
      EXPECT_FALSE(diff) << id << ": " << diff.value_or("");
    }
  }
  std::string dir_;
  experiment::Spec spec_;
  std::vector<experiment::SweepPoint> points_;
  std::vector<experiment::Task> tasks_;
};

// Delegates to a real executor; counts and orders calls; may raise the stop flag.
class Recording : public run::TaskRunner {
 public:
  Recording(run::TaskRunner& inner, std::atomic<int>* stop = nullptr, std::size_t stop_after = 0)
      : inner_(inner), stop_(stop), stop_after_(stop_after) {}
  store::TaskRecord run(const experiment::Task& t) override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      calls.push_back(t.id);
      if (stop_ && calls.size() == stop_after_) stop_->store(15);
    }
    return inner_.run(t);
  }
  std::vector<std::string> calls;

 private:
  std::mutex mu_;
  run::TaskRunner& inner_;
  std::atomic<int>* stop_;
  std::size_t stop_after_;
};

// Paired evaluation: two sets that choose the same plan for a pair get the
// same noise, so their runs are identical; different plans still share seeds.
TEST_F(RunnerTest, SetsThatChooseTheSamePlanGiveIdenticalRuns) {
  auto db = open("paired.db");
  run::Executor ex(spec_, points_);
  run(db, ex, 2);
  std::map<std::string, std::vector<store::TaskRecord>> by_pair;  // environment/start/goal -> one record per set
  for (const auto& [id, r] : records(db)) by_pair[r.key.environment + "/" + r.key.start + "/" + r.key.goal].push_back(r);
  int same_plan = 0;
  for (const auto& [pair, recs] : by_pair) {
    ASSERT_EQ(recs.size(), 2u) << pair;
    const auto &a = recs[0], &b = recs[1];
    ASSERT_EQ(a.episodes.size(), b.episodes.size());
    for (size_t i = 0; i < a.episodes.size(); ++i) EXPECT_EQ(a.episodes[i].seed, b.episodes[i].seed) << pair;
    if (a.plan.status != "found" || a.plan.commands != b.plan.commands) continue;
    ++same_plan;
    for (size_t i = 0; i < a.episodes.size(); ++i) {
      const auto &x = a.episodes[i], &y = b.episodes[i];
      EXPECT_EQ(x.outcome, y.outcome) << pair;
      EXPECT_EQ(x.path_length_m, y.path_length_m) << pair;
      EXPECT_EQ(x.steps, y.steps) << pair;
      EXPECT_EQ(x.final_x, y.final_x) << pair;
      EXPECT_EQ(x.final_y, y.final_y) << pair;
    }
  }
  EXPECT_GT(same_plan, 0) << "no pair where both sets chose the same plan: nothing was compared";
}

TEST_F(RunnerTest, RunsEveryTaskAndRecordsWhatTheStoreNeeds) {
  auto db = open("a.db");
  run::Executor ex(spec_, points_);
  const auto s = run(db, ex, 2);
  EXPECT_EQ(s.ran, tasks_.size());
  EXPECT_EQ(s.done, tasks_.size());
  EXPECT_EQ(s.episodes, tasks_.size() * 2);
  EXPECT_GT(s.sim_steps, 0u);
  EXPECT_FALSE(s.interrupted);
  const auto recs = records(db);
  ASSERT_EQ(recs.size(), tasks_.size());
  int found = 0;
  for (const auto& [id, r] : recs) {
    EXPECT_EQ(r.status, store::TaskStatus::done);
    ASSERT_EQ(r.episodes.size(), 2u);
    // Seeded by the pair, not the set: sets are compared on identical noise.
    const auto task = std::find_if(tasks_.begin(), tasks_.end(), [&](const auto& t) { return t.id == id; });
    ASSERT_NE(task, tasks_.end());
    EXPECT_EQ(r.episodes[1].seed, experiment::repetition_seed(task->pair_id, 1));
    if (r.plan.status == "found") {
      ++found;
      EXPECT_GT(r.plan.n_commands, 0);
      EXPECT_GT(r.plan.reference_length_m, 0);
      for (const auto& e : r.episodes) {
        EXPECT_GT(e.steps, 0u);
        if (e.success) EXPECT_GT(e.spl, 0);
        else EXPECT_EQ(e.spl, 0);
      }
    } else {
      for (const auto& e : r.episodes) EXPECT_EQ(e.outcome, r.plan.status);
    }
  }
  EXPECT_GT(found, 0);
  // A second run finds everything stored and runs nothing.
  run::Executor ex2(spec_, points_);
  Recording rec(ex2);
  const auto again = run(db, rec, 2);
  EXPECT_EQ(again.skipped, tasks_.size());
  EXPECT_TRUE(rec.calls.empty());
}

TEST_F(RunnerTest, ThreadCountDoesNotChangeResults) {
  auto a = open("t1.db");
  auto b = open("t2.db");
  auto c = open("t5.db");  // more workers than groups: three share one from its back
  run::Executor e1(spec_, points_), e2(spec_, points_), e5(spec_, points_);
  run(a, e1, 1);
  run(b, e2, 2);
  EXPECT_EQ(run(c, e5, 5).done, tasks_.size());
  expect_same(a, b);
  expect_same(a, c);
}

TEST_F(RunnerTest, StopThenResumeEqualsAnUninterruptedRun) {
  auto whole = open("whole.db");
  run::Executor e0(spec_, points_);
  run(whole, e0, 2);

  auto part = open("part.db");
  std::atomic<int> stop{0};
  run::Executor e1(spec_, points_);
  Recording stopper(e1, &stop, 3);
  const auto s1 = run(part, stopper, 2, &stop);
  EXPECT_TRUE(s1.interrupted);
  EXPECT_GE(s1.ran, 3u);               // the tasks in flight were finished and saved
  EXPECT_LT(s1.ran, tasks_.size());
  EXPECT_EQ(s1.ran, stopper.calls.size());  // nothing computed was lost
  EXPECT_EQ(records(part).size(), s1.ran);

  run::Executor e2(spec_, points_);
  Recording resumed(e2);
  const auto s2 = run(part, resumed, 2);
  EXPECT_FALSE(s2.interrupted);
  EXPECT_EQ(s2.skipped, s1.ran);
  EXPECT_EQ(s2.ran + s1.ran, tasks_.size());
  for (const auto& id : resumed.calls)  // nothing stored was run again
    EXPECT_EQ(std::count(stopper.calls.begin(), stopper.calls.end(), id), 0) << id;
  expect_same(whole, part);
}

TEST_F(RunnerTest, ShardsMergedEqualOneRun) {
  auto whole = open("whole.db");
  run::Executor e0(spec_, points_);
  run(whole, e0, 1);
  std::vector<std::string> inputs;
  for (int k = 0; k < 3; ++k) {
    std::vector<experiment::Task> mine;
    for (const auto& t : tasks_)
      if (experiment::in_shard(t, k, 3)) mine.push_back(t);
    const std::string name = "shard" + std::to_string(k) + ".db";
    auto db = open(name);
    run::Executor e(spec_, points_);
    run(db, e, 2, nullptr, &mine);
    inputs.push_back(dir_ + "/" + name);
  }
  store::merge_databases(dir_ + "/merged.db", inputs);
  auto merged = store::ResultStore::open_read_only(dir_ + "/merged.db");
  expect_same(whole, merged);
}

TEST_F(RunnerTest, ATaskThatThrowsIsAnErrorAndTheOthersFinish) {
  run::ExecutorHooks hooks;
  hooks.throw_task = "hall";
  run::Executor ex(spec_, points_, hooks);
  auto db = open("err.db");
  const auto s = run(db, ex, 2);
  EXPECT_EQ(s.failed, 4u);  // hall: 1 start x 2 goals x 2 sets
  EXPECT_EQ(s.done, 8u);
  for (const auto& [id, r] : records(db)) {
    if (r.key.environment == "hall") {
      EXPECT_EQ(r.status, store::TaskStatus::error);
      EXPECT_NE(r.error.find("throws on purpose"), std::string::npos) << r.error;
      ASSERT_EQ(r.episodes.size(), 2u);
      EXPECT_EQ(r.episodes[0].outcome, "error");
    } else {
      EXPECT_EQ(r.status, store::TaskStatus::done);
    }
  }
  // An error is a result: the next run does not retry it.
  run::Executor ex2(spec_, points_);
  Recording rec(ex2);
  EXPECT_EQ(run(db, rec, 2).skipped, tasks_.size());
}

TEST_F(RunnerTest, TasksThatKeepKillingTheProcessAreRecordedAsCrashed) {
  auto db = open("crash.db");
  // What three runs that died inside tasks_[0] (and once inside tasks_[1]) leave behind.
  for (int i = 0; i < 3; ++i) db.mark_started({tasks_[0].id});
  db.mark_started({tasks_[1].id});
  run::Executor ex(spec_, points_);
  Recording rec(ex);
  const auto s = run(db, rec, 2);
  EXPECT_EQ(s.crashed, 1u);
  EXPECT_EQ(s.done, tasks_.size() - 1);
  EXPECT_EQ(std::count(rec.calls.begin(), rec.calls.end(), tasks_[0].id), 0);  // not retried
  ASSERT_FALSE(rec.calls.empty());
  EXPECT_EQ(rec.calls.front(), tasks_[1].id);  // the suspect first, alone
  auto crashed = db.task(tasks_[0].id);
  ASSERT_TRUE(crashed);
  EXPECT_EQ(crashed->status, store::TaskStatus::crashed);
  EXPECT_EQ(crashed->attempts, 3);
  EXPECT_NE(crashed->error.find("died"), std::string::npos);
  ASSERT_EQ(crashed->episodes.size(), 2u);
  EXPECT_EQ(crashed->episodes[0].outcome, "crashed");
  EXPECT_EQ(db.task(tasks_[1].id)->status, store::TaskStatus::done);
}

// Two workers planning in one environment wait for each other's edges, so
// each keeps to its own (environment, sweep point) group and shares one only
// when no group is left to itself: a task may begin beside another of its
// group only once every task of the other groups has begun.
TEST_F(RunnerTest, WorkersShareAGroupOnlyWhenNoOtherIsLeft) {
  class Overlaps : public run::TaskRunner {
   public:
    explicit Overlaps(run::TaskRunner& inner) : inner_(inner) {}
    store::TaskRecord run(const experiment::Task& t) override {
      {
        std::lock_guard<std::mutex> lock(mu_);
        ++begun_[t.env];
        if (running_[t.env] > 0) {
          std::size_t others = 0, others_total = 0;
          for (const auto& [env, k] : begun_)
            if (env != t.env) others += k;
          for (const auto& [env, k] : per_env)
            if (env != t.env) others_total += k;
          if (others < others_total) early.push_back(t.id);
        }
        ++running_[t.env];
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(15));  // tasks overlap
      auto r = inner_.run(t);
      std::lock_guard<std::mutex> lock(mu_);
      --running_[t.env];
      return r;
    }
    std::map<std::size_t, std::size_t> per_env;  // tasks per environment
    std::vector<std::string> early;              // began beside their group while another group was waiting

   private:
    std::mutex mu_;
    run::TaskRunner& inner_;
    std::map<std::size_t, std::size_t> begun_, running_;
  };
  run::Executor ex(spec_, points_);
  Overlaps probe(ex);
  for (const auto& t : tasks_) ++probe.per_env[t.env];
  ASSERT_EQ(probe.per_env.size(), 2u);
  auto db = open("groups.db");
  const auto s = run(db, probe, 2);
  EXPECT_EQ(s.done, tasks_.size());
  EXPECT_TRUE(probe.early.empty()) << probe.early.size() << " tasks, first " << probe.early.front();
}

// The planner's edge cache is shared by an environment's tasks. Two starts in
// one cell of its pose grid once shared cached edges, and the task that ran
// first decided the other's plan: results depended on scheduling.
TEST_F(RunnerTest, PlansDoNotDependOnTheOrderTasksShareTheEdgeCache) {
  auto env = load::load_environment(test::source_path("environments/living_room.yaml"));
  ASSERT_FALSE(env.starts.empty());
  world::Start twin = env.starts[0];
  twin.id = "twin_of_" + twin.id;
  twin.at += world::Vec2(0.1, 0.0);  // same planner cell (0.25 m, 15 degrees)
  env.starts = {env.starts[0], twin};
  spec_.environments = {env};
  spec_.primitive_sets = {"approach_only"};
  spec_.repetitions = 1;
  spec_.planner = plan::Bounds{};
  const auto tasks = experiment::expand(spec_, points_);
  ASSERT_EQ(tasks.size(), 2 * env.goals.size());
  auto plans = [&](bool reversed) {
    run::Executor ex(spec_, points_);
    std::map<std::string, std::string> out;
    for (size_t i = 0; i < tasks.size(); ++i) {
      const auto r = ex.run(tasks[reversed ? tasks.size() - 1 - i : i]);
      EXPECT_EQ(r.status, store::TaskStatus::done) << r.error;
      out[r.task_id] = r.plan.status + " " + r.plan.commands + " " + std::to_string(r.plan.nominal_path_length_m);
    }
    return out;
  };
  EXPECT_EQ(plans(false), plans(true));
}

TEST(Shard, ParsesKOverN) {
  const auto s = run::parse_shard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  for (const char* bad : {"4/4", "1", "-1/2", "a/b", "1/0", "/2", "1/"})
    EXPECT_THROW(run::parse_shard(bad), deixis::Error) << bad;
}

TEST(Shard, DefaultsFromTheClusterEnvironment) {
  auto from = [](std::map<std::string, std::string> env) {
    return run::shard_from_environment([env](const char* k) -> const char* {
      auto it = env.find(k);
      return it == env.end() ? nullptr : it->second.c_str();
    });
  };
  auto s = from({});
  EXPECT_EQ(s.count, 1);
  EXPECT_EQ(s.source, "");
  s = from({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"OMPI_COMM_WORLD_RANK", "0"}});
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.source, "SLURM_ARRAY_TASK_ID");
  s = from({{"OMPI_COMM_WORLD_RANK", "1"}, {"OMPI_COMM_WORLD_SIZE", "2"}});
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 2);
  s = from({{"JOB_COMPLETION_INDEX", "5"}, {"DEIXIS_SHARD_COUNT", "8"}});
  EXPECT_EQ(s.index, 5);
  EXPECT_EQ(s.count, 8);
  // A resubmitted array task: SLURM counts 1 task, the experiment has 4 shards.
  s = from({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "1"}, {"DEIXIS_SHARD_COUNT", "4"}});
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_THROW(from({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "1"}}), deixis::Error);
  EXPECT_THROW(from({{"JOB_COMPLETION_INDEX", "1"}}), deixis::Error);
  EXPECT_THROW(from({{"OMPI_COMM_WORLD_RANK", "x"}, {"OMPI_COMM_WORLD_SIZE", "2"}}), deixis::Error);
}

}  // namespace
}  // namespace deixis
