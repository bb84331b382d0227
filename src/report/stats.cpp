#include "deixis/report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deixis/common/rng.hpp"

namespace deixis::report {

double binomial_half_upper_tail(std::int64_t k, std::int64_t n) {
  if (k <= 0) return 1.0;
  if (k > n) return 0.0;
  // Sum of C(n, i) / 2^n for i >= k, in logs (n may be thousands).
  const double ln_half_n = -static_cast<double>(n) * std::log(2.0);
  double sum = 0;
  for (std::int64_t i = k; i <= n; ++i) {
    const double ln_c = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    sum += std::exp(ln_c + ln_half_n);
  }
  return std::min(1.0, sum);
}

McNemar mcnemar_exact(std::int64_t lost, std::int64_t gained) {
  McNemar m;
  m.lost = lost;
  m.gained = gained;
  const std::int64_t n = lost + gained;
  if (n == 0) return m;
  m.p_drop = binomial_half_upper_tail(lost, n);
  m.p_two_sided = std::min(1.0, 2 * binomial_half_upper_tail(std::max(lost, gained), n));
  return m;
}

Interval paired_difference(std::int64_t lost, std::int64_t gained, std::int64_t base_successes, std::int64_t n,
                           double z) {
  if (n <= 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  // 2x2 table: a both succeed, b = lost, c = gained, d both fail.
  const double b = static_cast<double>(lost), c = static_cast<double>(gained), nn = static_cast<double>(n);
  const double a = static_cast<double>(base_successes) - b, d = nn - a - b - c;
  const std::int64_t current_successes = base_successes - lost + gained;
  const double p1 = static_cast<double>(base_successes) / nn, p2 = static_cast<double>(current_successes) / nn;
  const Interval w1 = wilson(base_successes, n, z), w2 = wilson(current_successes, n, z);
  const double den = (a + b) * (c + d) * (a + c) * (b + d);
  // Without any flip phi = 1 would shrink the interval to a point for some
  // tables and not others; take the samples as independent there (wider, consistent).
  const double phi = den > 0 && b + c > 0 ? (a * d - b * c) / std::sqrt(den) : 0.0;
  const double diff = p2 - p1;
  const double down = std::sqrt(std::max(0.0, (p2 - w2.lo) * (p2 - w2.lo) - 2 * phi * (p2 - w2.lo) * (w1.hi - p1) +
                                                  (w1.hi - p1) * (w1.hi - p1)));
  const double up = std::sqrt(std::max(0.0, (w2.hi - p2) * (w2.hi - p2) - 2 * phi * (w2.hi - p2) * (p1 - w1.lo) +
                                                (p1 - w1.lo) * (p1 - w1.lo)));
  return {std::max(-1.0, diff - down), std::min(1.0, diff + up)};
}

Interval cluster_bootstrap(const std::vector<std::pair<std::int64_t, std::int64_t>>& clusters, int resamples,
                           std::uint64_t seed) {
  std::vector<std::pair<std::int64_t, std::int64_t>> c;
  for (const auto& kn : clusters)
    if (kn.second > 0) c.push_back(kn);
  if (c.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  if (c.size() == 1) return wilson(c[0].first, c[0].second);
  Rng rng(seed);
  const auto n = static_cast<std::uint64_t>(c.size());
  std::vector<double> rates;
  rates.reserve(static_cast<std::size_t>(std::max(resamples, 1)));
  for (int b = 0; b < std::max(resamples, 1); ++b) {
    std::int64_t k = 0, m = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      // An index in [0, n) from the high bits (no modulo bias worth the name).
      const auto j = static_cast<std::size_t>((static_cast<unsigned __int128>(rng.next_u64()) * n) >> 64);
      k += c[j].first;
      m += c[j].second;
    }
    rates.push_back(static_cast<double>(k) / static_cast<double>(m));
  }
  std::sort(rates.begin(), rates.end());
  auto at = [&rates](double q) {
    const double pos = q * static_cast<double>(rates.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(rates.size() - 1, lo + 1);
    return rates[lo] + (rates[hi] - rates[lo]) * (pos - static_cast<double>(lo));
  };
  return {at(0.025), at(0.975)};
}

}  // namespace deixis::report
