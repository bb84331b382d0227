// deixis run: an experiment's tasks (or one shard of them), in parallel, into a results database.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/catalog_paths.hpp"
#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/usage_error.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/version.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/report/compare.hpp"
#include "deixis/report/csv_report.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/run/runner.hpp"
#include "deixis/store/result_store.hpp"
#include "deixis/store/writer_lock.hpp"

namespace deixis::app {

namespace {

struct RunArgs {
  std::string experiment, db, shard, progress = "auto", summary_json, catalog_dir = "catalog";
  std::vector<std::string> params;
  int threads = 0, max_attempts = 3;
  long long max_episodes = 0;
  bool force = false, dry_run = false;
};

std::atomic<int> g_stop{0};
extern "C" void on_stop_signal(int sig) { g_stop.store(sig); }

// First SIGINT/SIGTERM: finish the tasks in flight, save, exit; a second one kills at once.
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// Test only (docs/experiments.md, "Test hooks"): tests/app/ make the real
// binary throw, crash or dawdle inside chosen tasks. The library never reads
// the environment for them.
run::ExecutorHooks test_hooks_from_environment() {
  run::ExecutorHooks h;
  if (const char* v = std::getenv("DEIXIS_TEST_THROW_TASK")) h.throw_task = v;
  if (const char* v = std::getenv("DEIXIS_TEST_CRASH_TASK")) h.crash_task = v;
  if (const char* v = std::getenv("DEIXIS_TEST_TASK_DELAY_MS")) h.delay_ms = std::atoi(v);
  return h;
}

run::Shard shard_option(const std::string& text) {
  try {
    auto s = run::parse_shard(text);
    s.source = "--shard";
    return s;
  } catch (const Error& e) {
    throw UsageError(fmt::format("--shard: {}", e.what()));
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


void print_table(const store::ResultStore& db) {
  const auto rows = report::coverage_rows(db);
  bool swept = false;
  std::size_t w_env = 11, w_set = 13, w_pt = 11;
  for (const auto& r : rows) {
    swept = swept || r.sweep_point != "{}";
    w_env = std::max(w_env, r.environment.size());
    w_set = std::max(w_set, r.primitive_set.size());
    w_pt = std::max(w_pt, r.sweep_point.size());
  }
  std::string head = fmt::format("{:<{}}  {:<{}}  ", "environment", w_env, "primitive_set", w_set);
  if (swept) head += fmt::format("{:<{}}  ", "sweep_point", w_pt);
  // Existence, coverage (a range while some pairs are unknown: budget_exhausted, search_cut) and
  // the found plans' success; budget_exhausted is counted apart from no_plan.
  std::printf("%s%6s  %9s  %5s  %7s  %6s  %11s  %9s  %8s  %13s  %8s  %13s  %13s\n", head.c_str(), "pairs", "reachable",
              "found", "no_plan", "budget", "unreachable", "existence", "success", "95% (pairs)", "feasible",
              "95% (pairs)", "coverage");
  for (const auto& r : rows) {
    std::string line = fmt::format("{:<{}}  {:<{}}  ", r.environment, w_env, r.primitive_set, w_set);
    if (swept) line += fmt::format("{:<{}}  ", r.sweep_point, w_pt);
    auto ci = [](const Interval& i) { return std::isfinite(i.lo) ? report::percent_range(i.lo, i.hi) : std::string("-"); };
    std::printf("%s%6d  %9d  %5d  %7d  %6d  %11d  %9s  %8s  %13s  %8s  %13s  %13s\n", line.c_str(), r.pairs,
                r.reachable_pairs, r.planned_pairs, r.no_plan_pairs, r.budget_exhausted_pairs, r.unreachable_pairs,
                report::percent(r.existence).c_str(), report::percent(r.success_rate).c_str(), ci(r.success_ci).c_str(),
                report::percent(r.plan_success_rate).c_str(), ci(r.plan_success_ci).c_str(),
                report::coverage_text(r).c_str());
  }
  std::printf("(budget: pairs whose planning budget ran out, unknown; coverage low-high: unknown pairs as failures "
              "- as successes, unknown being those and the pairs whose plan was never accepted, failed, and came from "
              "a search cut short by planner.max_validated or a budget; success: all executions, pairs without a plan as failures; feasible: executions of "
              "the pairs with a plan (reachable and planned); 95%% (pairs): a bootstrap over pairs, a pair's runs "
              "being one cluster)\n");
}

// A database another build of deixis wrote is resumed, after saying so: if
// the builds compute differently, the set mixes their results (a new --db
// keeps them apart). The experiment row and every run record their build.
void warn_other_builds(const store::ResultStore& db) {
  std::set<std::string> others;
  if (db.meta().code_version != code_version()) others.insert(db.meta().code_version);
  for (const auto& r : db.runs())
    if (r.code_version != code_version()) others.insert(r.code_version);
  if (others.empty()) return;
  std::string list;
  for (const auto& o : others) list += (list.empty() ? "" : ", ") + o;
  std::fprintf(stderr,
               "deixis run: warning: %s holds results written by another build of deixis (%s; this is %s); resuming "
               "it: if the builds compute differently, the result set mixes their results (use a new --db to keep "
               "them apart)\n",
               db.path().c_str(), list.c_str(), code_version().c_str());
}

// The run's record in the store (runs.details): what was asked for.
nlohmann::json run_details(const experiment::Spec& spec, const run::Shard& shard, const RunArgs& a) {
  return nlohmann::json{{"experiment_file", spec.source_file},
                        {"experiment_hash", spec.file_hash},
                        {"shard", fmt::format("{}/{}", shard.index, shard.count)},
                        {"shard_source", shard.source},
                        {"threads", run::usable_threads(a.threads)},
                        {"params", a.params},
                        {"max_attempts", a.max_attempts},
                        {"pid", static_cast<long>(getpid())}};
}

// --summary-json: the run's statistics.
nlohmann::json summary_json(const experiment::Spec& spec, const std::string& db_path, const run::Shard& shard,
                            const run::RunSummary& sum) {
  const double steps_per_s = sum.wall_s > 0 ? sum.sim_steps / sum.wall_s : 0;
  return nlohmann::json{{"experiment", spec.name},
                        {"db", db_path},
                        {"shard", fmt::format("{}/{}", shard.index, shard.count)},
                        {"threads", sum.threads},
                        {"tasks", sum.ran},
                        {"tasks_total", sum.tasks_total},
                        {"tasks_shard", sum.tasks_shard},
                        {"tasks_skipped", sum.skipped},
                        {"tasks_done", sum.done},
                        {"tasks_failed", sum.failed},
                        {"tasks_crashed", sum.crashed},
                        {"tasks_unstarted", sum.unstarted},
                        {"episodes", sum.episodes},
                        {"sim_steps", sum.sim_steps},
                        {"planning_steps", sum.planning_steps},
                        {"execution_steps", sum.execution_steps},
                        {"wall_s", sum.wall_s},
                        {"steps_per_s", steps_per_s},
                        {"planning_s", sum.planning_s},
                        {"execution_s", sum.execution_s},
                        {"storage_s", sum.storage_s},
                        {"interrupted", sum.interrupted}};
}

// Long (about 105 lines): the run command's sequence (load, open or create
// the store with its checks, dry run, the runner with its progress line,
// the summary) in order; each step's work is in the library.
int run_experiment(const RunArgs& a) {
  load::ExperimentOptions lo;
  lo.catalog_dir = a.catalog_dir;  // resolved by the caller (catalog_paths.hpp)
  lo.environments_dir = environments_dir(a.catalog_dir);
  lo.base_dir = std::filesystem::path(a.catalog_dir).parent_path().string();
  lo.params_origin = "--param";
  lo.max_episodes = a.max_episodes;
  for (const auto& p : a.params) lo.params.push_back(experiment::parse_assignment(p));
  const auto spec = load::load_experiment(a.experiment, lo);  // InputError: exit 1, nothing written

  const run::Shard shard = a.shard.empty() ? run::shard_from_environment([](const char* k) { return std::getenv(k); })
                                           : shard_option(a.shard);
  const auto points = experiment::sweep_points(spec);
  const auto all = experiment::expand(spec, points);
  std::vector<experiment::Task> tasks;
  for (const auto& t : all)
    if (experiment::in_shard(t, shard.index, shard.count)) tasks.push_back(t);

  if (a.dry_run) {  // checked and expanded; nothing is written
    auto n = [](std::size_t k, const char* one, const char* many) { return fmt::format("{} {}", k, k == 1 ? one : many); };
    std::printf("%s: %s (%s), %s; shard %d/%d: %s\n", spec.name.c_str(), n(all.size(), "task", "tasks").c_str(),
                n(points.size(), "sweep point", "sweep points").c_str(),
                n(all.size() * spec.repetitions, "episode", "episodes").c_str(), shard.index, shard.count,
                n(tasks.size(), "task", "tasks").c_str());
    return 0;
  }
  std::string db_path = a.db;
  if (db_path.empty()) {
    std::filesystem::create_directories("results");  // git-ignored
    db_path = shard.count > 1 ? fmt::format("results/{}.shard-{}.db", spec.name, shard.index)
                              : fmt::format("results/{}.db", spec.name);
  }
  store::ExperimentMeta meta;
  meta.name = spec.name;
  meta.config_json = experiment::config_json(spec);
  // One writer at a time, for the run's whole life (before --force may discard anything).
  const store::WriterLock lock(db_path);
  if (!lock.removed_leftovers().empty())
    std::fprintf(stderr, "deixis run: %s: removed %zu temporary file(s) a killed run or merge left beside it\n",
                 db_path.c_str(), lock.removed_leftovers().size());
  store::ResultStore db = [&] {
    try {
      return store::ResultStore::open(db_path, meta, a.force);
    } catch (const store::ExperimentMismatch& e) {
      // Which keys differ, so the user can tell an intended change from a wrong --db.
      std::string keys;
      try {
        const auto old = store::ResultStore::open_read_only(db_path);
        for (const auto& d : report::config_differences(old.meta().config_json, meta.config_json, "the database",
                                                        "the experiment", 8))
          keys += "\n  " + d;
      } catch (const std::exception&) {
      }
      throw std::runtime_error(fmt::format("{}{}\n(run with --force to discard its results and start over, or use "
                                           "another --db)",
                                           e.what(), keys.empty() ? "" : "\ndiffering keys (database -> experiment):" + keys));
    }
  }();
  warn_other_builds(db);
  for (const auto& env : spec.environments) {
    const auto* gen = spec.generated_for(env.name);  // a family entry: its text is in the spec, not in a file
    db.put_environment(env.name, env.file_hash, gen ? gen->yaml : read_text(env.source_file));
  }

  run::RunOptions ro;
  ro.threads = a.threads;
  if (const int used = run::usable_threads(a.threads); a.threads > used)
    std::fprintf(stderr, "deixis run: --threads %d: using %d, the most this machine gives this process (TBB)\n",
                 a.threads, used);
  ro.max_attempts = a.max_attempts;
  ro.progress = run::parse_progress_mode(a.progress);
  db.begin_run(run_details(spec, shard, a).dump());
  install_stop_handlers();

  run::Executor executor(spec, points, test_hooks_from_environment());
  run::RunSummary sum;
  try {
    sum = run::run_tasks(spec, points, tasks, all.size(), executor, db, ro, &g_stop);
  } catch (...) {
    try {
      db.end_run("failed");
    } catch (...) {
    }
    throw;
  }
  const int sig = g_stop.load();
  db.end_run(sum.interrupted ? "interrupted" : "finished");

  if (!a.summary_json.empty()) {
    write_file_atomic(a.summary_json, summary_json(spec, db_path, shard, sum).dump(2) + "\n");
  }

  std::printf("%s: %zu of %zu tasks in shard %d/%d; this run: %zu done, %zu failed, %zu crashed, %zu skipped "
              "(already stored); %zu episodes, %llu steps in %.1f s (%.0f steps/s, %d threads)\n",
              spec.name.c_str(), sum.tasks_shard, sum.tasks_total, shard.index, shard.count, sum.done, sum.failed,
              sum.crashed, sum.skipped, sum.episodes, static_cast<unsigned long long>(sum.sim_steps), sum.wall_s,
              sum.wall_s > 0 ? sum.sim_steps / sum.wall_s : 0.0, sum.threads);
  if (sum.interrupted) {
    std::fprintf(stderr,
                 "deixis run: interrupted%s: %zu tasks not run; the same command resumes where this run stopped\n",
                 sig ? fmt::format(" by signal {}", sig).c_str() : "", sum.unstarted);
    std::printf("results: %s\n", db_path.c_str());
    std::fflush(stdout);
    return sig ? 128 + sig : 1;
  }
  print_table(db);
  std::printf("results: %s\n", db_path.c_str());
  return 0;
}

// A whole number >= 1, refused in words (CLI11's PositiveNumber says
// "Value 0 not in range 0.000000 to 1797...").
CLI::Validator at_least_one(const std::string& what) {
  return CLI::Validator(
      [what](std::string& v) -> std::string {
        const auto digits = v.find_first_not_of("0123456789");
        if (v.empty() || digits != std::string::npos || v.size() > 15 || std::stoll(v) < 1)
          return fmt::format("must be a whole number of at least 1 ({}), got '{}'", what, v);
        return "";
      },
      "N>=1");
}

}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run an experiment (or one shard of it) into a results database");
  cmd->add_option("experiment", a->experiment, "Experiment YAML file (experiments/NAME.yaml)")->required();
  cmd->add_option("--db", a->db, "Results database (default results/<experiment>.db; results/<experiment>.shard-K.db for a shard)");
  cmd->add_option("--threads", a->threads, "Compute threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", a->shard,
                  "Run shard K of N (K/N, 0-based); default from SLURM_ARRAY_TASK_ID/COUNT, OMPI_COMM_WORLD_RANK/SIZE "
                  "or JOB_COMPLETION_INDEX/DEIXIS_SHARD_COUNT");
  cmd->add_option("--param", a->params, "Fixed override KEY=VALUE, e.g. robot.joints.head_pan.rate=5 (repeatable)");
  cmd->add_flag("--force", a->force, "Discard the results of a database made by a different experiment definition");
  cmd->add_option("--progress", a->progress, "Progress display")
      ->check(CLI::IsMember({"auto", "bar", "log", "none"}))
      ->capture_default_str();
  cmd->add_option("--summary-json", a->summary_json, "Write run statistics (tasks, episodes, sim_steps, wall_s, steps_per_s, ...) here");
  cmd->add_option("--max-attempts", a->max_attempts,
                  "Runs that may die while running a task before it is recorded as crashed")
      ->check(at_least_one("runs that may die in a task before it is recorded as crashed"))
      ->capture_default_str();
  cmd->add_option("--max-episodes", a->max_episodes,
                  "Bound on the experiment's episodes (tasks x repetitions); default the experiment's max_episodes, "
                  "else 10,000,000")
      ->check(at_least_one("a bound on the experiment's episodes"));
  cmd->add_flag("--dry-run", a->dry_run, "Check and expand the experiment, print its task counts, write nothing");
  auto* cat = cmd->add_option("--catalog", a->catalog_dir, "Catalog folder (primitives.yaml, robots/; default: found, docs/catalog.md)");
  cmd->callback([a, cat, &exit_code] {
    RunArgs r = *a;
    r.catalog_dir = catalog_dir(cat, a->catalog_dir, {a->experiment});
    exit_code = run_experiment(r);
  });
}

}  // namespace deixis::app
