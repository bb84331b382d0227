#include "deixis/run/executor.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/angles.hpp"
#include "deixis/format/commands_json.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/spl.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/sim/episode.hpp"
#include "deixis/world/world.hpp"

namespace deixis::run {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr std::size_t kMaxTraceSamples = 3000;  // per stored trace: every k-th control period beyond this

std::vector<store::TracePoint> trace_points(const std::vector<sim::TraceRow>& rows) {
  const std::size_t stride = rows.size() <= kMaxTraceSamples ? 1 : (rows.size() + kMaxTraceSamples - 1) / kMaxTraceSamples;
  std::vector<store::TracePoint> out;
  out.reserve(rows.size() / stride + 1);
  for (std::size_t i = 0; i < rows.size(); i += stride) {
    const auto& r = rows[i];
    out.push_back({r.t, r.x, r.y, rad2deg(r.heading), rad2deg(r.head_pan), rad2deg(r.cam_left), rad2deg(r.cam_right),
                   r.speed, r.command_index});
  }
  return out;
}

int found_runs(const plan::Plan& p) { return p.status == plan::Status::found ? p.validation.runs : 0; }

bool hook_matches(const std::string& hook, const experiment::Task& t, const world::Environment& env) {
  return !hook.empty() && (hook == t.id || hook == env.name);
}

}  // namespace

// Everything one (environment, sweep point) shares. Members reference each
// other (the simulator holds the world and catalog), so a Group never moves.
struct Executor::Group {
  std::mutex mu;
  bool built = false;
  std::string build_error;  // non-empty: building failed, every task of the group is an error
  std::size_t expected = 0, finished = 0;

  std::unique_ptr<world::World> world;
  robot::RobotProfile profile;
  primitives::Catalog catalog;
  std::unique_ptr<sim::Simulator> sim;
  geo::FreeSpace free_space;
  std::unique_ptr<plan::EdgeCache> cache;
  std::unique_ptr<plan::PlanMemo> memo;  // plans per (pair, set), validations per (pair, plan)
  std::unique_ptr<plan::Planner> planner;

  void release() {
    planner.reset();
    memo.reset();
    cache.reset();
    free_space = geo::FreeSpace();
    sim.reset();
    world.reset();
    built = false;
  }
};

Executor::Executor(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                   ExecutorHooks hooks)
    : spec_(spec), points_(points), hooks_(std::move(hooks)) {
  groups_.resize(spec.environments.size() * points.size());
  for (auto& g : groups_) g = std::make_unique<Group>();
  hooks_.delay_ms = std::clamp(hooks_.delay_ms, 0, 60000);
}

Executor::~Executor() = default;

void Executor::expect(const std::vector<experiment::Task>& tasks) {
  for (auto& g : groups_) g->expected = 0, g->finished = 0;
  for (const auto& t : tasks) ++groups_.at(t.env * points_.size() + t.point)->expected;
}

Executor::Group& Executor::group(const experiment::Task& t) {
  Group& g = *groups_.at(t.env * points_.size() + t.point);
  std::lock_guard<std::mutex> lock(g.mu);
  if (g.built || !g.build_error.empty()) return g;
  try {
    const auto& env = spec_.environments.at(t.env);
    g.profile = spec_.robot_profile;
    g.catalog = spec_.catalog;
    experiment::apply_point(points_.at(t.point), g.profile, g.catalog);
    g.world = std::make_unique<world::World>(env);
    g.sim = std::make_unique<sim::Simulator>(*g.world, g.profile, g.catalog);
    g.free_space = plan::build_free_space(env, g.profile.radius);
    g.cache = std::make_unique<plan::EdgeCache>();
    g.memo = std::make_unique<plan::PlanMemo>();
    plan::Bounds bounds = spec_.planner;
    bounds.rollout_max_steps = spec_.episode.max_steps;  // rollouts are judged as the evaluation will be
    bounds.rollout_max_time_s = spec_.episode.max_time_s;
    g.planner = std::make_unique<plan::Planner>(*g.sim, g.free_space, bounds, g.cache.get(), g.memo.get());
    g.built = true;
  } catch (const std::exception& e) {
    g.release();
    g.build_error = fmt::format("setting up environment '{}' failed: {}", spec_.environments.at(t.env).name, e.what());
  }
  return g;
}

store::TaskKey task_key(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                        const experiment::Task& t) {
  const auto& env = spec.environments.at(t.env);
  return {spec.name, env.name, env.file_hash, t.start, t.goal, t.primitive_set, points.at(t.point).json};
}

store::TaskRecord failed_record(const experiment::Spec& spec, const std::vector<experiment::SweepPoint>& points,
                                const experiment::Task& t, store::TaskStatus status, const std::string& message) {
  store::TaskRecord rec;
  rec.task_id = t.id;
  rec.key = task_key(spec, points, t);
  rec.status = status;
  rec.error = message;
  const std::string outcome = status == store::TaskStatus::crashed ? "crashed" : "error";
  rec.plan = store::PlanInfo{};
  rec.plan.status = outcome == "crashed" ? "crashed" : "error";
  rec.plan.detail = message;
  rec.plan.commands = "[]";
  for (int rep = 0; rep < spec.repetitions; ++rep) {
    store::EpisodeRow row;
    row.repetition = rep;
    row.seed = experiment::repetition_seed(t.pair_id, rep);
    row.success = false;
    row.outcome = outcome;
    row.detail = message;
    rec.episodes.push_back(std::move(row));
  }
  return rec;
}

namespace {

// The stored summary of a plan (its wall time is the caller's).
store::PlanInfo plan_info(const plan::Plan& plan, const world::Environment& env) {
  store::PlanInfo pi;
  pi.status = plan::to_string(plan.status);
  pi.detail = plan.detail;
  pi.commands = format::commands_json(plan.commands);
  pi.words = plan.commands.empty() ? "" : plan::plan_in_words(plan.commands, env);
  pi.n_commands = static_cast<int>(plan.commands.size());
  pi.reference_length_m = plan.reference_length_m;
  pi.nominal_path_length_m = plan.nominal_path_length_m;
  pi.expansions = plan.expansions;
  pi.sim_steps = plan.sim_steps;
  pi.cache_hits = plan.cache_hits;
  pi.cache_misses = plan.cache_misses;
  pi.budget = plan.budget;
  pi.best_distance_m = plan.best_distance_m;
  pi.max_commands = plan.max_commands;
  pi.candidates = plan.candidates;
  pi.rollouts = plan.rollouts;
  pi.rollout_steps = plan.rollout_steps;
  pi.validation_runs = found_runs(plan);
  pi.validation_successes = plan.status == plan::Status::found ? plan.validation.successes : 0;
  pi.success_lb = plan.status == plan::Status::found ? plan.validation.lower : -1;
  pi.accepted = plan.status == plan::Status::found && plan.validation.accepted;
  pi.search = plan.search;
  return pi;
}

// A repetition of a pair without a plan: the plan's status is its outcome.
store::EpisodeRow unplanned_row(const experiment::Task& t, const world::Start& start, const plan::Plan& plan, int rep) {
  store::EpisodeRow row;
  row.repetition = rep;
  row.seed = experiment::repetition_seed(t.pair_id, rep);
  row.reference_length_m = plan.reference_length_m;
  row.success = false;
  row.outcome = std::string(plan::to_string(plan.status));
  row.detail = plan.detail;
  row.final_x = start.at.x();
  row.final_y = start.at.y();
  // It never moved: the distance to the goal is the reference's (undefined when unreachable).
  if (std::isfinite(plan.reference_length_m) && plan.reference_length_m >= 0) row.goal_distance_m = plan.reference_length_m;
  return row;
}

// Disc-geodesic distance from where the robot stopped to the goal point, the
// measure reference_length_m uses (Habitat's distance_to_goal). A disc that
// stopped against a wall has no room by a hair: the straight line then.
double goal_distance(const geo::FreeSpace& fs, world::Vec2 at, const world::Goal& goal) {
  const auto path = geo::shortest_path(fs, at, goal.at);
  if (path.reachable) return path.length_m;
  if (path.status == geo::PathStatus::start_blocked) return (goal.at - at).norm();
  return std::numeric_limits<double>::quiet_NaN();
}

// The structured failure of an executed row (after its outcome and final pose are set).
void set_failure(store::EpisodeRow& row, const sim::EpisodeResult& r, const std::vector<sim::Command>& cmds) {
  if (row.success || cmds.empty()) return;
  const int n = static_cast<int>(cmds.size());
  // missed_goal: every command finished; the last one ended outside the goal.
  const int i = r.outcome == sim::Outcome::missed_goal ? n - 1 : std::min(n - 1, r.commands_completed);
  row.failed_command = i;
  row.failed_primitive = cmds[static_cast<std::size_t>(i)].primitive;
  row.failure_x = r.final_state.x;  // an execution stops where it fails
  row.failure_y = r.final_state.y;
}

// Which repetitions keep their trace (experiment::TraceMode), decided in
// repetition order from outcomes alone, so the choice never depends on scheduling.
class TraceChooser {
 public:
  explicit TraceChooser(const experiment::Spec& spec) : spec_(spec) {}
  // Whether repetition `rep` must be simulated with a trace at all.
  bool record(int rep) const {
    switch (spec_.trace_mode) {
      case experiment::TraceMode::first: return rep < spec_.traces;
      case experiment::TraceMode::failures: return !(have_success_ && outcomes_.size() == kFailureOutcomes);
      case experiment::TraceMode::all: return true;
    }
    return false;
  }
  // Whether a recorded repetition with this outcome is kept.
  bool keep(const std::string& outcome, bool success) {
    if (spec_.trace_mode != experiment::TraceMode::failures) return true;
    if (success) return !std::exchange(have_success_, true);
    return outcomes_.insert(outcome).second;
  }

 private:
  static constexpr std::size_t kFailureOutcomes = 5;  // missed_goal, collision, target_lost, stuck, timeout
  const experiment::Spec& spec_;
  bool have_success_ = false;
  std::set<std::string> outcomes_;
};

// One execution of a found plan under noise, seeded by the pair and the
// repetition (not the set); its trace, when kept, goes to rec.
store::EpisodeRow run_repetition(const sim::Simulator& sim, const geo::FreeSpace& fs, const experiment::Spec& spec,
                                 const experiment::Task& t, const world::Start& start, const world::Goal& goal,
                                 const plan::Plan& plan, int rep, TraceChooser& traces, store::TaskRecord& rec) {
  const int n = static_cast<int>(plan.commands.size());
  store::EpisodeRow row;
  row.repetition = rep;
  row.seed = experiment::repetition_seed(t.pair_id, rep);
  row.reference_length_m = plan.reference_length_m;
  sim::Options opt;
  opt.noise = true;
  opt.seed = row.seed;
  opt.trace = traces.record(rep);
  opt.max_steps = spec.episode.max_steps;
  opt.max_time = spec.episode.max_time_s;
  const auto r = sim.run(sim::start_state(start), plan.commands, opt, &goal);
  row.success = r.outcome == sim::Outcome::reached;
  row.outcome = std::string(sim::to_string(r.outcome));
  row.detail = r.detail;
  row.commands_completed = r.commands_completed;
  const bool ran_all = r.outcome == sim::Outcome::reached || r.outcome == sim::Outcome::missed_goal;
  row.commands_issued = ran_all ? n : std::min(n, r.commands_completed + 1);
  row.path_length_m = r.path_length_m;
  row.spl = geo::spl(row.success, plan.reference_length_m, r.path_length_m);
  row.sim_time_s = r.sim_time_s;
  row.min_clearance_m = r.min_clearance_m;
  row.steps = r.steps;
  row.final_x = r.final_state.x;
  row.final_y = r.final_state.y;
  set_failure(row, r, plan.commands);
  row.goal_distance_m = goal_distance(fs, {r.final_state.x, r.final_state.y}, goal);
  if (opt.trace && traces.keep(row.outcome, row.success)) rec.traces.emplace_back(rep, trace_points(r.trace));
  return row;
}

}  // namespace

store::TaskRecord Executor::run(const experiment::Task& t) {
  const auto t0 = Clock::now();
  store::TaskRecord rec;
  try {
    const auto& env = spec_.environments.at(t.env);
    if (hook_matches(hooks_.crash_task, t, env)) {  // test hook: a task that kills the process
      const rlimit no_core{0, 0};
      setrlimit(RLIMIT_CORE, &no_core);
      std::abort();
    }
    if (hooks_.delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(hooks_.delay_ms));
    Group& g = group(t);
    if (!g.build_error.empty()) throw std::runtime_error(g.build_error);
    if (hook_matches(hooks_.throw_task, t, env))
      throw std::runtime_error(fmt::format("test hook: task {} throws on purpose", t.id));

    const world::Start* start = env.find_start(t.start);
    const world::Goal* goal = env.find_goal(t.goal);
    const auto* set = g.catalog.find_set(t.primitive_set);
    if (!start || !goal || !set)
      throw std::logic_error(fmt::format("task {} names an unknown start, goal or set", t.id));

    rec.task_id = t.id;
    rec.key = task_key(spec_, points_, t);

    const auto tp = Clock::now();
    const plan::Plan plan = g.planner->plan(*start, *goal, *set, t.pair_hash);
    auto& pi = rec.plan;
    pi = plan_info(plan, env);
    pi.plan_wall_s = seconds_since(tp);

    TraceChooser traces(spec_);
    for (int rep = 0; rep < spec_.repetitions; ++rep)
      rec.episodes.push_back(plan.status == plan::Status::found
                                 ? run_repetition(*g.sim, g.free_space, spec_, t, *start, *goal, plan, rep, traces, rec)
                                 : unplanned_row(t, *start, plan, rep));
    rec.status = store::TaskStatus::done;
  } catch (const std::exception& e) {
    rec = failed_record(spec_, points_, t, store::TaskStatus::error, e.what());
  } catch (...) {
    rec = failed_record(spec_, points_, t, store::TaskStatus::error, "unknown exception");
  }
  rec.wall_s = seconds_since(t0);

  // Free a group's shared state once its last expected task is done.
  Group& g = *groups_.at(t.env * points_.size() + t.point);
  std::lock_guard<std::mutex> lock(g.mu);
  if (g.expected > 0 && ++g.finished >= g.expected) g.release();
  return rec;
}

}  // namespace deixis::run
