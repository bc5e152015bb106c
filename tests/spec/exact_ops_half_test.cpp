// tests/spec/exact_ops_half_test.cpp — exact-op mode's fp16 software pow, exp, exp2, log, log2 and rsqrt
// (evaluated with the C++ target's half semantics, ir::evaluate_half_streams, as the emitted fp16 C++
// computes them) against MPFR: the unary ones on all 65,536 halves, pow on a dense grid, within the half
// ULP bounds spec/exact_ops.h states, and C's edge cases exactly.
#include <doctest/doctest.h>
#include <mpfr.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <vector>

#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "spec/exact_ops.h"

using namespace brdf;

namespace {

// How far |got| is from |exact| in half ULPs at |exact| (subnormal spacing 2^-24 below 2^-14); a result
// whose correctly rounded half is inf must be inf.
double half_ulp_error(float got, double exact) {
  if (std::isnan(exact)) return std::isnan(got) ? 0 : INFINITY;
  const float rounded = round_to_half(static_cast<float>(exact));
  if (std::isinf(rounded) || std::isinf(got)) return got == rounded ? 0 : INFINITY;
  const int e = std::max(std::ilogb(exact == 0 ? 0x1p-14 : exact), -14);
  return std::fabs(static_cast<double>(got) - exact) / std::ldexp(1.0, e - 10);
}

// 1/sqrt(x) exactly, with C's signed zero: 1/sqrt(-0) = -inf (the helper's definition, rsqrt = 1/sqrt).
int mpfr_inverse_sqrt(mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t rnd) {
  mpfr_sqrt(r, x, rnd);
  return mpfr_ui_div(r, 1, r, rnd);
}

double mpfr_one(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), float a) {
  mpfr_t x, r;
  mpfr_inits2(64, x, r, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_flt(x, a, MPFR_RNDN);
  f(r, x, MPFR_RNDN);
  const double d = mpfr_get_d(r, MPFR_RNDN);
  mpfr_clears(x, r, static_cast<mpfr_ptr>(nullptr));
  return d;
}

struct HalfHelpers {
  ir::Module m;
  passes::ExactOpFunctions f = spec::add_exact_op_helpers(m, spec::Precision::Fp16);
  std::vector<float> operator()(uint32_t fn, const std::vector<float>& x) {
    return ir::evaluate_half_streams(m, fn, {x}, x.size())[0];
  }
  std::vector<float> operator()(uint32_t fn, const std::vector<float>& x, const std::vector<float>& y) {
    return ir::evaluate_half_streams(m, fn, {x, y}, x.size())[0];
  }
  float operator()(uint32_t fn, float x) { return (*this)(fn, std::vector<float>{x})[0]; }
  float operator()(uint32_t fn, float x, float y) {
    return (*this)(fn, std::vector<float>{x}, std::vector<float>{y})[0];
  }
};

std::vector<float> all_halves() {
  std::vector<float> v(65536);
  for (uint32_t b = 0; b < 65536; ++b) v[b] = half_to_float(static_cast<uint16_t>(b));
  return v;
}

bool same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE(
    "exact_ops_half_test: log2, log, exp2, exp and rsqrt are within their stated half ULP of MPFR on every half") {
  HalfHelpers h;
  const std::vector<float> x = all_halves();
  struct Case {
    const char* name;
    uint32_t fn;
    int (*exact)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
    double bound;
  };
  const Case cases[] = {{"log2", *h.f.log2, &mpfr_log2, 0.55},
                        {"log", *h.f.log, &mpfr_log, 0.55},
                        {"exp2", *h.f.exp2, &mpfr_exp2, 1.0},
                        {"exp", *h.f.exp, &mpfr_exp, 1.2},
                        {"rsqrt", *h.f.rsqrt, &mpfr_inverse_sqrt, 1.5}};
  for (const Case& c : cases) {
    const std::vector<float> got = h(c.fn, x);
    double worst = 0;
    float worst_x = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double err = half_ulp_error(got[i], mpfr_one(c.exact, x[i]));
      if (err > worst) worst = err, worst_x = x[i];
    }
    MESSAGE(std::string(c.name) << ": max " << worst << " half ULP at x = " << worst_x);
    CHECK_MESSAGE(worst <= c.bound, std::string(c.name));
  }
}

TEST_CASE("exact_ops_half_test: pow is within its stated half ULP of MPFR where its result is a normal half") {
  HalfHelpers h;
  // Every 3rd positive finite half for x (subnormals included), and for each 24 values of y spread so
  // that y·log2 x covers [-14, 16] (results that are normal halves), rounded to halves.
  std::vector<float> xs, ys;
  for (uint32_t b = 1; b < 0x7c00u; b += 3) {
    const float x = half_to_float(static_cast<uint16_t>(b));
    const double l2 = std::log2(static_cast<double>(x));
    if (l2 == 0) continue;
    for (int k = 0; k < 24; ++k) {
      const float y = round_to_half(static_cast<float>((-14.0 + 30.0 * (k + 0.5) / 24) / l2));
      if (std::isinf(y) || y == 0) continue;
      xs.push_back(x), ys.push_back(y);
    }
  }
  const std::vector<float> got = h(*h.f.pow, xs, ys);
  mpfr_t x, y, r;
  mpfr_inits2(64, x, y, r, static_cast<mpfr_ptr>(nullptr));
  double worst = 0;
  float worst_x = 0, worst_y = 0;
  size_t judged = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    mpfr_set_flt(x, xs[i], MPFR_RNDN);
    mpfr_set_flt(y, ys[i], MPFR_RNDN);
    mpfr_pow(r, x, y, MPFR_RNDN);
    const double exact = mpfr_get_d(r, MPFR_RNDN);
    if (std::fabs(exact) < 0x1p-14 || std::fabs(exact) > 65504) continue;
    ++judged;
    const double err = half_ulp_error(got[i], exact);
    if (err > worst) worst = err, worst_x = xs[i], worst_y = ys[i];
  }
  mpfr_clears(x, y, r, static_cast<mpfr_ptr>(nullptr));
  MESSAGE("pow: max " << worst << " half ULP at x = " << worst_x << ", y = " << worst_y << " over " << judged
                      << " pairs");
  CHECK(judged > 200000);
  CHECK(worst <= 1.1);
}

TEST_CASE("exact_ops_half_test: the edge cases are C's, in half") {
  HalfHelpers h;
  const float inf = INFINITY, nan = NAN;
  CHECK(same(h(*h.f.log2, 0.0f), -inf));
  CHECK(same(h(*h.f.log2, -0.0f), -inf));
  CHECK(std::isnan(h(*h.f.log2, -1.0f)));
  CHECK(std::isnan(h(*h.f.log, -inf)));
  CHECK(std::isnan(h(*h.f.log, nan)));
  CHECK(same(h(*h.f.log, inf), inf));
  CHECK(same(h(*h.f.log2, 1.0f), 0.0f));
  CHECK(same(h(*h.f.log2, 0x1p-24f), -24.0f));  // the least subnormal half
  CHECK(same(h(*h.f.log2, 0x1p15f), 15.0f));
  CHECK(same(h(*h.f.exp2, 10.0f), 1024.0f));
  CHECK(same(h(*h.f.exp2, 15.0f), 32768.0f));
  CHECK(same(h(*h.f.exp2, -24.0f), 0x1p-24f));                                             // exactly
  CHECK(same(h(*h.f.exp2, -20.5f), round_to_half(static_cast<float>(std::exp2(-20.5)))));  // one rounding
  CHECK(same(h(*h.f.exp2, -26.0f), 0.0f));
  CHECK(same(h(*h.f.exp2, 16.0f), inf));
  CHECK(same(h(*h.f.exp2, 15.9921875f), 65184.0f));  // the greatest half below 16: 2^x = 65181.3
  CHECK(same(h(*h.f.exp2, -inf), 0.0f));
  CHECK(same(h(*h.f.exp, inf), inf));
  CHECK(same(h(*h.f.exp, 0.0f), 1.0f));
  CHECK(same(h(*h.f.exp, 12.0f), inf));
  CHECK(same(h(*h.f.exp, -65504.0f), 0.0f));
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
  CHECK(same(h(*h.f.pow, 0.5f, 24.0f), 0x1p-24f));
  CHECK(same(h(*h.f.pow, 0.99951171875f, 65504.0f), 0.0f));  // (1 - 2^-11)^65504 = e^-32
  CHECK(same(h(*h.f.pow, 2.0f, 65504.0f), inf));
  CHECK(std::isnan(h(*h.f.pow, -2.0f, 2.0f)));
  CHECK(std::isnan(h(*h.f.pow, 2.0f, nan)));
  CHECK(same(h(*h.f.rsqrt, 0.0f), inf));
  CHECK(same(h(*h.f.rsqrt, 4.0f), 0.5f));
}

TEST_CASE("exact_ops_half_test: every literal of the half helpers is a half value") {
  // (A float literal would be rounded where it is read, and its comment would say so: not the value meant.)
  HalfHelpers h;
  size_t constants = 0;
  for (uint32_t f = 0; f < h.m.size(); ++f) {
    const ir::Graph& g = h.m.at(f).graph;
    for (ir::NodeId id = 0; id < g.size(); ++id) {
      const ir::Node& n = g.node(id);
      if (n.op != ir::Op::Const || !n.type.is_float()) continue;
      ++constants;
      CHECK_MESSAGE(round_to_half(n.value) == n.value, h.m.at(f).name << ": " << n.value);
    }
  }
  CHECK(constants > 40);
}
