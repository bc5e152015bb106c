// verify/numbers/vulkan_interval.cpp — interval arithmetic under the Vulkan SPIR-V precision rules (see the header
// for the semantics). Exact values are computed in double from the float ends; every double that may be
// inexact is first pushed outward by a few double ULPs (slop), so the float ends stay sound.
#include "verify/numbers/vulkan_interval.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "gen/ir/diagnostics.h"
#include "verify/numbers/ulp.h"

namespace brdf::verify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A binary floating-point format: p fraction bits, smallest normal exponent emin, largest finite value.
struct Format {
  int p;
  int emin;
  double max;
  double min_normal;
  double div_lo, div_hi;  // the range of |divisor| where division is 2.5 ULP
  double exp_base;        // exp/exp2: base + 2|x| ULP
  double log_abs;         // log/log2: absolute error inside [0.5, 2]
};
constexpr Format kF32{23, -126, 0x1.fffffep127, 0x1p-126, 0x1p-126, 0x1p126, 3.0, 0x1p-21};
constexpr Format kF16{10, -14, 65504.0, 0x1p-14, 0x1p-14, 0x1p14, 1.0, 0x1p-7};

const Format& format_of(const VulkanIntervalOps& o) { return o.fp16 ? kF16 : kF32; }

// Relaxed precision: the hull of one op under the fp16 table and under the fp32 table (each without
// |relaxed|, so the formula of an inherited bound is evaluated in one format, not as a union per step).
template <class Fn>
FloatInterval relaxed_hull(const VulkanIntervalOps& o, Fn fn) {
  VulkanIntervalOps half = o, single = o;
  half.relaxed = single.relaxed = false;
  half.fp16 = true, single.fp16 = false;
  return hull(fn(half), fn(single));
}
#define BRDF_RELAXED(call) \
  if (relaxed) return relaxed_hull(*this, [&](const VulkanIntervalOps& o_) { return o_.call; })

// The exponent of |x| (ilogb), read off the bits for finite doubles, subnormals included; a zero gives
// FP_ILOGB0 as ilogb does, without its domain-error path. Zero and subnormal ends are common here: a
// result that underflowed, a clamp at 0, a zero end pushed one double outward.
inline int exponent_of(double x) {
  const uint64_t b = std::bit_cast<uint64_t>(x);
  const int e = static_cast<int>((b >> 52) & 0x7ff);
  if (e != 0 && e != 0x7ff) return e - 1023;
  if (x == 0) return FP_ILOGB0;
  // A subnormal is m·2^-1074; inf and NaN go to ilogb.
  if (e == 0) return 63 - std::countl_zero(b & ((uint64_t{1} << 52) - 1)) - 1074;
  return std::ilogb(x);
}
// 2^e (bits for a normal or subnormal double, ldexp beyond).
inline double power_of_two(int e) {
  if (e >= -1022 && e <= 1023) return std::bit_cast<double>(static_cast<uint64_t>(e + 1023) << 52);
  if (e >= -1074 && e < -1022) return std::bit_cast<double>(uint64_t{1} << (e + 1074));
  return std::ldexp(1.0, e);
}

// One float step down; -inf and NaN stay (double steps: next_double_up / next_double_down, verify/numbers/ulp.h).
inline float float_down(float x) {
  if (x == 0) return -std::numeric_limits<float>::denorm_min();
  if (x == -std::numeric_limits<float>::infinity() || x != x) return x;
  const uint32_t b = std::bit_cast<uint32_t>(x);
  return std::bit_cast<float>(x > 0 ? b - 1 : b + 1);
}

// Largest value of fp16 <= x (-inf below -max), on its grid; exact for every finite double.
double round_down_grid(double x, const Format& f) {
  const int e = std::max(std::ilogb(x), f.emin);  // ilogb(0) is FP_ILOGB0, far below emin
  const double q = std::ldexp(1.0, e - f.p);      // the grid spacing at x
  const double r = std::floor(x / q) * q;
  if (r > f.max) return f.max;
  if (r < -f.max) return -kInf;
  return r;
}
// Largest value of the format <= x (-inf below -max); exact for every finite double. fp32 (inline: every
// interval op rounds both ends) converts and steps back when the nearest float was above.
[[gnu::always_inline]] inline double round_down(double x, const Format& f) {
  if (!std::isfinite(x)) return x;
  if (f.p != 23) return round_down_grid(x, f);
  const float r = static_cast<float>(x);  // to nearest; beyond the range: ±FLT_MAX or ±inf
  return static_cast<double>(r) > x ? float_down(r) : r;
}
// Smallest value of the format >= x (+inf above max).
[[gnu::always_inline]] inline double round_up(double x, const Format& f) { return -round_down(-x, f); }

// Pushes a double k ULPs (of double) outward; infinities stay. Away from zero and infinity that is k
// steps of its bits (the usual case, so it has no loop); else k single steps.
inline double slop_down(double x, int k) {
  const uint64_t b = std::bit_cast<uint64_t>(x), magnitude = b & ~(uint64_t{1} << 63);
  constexpr uint64_t kInfBits = 0x7ff0000000000000ull;
  if (x > 0 && magnitude < kInfBits && magnitude > static_cast<uint64_t>(k)) return std::bit_cast<double>(b - k);
  if (x < 0 && magnitude + k < kInfBits) return std::bit_cast<double>(b + k);
  for (int i = 0; i < k && std::isfinite(x); ++i) x = next_double_down(x);
  return x;
}
inline double slop_up(double x, int k) { return -slop_down(-x, k); }

struct Range {
  double lo, hi;
};
Range slop(Range r, int k) { return {slop_down(r.lo, k), slop_up(r.hi, k)}; }
Range hull(Range a, Range b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

// ulp(x): the spacing of the format's floats in the binade of |x| (at a power of two the upper spacing,
// the larger reading); below the smallest normal the subnormal spacing.
double ulp(double x, const Format& f) { return power_of_two(std::max(exponent_of(x), f.emin) - f.p); }

// min over x in [lo, hi] of x - n*ulp(x). For x <= 0 the minimum is at lo (|x| and its ulp grow toward
// lo). Over the positive part [s, hi], x - n*ulp(x) increases inside each binade and drops at powers of
// two, where g(2^k) = 2^k (1 - n 2^-p) is monotone in k: so the minimum is at s, at the first power of
// two above s, or at the last power of two <= hi (or at hi itself).
double lowest_within_ulps(double lo, double hi, double n, const Format& f) {
  if (std::isinf(lo)) return lo;  // -inf stays; +inf means every exact value is +inf
  auto g = [&](double x) { return x - n * ulp(x, f); };
  double best = g(lo);
  if (hi > 0) {
    const double s = std::max(lo, 0.0);
    best = std::min(best, g(s));
    const double first = s == 0 ? power_of_two(f.emin + 1) : power_of_two(exponent_of(s) + 1);
    if (first <= hi) best = std::min(best, g(first));
    if (std::isinf(hi)) {
      if (n * power_of_two(-f.p) >= 1) return -kInf;  // g(2^k) falls without bound
    } else {
      const double last = power_of_two(exponent_of(hi));
      if (last >= s) best = std::min(best, g(last));
      best = std::min(best, g(hi));
    }
  }
  return best;
}

// The real range of results within n ULP of some exact value in |exact|.
Range widen_ulps(Range exact, double n, const Format& f) {
  return {lowest_within_ulps(exact.lo, exact.hi, n, f), -lowest_within_ulps(-exact.hi, -exact.lo, n, f)};
}

// The floats of a real range of allowed results (rounded inward: exactly the allowed floats); an end
// beyond the finite range admits the overflow to infinity.
FloatInterval inward(Range r, const Format& f) {
  r = slop(r, 2);
  double lo = r.lo < -f.max ? -kInf : round_up(r.lo, f);
  double hi = r.hi > f.max ? kInf : round_down(r.hi, f);
  if (lo > hi) lo = round_down(r.lo, f), hi = round_up(r.hi, f);  // no float inside: keep the neighbours
  return {static_cast<float>(lo), static_cast<float>(hi)};
}

// x + y (floats) rounded down / up to the format, exactly: TwoSum gives the double sum's error.
double sum_rounded(double x, double y, bool up, const Format& f) {
  const double s = x + y;
  double err = 0;
  if (std::isfinite(s)) {
    const double bb = s - x;
    err = (x - (s - bb)) + (y - bb);
  }
  if (up) {
    const double r = round_up(s, f);
    return (err > 0 && r == s) ? round_up(next_double_up(s), f) : r;
  }
  const double r = round_down(s, f);
  return (err < 0 && r == s) ? round_down(next_double_down(s), f) : r;
}

bool contains_zero(const FloatInterval& a) { return a.lo <= 0 && a.hi >= 0; }
bool has_inf(const FloatInterval& a) { return std::isinf(a.lo) || std::isinf(a.hi); }

}  // namespace

bool FloatInterval::contains(float v) const {
  if (any) return true;
  if (std::isnan(v)) return false;
  return lo <= v && v <= hi;  // IEEE: -0 == +0, so a zero end accepts both signs
}

FloatInterval hull(const FloatInterval& a, const FloatInterval& b) {
  if (a.any || b.any) return FloatInterval::anything();
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

namespace {
// Denormal flushing: a range touching subnormals also holds 0 (either sign, see contains()).
FloatInterval finish(FloatInterval r, const VulkanIntervalOps& o) {
  const Format& f = format_of(o);
  if (r.any || !o.allow_denorm_flush) return r;
  if (r.lo < f.min_normal && r.hi > -f.min_normal) {
    r.lo = std::min(r.lo, 0.0f);
    r.hi = std::max(r.hi, 0.0f);
  }
  return r;
}

// The inherited rule: formula range |F|, exact range |x|; allows [x.lo - E, x.hi + E] with
// E = max(x.lo - F.lo, F.hi - x.hi, 0) + (x.hi - x.lo), which bounds the spec's per-point
// max(|x - Fmin|, |x - Fmax|) at every point of the operands.
FloatInterval inherit(const FloatInterval& F, Range x, const VulkanIntervalOps& o) {
  if (F.any || std::isnan(x.lo) || std::isnan(x.hi)) return FloatInterval::anything();
  if (!std::isfinite(x.lo) || !std::isfinite(x.hi) || has_inf(F)) {
    if (F.lo == F.hi && x.lo == F.lo && x.hi == F.hi) return F;  // exactly one infinity, no error
    return {-std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity()};
  }
  const double e = std::max({x.lo - double(F.lo), double(F.hi) - x.hi, 0.0}) + (x.hi - x.lo);
  return finish(inward({x.lo - e, x.hi + e}, format_of(o)), o);
}
}  // namespace

FloatInterval input_interval(float x, const VulkanIntervalOps& ops) { return ops.constant(x); }

FloatInterval VulkanIntervalOps::constant(float v) const {
  BRDF_RELAXED(constant(v));
  if (std::isnan(v)) return T::anything();
  const Format& f = format_of(*this);
  return finish({static_cast<float>(round_down(v, f)), static_cast<float>(round_up(v, f))}, *this);
}

FloatInterval VulkanIntervalOps::neg(const T& a) const {
  if (a.any) return a;
  return {-a.hi, -a.lo};
}

FloatInterval VulkanIntervalOps::add(const T& a, const T& b) const {
  BRDF_RELAXED(add(a, b));
  if (a.any || b.any) return T::anything();
  if ((a.lo == -kInf && b.hi == kInf) || (a.hi == kInf && b.lo == -kInf)) return T::anything();  // inf - inf
  const Format& f = format_of(*this);
  return finish(
      {static_cast<float>(sum_rounded(a.lo, b.lo, false, f)), static_cast<float>(sum_rounded(a.hi, b.hi, true, f))},
      *this);
}

FloatInterval VulkanIntervalOps::sub(const T& a, const T& b) const { return add(a, neg(b)); }

FloatInterval VulkanIntervalOps::mul(const T& a, const T& b) const {
  BRDF_RELAXED(mul(a, b));
  if (a.any || b.any) return T::anything();
  if ((contains_zero(a) && has_inf(b)) || (contains_zero(b) && has_inf(a))) return T::anything();  // 0 * inf
  // Products of two floats are exact in double; the extremes are at the corners (for two intervals
  // above zero, the low and the high ends).
  const Format& f = format_of(*this);
  double lo, hi;
  if (a.lo > 0 && b.lo > 0) {
    lo = double(a.lo) * b.lo, hi = double(a.hi) * b.hi;
  } else {
    const double p[4] = {double(a.lo) * b.lo, double(a.lo) * b.hi, double(a.hi) * b.lo, double(a.hi) * b.hi};
    lo = *std::min_element(p, p + 4), hi = *std::max_element(p, p + 4);
  }
  return finish({static_cast<float>(round_down(lo, f)), static_cast<float>(round_up(hi, f))}, *this);
}

FloatInterval VulkanIntervalOps::div(const T& a, const T& b) const {
  BRDF_RELAXED(div(a, b));
  if (a.any || b.any) return T::anything();
  const Format& f = format_of(*this);
  const bool in_range = (b.lo >= f.div_lo && b.hi <= f.div_hi) || (b.hi <= -f.div_lo && b.lo >= -f.div_hi);
  if (!in_range) return T::anything();  // precision unspecified (includes a divisor that may be 0)
  // b keeps one sign, so x/y is monotone in each operand: the extremes are at the corners.
  const double q[4] = {double(a.lo) / b.lo, double(a.lo) / b.hi, double(a.hi) / b.lo, double(a.hi) / b.hi};
  Range exact = slop({*std::min_element(q, q + 4), *std::max_element(q, q + 4)}, 1);
  return finish(inward(widen_ulps(exact, 2.5, f), f), *this);
}

IntervalBool VulkanIntervalOps::lt(const T& a, const T& b) const {
  if (a.any || b.any) return {true, true};
  return {a.lo < b.hi, a.hi >= b.lo};
}
IntervalBool VulkanIntervalOps::le(const T& a, const T& b) const {
  if (a.any || b.any) return {true, true};
  return {a.lo <= b.hi, a.hi > b.lo};
}
IntervalBool VulkanIntervalOps::eq(const T& a, const T& b) const {
  if (a.any || b.any) return {true, true};
  const bool overlap = a.lo <= b.hi && b.lo <= a.hi;
  const bool same_point = a.lo == a.hi && b.lo == b.hi && a.lo == b.lo;
  return {overlap, !same_point};
}
IntervalBool VulkanIntervalOps::ne(const T& a, const T& b) const {
  const IntervalBool e = eq(a, b);
  return {e.can_be_false, e.can_be_true};
}

FloatInterval VulkanIntervalOps::select(const B& c, const T& a, const T& b) const {
  if (c.can_be_true && !c.can_be_false) return a;
  if (c.can_be_false && !c.can_be_true) return b;
  return hull(a, b);
}

FloatInterval VulkanIntervalOps::min(const T& a, const T& b) const {
  if (a.any || b.any) return T::anything();  // undefined for a NaN operand
  return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}
FloatInterval VulkanIntervalOps::max(const T& a, const T& b) const {
  if (a.any || b.any) return T::anything();
  return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}
FloatInterval VulkanIntervalOps::clamp(const T& x, const T& lo, const T& hi) const {
  if (x.any || lo.any || hi.any || lo.hi > hi.lo) return T::anything();  // undefined when lo > hi
  return min(max(x, lo), hi);
}
FloatInterval VulkanIntervalOps::saturate(const T& a) const { return clamp(a, T::point(0), T::point(1)); }

FloatInterval VulkanIntervalOps::abs(const T& a) const {
  if (a.any) return a;
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return {-a.hi, -a.lo};
  return {0.0f, std::max(-a.lo, a.hi)};
}

FloatInterval VulkanIntervalOps::rsqrt(const T& a) const {
  BRDF_RELAXED(rsqrt(a));
  if (a.any || a.lo <= 0) return T::anything();  // inversesqrt is undefined for x <= 0
  const Format& f = format_of(*this);
  const double at_hi = 1.0 / std::sqrt(double(a.hi)), at_lo = a.lo == a.hi ? at_hi : 1.0 / std::sqrt(double(a.lo));
  Range exact = slop({at_hi, at_lo}, 2);
  return finish(inward(widen_ulps(exact, 2.0, f), f), *this);
}

FloatInterval VulkanIntervalOps::sqrt(const T& a) const {
  BRDF_RELAXED(sqrt(a));
  if (a.any || a.lo <= 0) return T::anything();  // NaN below 0; 1/inversesqrt(0) is undefined
  const T formula = div(constant(1.0f), rsqrt(a));
  const double at_lo = std::sqrt(double(a.lo)), at_hi = a.lo == a.hi ? at_lo : std::sqrt(double(a.hi));
  return inherit(formula, slop({at_lo, at_hi}, 1), *this);
}

FloatInterval VulkanIntervalOps::rcp(const T& a) const { return div(constant(1.0f), a); }

FloatInterval VulkanIntervalOps::pow(const T& a, const T& b) const {
  BRDF_RELAXED(pow(a, b));
  if (a.any || b.any || a.lo < 0) return T::anything();  // undefined for x < 0
  const T formula = exp2(mul(b, log2(a)));               // any where x may be 0 (log2 undefined)
  if (formula.any) return formula;
  // y*log2(x) is bilinear in (y, log2 x) and log2 is monotone: the exact extremes are at the corners.
  double lo = kInf, hi = -kInf;
  const int xs = a.lo == a.hi ? 1 : 2, ys = b.lo == b.hi ? 1 : 2;  // (a point end once)
  for (int i = 0; i < xs; ++i)
    for (int j = 0; j < ys; ++j) {
      const double v = std::pow(double(i ? a.hi : a.lo), double(j ? b.hi : b.lo));
      if (std::isnan(v)) return T::anything();
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  return inherit(formula, slop({lo, hi}, 2), *this);
}

namespace {
// exp and exp2: n = base + 2 max|x| ULP (+ |extra|: a known device deviation) around the exact range of
// the monotone function.
template <class Fn>
FloatInterval exp_like(const FloatInterval& a, const VulkanIntervalOps& o, Fn fn, double extra = 0) {
  if (a.any) return a;
  const Format& f = format_of(o);
  const double n = f.exp_base + 2.0 * std::max(std::fabs(double(a.lo)), std::fabs(double(a.hi))) + extra;
  if (!std::isfinite(n)) return FloatInterval::anything();  // an infinite operand: unbounded error
  const double at_lo = fn(double(a.lo)), at_hi = a.lo == a.hi ? at_lo : fn(double(a.hi));
  Range exact = slop({at_lo, at_hi}, 2);
  return finish(inward(widen_ulps(exact, n, f), f), o);
}

// log and log2: split the operand at 0.5 and 2; 3 ULP outside, the absolute bound inside.
template <class Fn>
FloatInterval log_like(const FloatInterval& a, const VulkanIntervalOps& o, Fn fn) {
  if (a.any || a.lo <= 0) return FloatInterval::anything();  // undefined for x <= 0
  const Format& f = format_of(o);
  Range acc{kInf, -kInf};
  auto piece = [&](double lo, double hi, bool inside) {
    const double at_lo = fn(lo);
    Range exact = slop({at_lo, lo == hi ? at_lo : fn(hi)}, 2);
    acc = hull(acc, inside ? Range{exact.lo - f.log_abs, exact.hi + f.log_abs} : widen_ulps(exact, 3.0, f));
  };
  if (a.lo < 0.5) piece(a.lo, std::min(double(a.hi), 0.5), false);
  if (a.hi >= 0.5 && a.lo <= 2) piece(std::max(double(a.lo), 0.5), std::min(double(a.hi), 2.0), true);
  if (a.hi > 2) piece(std::max(double(a.lo), 2.0), a.hi, false);
  return finish(inward(acc, f), o);
}
}  // namespace

FloatInterval VulkanIntervalOps::exp(const T& a) const {
  BRDF_RELAXED(exp(a));
  return exp_like(a, *this, [](double x) { return std::exp(x); });
}
FloatInterval VulkanIntervalOps::exp2(const T& a) const {
  BRDF_RELAXED(exp2(a));
  return exp_like(a, *this, [](double x) { return std::exp2(x); });
}
FloatInterval exp_beyond_bound(const FloatInterval& a, double extra_ulp, const VulkanIntervalOps& o) {
  return exp_like(
      a, o, [](double x) { return std::exp(x); }, extra_ulp);
}
FloatInterval exp2_beyond_bound(const FloatInterval& a, double extra_ulp, const VulkanIntervalOps& o) {
  return exp_like(
      a, o, [](double x) { return std::exp2(x); }, extra_ulp);
}
FloatInterval VulkanIntervalOps::log(const T& a) const {
  BRDF_RELAXED(log(a));
  return log_like(a, *this, [](double x) { return std::log(x); });
}
FloatInterval VulkanIntervalOps::log2(const T& a) const {
  BRDF_RELAXED(log2(a));
  return log_like(a, *this, [](double x) { return std::log2(x); });
}

FloatInterval VulkanIntervalOps::lerp(const T& a, const T& b, const T& t) const {
  BRDF_RELAXED(lerp(a, b, t));
  if (a.any || b.any || t.any) return T::anything();
  // GLSL's mix formula and its distributive rewrite a + t*(b-a) (what lavapipe evaluates): the spec
  // lets the implementation pick any equivalent formula, so the formula range is their hull.
  const T one = constant(1.0f);
  const T formula = hull(add(mul(a, sub(one, t)), mul(b, t)), add(a, mul(t, sub(b, a))));
  if (formula.any) return formula;
  if (has_inf(a) || has_inf(b) || has_inf(t)) return inherit(formula, {-kInf, kInf}, *this);
  // a(1-t) + bt is linear in each operand: the exact extremes are at the 8 corners. The double
  // evaluation errs by at most a few units of 2^-53 of |a(1-t)| + |bt|.
  double lo = kInf, hi = -kInf;
  for (float x : {a.lo, a.hi})
    for (float y : {b.lo, b.hi})
      for (float s : {t.lo, t.hi}) {
        const double u = 1.0 - double(s), v = double(x) * u + double(y) * s;
        const double err = 0x1p-51 * (std::fabs(double(x) * u) + std::fabs(double(y) * s)) + 0x1p-1074;
        if (std::isnan(v)) return T::anything();
        lo = std::min(lo, v - err), hi = std::max(hi, v + err);
      }
  return inherit(formula, {lo, hi}, *this);
}

}  // namespace brdf::verify
