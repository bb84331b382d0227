#pragma once
// Runs one task: plan the pair nominally, then execute the plan under noise
// `repetitions` times. Per (environment, sweep point) the world, robot,
// catalog, simulator, free space and planner edge cache are built once and
// shared by that group's tasks (read-only but for the thread-safe cache).
// Faults on purpose come only from ExecutorHooks, given by the caller.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "deixis/experiment/spec.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/store/records.hpp"

namespace deixis::run {

// What the runner needs of an executor (tests substitute their own).
class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  // Thread-safe. Never throws for a problem of the task: that is recorded as
  // status error with its message.
  virtual store::TaskRecord run(const experiment::Task& t) = 0;
  // The tasks the runner will hand over this run (after skipping finished
  // ones): an executor may free what a task needs once it is done.
  virtual void expect(const std::vector<experiment::Task>& /*tasks*/) {}
};

// Faults on purpose, for tests of the runner and of `deixis run` (tests/app/
// kill the real binary). Each names a task id or an environment; empty: none.
struct ExecutorHooks {
  std::string throw_task;  // the task throws (recorded as status error)
  std::string crash_task;  // the task aborts the process (no core file)
  int delay_ms = 0;        // ms every task first sleeps (kill tests need a run in progress)
};

class Executor : public TaskRunner {
 public:
  // spec and points must outlive the executor.
  Executor(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
           ExecutorHooks hooks = {});
  ~Executor() override;

  // Optional: the tasks this executor will run; a group's shared state is
  // freed once all its expected tasks are done (bounded memory on long sweeps).
  void expect(const std::vector<experiment::Task>& tasks) override;
  store::TaskRecord run(const experiment::Task& t) override;

  struct Group;

 private:
  Group& group(const experiment::Task& t);
  const experiment::Spec& spec_;
  const std::vector<experiment::SweepPoint>& points_;
  std::vector<std::unique_ptr<Group>> groups_;  // env * points + point
  ExecutorHooks hooks_;
};

store::TaskKey task_key(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                        const experiment::Task& t);

// A record without results (status error or crashed): every repetition is a
// row with that outcome and the message as detail.
store::TaskRecord failed_record(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                                const experiment::Task& t, store::TaskStatus status, const std::string& message);

}  // namespace deixis::run
