// The simulation's hot path: one full control step (2 camera images with
// sight tests, a 24-sonar scan, tracker, primitive, mediator, 10 joint
// sub-steps, swept-disc collision), a whole episode per step, and the two
// sensor queries alone, on the living room (~150 walls) and the warehouse
// hall (~2,000 walls). States are taken along a real episode of each.
//
// A step is timed through Simulator::run_command with a budget of one step
// from a recorded state, so it includes the command's small setup (landmark
// lookup, tracker cue): an upper bound on the step itself.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "deixis/common/rng.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/perf/bench.hpp"
#include "deixis/sensors/camera.hpp"
#include "deixis/sensors/sonar.hpp"
#include "deixis/sim/episode.hpp"

namespace {

using namespace deixis;

struct Route {
  const char* env;
  const char* start;
  const char* landmark;
};
const Route kLivingRoom{"living_room", "door", "tv_screen"};
const Route kHall{"warehouse_hall", "office_door", "dock_1_sign"};

struct Setup {
  std::unique_ptr<world::World> world;
  robot::RobotProfile robot;
  primitives::Catalog catalog;
  std::unique_ptr<sim::Simulator> sim;
  sim::Command cmd;
  sim::RobotState start;
  std::vector<sim::RobotState> states;  // along the nominal episode
  std::vector<sim::RobotState> spread;  // poses with room for the robot, uniform over the floor
  std::uint64_t episode_steps = 0;
};

const Setup& setup(const Route& r) {
  static std::map<std::string, std::unique_ptr<Setup>> cache;
  auto& s = cache[r.env];
  if (s) return *s;
  s = std::make_unique<Setup>();
  const std::string root = DEIXIS_SOURCE_DIR;
  s->world = std::make_unique<world::World>(load::load_environment(root + "/environments/" + r.env + ".yaml"));
  s->robot = load::load_robot(root + "/catalog/robots/crisman1993.yaml");
  s->catalog = load::load_primitive_catalog(root + "/catalog/primitives.yaml");
  s->sim = std::make_unique<sim::Simulator>(*s->world, s->robot, s->catalog);
  s->cmd = {"approach", {r.landmark}};
  s->start = sim::start_state(*s->world->env().find_start(r.start));
  sim::Options o;
  o.noise = false;
  o.trace = true;
  const auto res = s->sim->run(s->start, {s->cmd}, o, nullptr);
  s->episode_steps = res.steps;
  for (const auto& row : res.trace) {
    sim::RobotState st;
    st.x = row.x;
    st.y = row.y;
    st.heading = row.heading;
    st.speed = row.speed;
    st.head.angle = row.head_pan;
    st.cam_left.angle = row.cam_left;
    st.cam_right.angle = row.cam_right;
    st.time = row.t;
    s->states.push_back(st);
  }
  Rng rng(2);
  const auto box = s->world->walls().bounds();
  while (s->spread.size() < 1024) {
    sim::RobotState st;
    st.x = box.xmin + rng.uniform() * (box.xmax - box.xmin);
    st.y = box.ymin + rng.uniform() * (box.ymax - box.ymin);
    st.heading = rng.uniform() * 6.283185307179586;
    if (s->world->in_free_space({st.x, st.y}, s->robot.radius)) s->spread.push_back(st);
  }
  return *s;
}

void BM_ControlStep(benchmark::State& state, Route route) {
  const auto& s = setup(route);
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) {
    sim::RobotState st = s.states[i++ % s.states.size()];
    const auto r = s.sim->run_command(st, s.cmd, &rng, nullptr, 0, 1);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(st);
  }
  state.counters["walls"] = static_cast<double>(s.world->walls().walls().size());
}
BENCHMARK_CAPTURE(BM_ControlStep, living_room, kLivingRoom);
BENCHMARK_CAPTURE(BM_ControlStep, warehouse_hall, kHall);

// A whole noisy episode; "per_step" is its time divided by its control steps.
void BM_Episode(benchmark::State& state, Route route) {
  const auto& s = setup(route);
  sim::Options o;
  o.noise = true;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    o.seed = steps + 1;
    const auto r = s.sim->run(s.start, {s.cmd}, o, nullptr);
    steps += r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps"] = static_cast<double>(s.episode_steps);
}
BENCHMARK_CAPTURE(BM_Episode, living_room, kLivingRoom)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Episode, warehouse_hall, kHall)->Unit(benchmark::kMicrosecond);

// poses: 0 = along the episode, 1 = spread over the floor (the hall's racks and aisles).
void BM_SonarScan(benchmark::State& state, Route route, robot::SonarModel model, int poses) {
  const auto& s = setup(route);
  const auto& at = poses ? s.spread : s.states;
  robot::Sonar cfg = s.robot.sonar;
  cfg.model = model;
  const sensors::SonarRing ring(cfg);
  sensors::SonarScan scan;
  size_t i = 0;
  for (auto _ : state) {
    const auto& st = at[i++ % at.size()];
    ring.scan(s.world->walls(), st.x, st.y, st.heading, scan);
    benchmark::DoNotOptimize(scan);
  }
}
BENCHMARK_CAPTURE(BM_SonarScan, living_room_exact, kLivingRoom, robot::SonarModel::exact, 0);
BENCHMARK_CAPTURE(BM_SonarScan, living_room_corners, kLivingRoom, robot::SonarModel::corners, 0);
BENCHMARK_CAPTURE(BM_SonarScan, warehouse_hall_exact, kHall, robot::SonarModel::exact, 0);
BENCHMARK_CAPTURE(BM_SonarScan, warehouse_hall_corners, kHall, robot::SonarModel::corners, 0);
BENCHMARK_CAPTURE(BM_SonarScan, warehouse_hall_spread_exact, kHall, robot::SonarModel::exact, 1);
BENCHMARK_CAPTURE(BM_SonarScan, warehouse_hall_spread_corners, kHall, robot::SonarModel::corners, 1);

// A camera's sight test of a landmark (range, facing, line of sight) from
// states of the episode to every landmark of the environment within tracking range.
void BM_LandmarkInSight(benchmark::State& state, Route route) {
  const auto& s = setup(route);
  struct Query {
    const world::Landmark* l;
    world::Vec2 from;
  };
  std::vector<Query> q;
  for (const auto& st : s.states)
    for (const auto& l : s.world->env().landmarks)
      if ((l.at - world::Vec2(st.x, st.y)).norm() < s.robot.tracking_range) q.push_back({&l, {st.x, st.y}});
  if (q.empty()) return state.SkipWithError("no landmark in range");
  size_t i = 0, seen = 0;
  for (auto _ : state) {
    const auto& x = q[i++ % q.size()];
    seen += sensors::landmark_in_sight(*s.world, *x.l, x.l->at, x.from, s.robot.tracking_range);
  }
  benchmark::DoNotOptimize(seen);
  state.counters["queries"] = static_cast<double>(q.size());
}
BENCHMARK_CAPTURE(BM_LandmarkInSight, living_room, kLivingRoom);
BENCHMARK_CAPTURE(BM_LandmarkInSight, warehouse_hall, kHall);

// Raw line of sight over 1 to 15 m segments from the episode's states (0) or
// from poses spread over the floor (1).
void BM_LineOfSight(benchmark::State& state, Route route, int poses) {
  const auto& s = setup(route);
  const auto& at = poses ? s.spread : s.states;
  Rng rng(3);
  std::vector<std::pair<world::Vec2, world::Vec2>> seg;
  for (size_t k = 0; k < 4096; ++k) {
    const auto& st = at[k % at.size()];
    const double a = rng.uniform() * 6.283185307179586, d = 1 + 14 * rng.uniform();
    seg.push_back({{st.x, st.y}, {st.x + d * std::cos(a), st.y + d * std::sin(a)}});
  }
  size_t i = 0, clear = 0;
  for (auto _ : state) {
    const auto& [a, b] = seg[i++ % seg.size()];
    clear += s.world->line_of_sight(a, b);
  }
  benchmark::DoNotOptimize(clear);
}
BENCHMARK_CAPTURE(BM_LineOfSight, living_room, kLivingRoom, 0);
BENCHMARK_CAPTURE(BM_LineOfSight, warehouse_hall, kHall, 0);
BENCHMARK_CAPTURE(BM_LineOfSight, warehouse_hall_spread, kHall, 1);

// One control step from poses spread over the hall (the target often out of
// sight there: the tracker's search path).
void BM_ControlStepSpread(benchmark::State& state, Route route) {
  const auto& s = setup(route);
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) {
    sim::RobotState st = s.spread[i++ % s.spread.size()];
    const auto r = s.sim->run_command(st, s.cmd, &rng, nullptr, 0, 1);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK_CAPTURE(BM_ControlStepSpread, warehouse_hall, kHall);

// The `deixis bench` workload: approach runs across the generated field of
// constant wall density (perf::generated_field), 100 or 10,000 walls; the
// brute-force variant reads every wall for every query and cone.
void BM_FieldStep(benchmark::State& state, int walls, sim::Sensing sensing) {
  static std::map<std::pair<int, int>, std::unique_ptr<world::World>> worlds;
  const std::string root = DEIXIS_SOURCE_DIR;
  static const auto robot = load::load_robot(root + "/catalog/robots/crisman1993.yaml");
  static const auto catalog = load::load_primitive_catalog(root + "/catalog/primitives.yaml");
  auto& w = worlds[{walls, static_cast<int>(sensing)}];
  if (!w) w = std::make_unique<world::World>(perf::generated_field(walls), sensing == sim::Sensing::indexed ? 0.0 : 1e9);
  const sim::Simulator sim(*w, robot, catalog, sensing);
  const auto s0 = sim::start_state(w->env().starts[0]);
  std::vector<sim::Command> cmds;
  for (const auto& l : w->env().landmarks)
    if (cmds.size() < 4 && sensors::landmark_in_sight(*w, l, l.at, {s0.x, s0.y}, robot.tracking_range))
      cmds.push_back({"approach", {l.id}});
  if (cmds.empty()) return state.SkipWithError("no landmark in sight");
  std::uint64_t steps = 0;
  size_t i = 0;
  for (auto _ : state) {
    sim::RobotState st = s0;
    Rng rng(++i);
    steps += sim.run_command(st, cmds[i % cmds.size()], &rng, nullptr, 0, 600).steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_FieldStep, 100, 100, sim::Sensing::indexed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FieldStep, 10000, 10000, sim::Sensing::indexed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FieldStep, 10000_brute_force, 10000, sim::Sensing::brute_force)->Unit(benchmark::kMillisecond);

}  // namespace
