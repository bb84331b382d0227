// The wall index against the alternative it was chosen over: CGAL's AABB
// tree (3D in CGAL 5.5, so walls are embedded at z = 0), on the generated
// field of constant density at 100 and 10,000 walls. Two queries the
// simulator makes every step: a sight line (any wall crossing an 8 m
// segment) and the nearest wall to a point. Only timing is compared here;
// the index's sight-line rules (grazing, corners) are tested in
// tests/geometry/wall_index_test.cpp. This is the one CGAL translation unit
// outside src/geometry, kept to benchmarks.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include "deixis/common/rng.hpp"
#include "deixis/perf/bench.hpp"
#include "deixis/world/world.hpp"

namespace {

using namespace deixis;
using K = CGAL::Simple_cartesian<double>;
using Seg3 = K::Segment_3;
using Segments = std::vector<Seg3>;
using Primitive = CGAL::AABB_segment_primitive<K, Segments::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct Field {
  std::unique_ptr<world::World> world;
  Segments segs;
  std::unique_ptr<Tree> tree;
  std::vector<std::array<double, 4>> lines;  // sight lines from free points, 8 m
};

const Field& field(int walls) {
  static std::map<int, std::unique_ptr<Field>> cache;
  auto& f = cache[walls];
  if (f) return *f;
  f = std::make_unique<Field>();
  f->world = std::make_unique<world::World>(perf::generated_field(walls));
  for (const auto& w : f->world->walls().walls()) f->segs.push_back({{w.ax, w.ay, 0}, {w.bx, w.by, 0}});
  f->tree = std::make_unique<Tree>(f->segs.begin(), f->segs.end());
  f->tree->accelerate_distance_queries();
  Rng rng(5);
  const auto b = f->world->walls().bounds();
  while (f->lines.size() < 1024) {
    const double x = b.xmin + rng.uniform() * (b.xmax - b.xmin), y = b.ymin + rng.uniform() * (b.ymax - b.ymin);
    if (!f->world->in_free_space({x, y}, 0.3)) continue;
    const double a = rng.uniform() * 6.283185307179586;
    f->lines.push_back({x, y, x + 8 * std::cos(a), y + 8 * std::sin(a)});
  }
  return *f;
}

void BM_SightGrid(benchmark::State& state) {
  const auto& f = field(static_cast<int>(state.range(0)));
  size_t i = 0, clear = 0;
  for (auto _ : state) {
    const auto& l = f.lines[i++ % f.lines.size()];
    clear += f.world->walls().segment_clear(l[0], l[1], l[2], l[3]);
  }
  benchmark::DoNotOptimize(clear);
}
void BM_SightAabbTree(benchmark::State& state) {
  const auto& f = field(static_cast<int>(state.range(0)));
  size_t i = 0, clear = 0;
  for (auto _ : state) {
    const auto& l = f.lines[i++ % f.lines.size()];
    clear += !f.tree->do_intersect(Seg3({l[0], l[1], 0}, {l[2], l[3], 0}));
  }
  benchmark::DoNotOptimize(clear);
}
void BM_NearestGrid(benchmark::State& state) {
  const auto& f = field(static_cast<int>(state.range(0)));
  size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const auto& l = f.lines[i++ % f.lines.size()];
    sum += f.world->walls().nearest_distance(l[0], l[1]);
  }
  benchmark::DoNotOptimize(sum);
}
void BM_NearestAabbTree(benchmark::State& state) {
  const auto& f = field(static_cast<int>(state.range(0)));
  size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const auto& l = f.lines[i++ % f.lines.size()];
    sum += std::sqrt(f.tree->squared_distance(K::Point_3(l[0], l[1], 0)));
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_SightGrid)->Arg(100)->Arg(10000);
BENCHMARK(BM_SightAabbTree)->Arg(100)->Arg(10000);
BENCHMARK(BM_NearestGrid)->Arg(100)->Arg(10000);
BENCHMARK(BM_NearestAabbTree)->Arg(100)->Arg(10000);

}  // namespace
