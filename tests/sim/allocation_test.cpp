// No allocation in the control step: the heap is touched only when a command
// starts and ends, never per step. Counted by replacing the global operator
// new in this test binary (counting only while a test asks for it).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sim/scenario.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace deixis::simtest {
namespace {

// Allocations of one noisy command run from the open field's start for `steps` control periods.
long allocations_for(const Scenario& sc, std::uint64_t steps, std::uint64_t* ran) {
  auto s = sim::start_state(sc.world->env().starts.at(0));
  const sim::Command cmd{"approach", {"target"}};
  Rng rng(7);
  g_allocations = 0;
  g_counting = true;
  const auto r = sc.sim->run_command(s, cmd, &rng, nullptr, 0, steps);
  g_counting = false;
  *ran = r.steps;
  return g_allocations.load();
}

TEST(Allocation, NoneInTheControlStep) {
  const Scenario sc("environments/crisman1993_open_field.yaml");
  std::uint64_t ran5 = 0, ran40 = 0;
  const long a5 = allocations_for(sc, 5, &ran5);
  const long a40 = allocations_for(sc, 40, &ran40);
  ASSERT_EQ(ran5, 5u);
  ASSERT_EQ(ran40, 40u);  // still driving: the step budget ended both
  EXPECT_EQ(a40, a5) << "allocations grew with the number of control steps";
  EXPECT_GT(a5, 0) << "the counter saw nothing: is operator new replaced?";
}

}  // namespace
}  // namespace deixis::simtest
