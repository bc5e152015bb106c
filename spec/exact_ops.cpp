// spec/exact_ops.cpp — the exact-op helpers (see exact_ops.h for what they guarantee).
#include "spec/exact_ops.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <string_view>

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
// Veltkamp's split of a float into two 12-bit halves, and Dekker's exact product a·b = p + e (no FMA).
DD split(Float a) {
  Float t = a * 4097.0f;
  Float hi = t - (t - a);
  return {hi, a - hi};
}
DD two_prod(Float a, Float b) {
  Float p = a * b;
  DD x = split(a), y = split(b);
  return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
}
// The same with a constant b, whose split is computed here (in float, as the DSL would: this file is
// built with -ffp-contract=off) rather than in every target.
DD two_prod(Float a, float b) {
  const float t = b * 4097.0f, b_hi = t - (t - b), b_lo = b - b_hi;
  Float p = a * b;
  DD x = split(a);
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

}  // namespace

passes::ExactOpFunctions add_exact_op_helpers(ir::Module& m) {
  auto add1 = [&](const char* name, Float (*body)(Float)) {
    auto found = m.find(ir::function_key(name, {ir::Type::f32()}));
    return found ? *found : dsl::trace_function(m, name, {"x"}, body, ir::Origin::LocalHelper);
  };
  passes::ExactOpFunctions f;
  f.exp2 = add1("ExactExp2", &exp2_body);
  f.exp = add1("ExactExp", &exp_body);
  f.log2 = add1("ExactLog2", &log2_body);
  f.log = add1("ExactLog", &log_body);
  f.rsqrt = add1("ExactRsqrt", &rsqrt_body);
  auto pow = m.find(ir::function_key("ExactPow", {ir::Type::f32(), ir::Type::f32()}));
  f.pow = pow ? *pow : dsl::trace_function(m, "ExactPow", {"x", "y"}, &pow_body, ir::Origin::LocalHelper);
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
