#pragma once
// The results store: one SQLite file per result set (one experiment), in WAL
// mode so reports can read while a sweep writes. Writers compute first and
// then write whole tasks in one short BEGIN IMMEDIATE transaction, so a task's
// rows land together or not at all and a kill loses only tasks in flight.
// A file that is not a deixis database is refused and never modified.
// Schema and rules: docs/results-store.md.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "deixis/common/error.hpp"
#include "deixis/store/records.hpp"

namespace deixis::store {

// Every store error names the file; the subclasses let callers react. All
// are library errors of kind io.
class StoreError : public Error {
 public:
  explicit StoreError(const std::string& what) : Error(ErrorKind::io, what) {}
};
// Not a deixis results database (foreign, empty, truncated, corrupt, or newer schema).
class NotADeixisDatabase : public StoreError {
 public:
  using StoreError::StoreError;
};
// A deixis database made by a different experiment definition.
class ExperimentMismatch : public StoreError {
 public:
  using StoreError::StoreError;
};

std::string_view to_string(TaskStatus s);                       // done | error | crashed
std::optional<TaskStatus> parse_task_status(std::string_view s);

// The experiment a result set belongs to (one per database).
struct ExperimentMeta {
  std::string name;           // experiment name
  std::string config_json;    // the resolved experiment config; the store keeps it canonical
                              // (keys sorted, no spaces), so equal configs compare equal
  std::string config_hash;    // hex64(stable_hash(canonical config_json)); always set by the store
  std::string code_version;   // build that created the database (defaults to deixis::code_version())
  std::string host;           // host that created it (defaults to deixis::host_name())
  std::string created_utc;    // ISO 8601 UTC, set by the store
  std::string updated_utc;    // ISO 8601 UTC of the last write, set by the store
};

// One invocation that wrote to the database (runs are kept across resumes and merges).
struct RunInfo {
  std::int64_t id = 0;
  std::string started_utc, ended_utc;  // ISO 8601 UTC; ended empty while running or after a kill
  std::string code_version, host;
  std::string details_json = "{}";     // free-form: shard, threads, arguments, ...
  std::string status;                  // running | finished | interrupted | failed | ... (caller's words)
  std::int64_t tasks_written = 0;
};

// An environment file as it was when the results were computed (reports redraw maps from it).
struct EnvironmentFile {
  std::string name;
  std::string file_hash;  // hex, as in TaskKey::env_hash
  std::string yaml;       // the file's full text
};

struct StoreSummary {
  std::int64_t tasks = 0, done = 0, error = 0, crashed = 0;
  std::int64_t episodes = 0, successes = 0, traces = 0;
  std::int64_t started_unfinished = 0;  // tasks with attempts recorded but no result yet
};

// What for_each_task loads with each task (the plan is always loaded).
struct TaskRead {
  bool episodes = true;  // sorted by repetition
  bool traces = false;   // decoded trace samples
};

class ResultStore {
 public:
  // Creates `path` (which must not exist; its folder must) or opens an existing
  // deixis database for writing. A database of a different experiment (name or
  // config hash differs) throws ExperimentMismatch unless `force`; with force
  // its results are DISCARDED and it is re-labelled with `meta` (mixing results
  // of two definitions in one set would make every report wrong).
  static ResultStore open(const std::string& path, const ExperimentMeta& meta, bool force = false);
  // Opens an existing deixis database for reading (reports, merge inputs).
  // `verify` runs SQLite's quick_check first (cost: one pass over the file).
  static ResultStore open_read_only(const std::string& path, bool verify = false);

  ResultStore(ResultStore&&) noexcept;
  ResultStore& operator=(ResultStore&&) noexcept;
  ~ResultStore();

  const std::string& path() const;
  bool read_only() const;

  // ---- writing (the runner) ----
  // Records the start of an invocation; write_tasks counts into it until end_run.
  std::int64_t begin_run(const std::string& details_json = "{}");
  void end_run(std::string_view status);  // e.g. "finished", "interrupted"
  // Environments used by the experiment; idempotent per (name, file_hash).
  void put_environment(const std::string& name, const std::string& file_hash, const std::string& yaml_text);
  // Tasks with a stored result (any status); the runner skips these on resume.
  std::unordered_set<std::string> finished_task_ids() const;
  // Adds one attempt to each task (one transaction); call before running them.
  void mark_started(const std::vector<std::string>& task_ids);
  // Takes back one attempt of each (tasks marked but never begun, e.g. after a
  // clean stop), so that only a real death counts against a task.
  void unmark_started(const std::vector<std::string>& task_ids);
  // Attempts recorded for tasks that have no result yet (task_id -> attempts).
  std::unordered_map<std::string, int> unfinished_attempts() const;
  int attempts(const std::string& task_id) const;  // 0 if never started
  // One BEGIN IMMEDIATE transaction for the batch: every row of every task lands,
  // or (on any error, e.g. disk full or a repeated repetition) none does and the
  // call throws StoreError. Tasks already stored are skipped (returns the number
  // written). The stored attempts = max(record.attempts, mark_started count).
  std::size_t write_tasks(const std::vector<TaskRecord>& tasks);

  // ---- reading (reports, merge, compare) ----
  const ExperimentMeta& meta() const;
  std::vector<RunInfo> runs() const;
  std::vector<EnvironmentFile> environments() const;  // sorted by name, file_hash
  StoreSummary summary() const;
  // Streams tasks sorted by identity (experiment, environment, start, goal,
  // primitive set, sweep point, env hash, task id) inside one read transaction,
  // so a concurrent writer never shows half a result set. The callback may call
  // other reading methods.
  void for_each_task(const std::function<void(const TaskRecord&)>& fn, TaskRead what = {}) const;
  // Every episode row in the same order, then by repetition; `task` has no episodes filled.
  void for_each_episode(const std::function<void(const TaskRecord& task, const EpisodeRow&)>& fn) const;
  std::vector<TaskRecord> tasks(TaskRead what = {.episodes = false, .traces = false}) const;
  std::optional<TaskRecord> task(const std::string& task_id, TaskRead what = {}) const;
  // Stored trace samples (float32 precision: for drawing, not recomputation).
  std::optional<std::vector<TracePoint>> trace(const std::string& task_id, int repetition) const;
  std::vector<std::pair<std::string, int>> trace_index() const;  // (task_id, repetition) with traces, sorted

  struct Impl;

 private:
  explicit ResultStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  friend struct MergeAccess;
};

}  // namespace deixis::store
