#include "deixis/perf/bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <utility>

#include <unistd.h>

#include <fmt/format.h>

#include "deixis/common/rng.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/common/version.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/run/executor.hpp"
#include "deixis/run/runner.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/sensors/camera.hpp"
#include "deixis/sensors/sonar.hpp"
#include "deixis/sim/episode.hpp"

namespace deixis::perf {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0;
  in >> a;
  return a;
}

// Times `body(n)` (which does n units of work and returns how many it did)
// until min_seconds pass; returns ns per unit. Repeated, the median.
template <class F>
double time_per_unit(const BenchOptions& opt, F&& body) {
  std::vector<double> samples;
  for (int r = 0; r < opt.repetitions; ++r) {
    double units = 0;
    const auto t0 = Clock::now();
    double el = 0;
    do {
      units += body();
      el = std::chrono::duration<double>(Clock::now() - t0).count();
    } while (el < opt.min_seconds);
    samples.push_back(el * 1e9 / std::max(1.0, units));
  }
  return median(samples);
}

// Episodes of single approach commands across a field: total steps simulated.
struct StepWorkload {
  const sim::Simulator& sim;
  std::vector<std::pair<sim::RobotState, sim::Command>> runs;
  bool noise = true;  // false: the planner's noise-free edges
  double operator()() const {
    std::uint64_t steps = 0;
    for (const auto& [s0, c] : runs) {
      sim::RobotState s = s0;
      Rng rng(11);
      steps += sim.run_command(s, c, noise ? &rng : nullptr, nullptr, 0, 600).steps;
    }
    return static_cast<double>(steps);
  }
};

std::vector<std::pair<sim::RobotState, sim::Command>> approach_runs(const sim::Simulator& sim, int max_runs) {
  std::vector<std::pair<sim::RobotState, sim::Command>> runs;
  const auto& env = sim.world().env();
  for (const auto& st : env.starts) {
    const auto s0 = sim::start_state(st);
    for (const auto& l : env.landmarks) {
      if (static_cast<int>(runs.size()) >= max_runs) return runs;
      if (!sensors::landmark_in_sight(sim.world(), l, l.at, {s0.x, s0.y}, sim.profile().tracking_range)) continue;
      runs.push_back({s0, {"approach", {l.id}}});
    }
  }
  return runs;
}

}  // namespace

world::Environment generated_field(int walls, unsigned seed) {
  // 0.6 m boxes on a jittered grid, one box per 16 m^2: the same local density at any size.
  const int boxes = std::max(1, walls / 4);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(boxes))));
  const double pitch = 4.0, size = side * pitch + 4.0;
  world::Environment env;
  env.name = fmt::format("field_{}", walls);
  env.boundary = {{0, 0}, {size, 0}, {size, size}, {0, size}};
  Rng rng(seed);
  int made = 0;
  for (int i = 0; i < side && made < boxes - 1; ++i)  // the boundary is one box's worth of walls
    for (int j = 0; j < side && made < boxes - 1; ++j, ++made) {
      const double x = 2.0 + i * pitch + 0.5 + 2.4 * rng.uniform(), y = 2.0 + j * pitch + 0.5 + 2.4 * rng.uniform();
      env.obstacles.push_back({fmt::format("b{}", made), {{x, y}, {x + 0.6, y}, {x + 0.6, y + 0.6}, {x, y + 0.6}}, true});
      if (made % 3 == 0) env.landmarks.push_back({fmt::format("l{}", made), "", {x, y + 0.3}, std::nullopt, {}});
    }
  // Starts in the corridors between boxes, near the middle of the field.
  for (int k = 0; k < 4; ++k) {
    const double c = size / 2 + (k - 1.5) * pitch;
    env.starts.push_back({fmt::format("s{}", k), {c + 0.1, 2.0 + pitch * std::floor(side / 2.0)}, 0.3 * k});
  }
  env.goals.push_back({"g", {size / 2, size / 2}, 1.0});
  return env;
}

// Long (about 140 lines): the benchmark's fixed sequence of measurements,
// each a commented block whose numbers land in one BenchResult.
BenchResult run_bench(const BenchOptions& opt) {
  BenchResult out;
  auto log = [&](const std::string& s) {
    if (opt.log) opt.log(s);
  };
  const double load0 = load_average();
  const double cpu0 = cpu_seconds();
  const auto wall0 = Clock::now();
  const auto robot = load::load_robot(load::robot_path("crisman1993", opt.catalog_dir));
  const auto catalog = load::load_primitive_catalog(opt.catalog_dir + "/primitives.yaml");

  for (int walls : {100, 10000}) {
    const auto env = generated_field(walls);
    const world::World w(env);
    // The brute-force reference: one grid cell (every sight line and collision
    // query scans every wall) and every wall against every sonar cone.
    const world::World naive(env, 1e9);
    const sim::Simulator sim(w, robot, catalog);
    const sim::Simulator sim_naive(naive, robot, catalog, sim::Sensing::brute_force);
    log(fmt::format("field with {} walls: {} obstacles, grid {}x{} cells of {:.2f} m", env.wall_count(),
                    env.obstacles.size(), w.walls().cells_x(), w.walls().cells_y(), w.walls().cell_size()));
    const auto runs = approach_runs(sim, 12);
    out.values[fmt::format("step_ns_{}", walls)] = time_per_unit(opt, StepWorkload{sim, runs});
    if (walls == 10000)
      out.values["naive_step_ns_10000"] = time_per_unit(opt, StepWorkload{sim_naive, approach_runs(sim_naive, 2)});

    // Sonar scans and sight lines from random free poses.
    Rng rng(5);
    std::vector<std::array<double, 3>> poses;
    const geo::Box b = geo::bounding_box(env.boundary);
    while (poses.size() < 512) {
      const world::Vec2 p(b.xmin + rng.uniform() * b.width(), b.ymin + rng.uniform() * b.height());
      if (w.in_free_space(p, robot.radius)) poses.push_back({p.x(), p.y(), rng.uniform() * 6.283});
    }
    const sensors::SonarRing ring(robot.sonar);
    sensors::SonarScan scan;
    double sink = 0;
    out.values[fmt::format("sonar_ns_{}", walls)] = time_per_unit(opt, [&] {
      for (const auto& p : poses) {
        ring.scan(w.walls(), p[0], p[1], p[2], scan);
        sink += scan.range[0];
      }
      return static_cast<double>(poses.size());
    });
    out.values[fmt::format("los_ns_{}", walls)] = time_per_unit(opt, [&] {
      for (size_t i = 0; i < poses.size(); ++i) {
        const auto& p = poses[i];
        // A sight line of typical tracking length, 8 m, in the pose's direction.
        sink += w.line_of_sight({p[0], p[1]}, {p[0] + 8 * std::cos(p[2]), p[1] + 8 * std::sin(p[2])});
      }
      return static_cast<double>(poses.size());
    });
    if (sink == 12345.678) log("");  // keep the work observable
  }
  const double s100 = out.values["step_ns_100"], s10k = out.values["step_ns_10000"];
  out.values["growth_10000_over_100"] = s100 > 0 ? s10k / s100 : 0;
  out.values["naive_over_indexed_10000"] = s10k > 0 ? out.values["naive_step_ns_10000"] / s10k : 0;
  out.values["steps_per_s_100"] = s100 > 0 ? 1e9 / s100 : 0;

  // The bundled catalog: approach runs from every start.
  {
    double steps = 0, secs = 0;
    std::error_code ec;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(opt.environments_glob_dir, ec))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const auto env = load::load_environment(f);
      const world::World w(env);
      const sim::Simulator sim(w, robot, catalog);
      const StepWorkload wl{sim, approach_runs(sim, 16)};
      const auto t0 = Clock::now();
      steps += wl();
      secs += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    out.values["steps_per_s_catalog"] = secs > 0 ? steps / secs : 0;
  }

  // A step in a real room (office_suite from the bundled file: ~38 walls in sonar range).
  if (const auto office = opt.environments_glob_dir + "/office_suite.yaml"; std::filesystem::exists(office)) {
    const auto env = load::load_environment(office);
    const world::World w(env);
    const sim::Simulator sim(w, robot, catalog);
    out.values["step_ns_office"] = time_per_unit(opt, StepWorkload{sim, approach_runs(sim, 16)});
    // The same runs without noise, as the planner simulates its edges (the sonar read only as far as the mediator needs).
    out.values["step_ns_office_nominal"] = time_per_unit(opt, StepWorkload{sim, approach_runs(sim, 16), false});
  }

  // Planning against execution on a fixed catalog sweep, one thread, caches
  // as in a sweep: control steps simulated per task by the planner (search
  // edges, cached ones included, and validation rollouts) and by executing
  // the chosen plan `repetitions` times.
  if (opt.planning && std::filesystem::exists(opt.planning_experiment)) {
    const auto spec = load::load_experiment(opt.planning_experiment);
    const auto points = experiment::sweep_points(spec);
    const auto tasks = experiment::expand(spec, points);
    log(fmt::format("planning cost: {} tasks of {}", tasks.size(), opt.planning_experiment));
    run::Executor ex(spec, points);
    ex.expect(tasks);
    double plan_steps = 0, exec_steps = 0, plan_wall = 0, misses = 0;
    const std::uint64_t simulated0 = plan::simulated_steps();
    for (const auto& t : tasks) {
      const auto rec = ex.run(t);
      plan_steps += static_cast<double>(rec.plan.sim_steps);
      misses += static_cast<double>(rec.plan.cache_misses);
      plan_wall += rec.plan.plan_wall_s;
      for (const auto& e : rec.episodes) exec_steps += static_cast<double>(e.steps);
    }
    const double simulated = static_cast<double>(plan::simulated_steps() - simulated0);
    const double n = static_cast<double>(std::max<std::size_t>(tasks.size(), 1));
    // The work: steps the planner simulated (edge-cache misses, validation
    // runs). The budget's accounting (cached edges counted too) apart.
    out.values["plan_steps_per_task_catalog"] = simulated / n;
    out.values["plan_steps_counted_per_task_catalog"] = plan_steps / n;
    out.values["exec_steps_per_task_catalog"] = exec_steps / n;
    out.values["plan_over_exec_steps_catalog"] = exec_steps > 0 ? simulated / exec_steps : 0;
    out.values["plan_wall_s_catalog"] = plan_wall;
    out.values["plan_edges_simulated_per_task_catalog"] = misses / n;
  }

  // The runner's parallel efficiency T1 / (2 T2) on a fixed sweep, into throw-away databases.
  if (opt.parallel && std::thread::hardware_concurrency() >= 2 && std::filesystem::exists(opt.parallel_experiment)) {
    const auto spec = load::load_experiment(opt.parallel_experiment);
    const auto points = experiment::sweep_points(spec);
    const auto tasks = experiment::expand(spec, points);
    // One run at `threads` into a throw-away database: wall and process CPU seconds.
    auto timed = [&](int threads) {
      const double cpu_start = cpu_seconds();
      const auto dir = std::filesystem::temp_directory_path() / fmt::format("deixis-bench-{}-{}", ::getpid(), threads);
      std::filesystem::create_directories(dir);
      store::ExperimentMeta meta;
      meta.name = spec.name;
      meta.config_json = experiment::config_json(spec);
      meta.code_version = code_version();
      meta.host = host_name();
      double wall;
      {
        auto db = store::ResultStore::open((dir / "bench.db").string(), meta, true);
        run::Executor ex(spec, points);
        ex.expect(tasks);
        run::RunOptions ro;
        ro.threads = threads;
        wall = run::run_tasks(spec, points, tasks, tasks.size(), ex, db, ro).wall_s;
      }
      std::filesystem::remove_all(dir);
      return std::pair<double, double>{wall, cpu_seconds() - cpu_start};
    };
    log(fmt::format("parallel efficiency: {} tasks of {}", tasks.size(), opt.parallel_experiment));
    // Alternate one and two threads, so a machine that speeds up or slows
    // down during the measurement biases neither.
    std::vector<double> w1, w2, c1, c2;
    for (int r = 0; r < std::max(1, opt.repetitions / 2); ++r) {
      const auto [wall1, cpu1] = timed(1);
      const auto [wall2, cpu2] = timed(2);
      w1.push_back(wall1), c1.push_back(cpu1);
      w2.push_back(wall2), c2.push_back(cpu2);
    }
    const double t1 = median(w1), t2 = median(w2);
    out.values["parallel_t1_s"] = t1;
    out.values["parallel_t2_s"] = t2;
    out.values["parallel_efficiency_2"] = t2 > 0 ? t1 / (2 * t2) : 0;
    // The share of the two cores kept busy at two threads: idle time (threads
    // waiting) shows here whatever the machine's speed did between runs.
    out.values["parallel_cpu_t1_s"] = median(c1);
    out.values["parallel_cpu_t2_s"] = median(c2);
    out.values["parallel_busy_2"] = t2 > 0 ? median(c2) / (2 * t2) : 0;
  }

  // Was anything else running? Compare our CPU time to the wall time, and the load average.
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const double cpu = cpu_seconds() - cpu0;
  const double load1 = load_average();
  out.values["wall_s"] = wall;
  if (std::max(load0, load1) > 1.5 || cpu < 0.85 * wall)
    out.notes.push_back(fmt::format("another process loads the machine (load average {:.1f} -> {:.1f}; this process "
                                    "got {:.0f}% of one core): figures are pessimistic",
                                    load0, load1, 100 * cpu / std::max(wall, 1e-9)));
  return out;
}

}  // namespace deixis::perf
