// verify/numbers/double_interval.h — rigorous double intervals (Interval, Tri) and their outward-rounded
// Ops policy, the exact reference's endpoint tier.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>

namespace brdf::verify {

// A closed interval of extended reals that contains the exact value; two NaN ends mean "certainly NaN",
// one NaN end "maybe NaN".
// Zero ends carry sign knowledge: a point's sign is its bits ([-0, +0] is a zero of unknown sign); in a
// wider interval a lower end +0 (upper end -0) says the exact value is certainly not 0 — say e^-10^5,
// below every double — and a lower end -0 (upper end +0) says nothing.
struct Interval {
  double lo = 0, hi = 0;
};

// Predicates on the encoding above.
namespace interval {
inline bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }
inline bool is_nan(Interval a) { return !(a.lo <= a.hi); }  // certainly or maybe NaN
inline bool certain_nan(Interval a) { return std::isnan(a.lo) && std::isnan(a.hi); }
inline bool is_point(Interval a) { return same_bits(a.lo, a.hi); }
// Whether the exact value is certainly not zero.
inline bool nonzero(Interval a) {
  return a.lo > 0 || a.hi < 0 ||
         (!is_point(a) && ((a.lo == 0 && !std::signbit(a.lo)) || (a.hi == 0 && std::signbit(a.hi))));
}
}  // namespace interval

enum class Tri : uint8_t { False, True, Unknown };

// Outward-rounded double interval arithmetic without touching the rounding mode: + − × ÷ sqrt find the
// sign of their rounding error exactly (TwoSum, FMA residuals), so each end is the directed rounding and
// exact operations stay exact points; far from the normal range they step one ulp outward instead.
// exp, exp2, log, log2 and pow call libm (glibc: < 1 ulp) and widen 2 ulps each way, except at their
// exact points (±inf, exp(0), exp2(k), log(1), log2(2^k), pow(x, 0), pow(1, y), pow(x, 1), pow(x, ±inf),
// pow(+0, y)). Certain NaNs (sqrt(-1), 0/0, NaN inputs) are decided here too; a value that may or may
// not be NaN is not. A comparison it cannot decide is Unknown; a select on Unknown sets |undecided|.
struct DoubleIntervalOps {
  using T = Interval;
  using B = Tri;
  bool undecided = false;

  static Interval constant(float v) { return {v, v}; }
  static Tri bool_constant(bool v) { return v ? Tri::True : Tri::False; }
  static Interval neg(Interval a) { return {-a.hi, -a.lo}; }  // keeps the zero-end encoding
  static Interval add(Interval a, Interval b);
  static Interval sub(Interval a, Interval b) { return add(a, neg(b)); }
  static Interval mul(Interval a, Interval b);
  static Interval div(Interval a, Interval b);
  // A comparison with NaN is false (Ne: true): certain for a certain NaN, Unknown for a maybe.
  static Tri nan_compare(Interval a, Interval b) {
    const bool certain = (a.lo != a.lo && a.hi != a.hi) || (b.lo != b.lo && b.hi != b.hi);
    return certain ? Tri::False : Tri::Unknown;
  }
  static Tri lt(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    return a.hi < b.lo ? Tri::True : a.lo >= b.hi ? Tri::False : Tri::Unknown;
  }
  static Tri le(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    return a.hi <= b.lo ? Tri::True : a.lo > b.hi ? Tri::False : Tri::Unknown;
  }
  static Tri eq(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) return Tri::True;
    return a.hi < b.lo || b.hi < a.lo ? Tri::False : Tri::Unknown;
  }
  static Tri ne(Interval a, Interval b) {
    const Tri e = eq(a, b);
    return e == Tri::Unknown ? e : e == Tri::True ? Tri::False : Tri::True;
  }
  Interval select(Tri c, Interval a, Interval b) {
    if (c == Tri::Unknown) undecided = true;
    return c == Tri::False ? b : a;
  }
  static Interval min(Interval a, Interval b);
  static Interval max(Interval a, Interval b);
  static Interval clamp(Interval x, Interval lo, Interval hi) { return min(max(x, lo), hi); }
  static Interval saturate(Interval x) { return clamp(x, {0.0, 0.0}, {1.0, 1.0}); }
  static Interval abs(Interval a);
  static Interval sqrt(Interval a);
  static Interval rsqrt(Interval a) { return div({1.0, 1.0}, sqrt(a)); }
  static Interval rcp(Interval a) { return div({1.0, 1.0}, a); }
  static Interval pow(Interval a, Interval b);
  static Interval exp(Interval a);
  static Interval exp2(Interval a);
  static Interval log(Interval a);
  static Interval log2(Interval a);
  static Interval lerp(Interval a, Interval b, Interval t) { return add(a, mul(sub(b, a), t)); }
};

}  // namespace brdf::verify
