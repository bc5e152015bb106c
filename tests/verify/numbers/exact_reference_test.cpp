// tests/verify/numbers/exact_reference_test.cpp — the exact reference returns correctly rounded floats: known
// values derived by hand, cancellation and double-rounding cases that float and double get wrong,
// subnormal, overflow, NaN, inf and signed-zero results, and the interval fast path agreeing with MPFR.
#include <doctest/doctest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>

#include "gen/ir/float_evaluator.h"
#include "spec/define.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/numbers/exact_reference.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
Float f_div(Float x, Float y) { return x / y; }
Float f_sqrt(Float x) { return sqrt(x); }
Float f_exp(Float x) { return exp(x); }
Float f_log(Float x) { return log(x); }
Float f_rcp(Float x) { return rcp(x); }
Float f_rsqrt(Float x) { return rsqrt(x); }
Float f_mul(Float x, Float y) { return x * y; }
Float f_add(Float x, Float y) { return x + y; }
Float f_mul3(Float a, Float b, Float c) { return a * b * c; }
Float f_squares(Float x, Float y) { return x * x - y * y; }
Float f_sum3(Float x, Float y, Float z) { return x + y - z; }
Float f_min(Float x, Float y) { return min(x, y); }
Float f_pick(Float x, Float y) { return select(x * 3 < y, sqrt(y - x * 3), sqrt(x - y)); }
Float3 f_vec(Float3 v, Float s) { return normalize(v) * s; }
Float f_pow(Float x, Float y) { return pow(x, y); }
Float f_tiny(Float x, Float y) { return x - exp(y); }

template <class R, class... A>
ir::Module traced(R (*f)(A...), std::vector<std::string> names) {
  ir::Module m;
  dsl::trace_function(m, "f", names, f, ir::Origin::Term);
  return m;
}

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// The correctly rounded scalar result of |f| at |args|, checked to be the same on every path: per sample
// (endpoint intervals, then MPFR), batched (midpoint-radius lanes first) and MPFR alone.
template <class R, class... A>
float exact(R (*f)(A...), std::vector<float> args) {
  ir::Module m = traced(f, std::vector<std::string>(sizeof...(A), "p"));
  verify::ExactReference ref(m);
  verify::ExactResult r = ref.evaluate(0, args);
  verify::ExactResult slow = ref.evaluate_mpfr(0, args);
  CHECK(test::same_bits(r.value[0], slow.value[0]));
  std::vector<std::vector<float>> streams;
  for (float a : args) streams.push_back({a});
  CHECK(test::same_bits(r.value[0], ref.evaluate_streams(0, streams, 1)[0][0]));
  return r.value[0];
}
}  // namespace

TEST_CASE("exact_reference_test: known correctly rounded values") {
  // Derived by hand from the binary expansions (and re-checked with Python's Decimal at 80 digits and
  // exact Fraction rounding): the tail after 24 significant bits, in ulps, decides.
  // 1/3 = 1.0101…01|0101…·2^-2: tail 2/3 ulp > 1/2, rounds up (IEEE 1.0f/3.0f agrees).
  CHECK(bits(exact(&f_div, {1.0f, 3.0f})) == 0x3eaaaaab);
  // sqrt(2) = 0x1.6a09e667f3bcc9p+0: tail 0.203 ulp, rounds down.
  CHECK(bits(exact(&f_sqrt, {2.0f})) == 0x3fb504f3);
  // e = 0x1.5bf0a8b145769p+1: tail 0.346 ulp, rounds down.
  CHECK(bits(exact(&f_exp, {1.0f})) == 0x402df854);
  // ln 2 = 0x1.62e42fefa39efp-1: tail 0.968 ulp, rounds up.
  CHECK(bits(exact(&f_log, {2.0f})) == 0x3f317218);
  // 1/sqrt(2) = sqrt(2)/2: sqrt(2)'s significand, exponent one lower.
  CHECK(bits(exact(&f_rsqrt, {2.0f})) == 0x3f3504f3);
}

TEST_CASE("exact_reference_test: cancellation that float evaluation gets wrong") {
  // x = 1 + 2^-12: x² − 1 = 2^-11 + 2^-24 exactly (representable). In float x² = 1 + 2^-11 + 2^-24 is a
  // tie at 1 (ulp 2^-23) and rounds to even, 1 + 2^-11, so float gives 2^-11.
  ir::Module m = traced(&f_squares, {"x", "y"});
  verify::ExactReference ref(m);
  ir::FloatEvaluator fe(m);
  const std::vector<float> args{1.0f + 0x1p-12f, 1.0f};
  CHECK(ref.evaluate(0, args).value[0] == 0x1p-11f + 0x1p-24f);
  CHECK(ir::evaluate_float(fe, 0, args)[0] == 0x1p-11f);

  // 0.1f + 0.2f − 0.3f: with 0.1f = 13421773·2^-27, 0.2f = 13421773·2^-26, 0.3f = 10066330·2^-25 the exact
  // value is (13421773 + 26843546 − 40265320)·2^-27 = −2^-27; in float 0.1f + 0.2f rounds to 0.3f and the
  // result is 0.
  ir::Module m3 = traced(&f_sum3, {"x", "y", "z"});
  verify::ExactReference ref3(m3);
  ir::FloatEvaluator fe3(m3);
  const std::vector<float> a3{0.1f, 0.2f, 0.3f};
  CHECK(bits(ref3.evaluate(0, a3).value[0]) == 0xb2000000);  // −2^-27
  CHECK(ir::evaluate_float(fe3, 0, a3)[0] == 0.0f);
  CHECK(ref3.evaluate(0, a3).value_double[0] == -0x1p-27);
}

TEST_CASE("exact_reference_test: MPFR keeps the bits that absorption would lose") {
  // 1 + 2^-298 − 1 is 2^-298 (x = y = 2^-149, z = 1: x·y + z − z); at 128 and 256 bits the sum rounds
  // to 1, the result would be 0, and both of Ziv's precisions would agree on it.
  verify::MpfrOps o;
  o.precision = 128;
  const verify::Mpfr tiny = o.mul(o.constant(0x1p-149f), o.constant(0x1p-149f));
  const verify::Mpfr r = o.sub(o.add(o.constant(1.0f), tiny), o.constant(1.0f));
  CHECK(mpfr_cmp_d(r.get(), 0x1p-298) == 0);
  CHECK_FALSE(o.inexact);
  // F_Fresnel at SpecularColor 0 and VoH = 2^-149: n = (1 + 0)/(1 − 0) = 1, g = sqrt(n² + VoH² − 1) =
  // VoH, so g − VoH = 0 and the whole product is 0. (Float evaluation flushes VoH² to 0: g = 0 gives 1.)
  const spec::Term* fresnel = nullptr;
  for (const spec::Term* t : spec::terms_in_profile(spec::Profile::Ue4))
    if (t->info.name == "F_Fresnel") fresnel = t;
  REQUIRE(fresnel != nullptr);
  spec::TracedModule tm = spec::trace_terms({fresnel});
  verify::ExactReference ref(tm.module);
  const std::vector<float> args{0.0f, 0.0f, 0.0f, 0x1p-149f};
  const verify::ExactResult slow = ref.evaluate_mpfr(tm.term_functions[0], args);
  const verify::ExactResult fast = ref.evaluate(tm.term_functions[0], args);
  for (int c = 0; c < 3; ++c) {
    CHECK(bits(slow.value[c]) == 0u);
    CHECK(bits(fast.value[c]) == 0u);
  }
}

TEST_CASE("exact_reference_test: a value next to a rounding boundary goes to MPFR") {
  // (1 + 2^-23)(1 − 2^-24)(1 + 2^-23) = 1 + 3·2^-24 − 2^-70 (expand the product): just below the midpoint
  // between 1 + 2^-23 and 1 + 2^-22, so it rounds down to 0x3f800001. The double product rounds to the
  // midpoint itself, which then ties to even, 0x3f800002: double alone is not enough here.
  ir::Module m = traced(&f_mul3, {"a", "b", "c"});
  verify::ExactReference ref(m);
  const std::vector<float> args{1.0f + 0x1p-23f, 1.0f - 0x1p-24f, 1.0f + 0x1p-23f};
  CHECK(bits(static_cast<float>(static_cast<double>(args[0]) * args[1] * args[2])) == 0x3f800002);
  CHECK_FALSE(ref.evaluate_fast(0, args).has_value());
  verify::ExactResult r = ref.evaluate(0, args);
  CHECK(bits(r.value[0]) == 0x3f800001);
  CHECK_FALSE(r.fast);
  CHECK(ref.fast_path() == 0);
  CHECK(ref.mpfr_path() == 1);
  CHECK(r.value_double[0] == 1.0 + 3 * 0x1p-24);  // 1 + 3·2^-24 − 2^-70 rounded to double
  // Away from the boundary the fast path answers and MPFR is not called.
  r = ref.evaluate(0, std::vector<float>{1.5f, 3.0f, 0.25f});
  CHECK(r.fast);
  CHECK(r.value[0] == 1.125f);
  CHECK(ref.fast_path() == 1);
  CHECK(ref.mpfr_path() == 1);
}

TEST_CASE("exact_reference_test: subnormals, overflow, NaN, inf and signed zeros") {
  // 2^-75 · 2^-75 = 2^-150: half the smallest subnormal, a tie, rounds to even (+0); 3·2^-150 ties to
  // 2^-148; 2^-150 · (1 + 2^-23) is above the tie and rounds to 2^-149.
  CHECK(bits(exact(&f_mul, {0x1p-75f, 0x1p-75f})) == 0x00000000);
  CHECK(bits(exact(&f_mul, {3 * 0x1p-76f, 0x1p-74f})) == 0x00000002);
  CHECK(bits(exact(&f_mul, {0x1p-75f, 0x1p-75f * (1 + 0x1p-23f)})) == 0x00000001);
  verify::Mpfr x(256);
  mpfr_set_ui_2exp(x.get(), 1, -150, MPFR_RNDN);
  mpfr_nextabove(x.get());
  CHECK(bits(verify::round_to_float(x)) == 0x00000001);
  // FLT_MAX + 2^103 is the tie between FLT_MAX (odd significand) and 2^128: rounds to +inf; + 2^102 stays.
  CHECK(exact(&f_add, {FLT_MAX, 0x1p103f}) == std::numeric_limits<float>::infinity());
  CHECK(exact(&f_add, {FLT_MAX, 0x1p102f}) == FLT_MAX);
  CHECK(exact(&f_mul, {0x1p100f, -0x1p100f}) == -std::numeric_limits<float>::infinity());
  // Undefined math is NaN; poles are infinities with the IEEE signs.
  CHECK(std::isnan(exact(&f_sqrt, {-1.0f})));
  CHECK(std::isnan(exact(&f_div, {0.0f, 0.0f})));
  CHECK(std::isnan(exact(&f_log, {-1.0f})));
  CHECK(exact(&f_div, {1.0f, 0.0f}) == std::numeric_limits<float>::infinity());
  CHECK(exact(&f_rcp, {-0.0f}) == -std::numeric_limits<float>::infinity());
  CHECK(exact(&f_rsqrt, {-0.0f}) == -std::numeric_limits<float>::infinity());
  CHECK(exact(&f_log, {0.0f}) == -std::numeric_limits<float>::infinity());
  CHECK(bits(exact(&f_mul, {-0.0f, 3.0f})) == 0x80000000);
  CHECK(bits(exact(&f_squares, {1.5f, 1.5f})) == 0x00000000);
  CHECK(bits(exact(&f_sqrt, {-0.0f})) == 0x80000000);
  // min(x, y) = y < x ? y : x: a NaN second operand gives x, a NaN first operand NaN.
  CHECK(exact(&f_min, {2.0f, NAN}) == 2.0f);
  CHECK(std::isnan(exact(&f_min, {NAN, 2.0f})));
  // pow(x, 0) = pow(1, y) = 1 even for NaN (C99, MPFR); a negative base to a non-integer power is NaN.
  CHECK(exact(&f_pow, {NAN, 0.0f}) == 1.0f);
  CHECK(exact(&f_pow, {1.0f, NAN}) == 1.0f);
  CHECK(std::isnan(exact(&f_pow, {-2.0f, 0.5f})));
  CHECK(exact(&f_pow, {-2.0f, 3.0f}) == -8.0f);
  // 0 − e^(−10^30): a nonzero value far below every double (and below MPFR's exponent range) keeps its
  // sign, so the result is −0.
  CHECK(bits(exact(&f_tiny, {0.0f, -1e30f})) == 0x80000000);
  CHECK(bits(exact(&f_tiny, {0.0f, -1e3f})) == 0x80000000);
  // A select decided exactly; the unused side's NaN is ignored.
  CHECK(exact(&f_pick, {1.0f, 4.0f}) == 1.0f);
  CHECK(exact(&f_pick, {2.0f, 1.0f}) == 1.0f);
  CHECK(std::isnan(exact(&f_pick, {1.0f, 3.0f})));  // 3 < 3 is false
  // A certain NaN (and a pole) is decided by the interval path itself.
  ir::Module m = traced(&f_sqrt, {"x"});
  verify::ExactReference ref(m);
  CHECK(std::isnan(ref.evaluate_fast(0, std::vector<float>{-1.0f}).value().value[0]));
  ir::Module mr = traced(&f_rcp, {"x"});
  verify::ExactReference ref_r(mr);
  CHECK(ref_r.evaluate_fast(0, std::vector<float>{0.0f}).value().value[0] == std::numeric_limits<float>::infinity());
}

TEST_CASE("exact_reference_test: vector terms and streams match per-sample evaluation") {
  ir::Module m = traced(&f_vec, {"v", "s"});
  verify::ExactReference ref(m);
  std::vector<std::vector<float>> in{{3.0f, 1.0f, 0.0f}, {4.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {5.0f, 3.0f, 1.0f}};
  auto out = ref.evaluate_streams(0, in, 3);
  auto out_d = ref.evaluate_streams_double(0, in, 3);
  REQUIRE(out.size() == 3);
  CHECK(out[0][0] == 3.0f);  // (3, 4, 0)/5 · 5
  CHECK(out[1][0] == 4.0f);
  CHECK(out[2][0] == 0.0f);
  CHECK(out[0][1] == static_cast<float>(3 / std::sqrt(3.0L)));  // (1, 1, 1)/sqrt(3) · 3 = sqrt(3)
  CHECK(out_d[0][1] == doctest::Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(std::isnan(out[0][2]));  // normalize of the zero vector
  for (size_t i = 0; i < 3; ++i) {
    verify::ExactResult r = ref.evaluate(0, std::vector<float>{in[0][i], in[1][i], in[2][i], in[3][i]});
    for (int c = 0; c < 3; ++c) CHECK(test::same_bits(r.value[c], out[c][i]));
  }
}

TEST_CASE("exact_reference_test: the fast path agrees with MPFR on random inputs of every UE4 term") {
  constexpr size_t kSamples = 10000;
  auto terms = spec::terms_in_profile(spec::Profile::Ue4);
  spec::TracedModule tm = spec::trace_terms(terms);
  verify::ExactReference ref(tm.module);
  size_t fast = 0, total = 0, disagree = 0;
  for (size_t k = 0; k < terms.size(); ++k) {
    auto in = test::random_streams(terms[k]->info, kSamples, 1000 + k);
    std::vector<float> args(in.size());
    for (size_t i = 0; i < kSamples; ++i) {
      for (size_t s = 0; s < in.size(); ++s) args[s] = in[s][i];
      auto f = ref.evaluate_fast(tm.term_functions[k], args);
      ++total;
      if (!f) continue;
      ++fast;
      verify::ExactResult slow = ref.evaluate_mpfr(tm.term_functions[k], args);
      for (int c = 0; c < f->width; ++c) {
        const bool same = test::same_bits(f->value[c], slow.value[c]);
        const double ulp =
            std::max(std::fabs(static_cast<double>(std::nextafter(f->value[c], INFINITY)) - f->value[c]), 0x1p-149);
        const bool close =
            !std::isfinite(f->value[c]) || std::fabs(f->value_double[c] - slow.value_double[c]) <= ulp * 0x1p-16;
        if ((!same || !close) && disagree++ < 5)
          MESSAGE(terms[k]->info.name << " sample " << i << " component " << c << ": fast " << f->value[c] << " ("
                                      << f->value_double[c] << ") vs MPFR " << slow.value[c] << " ("
                                      << slow.value_double[c] << ")");
      }
    }
  }
  MESSAGE("fast path decided " << fast << " of " << total << " samples");
  CHECK(disagree == 0);
  CHECK(fast > total * 9 / 10);
  CHECK(verify::ExactReference::thread_safe());
}
