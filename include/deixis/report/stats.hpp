#pragma once
// Small, exact statistics for the reports: the exact McNemar test for paired
// outcomes (flips between two result sets) and intervals built on the Wilson
// score interval of common/stats.hpp (the one the planner uses too).
#include <cstdint>
#include <utility>
#include <vector>

#include "deixis/common/stats.hpp"

namespace deixis::report {

using deixis::Interval;
using deixis::wilson;

// Exact binomial tail: P(X >= k) for X ~ Binomial(n, 1/2).
double binomial_half_upper_tail(std::int64_t k, std::int64_t n);

// Exact McNemar test on discordant pairs: `lost` = success -> failure,
// `gained` = failure -> success.
struct McNemar {
  std::int64_t lost = 0, gained = 0;
  double p_two_sided = 1;  // H0: flips are symmetric
  double p_drop = 1;       // one-sided: P(at least `lost` of the flips go that way | H0)
};
McNemar mcnemar_exact(std::int64_t lost, std::int64_t gained);

// 95% interval of the paired difference of proportions current - base
// (= (gained - lost) / n) by Newcombe's hybrid score method (Newcombe 1998,
// method 10): Wilson intervals of both sides combined with the phi correlation
// of the 2x2 table. Unlike the Wald interval it does not collapse to a point
// when every flip goes one way. Without flips phi is taken as 0. `base_successes`
// counts successes in BASE.
Interval paired_difference(std::int64_t lost, std::int64_t gained, std::int64_t base_successes, std::int64_t n,
                           double z = kZ95);

// 95% interval of a pooled rate sum(k_i) / sum(n_i) whose runs come in
// clusters (the runs of one plan are not independent of each other): a
// percentile bootstrap over clusters, `resamples` draws from a fixed seed, so
// the same clusters always give the same interval. Clusters are (k_i, n_i);
// those with n_i = 0 are left out. No cluster: NaN, NaN. One cluster: its
// Wilson interval (there is no between-cluster spread to resample).
Interval cluster_bootstrap(const std::vector<std::pair<std::int64_t, std::int64_t>>& clusters, int resamples = 2000,
                           std::uint64_t seed = 0x6465697869730001ULL);

}  // namespace deixis::report
