// Planning cost: time per start-goal pair and edge-cache hit rate, on the
// bundled catalog and on generated rooms with 10, 30 and 100 landmarks.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <fmt/format.h>

#include "deixis/common/rng.hpp"
#include "deixis/geometry/free_space.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/plan/planner.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"

namespace {

using namespace deixis;

// A 30 x 30 m hall with a grid of pillars; landmarks on pillar faces and walls.
world::Environment generated_room(int landmarks) {
  world::Environment env;
  env.name = "generated";
  env.boundary = {{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 4 + i * 7, y = 4 + j * 7;
      env.obstacles.push_back({fmt::format("p{}{}", i, j), {{x, y}, {x + 1.5, y}, {x + 1.5, y + 1.5}, {x, y + 1.5}}, true});
    }
  Rng rng(7);
  for (int k = 0; k < landmarks; ++k) {
    world::Landmark l;
    l.id = fmt::format("l{}", k);
    l.label = l.id;
    const auto& pillar = env.obstacles[k % env.obstacles.size()].polygon;
    const int side = static_cast<int>(rng.uniform() * 4);
    const double u = 0.1 + 0.8 * rng.uniform();
    l.at = pillar[side] + u * (pillar[(side + 1) % 4] - pillar[side]);
    env.landmarks.push_back(l);
  }
  for (int k = 0; k < 3; ++k) {
    env.starts.push_back({fmt::format("s{}", k), {2 + 9.0 * k, 2}, 0.7});
    env.goals.push_back({fmt::format("g{}", k), {3.5 + 9.0 * k, 26.5}, 1.0});
  }
  return env;
}

void plan_all_pairs(benchmark::State& state, const world::Environment& env, const std::string& set_name) {
  const auto robot = robot::crisman1993();
  const auto catalog = primitives::default_catalog();
  const world::World w(env);
  const sim::Simulator sim(w, robot, catalog);
  const auto fs = plan::build_free_space(env, robot.radius);
  std::uint64_t hits = 0, misses = 0, pairs = 0, found = 0;
  for (auto _ : state) {
    plan::EdgeCache cache;  // fresh per iteration: the cost of a whole environment
    const plan::Planner planner(sim, fs, plan::Bounds{}, &cache);
    for (const auto& s : env.starts)
      for (const auto& g : env.goals) {
        const auto p = planner.plan(s, g, *catalog.find_set(set_name));
        hits += p.cache_hits;
        misses += p.cache_misses;
        found += p.status == plan::Status::found;
        ++pairs;
      }
  }
  state.counters["pairs"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate,
                                               benchmark::Counter::kIs1000);
  state.counters["s_per_pair"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate |
                                                                                    benchmark::Counter::kInvert);
  state.counters["cache_hit_rate"] = hits + misses ? static_cast<double>(hits) / (hits + misses) : 0.0;
  state.counters["found_fraction"] = pairs ? static_cast<double>(found) / pairs : 0.0;
}

void BM_PlanGenerated(benchmark::State& state) {
  plan_all_pairs(state, generated_room(static_cast<int>(state.range(0))), "paper");
}
BENCHMARK(BM_PlanGenerated)->Arg(10)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PlanCatalog(benchmark::State& state, std::string file) {
  plan_all_pairs(state, load::load_environment(file), "full");
}

int register_catalog() {
  const std::string dir = std::string(DEIXIS_SOURCE_DIR) + "/environments";
  if (!std::filesystem::is_directory(dir)) return 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    benchmark::RegisterBenchmark(("BM_PlanCatalog/" + e.path().stem().string()).c_str(), BM_PlanCatalog,
                                 e.path().string())
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return 0;
}
const int registered = register_catalog();

}  // namespace
