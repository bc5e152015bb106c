// spec/exact_ops.cpp — the exact-op helpers (see exact_ops.h for what they guarantee).
#include "spec/exact_ops.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "gen/ir/half.h"
#include "gen/passes/dependency_closure.h"
#include "spec/dsl.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;

// Splits of constants that need more than a float: hi = float(c), lo = float(c - hi).
constexpr float kLog2eHi = 1.4426950216293335f, kLog2eLo = 1.925963033500011e-08f;  // 1/ln 2
constexpr float kLn2Hi = 0.6931471824645996f, kLn2Lo = -1.9046542121259336e-09f;    // ln 2
constexpr float kMagic = 12582912.0f;  // 1.5·2^23: (x + kMagic) - kMagic rounds |x| < 2^22 to an integer

struct DD {  // an unevaluated sum hi + lo, |lo| <= ulp(hi) / 2
  Float hi, lo;
};

// Knuth's TwoSum: a + b = s + e exactly.
DD two_sum(Float a, Float b) {
  Float s = a + b;
  Float bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
// Dekker's Fast2Sum, for |a| >= |b|.
DD fast_two_sum(Float a, Float b) {
  Float s = a + b;
  return {s, b - (s - a)};
}
// A working precision: Veltkamp's split constant 2^ceil(p/2) + 1 for p significand bits, and rounding
// to it (what each target's operation does, for constants split here).
struct Format {
  float split;
  float (*round)(float);
};
const Format kFloat{4097.0f, [](float v) { return v; }};
const Format kHalf{65.0f, &round_to_half};

// Veltkamp's split into two halves of at most ceil(p/2) bits, and Dekker's exact product a·b = p + e (no
// FMA). Exact while a·split does not overflow (half: |a| <= 1007) and no partial product underflows.
DD split(Float a, const Format& f) {
  Float t = a * f.split;
  Float hi = t - (t - a);
  return {hi, a - hi};
}
DD two_prod(Float a, Float b, const Format& f = kFloat) {
  Float p = a * b;
  DD x = split(a, f), y = split(b, f);
  return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
}
// The same with a constant b, whose split is computed here, rounding each step as the target would
// (this file is built with -ffp-contract=off), rather than in every target.
DD two_prod(Float a, float b, const Format& f = kFloat) {
  const float t = f.round(b * f.split), b_hi = f.round(t - f.round(t - b)), b_lo = f.round(b - b_hi);
  Float p = a * b;
  DD x = split(a, f);
  return {p, ((x.hi * b_hi - p) + x.hi * b_lo + x.lo * b_hi) + x.lo * b_lo};
}

// 2^k for an integer k, |k| <= 127.
float pow2(int k) { return std::ldexp(1.0f, k); }

// log2 x as hi + lo for a positive finite x (anything for other x), to about 2^-30 relative.
Float2 log2_split_body(Float x) {
  // Subnormals first become normal, values below 1 become at least 2 (so that only powers of two at or
  // above 1 remain to be divided out); then x = m·2^e with m in [1, 2), by exact scaling, greatest first.
  Bool tiny = x < FLT_MIN;
  Float m = select(tiny, x * pow2(24), x);
  Float e = select(tiny, Float(-24.0f), Float(0.0f));
  Bool below = m < 1.0f;
  m = select(below, m * pow2(126), m);
  e = select(below, e - 126.0f, e);
  for (int k : {64, 32, 16, 8, 4, 2, 1}) {
    Bool big = m >= pow2(k);
    m = select(big, m * pow2(-k), m);
    e = select(big, e + static_cast<float>(k), e);
  }
  // m in [sqrt(1/2), sqrt(2)).
  Bool high = m > 1.41421356f;
  m = select(high, m * 0.5f, m);
  e = select(high, e + 1.0f, e);
  // ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716: 2s + 2s^3/3 + ... with s in double-float.
  Float num = m - 1.0f;  // exact (Sterbenz)
  DD den = two_sum(m, Float(1.0f));
  Float s = num / den.hi;
  DD sd = two_prod(s, den.hi);
  Float s_lo = (((num - sd.hi) - sd.lo) - s * den.lo) / den.hi;
  Float z = s * s;
  Float p = 2.0f / 13.0f * z + 2.0f / 11.0f;
  p = p * z + 2.0f / 9.0f;
  p = p * z + 2.0f / 7.0f;
  p = p * z + 2.0f / 5.0f;
  p = p * z + 2.0f / 3.0f;
  DD ln = fast_two_sum(s * 2.0f, s_lo * 2.0f + s * z * p);
  // log2 m = ln m · log2(e), then + e.
  DD q = two_prod(ln.hi, kLog2eHi);
  Float q_lo = q.lo + (ln.hi * kLog2eLo + ln.lo * kLog2eHi);
  DD sum = two_sum(e, q.hi);
  DD r = fast_two_sum(sum.hi, sum.lo + q_lo);
  return Float2(r.hi, r.lo);
}
Float2 log2_split(Float x) {
  return call_helper(ir::Origin::LocalHelper, "ExactLog2Split", {"x"}, &log2_split_body, x);
}

// 2^(hi + lo) for |lo| <= ulp(hi): overflow to inf, underflow through the subnormals with one rounding.
Float exp2_split_body(Float hi, Float lo) {
  Float t = select(hi > 192.0f, Float(192.0f), select(hi < -192.0f, Float(-192.0f), hi));  // NaN stays
  Float tl = select(abs(hi) <= 192.0f, lo, Float(0.0f));
  Float n = (t + kMagic) - kMagic;  // nearest integer
  Float f = (t - n) + tl;           // t - n exact; |f| <= 1/2
  // 2^f = e^(f ln 2): Taylor to degree 8 (truncation below 2^-31 relative on |f| <= 1/2).
  std::array<float, 9> c{};
  double term = 1;
  for (int k = 1; k <= 8; ++k) term *= std::log(2.0) / k, c[k] = static_cast<float>(term);
  Float q = c[8] * f + c[7];
  for (int k = 6; k >= 1; --k) q = q * f + c[k];
  Float p = q * f + 1.0f;
  // p·2^n: first 2^±96 when |n| >= 96, then the bits of the rest, so that each factor is an exact
  // power of two and only the last product rounds (into the subnormals, or to inf).
  Bool neg = n < 0.0f;
  Float a = abs(n);
  Bool far = a >= 96.0f;
  Float r = p * select(far, select(neg, Float(pow2(-96)), Float(pow2(96))), Float(1.0f));
  a = select(far, a - 96.0f, a);
  Float scale = select(a >= 64.0f, select(neg, Float(pow2(-64)), Float(pow2(64))), Float(1.0f));
  a = select(a >= 64.0f, a - 64.0f, a);
  for (int k : {32, 16, 8, 4, 2, 1}) {
    Bool bit = a >= static_cast<float>(k);
    scale = scale * select(bit, select(neg, Float(pow2(-k)), Float(pow2(k))), Float(1.0f));
    if (k > 1) a = select(bit, a - static_cast<float>(k), a);
  }
  return r * scale;
}
Float exp2_split(Float hi, Float lo) {
  return call_helper(ir::Origin::LocalHelper, "ExactExp2Split", {"hi", "lo"}, &exp2_split_body, hi, lo);
}

// NaN for any x, without a NaN literal: 0/0, or NaN - NaN.
Float nan_from(Float x) { return (x - x) / (x - x); }

// A logarithm's edge cases around its value |v| for positive finite x.
Float log_edges(Float x, Float v) {
  return select(x > 0.0f, select(x <= FLT_MAX, v, x), select(x == 0.0f, -1.0f / abs(x), nan_from(x)));
}

Float log2_body(Float x) { return log_edges(x, log2_split(x).x()); }
Float log_body(Float x) {
  Float2 l = log2_split(x);
  DD p = two_prod(l.x(), kLn2Hi);
  return log_edges(x, p.hi + (p.lo + (l.x() * kLn2Lo + l.y() * kLn2Hi)));
}
Float exp2_body(Float x) { return exp2_split(x, Float(0.0f)); }
Float exp_body(Float x) {
  DD p = two_prod(x, kLog2eHi);
  return exp2_split(p.hi, p.lo + x * kLog2eLo);
}
Float pow_body(Float x, Float y) {
  Float2 l = log2_split(x);
  DD t = two_prod(y, l.x());
  Float general = exp2_split(t.hi, t.lo + y * l.y());
  Float at_zero = select(y > 0.0f, Float(0.0f), select(y < 0.0f, 1.0f / abs(x), y));
  Float at_inf = select(y > 0.0f, x, select(y < 0.0f, Float(0.0f), y));
  Float r = select(x > 0.0f, select(x <= FLT_MAX, general, at_inf), select(x == 0.0f, at_zero, nan_from(x)));
  return select(x == 1.0f, Float(1.0f), select(y == 0.0f, Float(1.0f), r));
}
Float rsqrt_body(Float x) { return 1.0f / sqrt(x); }

// ---- fp16: the same functions over halves (11-bit significands, 2^-24 .. 65504), every literal a half.
namespace fp16 {
constexpr float kMax = 65504.0f, kMinNormal = 0x1p-14f;
constexpr float kMagic = 1536.0f;     // 1.5·2^10: (x + kMagic) - kMagic rounds |x| < 2^9 to an integer
constexpr float kSqrt2 = 1.4140625f;  // sqrt(2) rounded down to a half: any threshold near it serves
constexpr float kScale = 1024.0f;     // log2's reduced argument is carried scaled by it (see below)
// hi = half(c), lo = half(c - hi), from double.
struct Split {
  float hi, lo;
  explicit Split(double c) : hi(round_to_half(static_cast<float>(c))), lo(round_to_half(static_cast<float>(c - hi))) {}
};
const Split kLog2e(1.4426950408889634), kLn2(0.6931471805599453);

// log2 x as hi + lo for a positive finite half x (anything for other x).
Float2 log2_split_body(Float x) {
  // Subnormals become normal, values below 1 at least 1, then x = m·2^e with m in [1, 2) by exact
  // scaling, greatest first, and m in [sqrt(1/2), sqrt(2)).
  Bool tiny = x < kMinNormal;
  Float m = select(tiny, x * 1024.0f, x);
  Float e = select(tiny, Float(-10.0f), Float(0.0f));
  Bool below = m < 1.0f;
  m = select(below, m * 16384.0f, m);
  e = select(below, e - 14.0f, e);
  for (int k : {8, 4, 2, 1}) {
    Bool big = m >= pow2(k);
    m = select(big, m * pow2(-k), m);
    e = select(big, e + static_cast<float>(k), e);
  }
  Bool high = m > kSqrt2;
  m = select(high, m * 0.5f, m);
  e = select(high, e + 1.0f, e);
  // ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716, in double-half. Half's exponent range is
  // narrow: the low parts of s near 0 would be subnormal and lose their bits, so s and ln m are carried
  // times 2^10 (exact scalings) and only the sum with e is unscaled.
  Float num = (m - 1.0f) * kScale;  // m - 1 exact (Sterbenz)
  DD den = two_sum(m, Float(1.0f));
  Float s = num / den.hi;
  DD sd = two_prod(s, den.hi, kHalf);
  Float s_lo = (((num - sd.hi) - sd.lo) - s * den.lo) / den.hi;
  Float z = (s * s) * (1.0f / (kScale * kScale));  // s^2 unscaled: the series' tail needs no more
  // 2/3 + 2/5 z + 2/7 z^2 + 2/9 z^3, the coefficients rounded to halves (truncation below 2^-26 relative).
  auto c = [](float k) { return round_to_half(2.0f / k); };
  Float p = c(9) * z + c(7);
  p = p * z + c(5);
  p = p * z + c(3);
  DD ln = fast_two_sum(s * 2.0f, s_lo * 2.0f + s * z * p);
  DD q = two_prod(ln.hi, kLog2e.hi, kHalf);
  Float q_lo = q.lo + (ln.hi * kLog2e.lo + ln.lo * kLog2e.hi);
  DD sum = two_sum(e, q.hi * (1.0f / kScale));
  DD r = fast_two_sum(sum.hi, sum.lo + q_lo * (1.0f / kScale));
  return Float2(r.hi, r.lo);
}
Float2 log2_split(Float x) {
  return call_helper(ir::Origin::LocalHelper, "ExactLog2Split", {"x"}, &log2_split_body, x);
}

// 2^(hi + lo) for |lo| <= ulp(hi): overflow to inf, underflow through the subnormals with one rounding.
Float exp2_split_body(Float hi, Float lo) {
  Float t = select(hi > 32.0f, Float(32.0f), select(hi < -32.0f, Float(-32.0f), hi));  // NaN stays
  Float tl = select(abs(hi) <= 32.0f, lo, Float(0.0f));
  Float n = (t + kMagic) - kMagic;  // nearest integer
  Float f = t - n;                  // exact; |f| <= 1/2
  // 2^f - 1 = e^(f ln 2) - 1: Taylor to degree 5 (truncation below 2^-18 relative on |f| <= 1/2), its
  // first term with ln 2 in double-half; then 2^(f + tl) = 2^f (1 + tl ln 2) to first order in the
  // argument's low part |tl| (|tl ln 2| <= 2^-7.5), 1 added last.
  std::array<float, 6> c{};
  double term = 1;
  for (int k = 1; k <= 5; ++k) term *= std::log(2.0) / k, c[k] = round_to_half(static_cast<float>(term));
  Float q = c[5] * f + c[4];
  for (int k = 3; k >= 2; --k) q = q * f + c[k];
  Float em1 = f * kLn2.hi + (f * kLn2.lo + f * f * q);
  Float corr = tl * kLn2.hi;
  Float p = 1.0f + (em1 + (corr + em1 * corr));
  // p·2^n: first 2^±8 when |n| >= 16, then the bits of the rest (|n| <= 24 left: 2^-24 is a half), so
  // that each factor is an exact power of two and only the last product rounds (into the subnormals,
  // or to inf).
  Bool neg = n < 0.0f;
  Float a = abs(n);
  Bool far = a >= 16.0f;
  Float r = p * select(far, select(neg, Float(pow2(-8)), Float(pow2(8))), Float(1.0f));
  a = select(far, a - 8.0f, a);
  Float scale = Float(1.0f);
  for (int k : {16, 8, 4, 2, 1}) {
    Bool bit = a >= static_cast<float>(k);
    // (2^16 is no half: for n > 0 that bit means n >= 24, where 2^15 overflows the product as surely.)
    scale = scale * select(bit, select(neg, Float(pow2(-k)), Float(pow2(std::min(k, 15)))), Float(1.0f));
    if (k > 1) a = select(bit, a - static_cast<float>(k), a);
  }
  return r * scale;
}
Float exp2_split(Float hi, Float lo) {
  return call_helper(ir::Origin::LocalHelper, "ExactExp2Split", {"hi", "lo"}, &exp2_split_body, hi, lo);
}

Float log_edges(Float x, Float v) {
  return select(x > 0.0f, select(x <= kMax, v, x), select(x == 0.0f, -1.0f / abs(x), nan_from(x)));
}
Float log2_body(Float x) { return log_edges(x, log2_split(x).x()); }
Float log_body(Float x) {
  Float2 l = log2_split(x);
  DD p = two_prod(l.x(), kLn2.hi, kHalf);
  return log_edges(x, p.hi + (p.lo + (l.x() * kLn2.lo + l.y() * kLn2.hi)));
}
Float exp2_body(Float x) { return exp2_split(x, Float(0.0f)); }
Float exp_body(Float x) {
  // |x| > 32 overflows or underflows whatever its digits: clamped first, so that the split cannot overflow.
  Float c = select(x > 32.0f, Float(32.0f), select(x < -32.0f, Float(-32.0f), x));
  DD p = two_prod(c, kLog2e.hi, kHalf);
  return exp2_split(p.hi, p.lo + c * kLog2e.lo);
}
Float pow_body(Float x, Float y) {
  Float2 l = log2_split(x);
  // y·log2 x in double-half: |y| > 512 is first scaled by 2^-10 (exact), so that the split of y cannot
  // overflow, and the product scaled back (an inf product is overflow, which exp2 clamps).
  Bool big = abs(y) > 512.0f;
  DD t = two_prod(select(big, y * (1.0f / kScale), y), l.x(), kHalf);
  Float back = select(big, Float(kScale), Float(1.0f));
  Float general = exp2_split(t.hi * back, t.lo * back + y * l.y());
  Float at_zero = select(y > 0.0f, Float(0.0f), select(y < 0.0f, 1.0f / abs(x), y));
  Float at_inf = select(y > 0.0f, x, select(y < 0.0f, Float(0.0f), y));
  Float r = select(x > 0.0f, select(x <= kMax, general, at_inf), select(x == 0.0f, at_zero, nan_from(x)));
  return select(x == 1.0f, Float(1.0f), select(y == 0.0f, Float(1.0f), r));
}
}  // namespace fp16

}  // namespace

passes::ExactOpFunctions add_exact_op_helpers(ir::Module& m, Precision precision) {
  if (precision == Precision::Relaxed)
    throw std::invalid_argument(
        "exact-op mode has no relaxed form: relaxed lets a device compute each "
        "operation in fp16 or fp32, so there are no bits to agree on");
  const bool half = precision == Precision::Fp16;
  auto add1 = [&](const char* name, Float (*fp32)(Float), Float (*fp16)(Float)) {
    auto found = m.find(ir::function_key(name, {ir::Type::f32()}));
    return found ? *found : dsl::trace_function(m, name, {"x"}, half ? fp16 : fp32, ir::Origin::LocalHelper);
  };
  passes::ExactOpFunctions f;
  f.exp2 = add1("ExactExp2", &exp2_body, &fp16::exp2_body);
  f.exp = add1("ExactExp", &exp_body, &fp16::exp_body);
  f.log2 = add1("ExactLog2", &log2_body, &fp16::log2_body);
  f.log = add1("ExactLog", &log_body, &fp16::log_body);
  f.rsqrt = add1("ExactRsqrt", &rsqrt_body, &rsqrt_body);
  auto pow = m.find(ir::function_key("ExactPow", {ir::Type::f32(), ir::Type::f32()}));
  f.pow =
      pow ? *pow
          : dsl::trace_function(m, "ExactPow", {"x", "y"}, half ? &fp16::pow_body : &pow_body, ir::Origin::LocalHelper);
  return f;
}

bool calls_exact_op_helpers(const ir::Module& m, uint32_t fn) {
  static const std::array<std::string_view, 8> names{"ExactPow",  "ExactExp",   "ExactExp2",      "ExactLog",
                                                     "ExactLog2", "ExactRsqrt", "ExactLog2Split", "ExactExp2Split"};
  for (uint32_t f : passes::dependency_closure(m, {fn}))
    if (m.at(f).origin == ir::Origin::LocalHelper && std::find(names.begin(), names.end(), m.at(f).name) != names.end())
      return true;
  return false;
}

}  // namespace brdf::spec
