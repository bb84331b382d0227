#pragma once
// Runs one task: plan the pair nominally, then execute the plan under noise
// `repetitions` times. Per (environment, sweep point) the world, robot,
// catalog, simulator, free space and planner edge cache are built once and
// shared by that group's tasks (read-only but for the thread-safe cache).
//
// Test hooks (documented in docs/experiments.md), read once at construction:
//   DEIXIS_TEST_THROW_TASK=<task id | environment name>  the task throws (recorded as error)
//   DEIXIS_TEST_CRASH_TASK=<task id | environment name>  the task aborts the process
//   DEIXIS_TEST_TASK_DELAY_MS=<ms>  every task first sleeps this long (kill tests need a run in progress)
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/spec.hpp"
#include "experiment/tasks.hpp"
#include "store/records.hpp"

namespace deixis::run {

// What the runner needs of an executor (tests substitute their own).
class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  // Thread-safe. Never throws for a problem of the task: that is recorded as
  // status error with its message.
  virtual store::TaskRecord run(const experiment::Task& t) = 0;
};

class Executor : public TaskRunner {
 public:
  // spec and points must outlive the executor.
  Executor(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points);
  ~Executor() override;

  // Optional: the tasks this executor will run; a group's shared state is
  // freed once all its expected tasks are done (bounded memory on long sweeps).
  void expect(const std::vector<experiment::Task>& tasks);
  store::TaskRecord run(const experiment::Task& t) override;

  struct Group;

 private:
  Group& group(const experiment::Task& t);
  const experiment::Spec& spec_;
  const std::vector<experiment::SweepPoint>& points_;
  std::vector<std::unique_ptr<Group>> groups_;  // env * points + point
  std::string throw_hook_, crash_hook_;
  int delay_ms_ = 0;
};

store::TaskKey task_key(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                        const experiment::Task& t);

// A record without results (status error or crashed): every repetition is a
// row with that outcome and the message as detail.
store::TaskRecord failed_record(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                                const experiment::Task& t, store::TaskStatus status, const std::string& message);

}  // namespace deixis::run
