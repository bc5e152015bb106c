// verify/numbers/vulkan_interval.h — the acceptance bound: interval arithmetic over the IR under the Vulkan
// SPIR-V precision rules (fp32 and fp16 tables). A GPU result passes when it lies in the interval that
// ir::Evaluator<VulkanIntervalOps> computes for the same inputs.
//
// Semantics, shared by every op:
// - An interval [lo, hi] holds every float a conforming implementation may return; `any` means every
//   result (NaN included) is allowed: NaN was possible somewhere (0*inf, inf-inf, sqrt of a negative...),
//   or an operand reached a value where the op is undefined or its precision is unspecified.
// - Correctly rounded ops (+ - *, conversions, neg, abs, min, max, clamp, saturate) give the outward
//   rounded exact result [RD(exact), RU(exact)]: the rounding mode is undefined, so both neighbours are
//   allowed; the exact result is inside too, which makes contraction of a*b+c into an fma sound.
// - A bound of n ULP (n may be fractional: 2.5) allows every float r with |r - x| <= n * ulp(x) for an
//   exact value x; ulp(x) is the spacing of the format's floats in the binade of |x| (at a power of two
//   the larger, upper spacing; below the smallest normal the subnormal spacing). The real range is
//   computed in double with n as given and rounded inward to the float grid, so 2.5 ULP admits exactly
//   the floats within 2.5 ULP (no ceil to 3). An absolute bound a allows |r - x| <= a.
// - An inherited bound (pow, sqrt, lerp) evaluates the formula in this arithmetic to [Fmin, Fmax] and
//   allows [x - E, x + E] with E = max(|x - Fmin|, |x - Fmax|) (the spec's symmetric rule). Over an
//   interval operand the exact range [xlo, xhi] replaces x and E gains the width xhi - xlo, which bounds
//   the per-point E at every point of the operand (sound, not tight for wide operands).
// - With allow_denorm_flush, any result or input whose range touches subnormals is widened to include 0;
//   operands are assumed to come from these ops or input_interval (so already widened).
// - Signed zero: an interval end of 0 accepts +0 and -0 (IEEE comparison), since the sign of zero
//   from min/max/clamp is left open (lavapipe's max(-0, +0) is +0 where C++ gives -0).
#pragma once
#include <cstdint>
#include <vector>

#include "gen/ir/module.h"

namespace brdf::verify {

struct FloatInterval {
  float lo = 0, hi = 0;
  bool any = false;  // every result allowed, NaN included

  // any: true; a NaN |v|: false; else lo <= v <= hi (a zero end accepts both signs of zero).
  bool contains(float v) const;

  static FloatInterval point(float v) { return {v, v, false}; }
  static FloatInterval anything() { return {0, 0, true}; }
};

// The smallest interval holding both; any if either is any.
FloatInterval hull(const FloatInterval& a, const FloatInterval& b);

// The possible outcomes of a comparison.
struct IntervalBool {
  bool can_be_true = false, can_be_false = false;
};

// The Ops policy of ir::Evaluator (gen/ir/evaluator.h). fp16 selects the 16-bit table and the half
// grid for every rounding (half values are floats, so the ends stay floats).
struct VulkanIntervalOps {
  using T = FloatInterval;
  using B = IntervalBool;
  bool fp16 = false;
  // Relaxed precision (SPIR-V RelaxedPrecision: each operation in fp16 or in fp32, the device's choice):
  // every rounding op gives the hull of its fp16 and its fp32 interval, operation by operation; |fp16|
  // is then ignored. Exact ops (neg, abs, min, max, select, comparisons) are the same in both.
  bool relaxed = false;
  bool allow_denorm_flush = true;

  // A literal, converted to the format (correctly rounded, either neighbour).
  T constant(float v) const;
  B bool_constant(bool v) const { return {v, !v}; }

  // Correctly rounded.
  T neg(const T& a) const;
  T add(const T& a, const T& b) const;
  T sub(const T& a, const T& b) const;
  T mul(const T& a, const T& b) const;
  // 2.5 ULP while |b| stays in [2^-126, 2^126] (fp16: [2^-14, 2^14]); any otherwise.
  T div(const T& a, const T& b) const;

  // Exact order of the intervals; an any operand gives both outcomes.
  B lt(const T& a, const T& b) const;
  B le(const T& a, const T& b) const;
  B eq(const T& a, const T& b) const;
  B ne(const T& a, const T& b) const;
  // c only true: a; only false: b; both: hull(a, b).
  T select(const B& c, const T& a, const T& b) const;

  // Exact (0 ULP). clamp is undefined (any) when lo may exceed hi; saturate is clamp(x, 0, 1).
  T min(const T& a, const T& b) const;
  T max(const T& a, const T& b) const;
  T clamp(const T& x, const T& lo, const T& hi) const;
  T saturate(const T& a) const;
  T abs(const T& a) const;

  T sqrt(const T& a) const;             // inherited from 1.0 / inversesqrt(x): any when x may be <= 0
  T rsqrt(const T& a) const;            // 2 ULP; undefined (any) for x <= 0
  T rcp(const T& a) const;              // 1.0 / x under the division rule
  T pow(const T& a, const T& b) const;  // inherited from exp2(y * log2(x)); any when x may be <= 0
  T exp(const T& a) const;              // 3 + 2|x| ULP (fp16: 1 + 2|x|)
  T exp2(const T& a) const;             // same
  T log(const T& a) const;              // 3 ULP outside [0.5, 2], absolute 2^-21 inside (fp16: 2^-7); any for x <= 0
  T log2(const T& a) const;             // same
  T lerp(const T& a, const T& b, const T& t) const;  // inherited from a*(1-t) + b*t and a + t*(b-a)
  // normalize(x) is inherited from x / length(x) = x / sqrt(dot(x, x)): component |x| given dot(x, x).
  T normalize_component(const T& x, const T& dot) const { return div(x, sqrt(dot)); }
};

// exp and exp2 with their bound raised by |extra_ulp| ULPs (3 + 2|x| + extra_ulp for fp32): how far a known
// device deviation lets a driver's result go (verify/deviation_waiver.h). 0 gives the ops' own interval.
FloatInterval exp_beyond_bound(const FloatInterval& a, double extra_ulp, const VulkanIntervalOps& ops);
FloatInterval exp2_beyond_bound(const FloatInterval& a, double extra_ulp, const VulkanIntervalOps& ops);

// A kernel input as the GPU sees it: converted to the format (fp16: either neighbour), flushed to
// include 0 when subnormal and flushing is allowed; a NaN input gives any.
FloatInterval input_interval(float x, const VulkanIntervalOps& ops);

}  // namespace brdf::verify
