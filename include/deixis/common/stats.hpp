#pragma once
// Score intervals shared by the planner (validation of candidate plans) and
// the reports.
#include <cstdint>

namespace deixis {

struct Interval {
  double lo = 0, hi = 0;  // NaN, NaN when n == 0
};

inline constexpr double kZ95 = 1.959963984540054;  // two-sided 95% normal quantile

// Wilson score interval of k successes in n trials (95% by default).
Interval wilson(std::int64_t k, std::int64_t n, double z = kZ95);

}  // namespace deixis
