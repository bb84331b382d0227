// wrap_pi: the range (-pi, pi], the same direction, and exactness on the fast path.
#include <gtest/gtest.h>

#include <cmath>

#include "deixis/common/angles.hpp"
#include "deixis/common/rng.hpp"

namespace deixis {
namespace {

TEST(Angles, WrapPiRangeAndDirection) {
  Rng rng(3);
  for (int k = 0; k < 200000; ++k) {
    // Mostly near the range, some many turns away.
    const double a = (rng.uniform() * 2 - 1) * (k % 10 == 0 ? 1e4 : 4 * kPi);
    const double w = wrap_pi(a);
    ASSERT_GT(w, -kPi) << a;
    ASSERT_LE(w, kPi) << a;
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9) << a;
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9) << a;
  }
}

TEST(Angles, WrapPiBoundariesAndExactness) {
  EXPECT_EQ(wrap_pi(kPi), kPi);
  EXPECT_EQ(wrap_pi(-kPi), kPi);
  EXPECT_EQ(wrap_pi(3 * kPi), kPi);
  EXPECT_EQ(wrap_pi(0.0), 0.0);
  EXPECT_EQ(wrap_pi(2 * kPi), 0.0);
  EXPECT_EQ(wrap_pi(-2 * kPi), 0.0);
  // In range: returned unchanged, to the last bit.
  for (double a : {1e-300, 0.1, -3.1, 3.14159, -1e-17}) EXPECT_EQ(wrap_pi(a), a);
  // One turn out: exactly a -/+ 2 pi.
  EXPECT_EQ(wrap_pi(4.0), 4.0 - 2 * kPi);
  EXPECT_EQ(wrap_pi(-4.0), -4.0 + 2 * kPi);
}

}  // namespace
}  // namespace deixis
