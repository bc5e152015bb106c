// tests/verify/numbers/vulkan_interval_test.cpp — the Vulkan acceptance intervals on hand-derived cases (each
// expected end is derived in a comment, in units of the float grid at that value), and a traced IR
// function whose interval holds the C++ float result on 1000 random inputs.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

// GCC 12 false positive: it cannot see that a node's width is at most 4 in Evaluator's Construct loop
// once inlined with a 12-byte T (-Wstringop-overflow on Value::c). The code is correct.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#include "gen/ir/evaluator.h"
#include "gen/ir/float_evaluator.h"
#pragma GCC diagnostic pop
#include "spec/dsl.h"
#include "verify/numbers/vulkan_interval.h"

using namespace brdf;
using namespace brdf::verify;
using I = FloatInterval;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
float from_bits(uint32_t b) { return std::bit_cast<float>(b); }
float steps(float x, int n) {  // n floats up (n > 0) or down
  for (int i = 0; i < (n < 0 ? -n : n); ++i) x = std::nextafter(x, n < 0 ? -kInf : kInf);
  return x;
}
const VulkanIntervalOps kOps{};
I pt(float v) { return I::point(v); }
}  // namespace

TEST_CASE("vulkan_interval_test: contains() and signed zero") {
  CHECK(I{0.0f, 0.0f}.contains(-0.0f));
  CHECK(I{-0.0f, -0.0f}.contains(0.0f));
  CHECK(I{0.0f, 1.0f}.contains(-0.0f));
  CHECK_FALSE(I{0.0f, 1.0f}.contains(std::nanf("")));
  CHECK_FALSE(I{1.0f, 2.0f}.contains(steps(2.0f, 1)));
  CHECK(I::anything().contains(std::nanf("")));
  // lavapipe's max(-0, +0) is +0, C++'s is -0: the interval [±0, ±0] accepts both.
  I m = kOps.max(pt(-0.0f), pt(0.0f));
  CHECK(m.contains(0.0f));
  CHECK(m.contains(-0.0f));
}

TEST_CASE("vulkan_interval_test: correctly rounded ops give [RD, RU] of the exact result") {
  // 1 + 2^-24 lies halfway between 1 and 1 + 2^-23: both neighbours are allowed.
  I s = kOps.add(pt(1.0f), pt(0x1p-24f));
  CHECK(s.lo == 1.0f);
  CHECK(s.hi == 1.0f + 0x1p-23f);
  // 1 - 2^-60 is just below 1: RD is the float below 1 (1 - 2^-24), RU is 1.
  I d = kOps.sub(pt(1.0f), pt(0x1p-60f));
  CHECK(d.lo == 1.0f - 0x1p-24f);
  CHECK(d.hi == 1.0f);
  // 3 * 5 = 15 exactly; mixed-sign interval product: [-1, 2] * [3, 4] = [-4, 8].
  CHECK(kOps.mul(pt(3), pt(5)).lo == 15.0f);
  I p = kOps.mul(I{-1, 2}, I{3, 4});
  CHECK(p.lo == -4.0f);
  CHECK(p.hi == 8.0f);
  I a = kOps.abs(I{-3, 2});
  CHECK(a.lo == 0.0f);
  CHECK(a.hi == 3.0f);
}

TEST_CASE("vulkan_interval_test: division is 2.5 ULP inside the divisor range, any outside") {
  // 1/3 = 11184810.67 * 2^-25 (the grid in [0.25, 0.5) is 2^-25). Floats within 2.5 ULP: k * 2^-25 with
  // k in [11184808.17, 11184813.17], i.e. k = 11184809 .. 11184813 = 0x3EAAAAA9 .. 0x3EAAAAAD. The
  // correctly rounded 1.0f/3.0f is 0x3EAAAAAB (k = 11184811), so those are 2 steps either side of it.
  I q = kOps.div(pt(1), pt(3));
  CHECK_FALSE(q.any);
  CHECK(q.lo == from_bits(0x3EAAAAA9));
  CHECK(q.hi == from_bits(0x3EAAAAAD));
  const float rn = 1.0f / 3.0f;
  CHECK(q.lo == steps(rn, -2));
  CHECK(q.hi == steps(rn, 2));
  // |y| outside [2^-126, 2^126], or a divisor interval reaching 0: any.
  CHECK(kOps.div(pt(1), pt(0x1p-127f)).any);
  CHECK(kOps.div(pt(1), pt(0x1p127f)).any);
  CHECK(kOps.div(pt(1), I{-1, 1}).any);
  CHECK_FALSE(kOps.div(pt(1), I{0x1p-126f, 0x1p126f}).any);
  CHECK(kOps.rcp(pt(0)).any);
  VulkanIntervalOps half{};
  half.fp16 = true;
  CHECK(half.div(pt(1), pt(0x1p-15f)).any);  // fp16 range is [2^-14, 2^14]
}

TEST_CASE("vulkan_interval_test: exp2 allows 3 + 2|x| ULP") {
  // exp2(0) = 1 exactly; 3 ULP with ulp(1) = 2^-23 (the spacing in 1's binade).
  I e0 = kOps.exp2(pt(0));
  CHECK(e0.lo == 1.0f - 3 * 0x1p-23f);
  CHECK(e0.hi == 1.0f + 3 * 0x1p-23f);
  // exp2(10) = 1024 exactly; 3 + 2*10 = 23 ULP of ulp(1024) = 2^(10-23) = 2^-13.
  I e10 = kOps.exp2(pt(10));
  CHECK(e10.lo == 1024.0f - 23 * 0x1p-13f);
  CHECK(e10.hi == 1024.0f + 23 * 0x1p-13f);
  // fp16: 1 + 2|x| ULP; at 0 one ULP of half's 1, 2^-10.
  VulkanIntervalOps half{};
  half.fp16 = true;
  I h = half.exp2(pt(0));
  CHECK(h.lo == 1.0f - 0x1p-10f);
  CHECK(h.hi == 1.0f + 0x1p-10f);
  CHECK(kOps.exp2(pt(-kInf)).any);  // unbounded ULP count
}

TEST_CASE("vulkan_interval_test: log2 is absolute 2^-21 inside [0.5, 2], 3 ULP outside") {
  // log2(1.5) = 0.5849625007 = 9814042.2265 * 2^-24 (grid 2^-24 in [0.5, 1)). Within 2^-21 = 8 * 2^-24:
  // k in [9814034.23, 9814050.23], i.e. k = 9814035 .. 9814050.
  I l = kOps.log2(pt(1.5f));
  CHECK(l.lo == std::ldexp(9814035.0f, -24));
  CHECK(l.hi == std::ldexp(9814050.0f, -24));
  // log2(8) = 3 exactly, outside [0.5, 2]: 3 ULP of ulp(3) = 2^-22.
  I l8 = kOps.log2(pt(8));
  CHECK(l8.lo == 3.0f - 3 * 0x1p-22f);
  CHECK(l8.hi == 3.0f + 3 * 0x1p-22f);
  CHECK(kOps.log2(I{-1, 2}).any);
  CHECK(kOps.log(pt(0)).any);
}

TEST_CASE("vulkan_interval_test: pow is inherited from exp2(y * log2(x)) and made symmetric") {
  // log2(2) = 1 inside [0.5, 2]: [1 - 2^-21, 1 + 2^-21]. Times 3 (exact): [3 - 3*2^-21, 3 + 3*2^-21].
  // exp2 of that: exact ends 8 * 2^(+-3*2^-21) = 8 +- 8.318 * 2^-20, with n = 3 + 2*3.0000014 = 9.0000029
  // ULP: above 8 the ULP is 2^-20, so Fmax = RD(8 + 17.318 * 2^-20) = 8 + 17 * 2^-20; below 8 the ULP is
  // 2^-21, so Fmin = RU(8 - 8.318 * 2^-20 - 9 * 2^-21) = 8 - 12.5 * 2^-20. The exact pow(2, 3) = 8, so
  // E = max(12.5, 17) * 2^-20 and the bound is [8 - 17 * 2^-20, 8 + 17 * 2^-20].
  I p = kOps.pow(pt(2), pt(3));
  CHECK_FALSE(p.any);
  CHECK(p.contains(8.0f));
  CHECK(p.lo == 8.0f - 17 * 0x1p-20f);
  CHECK(p.hi == 8.0f + 17 * 0x1p-20f);
  CHECK(8.0f - p.lo == p.hi - 8.0f);
  CHECK(kOps.pow(pt(-2), pt(2)).any);  // undefined for x < 0
  CHECK(kOps.pow(pt(0), pt(0)).any);   // undefined for x = 0, y <= 0
  CHECK(kOps.pow(pt(0), pt(2)).any);   // log2(0) in the inherited formula is undefined
}

TEST_CASE("vulkan_interval_test: sqrt is inherited from 1.0 / inversesqrt(x)") {
  // inversesqrt(4) = 0.5, 2 ULP with ulp(0.5) = 2^-24 (below 0.5 the grid is 2^-25):
  // [0.5 - 2^-23, 0.5 + 2^-23]. 1.0 / that, exact ends 2/(1 +- 2^-22) = 2 -+ 2^-21 (+ 2^-43):
  // lower 2 - 4*2^-23 - 2.5*2^-23 -> RU = 2 - 6*2^-23; upper 2 + 2*2^-22 + 2.5*2^-22 -> RD = 2 + 4*2^-22.
  // Exact sqrt(4) = 2: E = max(3, 4) * 2^-22, so the bound is [2 - 2^-20, 2 + 2^-20].
  I s = kOps.sqrt(pt(4));
  CHECK(s.lo == 2.0f - 0x1p-20f);
  CHECK(s.hi == 2.0f + 0x1p-20f);
  CHECK(kOps.sqrt(I{-1, 4}).any);  // NaN possible
  CHECK(kOps.sqrt(pt(0)).any);     // 1/inversesqrt(0) is undefined
}

TEST_CASE("vulkan_interval_test: lerp is inherited from the mix formula") {
  // lerp(1, 0, t) with t = 1/3f = 11184811 * 2^-25: exact 1 - t = 22369621 * 2^-25, between the floats
  // 11184810 * 2^-24 and 11184811 * 2^-24 (grid 2^-24 in [0.5, 1)). Both formulas round 1 - t once, so
  // F = those two neighbours, each 2^-25 from the exact value: E = 2^-25 and no float is added.
  I l = kOps.lerp(pt(1), pt(0), pt(1.0f / 3.0f));
  CHECK(l.lo == from_bits(0x3F2AAAAA));
  CHECK(l.hi == from_bits(0x3F2AAAAB));
  // lerp(1, 1 + 2^-23, 0.5): exact 1 + 2^-24, halfway; both forms give [1, 1 + 2^-23].
  I h = kOps.lerp(pt(1), pt(1.0f + 0x1p-23f), pt(0.5f));
  CHECK(h.lo == 1.0f);
  CHECK(h.hi == 1.0f + 0x1p-23f);
  // inf * (1 - 1) is NaN in the formula: any.
  CHECK(kOps.lerp(pt(kInf), pt(0), pt(1)).any);
  // Both float evaluations (GLSL's mix and lavapipe's a + t(b - a)) lie inside on random operands.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-4, 4), ut(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const float a = u(rng), b = u(rng), t = ut(rng);
    I r = kOps.lerp(pt(a), pt(b), pt(t));
    CHECK(r.contains(a * (1 - t) + b * t));
    CHECK(r.contains(a + t * (b - a)));
  }
}

TEST_CASE("vulkan_interval_test: NaN anywhere allows any result") {
  CHECK(kOps.mul(pt(0), pt(kInf)).any);
  CHECK(kOps.mul(I{0, 1}, I{1, kInf}).any);
  CHECK(kOps.add(pt(kInf), pt(-kInf)).any);
  CHECK(kOps.sub(pt(kInf), pt(kInf)).any);
  CHECK(kOps.constant(std::nanf("")).any);
  // An any operand propagates, except through the side a select does not take.
  CHECK(kOps.add(I::anything(), pt(1)).any);
  const IntervalBool yes{true, false};
  CHECK_FALSE(kOps.select(yes, pt(1), I::anything()).any);
}

TEST_CASE("vulkan_interval_test: comparisons and select") {
  IntervalBool c = kOps.lt(I{0, 2}, pt(1));
  CHECK(c.can_be_true);
  CHECK(c.can_be_false);
  I s = kOps.select(c, I{5, 6}, I{1, 2});
  CHECK(s.lo == 1.0f);
  CHECK(s.hi == 6.0f);
  IntervalBool t = kOps.lt(I{0, 0.5f}, pt(1));
  CHECK(t.can_be_true);
  CHECK_FALSE(t.can_be_false);
  CHECK(kOps.select(t, I{5, 6}, I{1, 2}).lo == 5.0f);
  IntervalBool e = kOps.eq(pt(-0.0f), pt(0.0f));
  CHECK(e.can_be_true);
  CHECK_FALSE(e.can_be_false);
  IntervalBool n = kOps.ne(I{0, 1}, pt(1));
  CHECK(n.can_be_true);
  CHECK(n.can_be_false);
  CHECK(kOps.le(I::anything(), pt(0)).can_be_false);
}

TEST_CASE("vulkan_interval_test: denormals may be flushed to zero") {
  // 2^-100 * 2^-30 = 2^-130, subnormal: the interval also holds 0.
  I m = kOps.mul(pt(0x1p-100f), pt(0x1p-30f));
  CHECK(m.lo == 0.0f);
  CHECK(m.hi == 0x1p-130f);
  I in = input_interval(-0x1p-140f, kOps);
  CHECK(in.lo == -0x1p-140f);
  CHECK(in.hi == 0.0f);
  VulkanIntervalOps strict{};
  strict.allow_denorm_flush = false;
  CHECK(input_interval(0x1p-140f, strict).lo == 0x1p-140f);
  // fp16: 2^-16 is a half subnormal (the smallest half normal is 2^-14).
  VulkanIntervalOps half{};
  half.fp16 = true;
  CHECK(input_interval(0x1p-16f, half).lo == 0.0f);
  // fp16 conversion of 0.1 (not a half): its two half neighbours, 0x2E66 and 0x2E67 = 1638 and 1639 * 2^-14.
  I h = input_interval(0.1f, half);
  CHECK(h.lo == std::ldexp(1638.0f, -14));
  CHECK(h.hi == std::ldexp(1639.0f, -14));
}

namespace {
using dsl::Float;
using dsl::Float3;
// A small BRDF-shaped function touching most ops.
Float tiny_brdf(Float a2, Float NoH, Float VoH, Float3 n) {
  Float d = (NoH * a2 - NoH) * NoH + 1;
  Float D = a2 / (dsl::PI * d * d);
  Float F = lerp(Float(0.04f), Float(1.0f), exp2((-5.55473f * VoH - 6.98316f) * VoH));
  Float k = sqrt(a2) * 0.5f;
  Float G = NoH / (NoH * (1 - k) + k);
  Float3 nn = normalize(n);
  Float s = select(VoH > 0.5f, saturate(nn.x()), abs(nn.y()) + length(n) * 0.01f);
  return D * F * G + pow(VoH, 2.5f) + s * log2(1 + NoH) + max(rcp(a2), exp(-a2)) * 0.001f;
}
}  // namespace

TEST_CASE("vulkan_interval_test: a traced IR function's interval holds its float result") {
  ir::Module m;
  const uint32_t fn = dsl::trace_function(m, "tiny_brdf", {"a2", "NoH", "VoH", "n"}, &tiny_brdf, ir::Origin::Term);
  ir::FloatEvaluator fe(m);
  ir::Evaluator<VulkanIntervalOps> ie(m);
  VulkanIntervalOps half{};
  half.fp16 = true;
  ir::Evaluator<VulkanIntervalOps> he(m, half);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> ua2(0.01f, 1), unoh(0.1f, 1), uvoh(0.05f, 1), un(-1, 1), unz(0.5f, 1);
  int contained = 0, contained16 = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::vector<float> in{ua2(rng), unoh(rng), uvoh(rng), un(rng), un(rng), unz(rng)};
    const float f = ir::evaluate_float(fe, fn, in)[0];
    auto run = [&](ir::Evaluator<VulkanIntervalOps>& e, const VulkanIntervalOps& o) {
      std::vector<ir::Evaluator<VulkanIntervalOps>::V> args(4);
      for (int p = 0; p < 3; ++p) args[p].c[0] = input_interval(in[p], o);
      for (int c = 0; c < 3; ++c) args[3].c[c] = input_interval(in[3 + c], o);
      return e.run(fn, args).c[0];
    };
    const I r = run(ie, kOps);
    REQUIRE_FALSE(r.any);
    CHECK(r.hi - r.lo <= 1e-4f * std::fabs(f));  // tight: a few hundred ULP at most
    if (r.contains(f))
      ++contained;
    else
      FAIL_CHECK("float result " << f << " outside [" << r.lo << ", " << r.hi << "]");
    // The fp32 result also lies in the (wider) fp16 interval: every fp16 bound is coarser.
    if (run(he, half).contains(f)) ++contained16;
  }
  CHECK(contained == 1000);
  CHECK(contained16 == 1000);
}
