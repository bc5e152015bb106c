// tests/spec/exact_ops_test.cpp — exact-op mode's software pow, exp, exp2, log, log2 and rsqrt (evaluated
// with the C++ target's float semantics, as the emitted C++ computes them) against MPFR: within the ULP
// bounds spec/exact_ops.h states, over many inputs, and C's edge cases exactly.
#include <doctest/doctest.h>
#include <mpfr.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <random>

#include "gen/ir/float_evaluator.h"
#include "spec/exact_ops.h"

using namespace brdf;

namespace {

// How far |got| is from |exact| in units of the float ULP at |exact| (subnormal spacing below FLT_MIN).
double ulp_error(float got, double exact) {
  if (std::isnan(exact)) return std::isnan(got) ? 0 : INFINITY;
  // Beyond the float range, the correctly rounded result is inf.
  if (std::isinf(static_cast<float>(exact)) || std::isinf(got)) return got == static_cast<float>(exact) ? 0 : INFINITY;
  const int e = std::max(std::ilogb(exact == 0 ? FLT_MIN : exact), -126);
  return std::fabs(static_cast<double>(got) - exact) / std::ldexp(1.0, e - 23);
}

struct Mpfr {
  mpfr_t x, y, r;
  Mpfr() { mpfr_inits2(96, x, y, r, static_cast<mpfr_ptr>(nullptr)); }
  ~Mpfr() { mpfr_clears(x, y, r, static_cast<mpfr_ptr>(nullptr)); }
  double one(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), float a) {
    mpfr_set_flt(x, a, MPFR_RNDN);
    f(r, x, MPFR_RNDN);
    return mpfr_get_d(r, MPFR_RNDN);
  }
  double pow(float a, float b) {
    mpfr_set_flt(x, a, MPFR_RNDN);
    mpfr_set_flt(y, b, MPFR_RNDN);
    mpfr_pow(r, x, y, MPFR_RNDN);
    return mpfr_get_d(r, MPFR_RNDN);
  }
};

struct Helpers {
  ir::Module m;
  passes::ExactOpFunctions f = spec::add_exact_op_helpers(m);
  ir::FloatEvaluator e{m};
  float operator()(uint32_t fn, float a) { return ir::evaluate_float(e, fn, std::vector<float>{a})[0]; }
  float operator()(uint32_t fn, float a, float b) { return ir::evaluate_float(e, fn, std::vector<float>{a, b})[0]; }
};

float random_positive(std::mt19937& rng) {  // any positive finite float, subnormals included
  return std::bit_cast<float>(static_cast<uint32_t>(rng() % 0x7f800000u));
}

}  // namespace

TEST_CASE("exact_ops_test: log2, log, exp2, exp and rsqrt are within their stated ULP of MPFR") {
  Helpers h;
  Mpfr mp;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> exp_range(-160.0f, 130.0f), near_one(0.5f, 2.0f);
  double worst_log2 = 0, worst_log = 0, worst_exp2 = 0, worst_exp = 0, worst_rsqrt = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = i % 2 ? random_positive(rng) : near_one(rng);
    worst_log2 = std::max(worst_log2, ulp_error(h(*h.f.log2, x), mp.one(&mpfr_log2, x)));
    worst_log = std::max(worst_log, ulp_error(h(*h.f.log, x), mp.one(&mpfr_log, x)));
    worst_rsqrt = std::max(worst_rsqrt, ulp_error(h(*h.f.rsqrt, x), mp.one(&mpfr_rec_sqrt, x)));
    const float t = i % 4 == 3 ? exp_range(rng) * 1e-3f : exp_range(rng);
    worst_exp2 = std::max(worst_exp2, ulp_error(h(*h.f.exp2, t), mp.one(&mpfr_exp2, t)));
    const float u = t * 0.69314718f;
    worst_exp = std::max(worst_exp, ulp_error(h(*h.f.exp, u), mp.one(&mpfr_exp, u)));
  }
  MESSAGE("max ULP: log2 " << worst_log2 << ", log " << worst_log << ", exp2 " << worst_exp2 << ", exp " << worst_exp
                           << ", rsqrt " << worst_rsqrt);
  CHECK(worst_log2 <= 1.5);
  CHECK(worst_log <= 1.5);
  CHECK(worst_exp2 <= 1.5);
  CHECK(worst_exp <= 1.5);
  CHECK(worst_rsqrt <= 1.5);
}

TEST_CASE("exact_ops_test: pow is within 5 ULP of MPFR where its result is a normal float") {
  Helpers h;
  Mpfr mp;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> base(0.0f, 4.0f), t_range(-126.0f, 126.0f), unit(0.0f, 1.0f);
  double worst = 0;
  float worst_x = 0, worst_y = 0;
  for (int i = 0; i < 200000; ++i) {
    // x anywhere (near 1 often: pow(NoH, n) with a large n), y so that |y log2 x| <= 126.
    float x = i % 3 == 0 ? 1.0f - unit(rng) * 1e-3f : i % 3 == 1 ? base(rng) : random_positive(rng);
    const double l2 = std::log2(static_cast<double>(x));
    if (l2 == 0) continue;
    const float y = static_cast<float>(t_range(rng) / l2);
    const double exact = mp.pow(x, y);
    if (std::fabs(exact) < FLT_MIN || std::fabs(exact) > FLT_MAX) continue;
    const double err = ulp_error(h(*h.f.pow, x, y), exact);
    if (err > worst) worst = err, worst_x = x, worst_y = y;
  }
  MESSAGE("max ULP: pow " << worst << " at x = " << worst_x << ", y = " << worst_y);
  CHECK(worst <= 5.0);
}

TEST_CASE("exact_ops_test: the edge cases are C's") {
  Helpers h;
  const float inf = INFINITY, nan = NAN;
  auto same = [](float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); };
  CHECK(same(h(*h.f.log2, 0.0f), -inf));
  CHECK(same(h(*h.f.log2, -0.0f), -inf));
  CHECK(std::isnan(h(*h.f.log2, -1.0f)));
  CHECK(std::isnan(h(*h.f.log, -inf)));
  CHECK(std::isnan(h(*h.f.log, nan)));
  CHECK(same(h(*h.f.log, inf), inf));
  CHECK(same(h(*h.f.log2, 1.0f), 0.0f));
  CHECK(same(h(*h.f.log2, 0x1p-149f), -149.0f));
  CHECK(same(h(*h.f.log2, 0x1p127f), 127.0f));
  CHECK(same(h(*h.f.exp2, 10.0f), 1024.0f));
  CHECK(same(h(*h.f.exp2, -149.0f), 0x1p-149f));                              // the least subnormal, exactly
  CHECK(same(h(*h.f.exp2, -140.5f), static_cast<float>(std::exp2(-140.5))));  // one rounding in the subnormals
  CHECK(same(h(*h.f.exp2, -151.0f), 0.0f));
  CHECK(same(h(*h.f.exp2, 128.0f), inf));
  CHECK(same(h(*h.f.exp2, -inf), 0.0f));
  CHECK(same(h(*h.f.exp, inf), inf));
  CHECK(same(h(*h.f.exp, 0.0f), 1.0f));
  CHECK(same(h(*h.f.exp, 89.0f), inf));
  CHECK(std::isnan(h(*h.f.exp2, nan)));
  CHECK(same(h(*h.f.pow, 0.0f, 0.0f), 1.0f));
  CHECK(same(h(*h.f.pow, nan, 0.0f), 1.0f));
  CHECK(same(h(*h.f.pow, 1.0f, nan), 1.0f));
  CHECK(same(h(*h.f.pow, 0.0f, 2.5f), 0.0f));
  CHECK(same(h(*h.f.pow, 0.0f, -2.5f), inf));
  CHECK(same(h(*h.f.pow, inf, 2.0f), inf));
  CHECK(same(h(*h.f.pow, inf, -2.0f), 0.0f));
  CHECK(same(h(*h.f.pow, 0.5f, inf), 0.0f));
  CHECK(same(h(*h.f.pow, 0.5f, -inf), inf));
  CHECK(same(h(*h.f.pow, 2.0f, 10.0f), 1024.0f));
  CHECK(same(h(*h.f.pow, 0.999f, 1e9f), 0.0f));
  CHECK(std::isnan(h(*h.f.pow, -2.0f, 2.0f)));
  CHECK(std::isnan(h(*h.f.pow, 2.0f, nan)));
  CHECK(same(h(*h.f.rsqrt, 0.0f), inf));
  CHECK(same(h(*h.f.rsqrt, 4.0f), 0.5f));
}
