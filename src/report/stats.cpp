#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deixis::report {

Interval wilson(std::int64_t k, std::int64_t n, double z) {
  if (n <= 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  // Exact ends at 0 and n (the formula gives them up to rounding).
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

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

Interval paired_difference(std::int64_t lost, std::int64_t gained, std::int64_t n, double z) {
  if (n <= 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double nn = static_cast<double>(n);
  const double d = static_cast<double>(gained - lost) / nn;
  const double var = (static_cast<double>(gained + lost) / nn - d * d) / nn;
  const double half = z * std::sqrt(std::max(0.0, var));
  return {std::max(-1.0, d - half), std::min(1.0, d + half)};
}

}  // namespace deixis::report
