// Reference path: build time of the tangent graph and query time, on generated
// fields of constant obstacle density with ~100 and ~2,000 wall segments
// (one box per 5 m^2), and a sparse 2,000-segment field (one per 25 m^2) where
// far more corners see each other.
// Args: segments, m^2 of floor per box.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "deixis/geometry/free_space.hpp"
#include "deixis/geometry/polygon.hpp"

namespace {

using deixis::geo::Box;
using deixis::geo::FreeSpace;
using deixis::geo::Ring;
using deixis::geo::Vec2;

constexpr double kRadius = 0.3;  // m, about the paper's robot

struct Rng {  // splitmix64, uniform doubles from the raw bits
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

struct Field {
  Ring boundary;
  std::vector<Ring> obstacles;
  std::vector<Vec2> ends;  // disc centres with room
  FreeSpace fs;
  int segments = 0;
};

// A square room with (segments - 4) / 4 rotated boxes, one per `area` m^2.
Field make_field(int segments, double area) {
  Field f;
  const int boxes = (segments - 4) / 4;
  const double side = std::sqrt(area * boxes);
  f.boundary = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  Rng rng{0x5eedULL + static_cast<std::uint64_t>(segments)};
  std::vector<Box> placed;
  while (static_cast<int>(f.obstacles.size()) < boxes) {
    const Vec2 c(rng.uniform(1, side - 1), rng.uniform(1, side - 1));
    const double a = rng.uniform(0.15, 0.7), b = rng.uniform(0.15, 0.7), th = rng.uniform(0, std::numbers::pi);
    Ring r;
    for (Vec2 q : {Vec2(-a, -b), Vec2(a, -b), Vec2(a, b), Vec2(-a, b)})
      r.push_back(c + Vec2(q.x() * std::cos(th) - q.y() * std::sin(th), q.x() * std::sin(th) + q.y() * std::cos(th)));
    const Box bb = deixis::geo::bounding_box(r);
    bool ok = true;
    for (const auto& o : placed)
      ok = ok && (bb.xmin > o.xmax + 0.1 || o.xmin > bb.xmax + 0.1 || bb.ymin > o.ymax + 0.1 || o.ymin > bb.ymax + 0.1);
    if (!ok) continue;
    placed.push_back(bb);
    f.obstacles.push_back(std::move(r));
  }
  f.segments = 4 + 4 * boxes;
  f.fs = deixis::geo::build_free_space(f.boundary, f.obstacles, kRadius);
  while (f.ends.size() < 64) {
    const Vec2 p(rng.uniform(0, side), rng.uniform(0, side));
    if (f.fs.has_room(p)) f.ends.push_back(p);
  }
  return f;
}

const Field& field(const benchmark::State& st) {
  static const Field f100 = make_field(100, 5);
  static const Field f2000 = make_field(2000, 5);
  static const Field sparse = make_field(2000, 25);
  if (st.range(0) <= 100) return f100;
  return st.range(1) > 5 ? sparse : f2000;
}

void counters(benchmark::State& st, const Field& f) {
  st.counters["segments"] = f.segments;
  st.counters["corners"] = static_cast<double>(f.fs.corner_count());
  st.counters["bitangents"] = static_cast<double>(f.fs.edge_count());
  st.counters["nodes"] = static_cast<double>(f.fs.node_count());
}

void BM_Build(benchmark::State& st) {
  const Field& f = field(st);
  for (auto _ : st) {
    FreeSpace fs = deixis::geo::build_free_space(f.boundary, f.obstacles, kRadius);
    benchmark::DoNotOptimize(fs);
  }
  counters(st, f);
}
BENCHMARK(BM_Build)->Args({100, 5})->Args({2000, 5})->Args({2000, 25})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// One start-goal pair per call (A*), cycling through 32 pairs.
void BM_Query(benchmark::State& st) {
  const Field& f = field(st);
  size_t i = 0, reached = 0, n = 0;
  for (auto _ : st) {
    const auto p = deixis::geo::shortest_path(f.fs, f.ends[i % 32], f.ends[32 + i % 32]);
    reached += p.reachable;
    ++n;
    ++i;
    benchmark::DoNotOptimize(p);
  }
  counters(st, f);
  st.counters["reachable"] = static_cast<double>(reached) / static_cast<double>(n);
}
BENCHMARK(BM_Query)->Args({100, 5})->Args({2000, 5})->Args({2000, 25})->Unit(benchmark::kMicrosecond);

// One start to 32 goals in one call (the planner's pattern); time per call,
// and per pair as a counter.
void BM_QueryOneToMany(benchmark::State& st) {
  const Field& f = field(st);
  const std::vector<Vec2> goals(f.ends.begin() + 32, f.ends.end());
  size_t i = 0;
  for (auto _ : st) {
    auto ps = deixis::geo::shortest_paths(f.fs, f.ends[i++ % 32], goals);
    benchmark::DoNotOptimize(ps);
  }
  counters(st, f);
  st.counters["per_pair"] =
      benchmark::Counter(static_cast<double>(st.iterations() * goals.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_QueryOneToMany)->Args({100, 5})->Args({2000, 5})->Args({2000, 25})->Unit(benchmark::kMillisecond);

// Every start to every goal of a 16 x 16 table in one call (path_matrix).
void BM_PathMatrix(benchmark::State& st) {
  const Field& f = field(st);
  const std::vector<Vec2> starts(f.ends.begin(), f.ends.begin() + 16), goals(f.ends.begin() + 32, f.ends.begin() + 48);
  for (auto _ : st) {
    auto m = deixis::geo::path_matrix(f.fs, starts, goals);
    benchmark::DoNotOptimize(m);
  }
  counters(st, f);
  st.counters["per_pair"] =
      benchmark::Counter(static_cast<double>(st.iterations() * starts.size() * goals.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PathMatrix)->Args({100, 5})->Args({2000, 5})->Args({2000, 25})->Unit(benchmark::kMillisecond);

}  // namespace
