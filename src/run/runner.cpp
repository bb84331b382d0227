#include "deixis/run/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "deixis/common/error.hpp"
#include "deixis/common/utc.hpp"

namespace deixis::run {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string duration_text(double s) {
  if (!(s >= 0) || s > 1e8) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

// Live progress on stderr: a redrawn bar on a terminal, a line every N seconds otherwise.
class Progress {
 public:
  Progress(ProgressMode mode, double log_every, std::size_t shard_tasks, std::size_t skipped)
      : mode_(mode), log_every_(log_every), total_(shard_tasks), skipped_(skipped), t0_(Clock::now()) {
    if (mode_ == ProgressMode::automatic) mode_ = isatty(2) ? ProgressMode::bar : ProgressMode::log;
    last_ = t0_;
    if (mode_ == ProgressMode::log)
      line(fmt::format("{} tasks in this shard, {} already stored, {} to run", total_, skipped_, total_ - skipped_));
  }
  void update(std::size_t done, std::size_t failed, bool force = false) {
    done_ = done, failed_ = failed;
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_).count();
    if (mode_ == ProgressMode::bar && (force || dt >= 0.25)) {
      last_ = now;
      std::fprintf(stderr, "\r%s\x1b[K", text(true).c_str());
      std::fflush(stderr);
      drawn_ = true;
    } else if (mode_ == ProgressMode::log && (force || dt >= log_every_)) {
      last_ = now;
      line(text(false));
    }
  }
  void finish() {
    update(done_, failed_, true);
    if (mode_ == ProgressMode::bar && drawn_) std::fprintf(stderr, "\n");
  }

 private:
  std::string text(bool bar) const {
    const std::size_t finished = done_ + failed_ + skipped_;
    const double elapsed = since(t0_);
    const double rate = elapsed > 0 ? (done_ + failed_) / elapsed : 0;
    const std::size_t left = total_ > finished ? total_ - finished : 0;
    const std::string eta = rate > 0 ? duration_text(left / rate) : "?";
    std::string head;
    if (bar) {
      constexpr int width = 30;
      const int fill = total_ ? static_cast<int>(width * finished / total_) : width;
      head = "[" + std::string(fill, '#') + std::string(width - fill, '.') + "] ";
    }
    return fmt::format("{}{}/{} tasks: {} done, {} failed, {} skipped | {:.2f} tasks/s | elapsed {} | ETA {}", head,
                       finished, total_, done_, failed_, skipped_, rate, duration_text(elapsed), eta);
  }
  static void line(const std::string& s) {
    std::fprintf(stderr, "[%s] deixis run: %s\n", utc_now().c_str(), s.c_str());
    std::fflush(stderr);
  }
  ProgressMode mode_;
  double log_every_;
  std::size_t total_, skipped_, done_ = 0, failed_ = 0;
  Clock::time_point t0_, last_;
  bool drawn_ = false;
};

void account(RunSummary& s, const store::TaskRecord& r) {
  ++s.ran;
  if (r.status == store::TaskStatus::done) ++s.done;
  else if (r.status == store::TaskStatus::error) ++s.failed;
  else ++s.crashed;
  s.episodes += r.episodes.size();
  s.planning_steps += r.plan.sim_steps;
  for (const auto& e : r.episodes) s.execution_steps += e.steps;
  s.planning_s += r.plan.plan_wall_s;
  s.execution_s += std::max(0.0, r.wall_s - r.plan.plan_wall_s);
}

bool stopping(const std::atomic<int>* stop) { return stop && stop->load() != 0; }

// The store's view of this run's tasks (crash accounting): finished ones are
// skipped; one started max_attempts times without a result is crashed (it
// killed the process each time); one started fewer times is a suspect.
struct Triage {
  std::vector<const experiment::Task*> crashed, suspects, fresh;
  std::unordered_map<std::string, int> attempts;  // starts without a result, by task id
  std::size_t skipped = 0;
};

Triage triage(const std::vector<experiment::Task>& tasks, const std::unordered_set<std::string>& finished,
              std::unordered_map<std::string, int> attempts, int max_attempts) {
  Triage tr;
  tr.attempts = std::move(attempts);
  for (const auto& t : tasks) {
    if (finished.count(t.id)) {
      ++tr.skipped;
      continue;
    }
    auto it = tr.attempts.find(t.id);
    const int a = it == tr.attempts.end() ? 0 : it->second;
    if (a >= max_attempts) tr.crashed.push_back(&t);
    else if (a > 0) tr.suspects.push_back(&t);
    else tr.fresh.push_back(&t);
  }
  // Innocent bystanders of an earlier crash (fewest attempts) first.
  std::stable_sort(tr.suspects.begin(), tr.suspects.end(),
                   [&](const auto* a, const auto* b) { return tr.attempts[a->id] < tr.attempts[b->id]; });
  return tr;
}

// Crash accounting: the crashed tasks' records, not retried.
std::vector<store::TaskRecord> crashed_records(const experiment::Spec& spec,
                                               const std::vector<experiment::SweepPoint>& points, Triage& tr,
                                               int max_attempts) {
  std::vector<store::TaskRecord> recs;
  for (const auto* t : tr.crashed) {
    const int a = tr.attempts[t->id];
    auto r = failed_record(spec, points, *t, store::TaskStatus::crashed,
                           fmt::format("the process died during each of the {} runs that started this task "
                                       "(a crash?); not retried (max attempts {})",
                                       a, max_attempts));
    r.attempts = a;
    recs.push_back(std::move(r));
  }
  return recs;
}

// The scheduler of the parallel part. The tasks of one (environment, sweep
// point) share a planner edge cache, and two threads planning in one group
// keep waiting for the edges each other is simulating (bench.yaml: a fifth of
// the thread time). So a worker stays in its group (lane), moves to the
// largest lane no other worker is in when its own runs out, and only when none
// is left joins the largest one still open, taking its tasks from the back
// (other starts, other edges). Not thread-safe: callers hold one lock.
class Scheduler {
 public:
  // Where a worker claims: its lane and which end.
  struct Seat {
    std::size_t lane = SIZE_MAX;  // none yet
    bool from_back = false;
  };

  Scheduler(const std::vector<const experiment::Task*>& fresh, std::size_t n, std::size_t n_points) {
    std::unordered_map<std::size_t, std::size_t> lane_of;  // env * points + point -> lane
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t key = fresh[i]->env * n_points + fresh[i]->point;
      auto [it, added] = lane_of.emplace(key, lanes_.size());
      if (added) lanes_.emplace_back();
      lanes_[it->second].open.push_back(i);
    }
  }

  // A worker's next task (SIZE_MAX when none is left); moves the worker to
  // another lane when its own has nothing left to claim.
  std::size_t claim(Seat& seat) {
    if (seat.lane != SIZE_MAX && lanes_[seat.lane].open.empty()) {
      (seat.from_back ? lanes_[seat.lane].back : lanes_[seat.lane].front) -= 1;
      seat.lane = SIZE_MAX;
    }
    if (seat.lane == SIZE_MAX) {
      std::size_t best = SIZE_MAX;
      bool best_free = false;
      for (std::size_t k = 0; k < lanes_.size(); ++k) {
        const Lane& l = lanes_[k];
        if (l.open.empty()) continue;
        const bool free = l.front + l.back == 0;
        if (best == SIZE_MAX || (free && !best_free) ||
            (free == best_free && l.open.size() > lanes_[best].open.size()))
          best = k, best_free = free;
      }
      if (best == SIZE_MAX) return SIZE_MAX;
      seat.lane = best;
      seat.from_back = lanes_[best].front > 0;
      (seat.from_back ? lanes_[best].back : lanes_[best].front) += 1;
    }
    auto& open = lanes_[seat.lane].open;
    const std::size_t i = seat.from_back ? open.back() : open.front();
    seat.from_back ? open.pop_back() : open.pop_front();
    return i;
  }

  // Calls add(i) for the next `ahead` tasks at each occupied end of a lane.
  template <class Add>
  void next_at_occupied_ends(std::size_t ahead, const Add& add) const {
    for (const Lane& l : lanes_) {
      const std::size_t m = l.open.size();
      if (l.front > 0)
        for (std::size_t j = 0; j < std::min(m, ahead); ++j) add(l.open[j]);
      if (l.back > 0)
        for (std::size_t j = 0; j < std::min(m, ahead); ++j) add(l.open[m - 1 - j]);
    }
  }

 private:
  struct Lane {
    std::deque<std::size_t> open;  // indices into fresh, not yet claimed
    int front = 0, back = 0;       // workers taking from each end
  };
  std::vector<Lane> lanes_;
};

// The mark protocol (crash accounting): a task runs only once the writer has
// stored it as started, so a crash inside it is blamed on it alone. The
// writer marks any task a worker waits for, and the next few at each
// worker's end of its lane. Not thread-safe: callers hold one lock.
class Marks {
 public:
  static constexpr std::size_t kAhead = 2;  // tasks marked ahead at each worker's end of its lane

  explicit Marks(std::size_t n) : mark_(n, unmarked), begun_(n, 0) {}

  // A worker claimed task i and will wait until it is marked.
  void want(std::size_t i) {
    if (mark_[i] == unmarked) wanted_.push_back(i);
    needed_ = true;
  }
  bool needed() const { return needed_; }
  // What the writer should mark now: waited-for tasks, then the next few at
  // each occupied end of a lane.
  std::vector<std::size_t> take(const Scheduler& sched) {
    std::vector<std::size_t> out;
    auto add = [&](std::size_t i) {
      if (mark_[i] == unmarked) mark_[i] = marking, out.push_back(i);
    };
    for (std::size_t i : wanted_) add(i);
    wanted_.clear();
    sched.next_at_occupied_ends(kAhead, add);
    needed_ = false;
    return out;
  }
  void stored(const std::vector<std::size_t>& is) {
    for (std::size_t i : is) mark_[i] = marked;
  }
  bool is_marked(std::size_t i) const { return mark_[i] == marked; }
  void begin(std::size_t i) { begun_[i] = 1; }
  // Marked ahead of the workers but never begun (a stop): their attempt is
  // taken back, so a clean stop never counts as a crash.
  std::vector<std::size_t> unbegun() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < mark_.size(); ++i)
      if (mark_[i] == marked && !begun_[i]) out.push_back(i);
    return out;
  }

 private:
  enum Mark : char { unmarked, marking, marked };
  std::vector<char> mark_;
  std::vector<char> begun_;
  std::vector<std::size_t> wanted_;  // claimed but not yet marked
  bool needed_ = false;              // a claim moved a lane's end
};

// The parallel part: workers (work, on a TBB arena) claim tasks from the
// scheduler and run them once marked; one writer (write, the calling thread)
// marks tasks started and stores results in batches. Results do not depend
// on the schedule.
class ParallelRun {
 public:
  ParallelRun(const std::vector<const experiment::Task*>& fresh, std::size_t n, std::size_t n_points,
              TaskRunner& runner, store::ResultStore& db, const RunOptions& opt, const std::atomic<int>* stop,
              RunSummary& s, std::function<void(const std::function<void()>&)> timed, std::function<void()> show)
      : fresh_(fresh), sched_(fresh, n, n_points), marks_(n), runner_(runner), db_(db), opt_(opt), stop_(stop), s_(s),
        timed_(std::move(timed)), show_(std::move(show)) {}

  // Runs every task (or until a stop); rethrows the writer's error, else a worker's.
  void run() {
    std::exception_ptr worker_failure;
    std::thread compute([&] {
      try {
        work();
      } catch (...) {  // a TaskRunner that broke its contract
        worker_failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu_);
      compute_done_ = true;
      cv_writer_.notify_one();
    });
    std::exception_ptr failure;
    try {
      write();
    } catch (...) {
      failure = std::current_exception();
      std::lock_guard<std::mutex> lock(mu_);
      abort_workers_ = true;
      cv_workers_.notify_all();
    }
    compute.join();
    take_back_unbegun(failure || worker_failure);
    if (failure) std::rethrow_exception(failure);
    if (worker_failure) std::rethrow_exception(worker_failure);
  }

 private:
  bool halt() const { return stopping(stop_) || abort_workers_; }

  void work() {
    tbb::task_arena arena(s_.threads);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, static_cast<std::size_t>(s_.threads), 1),
          [&](const tbb::blocked_range<std::size_t>&) {
            Scheduler::Seat seat;
            for (;;) {
              std::size_t i;
              {
                std::unique_lock<std::mutex> lock(mu_);
                if (halt()) return;
                i = sched_.claim(seat);
                if (i == SIZE_MAX) return;
                marks_.want(i);
                cv_writer_.notify_one();
                cv_workers_.wait(lock, [&] { return marks_.is_marked(i) || halt(); });
                if (halt() || !marks_.is_marked(i)) return;  // left for a later run
                marks_.begin(i);
              }
              auto r = runner_.run(*fresh_[i]);
              std::lock_guard<std::mutex> lock(mu_);
              results_.push_back(std::move(r));
              cv_writer_.notify_one();
            }
          },
          tbb::simple_partitioner());
    });
  }

  void write() {
    const std::size_t batch = opt_.batch_tasks ? opt_.batch_tasks : std::max<std::size_t>(4, 2 * s_.threads);
    std::vector<store::TaskRecord> pending;
    Clock::time_point oldest{};
    for (;;) {
      std::vector<std::size_t> to_mark;
      bool done_now = false;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_writer_.wait_for(lock, std::chrono::milliseconds(200),
                            [&] { return !results_.empty() || compute_done_ || (marks_.needed() && !halt()); });
        while (!results_.empty()) {
          if (pending.empty()) oldest = Clock::now();
          pending.push_back(std::move(results_.front()));
          results_.pop_front();
        }
        if (!halt() && marks_.needed()) to_mark = marks_.take(sched_);
        done_now = compute_done_ && results_.empty();
        if (halt()) cv_workers_.notify_all();
      }
      if (!to_mark.empty()) {
        std::vector<std::string> ids;
        for (std::size_t i : to_mark) ids.push_back(fresh_[i]->id);
        timed_([&] { db_.mark_started(ids); });
        std::lock_guard<std::mutex> lock(mu_);
        marks_.stored(to_mark);
        cv_workers_.notify_all();
      }
      const bool flush = !pending.empty() &&
                         (done_now || halt() || pending.size() >= batch || since(oldest) >= opt_.batch_seconds);
      if (flush) {
        timed_([&] { db_.write_tasks(pending); });
        for (const auto& r : pending) account(s_, r);
        pending.clear();
      }
      show_();
      if (done_now && pending.empty()) break;
    }
  }

  // After the workers: see Marks::unbegun. With an earlier failure, that one
  // is the error to report.
  void take_back_unbegun(bool failed_already) {
    std::vector<std::string> never;
    for (std::size_t i : marks_.unbegun()) never.push_back(fresh_[i]->id);
    try {
      timed_([&] { db_.unmark_started(never); });
    } catch (...) {
      if (!failed_already) throw;
    }
  }

  const std::vector<const experiment::Task*>& fresh_;
  Scheduler sched_;  // guarded by mu_
  Marks marks_;      // guarded by mu_
  TaskRunner& runner_;
  store::ResultStore& db_;
  const RunOptions& opt_;
  const std::atomic<int>* stop_;
  RunSummary& s_;  // the writer's
  std::function<void(const std::function<void()>&)> timed_;
  std::function<void()> show_;

  std::mutex mu_;
  std::condition_variable cv_workers_, cv_writer_;
  bool abort_workers_ = false;            // the writer failed (guarded by mu_)
  bool compute_done_ = false;             // guarded by mu_
  std::deque<store::TaskRecord> results_; // guarded by mu_
};

}  // namespace

ProgressMode parse_progress_mode(const std::string& s) {
  if (s == "auto") return ProgressMode::automatic;
  if (s == "bar") return ProgressMode::bar;
  if (s == "log") return ProgressMode::log;
  if (s == "none") return ProgressMode::none;
  throw bad_input(fmt::format("progress mode must be auto, bar, log or none, got '{}'", s));
}

// In order: crashed tasks are recorded, suspects of an earlier crash run one
// at a time (only the culprit is blamed if it dies again), the rest in
// parallel (ParallelRun).
RunSummary run_tasks(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                     const std::vector<experiment::Task>& tasks, std::size_t total_tasks, TaskRunner& runner,
                     store::ResultStore& db, const RunOptions& opt, const std::atomic<int>* stop) {
  const auto t0 = Clock::now();
  RunSummary s;
  s.tasks_total = total_tasks;
  s.tasks_shard = tasks.size();
  s.threads = opt.threads > 0 ? opt.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (opt.max_attempts < 1) throw contract_violation(fmt::format("RunOptions::max_attempts must be >= 1, got {}", opt.max_attempts));

  auto timed = [&](const std::function<void()>& fn) {
    const auto ts = Clock::now();
    fn();
    s.storage_s += since(ts);
  };

  // What the store already holds.
  std::unordered_set<std::string> finished;
  std::unordered_map<std::string, int> attempts;
  timed([&] {
    finished = db.finished_task_ids();
    attempts = db.unfinished_attempts();
  });
  Triage tr = triage(tasks, finished, std::move(attempts), opt.max_attempts);
  s.skipped = tr.skipped;
  {
    std::vector<experiment::Task> expected;
    for (const auto* v : {&tr.suspects, &tr.fresh})
      for (const auto* t : *v) expected.push_back(*t);
    runner.expect(expected);
  }

  Progress progress(opt.progress, opt.log_every_s, tasks.size(), s.skipped);
  auto show = [&](bool force = false) { progress.update(s.done, s.failed + s.crashed, force); };

  if (!tr.crashed.empty()) {
    const auto recs = crashed_records(spec, points, tr, opt.max_attempts);
    timed([&] { db.write_tasks(recs); });
    for (const auto& r : recs) account(s, r);
    show();
  }
  for (const auto* t : tr.suspects) {
    if (stopping(stop)) break;
    timed([&] { db.mark_started({t->id}); });
    auto r = runner.run(*t);
    timed([&] { db.write_tasks({r}); });
    account(s, r);
    show();
  }
  const std::size_t n = stopping(stop) ? 0 : tr.fresh.size();
  {
    ParallelRun par(tr.fresh, n, points.size(), runner, db, opt, stop, s, timed, [&] { show(); });
    try {
      par.run();
    } catch (...) {
      progress.finish();
      throw;
    }
  }
  progress.finish();

  s.sim_steps = s.planning_steps + s.execution_steps;
  const std::size_t stored = s.skipped + s.ran;
  s.unstarted = tasks.size() > stored ? tasks.size() - stored : 0;
  s.interrupted = s.unstarted > 0;
  s.wall_s = since(t0);
  return s;
}

namespace {

// A shard's K or N, from the command line or the environment: decimal digits
// only, at most 9 of them (an int).
std::optional<int> shard_number(const std::string& x) {
  if (x.empty() || x.size() > 9 || x.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoi(x);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad_input(fmt::format("a shard must be K/N, got '{}'", text));
  const auto k = shard_number(text.substr(0, slash)), n = shard_number(text.substr(slash + 1));
  if (!k || !n || !experiment::is_shard(*k, *n))
    throw bad_input(fmt::format("a shard must be K/N with 0 <= K < N, got '{}'", text));
  return Shard{*k, *n, "K/N"};
}

Shard shard_from_environment(const std::function<const char*(const char*)>& getenv_fn) {
  auto get = [&](const char* k) -> std::string {
    const char* v = getenv_fn(k);
    return v ? v : "";
  };
  // DEIXIS_SHARD_COUNT overrides the engine's count: a resubmitted part of an
  // array (sbatch --array=2) has SLURM_ARRAY_TASK_COUNT=1 but is still shard 2 of N.
  const std::string count_override = get("DEIXIS_SHARD_COUNT");
  auto make = [&](const char* id_name, const char* count_name) {
    const std::string id = get(id_name);
    const std::string count = count_override.empty() ? get(count_name) : count_override;
    const char* cname = count_override.empty() ? count_name : "DEIXIS_SHARD_COUNT";
    if (count.empty())
      throw bad_input(fmt::format("{} is set but {} is not: set it or give the shard as K/N", id_name, cname));
    auto number = [&](const std::string& v, const char* name) {
      const auto n = shard_number(v);
      if (!n) throw bad_input(fmt::format("{}='{}' is not a whole number", name, v));
      return *n;
    };
    const int k = number(id, id_name), c = number(count, cname);
    if (!experiment::is_shard(k, c))
      throw bad_input(fmt::format(
          "{}={} is not a shard of {}={} (shards are 0..N-1: number array tasks from 0, e.g. --array=0-{}; "
          "when resubmitting part of an array set DEIXIS_SHARD_COUNT=N or give the shard as K/N)",
          id_name, k, cname, c, std::max(0, c - 1)));
    return Shard{k, c, id_name};
  };
  if (!get("SLURM_ARRAY_TASK_ID").empty()) return make("SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT");
  if (!get("OMPI_COMM_WORLD_RANK").empty()) return make("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE");
  if (!get("JOB_COMPLETION_INDEX").empty()) return make("JOB_COMPLETION_INDEX", "DEIXIS_SHARD_COUNT");
  return Shard{};
}

}  // namespace deixis::run
