#pragma once
// Motion measures of a sampled signal (docs/stability.md), shared by the
// paper's reproduction and the simulator's tests.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace deixis {

// Direction reversals with hysteresis: a reversal is counted when the signal
// moves back by more than `band` from its last extreme. The band keeps
// pixel-quantization dither (a pixel is 0.19 deg) from counting; a real swing
// of the joint exceeds it.
inline int reversals(const std::vector<double>& v, double band) {
  if (v.empty()) return 0;
  int n = 0, dir = 0;  // dir: +1 rising, -1 falling, 0 not yet moved by a band
  double hi = v[0], lo = v[0];
  for (double x : v) {
    if (dir == 0) {
      hi = std::max(hi, x);
      lo = std::min(lo, x);
      if (x < hi - band) dir = -1, lo = x;
      else if (x > lo + band) dir = 1, hi = x;
    } else if (dir > 0) {
      if (x > hi) hi = x;
      else if (x < hi - band) ++n, dir = -1, lo = x;
    } else {
      if (x < lo) lo = x;
      else if (x > lo + band) ++n, dir = 1, hi = x;
    }
  }
  return n;
}

// Total variation: the sum of the absolute steps.
inline double total_variation(const std::vector<double>& v) {
  double s = 0;
  for (std::size_t i = 1; i < v.size(); ++i) s += std::abs(v[i] - v[i - 1]);
  return s;
}

}  // namespace deixis
