#pragma once
// Angles: radians inside the engine, degrees only at the file and report edges.
#include <cmath>
#include <numbers>

namespace deixis {

constexpr double kPi = std::numbers::pi;
constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

// Wrap to (-pi, pi]. Angles within one turn of the range (nearly every call)
// take the exact fast path (Sterbenz: a -/+ 2 pi is exact there); fmod otherwise.
inline double wrap_pi(double a) {
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= 3.0 * kPi) return a - 2.0 * kPi;
  if (a <= -kPi && a > -3.0 * kPi) return a + 2.0 * kPi;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace deixis
