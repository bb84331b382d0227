#include "run/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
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

#include "common/error.hpp"
#include "common/utc.hpp"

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

}  // namespace

ProgressMode parse_progress_mode(const std::string& s) {
  if (s == "auto") return ProgressMode::automatic;
  if (s == "bar") return ProgressMode::bar;
  if (s == "log") return ProgressMode::log;
  if (s == "none") return ProgressMode::none;
  throw bad_input(fmt::format("progress mode must be auto, bar, log or none, got '{}'", s));
}

RunSummary run_tasks(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                     const std::vector<experiment::Task>& tasks, std::size_t total_tasks, TaskRunner& runner,
                     store::ResultStore& db, const RunOptions& opt, const std::atomic<int>* stop) {
  const auto t0 = Clock::now();
  RunSummary s;
  s.tasks_total = total_tasks;
  s.tasks_shard = tasks.size();
  s.threads = opt.threads > 0 ? opt.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (opt.max_attempts < 1) throw contract_violation(fmt::format("RunOptions::max_attempts must be >= 1, got {}", opt.max_attempts));

  auto timed = [&](auto&& fn) {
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
  std::vector<const experiment::Task*> crashed, suspects, fresh;
  for (const auto& t : tasks) {
    if (finished.count(t.id)) {
      ++s.skipped;
      continue;
    }
    auto it = attempts.find(t.id);
    const int a = it == attempts.end() ? 0 : it->second;
    if (a >= opt.max_attempts) crashed.push_back(&t);
    else if (a > 0) suspects.push_back(&t);
    else fresh.push_back(&t);
  }
  // Innocent bystanders of an earlier crash (fewest attempts) first.
  std::stable_sort(suspects.begin(), suspects.end(),
                   [&](const auto* a, const auto* b) { return attempts[a->id] < attempts[b->id]; });

  {
    std::vector<experiment::Task> expected;
    for (const auto* v : {&suspects, &fresh})
      for (const auto* t : *v) expected.push_back(*t);
    runner.expect(expected);
  }

  Progress progress(opt.progress, opt.log_every_s, tasks.size(), s.skipped);
  auto show = [&](bool force = false) { progress.update(s.done, s.failed + s.crashed, force); };

  // 1. Tasks that died with the process max_attempts times: recorded, not retried.
  if (!crashed.empty()) {
    std::vector<store::TaskRecord> recs;
    for (const auto* t : crashed) {
      const int a = attempts[t->id];
      auto r = failed_record(spec, points, *t, store::TaskStatus::crashed,
                             fmt::format("the process died during each of the {} runs that started this task "
                                         "(a crash?); not retried (max attempts {})",
                                         a, opt.max_attempts));
      r.attempts = a;
      recs.push_back(std::move(r));
    }
    timed([&] { db.write_tasks(recs); });
    for (const auto& r : recs) account(s, r);
    show();
  }

  // 2. Suspects of an earlier crash, one at a time: only the culprit is blamed if it dies again.
  for (const auto* t : suspects) {
    if (stopping(stop)) break;
    timed([&] { db.mark_started({t->id}); });
    auto r = runner.run(*t);
    timed([&] { db.write_tasks({r}); });
    account(s, r);
    show();
  }

  // 3. The rest in parallel, scheduled by group: the tasks of one
  // (environment, sweep point) share a planner edge cache, and two threads
  // planning in one group keep waiting for the edges each other is simulating
  // (bench.yaml: a fifth of the thread time). So a worker stays in its group,
  // moves to the largest group no other worker is in when its own runs out,
  // and only when none is left joins the largest one still open, taking its
  // tasks from the back (other starts, other edges). A task runs only once the
  // writer has marked it started (crash accounting): the writer marks the next
  // few at each worker's end of its group, and any task a worker is waiting
  // for. Results do not depend on the schedule.
  const std::size_t n = stopping(stop) ? 0 : fresh.size();
  const std::size_t batch = opt.batch_tasks ? opt.batch_tasks : std::max<std::size_t>(4, 2 * s.threads);
  constexpr std::size_t mark_ahead = 2;  // tasks marked ahead at each worker's end of its group
  struct Lane {
    std::deque<std::size_t> open;  // indices into fresh, not yet claimed
    int front = 0, back = 0;       // workers taking from each end
  };
  std::vector<Lane> lanes;
  {
    std::unordered_map<std::size_t, std::size_t> lane_of;  // env * points + point -> lane
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t key = fresh[i]->env * points.size() + fresh[i]->point;
      auto [it, added] = lane_of.emplace(key, lanes.size());
      if (added) lanes.emplace_back();
      lanes[it->second].open.push_back(i);
    }
  }
  enum Mark : char { unmarked, marking, marked };
  std::mutex mu;
  std::condition_variable cv_workers, cv_writer;
  std::vector<char> mark(n, unmarked);  // guarded by mu
  std::vector<char> begun(n, 0);        // a worker began task i (guarded by mu)
  std::vector<std::size_t> wanted;      // claimed but not yet marked (guarded by mu)
  bool need_mark = false;               // a claim moved a lane's end (guarded by mu)
  bool abort_workers = false;           // the writer failed (guarded by mu)
  bool compute_done = false;
  std::deque<store::TaskRecord> results;

  auto halt = [&] { return stopping(stop) || abort_workers; };
  // Where a worker claims: its lane and which end.
  struct Seat {
    std::size_t lane = SIZE_MAX;  // none yet
    bool from_back = false;
  };
  // A worker's next task (SIZE_MAX when none is left), under mu; moves the
  // worker to another lane when its own has nothing left to claim.
  auto claim = [&](Seat& seat) -> std::size_t {
    if (seat.lane != SIZE_MAX && lanes[seat.lane].open.empty()) {
      (seat.from_back ? lanes[seat.lane].back : lanes[seat.lane].front) -= 1;
      seat.lane = SIZE_MAX;
    }
    if (seat.lane == SIZE_MAX) {
      std::size_t best = SIZE_MAX;
      bool best_free = false;
      for (std::size_t k = 0; k < lanes.size(); ++k) {
        const Lane& l = lanes[k];
        if (l.open.empty()) continue;
        const bool free = l.front + l.back == 0;
        if (best == SIZE_MAX || (free && !best_free) ||
            (free == best_free && l.open.size() > lanes[best].open.size()))
          best = k, best_free = free;
      }
      if (best == SIZE_MAX) return SIZE_MAX;
      seat.lane = best;
      seat.from_back = lanes[best].front > 0;
      (seat.from_back ? lanes[best].back : lanes[best].front) += 1;
    }
    auto& open = lanes[seat.lane].open;
    const std::size_t i = seat.from_back ? open.back() : open.front();
    seat.from_back ? open.pop_back() : open.pop_front();
    return i;
  };
  // What the writer should mark now, under mu: waited-for tasks, then the next
  // few at each occupied end of a lane.
  auto take_marks = [&] {
    std::vector<std::size_t> out;
    auto add = [&](std::size_t i) {
      if (mark[i] == unmarked) mark[i] = marking, out.push_back(i);
    };
    for (std::size_t i : wanted) add(i);
    wanted.clear();
    for (const Lane& l : lanes) {
      const std::size_t m = l.open.size();
      if (l.front > 0)
        for (std::size_t j = 0; j < std::min(m, mark_ahead); ++j) add(l.open[j]);
      if (l.back > 0)
        for (std::size_t j = 0; j < std::min(m, mark_ahead); ++j) add(l.open[m - 1 - j]);
    }
    need_mark = false;
    return out;
  };

  std::exception_ptr worker_failure;
  std::thread compute([&] {
    try {
    tbb::task_arena arena(s.threads);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, static_cast<std::size_t>(s.threads), 1),
          [&](const tbb::blocked_range<std::size_t>&) {
            Seat seat;
            for (;;) {
              std::size_t i;
              {
                std::unique_lock<std::mutex> lock(mu);
                if (halt()) return;
                i = claim(seat);
                if (i == SIZE_MAX) return;
                if (mark[i] == unmarked) wanted.push_back(i);
                need_mark = true;
                cv_writer.notify_one();
                cv_workers.wait(lock, [&] { return mark[i] == marked || halt(); });
                if (halt() || mark[i] != marked) return;  // left for a later run
                begun[i] = 1;
              }
              auto r = runner.run(*fresh[i]);
              std::lock_guard<std::mutex> lock(mu);
              results.push_back(std::move(r));
              cv_writer.notify_one();
            }
          },
          tbb::simple_partitioner());
    });
    } catch (...) {  // a TaskRunner that broke its contract
      worker_failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu);
    compute_done = true;
    cv_writer.notify_one();
  });

  std::exception_ptr failure;
  std::vector<store::TaskRecord> pending;
  Clock::time_point oldest{};
  try {
    for (;;) {
      std::vector<std::size_t> to_mark;
      bool done_now = false;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv_writer.wait_for(lock, std::chrono::milliseconds(200),
                           [&] { return !results.empty() || compute_done || (need_mark && !halt()); });
        while (!results.empty()) {
          if (pending.empty()) oldest = Clock::now();
          pending.push_back(std::move(results.front()));
          results.pop_front();
        }
        if (!halt() && need_mark) to_mark = take_marks();
        done_now = compute_done && results.empty();
        if (halt()) cv_workers.notify_all();
      }
      if (!to_mark.empty()) {
        std::vector<std::string> ids;
        for (std::size_t i : to_mark) ids.push_back(fresh[i]->id);
        timed([&] { db.mark_started(ids); });
        std::lock_guard<std::mutex> lock(mu);
        for (std::size_t i : to_mark) mark[i] = marked;
        cv_workers.notify_all();
      }
      const bool flush = !pending.empty() &&
                         (done_now || halt() || pending.size() >= batch || since(oldest) >= opt.batch_seconds);
      if (flush) {
        timed([&] { db.write_tasks(pending); });
        for (const auto& r : pending) account(s, r);
        pending.clear();
      }
      show();
      if (done_now && pending.empty()) break;
    }
  } catch (...) {
    failure = std::current_exception();
    std::lock_guard<std::mutex> lock(mu);
    abort_workers = true;
    cv_workers.notify_all();
  }
  compute.join();
  progress.finish();
  // Tasks marked started ahead of the workers that none began (a stop): their
  // attempt is taken back, so a clean stop never counts as a crash.
  {
    std::vector<std::string> never;
    for (std::size_t i = 0; i < n; ++i)
      if (mark[i] == marked && !begun[i]) never.push_back(fresh[i]->id);
    try {
      timed([&] { db.unmark_started(never); });
    } catch (...) {
      if (!failure && !worker_failure) throw;  // else the first error is the one to report
    }
  }
  if (failure) std::rethrow_exception(failure);
  if (worker_failure) std::rethrow_exception(worker_failure);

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
  if (!k || !n || *n < 1 || *k >= *n)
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
    if (c < 1 || k >= c)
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
