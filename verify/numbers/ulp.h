// verify/numbers/ulp.h — distances between floats in units in the last place, and bits of error.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "gen/ir/half.h"

namespace brdf::verify {

// The next double above |x|: the smallest subnormal above either zero; +inf and NaN stay. (Outward
// rounding in the exact reference and the Vulkan intervals.)
inline double next_double_up(double x) {
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  if (x == std::numeric_limits<double>::infinity() || x != x) return x;
  const uint64_t b = std::bit_cast<uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? b + 1 : b - 1);
}
// The next double below |x|: the negative smallest subnormal below either zero; -inf and NaN stay.
inline double next_double_down(double x) { return -next_double_up(-x); }

// Maps a float onto a line where adjacent floats differ by one; +0 and -0 both map to 0.
inline int64_t ordered_float(float x) {
  int32_t i = std::bit_cast<int32_t>(x);
  return i < 0 ? -static_cast<int64_t>(i & 0x7fffffff) : static_cast<int64_t>(i);
}

// ULPs between |a| and |b|: 0 for equal values (±0 are equal), for two NaNs, and for equal infinities;
// the maximum for a NaN against a number.
inline uint64_t ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : std::numeric_limits<uint64_t>::max();
  int64_t d = ordered_float(a) - ordered_float(b);
  return static_cast<uint64_t>(d < 0 ? -d : d);
}

// The same on the half grid: |x| rounded to the nearest half (a half value stays), then placed on a line
// where adjacent halves differ by one (both zeros at 0).
inline int64_t ordered_half(float x) {
  const uint16_t h = half_from_float(x);
  return (h & 0x8000u) ? -static_cast<int64_t>(h & 0x7fffu) : static_cast<int64_t>(h);
}
// Half ULPs between |a| and |b| (each rounded to the nearest half first; fp16 and relaxed results are
// counted so), with ulp_distance's NaN rules.
inline uint64_t half_ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : std::numeric_limits<uint64_t>::max();
  const int64_t d = ordered_half(a) - ordered_half(b);
  return static_cast<uint64_t>(d < 0 ? -d : d);
}
// ulp_distance on the float grid, or on the half grid when |half|.
inline uint64_t ulp_distance(float a, float b, bool half) {
  return half ? half_ulp_distance(a, b) : ulp_distance(a, b);
}

// log2(1 + ulps): 0 for exact agreement, about 23 for an error as large as the value itself.
inline double bits_of_error(uint64_t ulps) {
  return ulps == std::numeric_limits<uint64_t>::max() ? 64.0 : std::log2(1.0 + static_cast<double>(ulps));
}

}  // namespace brdf::verify
