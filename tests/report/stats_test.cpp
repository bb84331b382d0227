// Wilson intervals and the exact McNemar test against hand-computed values.
#include "deixis/report/stats.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace deixis::report {
namespace {

TEST(Wilson, MatchesPublishedValues) {
  // Newcombe (1998), Table I: 0/10 -> 0 to 0.2775; 5/10 -> 0.2366 to 0.7634; 81/263 -> 0.2553 to 0.3662.
  auto a = wilson(0, 10);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_NEAR(a.hi, 0.2775, 1e-4);
  auto b = wilson(5, 10);
  EXPECT_NEAR(b.lo, 0.2366, 1e-4);
  EXPECT_NEAR(b.hi, 0.7634, 1e-4);
  auto c = wilson(81, 263);
  EXPECT_NEAR(c.lo, 0.2553, 1e-4);
  EXPECT_NEAR(c.hi, 0.3662, 1e-4);
  EXPECT_DOUBLE_EQ(wilson(10, 10).hi, 1.0);
  EXPECT_TRUE(std::isnan(wilson(0, 0).lo));
}

TEST(McNemar, ExactBinomialTails) {
  // 5 flips all one way: P = 1/32 one-sided, 2/32 two-sided.
  auto m = mcnemar_exact(5, 0);
  EXPECT_NEAR(m.p_drop, 1.0 / 32, 1e-12);
  EXPECT_NEAR(m.p_two_sided, 2.0 / 32, 1e-12);
  // 3 lost, 1 gained: P(X >= 3 | 4) = 5/16.
  EXPECT_NEAR(mcnemar_exact(3, 1).p_drop, 5.0 / 16, 1e-12);
  // Gains only: a drop is not supported at all.
  EXPECT_DOUBLE_EQ(mcnemar_exact(0, 4).p_drop, 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact(0, 0).p_two_sided, 1.0);
  // Large n stays finite and symmetric.
  EXPECT_NEAR(binomial_half_upper_tail(1000, 2000), 0.5089195, 1e-6);  // Python: sum(comb(2000, i)) / 2**2000
}

TEST(PairedDifference, NewcombeHybridScore) {
  // Newcombe (1998), Statistics in Medicine 17:2635-2650, worked example:
  // 36 pairs both succeed, 12 lost, 2 gained, 0 both fail (n = 50): the difference of the marginal
  // proportions is -0.2 with 95% interval -0.3404 to -0.0569 (method 10).
  auto d = paired_difference(12, 2, 48, 50);
  EXPECT_NEAR(d.lo, -0.3404, 1e-4);
  EXPECT_NEAR(d.hi, -0.0569, 1e-4);
  // Every flip one way: still a real interval (Wald would collapse to a point).
  auto all = paired_difference(4, 0, 4, 4);
  EXPECT_DOUBLE_EQ(all.lo, -1.0);
  EXPECT_GT(all.hi, -0.8);
  EXPECT_LT(all.hi, 0.0);
  auto none = paired_difference(0, 0, 20, 40);  // no flip: centred on 0, not a point
  EXPECT_LT(none.lo, -0.1);
  EXPECT_NEAR(none.hi, -none.lo, 1e-12);
}

}  // namespace
}  // namespace deixis::report
