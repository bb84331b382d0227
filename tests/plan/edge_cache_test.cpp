// EdgeCache: each edge simulated once, whichever threads ask for it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "deixis/plan/planner.hpp"

namespace deixis::plan {
namespace {

EdgeCache::Edge edge(double length) { return {sim::Outcome::reached, {}, length, 1.0, 0.5, 10}; }

TEST(EdgeCache, ComputesEachKeyOnceAcrossThreads) {
  EdgeCache cache;
  std::atomic<int> computed{0}, hits{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] {
      for (int k = 0; k < 50; ++k) {
        EdgeCache::Edge e;
        const bool hit = cache.get_or_compute("k" + std::to_string(k), e, [&] {
          ++computed;
          std::this_thread::sleep_for(std::chrono::microseconds(200));  // widen the window for a second asker
          return edge(k);
        });
        hits += hit;
        EXPECT_EQ(e.path_length, k);
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(computed.load(), 50);
  EXPECT_EQ(hits.load(), 8 * 50 - 50);
  EXPECT_EQ(cache.size(), 50u);
}

TEST(EdgeCache, ThrowingComputeLeavesNoEntry) {
  EdgeCache cache;
  EdgeCache::Edge e;
  EXPECT_THROW(cache.get_or_compute("x", e, []() -> EdgeCache::Edge { throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_FALSE(cache.get_or_compute("x", e, [] { return edge(2); }));
  EXPECT_TRUE(cache.get_or_compute("x", e, [] { return edge(3); }));
  EXPECT_EQ(e.path_length, 2);
}

}  // namespace
}  // namespace deixis::plan
