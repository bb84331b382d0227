#pragma once
// The parallel runner: takes the tasks of one shard, skips those already in
// the store (resume), runs the rest on a TBB arena and writes their records
// from one writer thread in short transactions (docs/experiments.md, "Running").
//
// Crash accounting: each task is marked started (one attempt) in the store
// before a worker may take it. A task that was started but never finished by
// an earlier run is a suspect: suspects run first, one at a time, so a task
// that kills the process is the only one blamed for it; after max_attempts
// such deaths it is recorded as crashed and never retried.
//
// Stopping: when *stop becomes non-zero (a signal), no new task is taken; the
// tasks in flight finish and are written; run_tasks returns with interrupted set.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "deixis/experiment/spec.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::run {

enum class ProgressMode { automatic, bar, log, none };
ProgressMode parse_progress_mode(const std::string& s);  // throws Error (bad_input)

struct RunOptions {
  int threads = 0;            // compute threads; 0 = all cores
  int max_attempts = 3;       // starts without a result before a task is recorded as crashed
  ProgressMode progress = ProgressMode::none;
  double log_every_s = 30.0;  // log mode: seconds between progress lines
  std::size_t batch_tasks = 0;  // tasks per write transaction; 0 = 2 x threads (at least 4)
  double batch_seconds = 2.0;   // ... or when the oldest unwritten record is this old
};

struct RunSummary {
  std::size_t tasks_total = 0;   // in the experiment (all shards)
  std::size_t tasks_shard = 0;   // in this shard
  std::size_t skipped = 0;       // already stored when this run began
  std::size_t ran = 0;           // computed and written by this run
  std::size_t done = 0, failed = 0, crashed = 0;  // of those written by this run (failed = status error)
  std::size_t episodes = 0;      // episode rows written by this run
  std::uint64_t sim_steps = 0;   // control periods simulated by this run (planning + execution)
  std::uint64_t planning_steps = 0, execution_steps = 0;
  double wall_s = 0;             // wall-clock seconds of run_tasks
  double planning_s = 0;         // summed over threads: seconds in the planner
  double execution_s = 0;        // summed over threads: seconds executing plans under noise
  double storage_s = 0;          // writer thread: seconds inside store calls
  int threads = 1;
  bool interrupted = false;      // stopped by *stop before every task ran
  std::size_t unstarted = 0;     // tasks of the shard left for a later run
};

// `tasks` are this shard's tasks; `total_tasks` the experiment's count (for the summary).
// Throws store::StoreError when writing fails (after stopping the workers).
RunSummary run_tasks(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                     const std::vector<experiment::Task>& tasks, std::size_t total_tasks, TaskRunner& runner,
                     store::ResultStore& db, const RunOptions& opt, const std::atomic<int>* stop = nullptr);

// Shard K/N from the environment of a cluster job, in this order:
// SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, OMPI_COMM_WORLD_RANK/OMPI_COMM_WORLD_SIZE,
// JOB_COMPLETION_INDEX/DEIXIS_SHARD_COUNT; DEIXIS_SHARD_COUNT, when set, is the
// count for all three (a resubmitted array task). K must be in 0..N-1.
// Returns {0, 1} when none is set. Throws Error (bad_input) on inconsistent values.
struct Shard {
  int index = 0, count = 1;
  std::string source;  // "K/N" (parse_shard; the CLI says "--shard"), "SLURM_ARRAY_TASK_ID", ... or "" for none
};
Shard shard_from_environment(const std::function<const char*(const char*)>& getenv_fn);
Shard parse_shard(const std::string& text);  // "K/N"; throws Error (bad_input)

}  // namespace deixis::run
