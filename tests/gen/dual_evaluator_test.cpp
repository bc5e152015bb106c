// tests/gen/dual_evaluator_test.cpp — gen/ir/dual_evaluator.h: values and partial derivatives against
// derivatives worked by hand, through helpers, branches, vectors and the transcendental ops.
#include "gen/ir/dual_evaluator.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "spec/dsl.h"
#include "spec/registry.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
Float f_poly(Float x, Float y) { return x * y + sqrt(x) / y; }
Float f_trans(Float x, Float y) { return pow(x, y) + exp2(x) * log(y); }
Float f_branch(Float x, Float y) { return max(x, y) * min(x, y) + select(x < y, x, y * y); }
Float f_vec(Float3 v, Float s) { return dot(normalize(v), Float3(1, 0, 0)) * s; }

template <class R, class... A>
std::vector<ir::Dual> grad(R (*f)(A...), std::vector<float> args) {
  ir::Module m;
  const uint32_t fn = trace_function(m, "f", std::vector<std::string>(sizeof...(A), "p"), f, ir::Origin::Term);
  ir::DualEvaluator e(m);
  return ir::evaluate_dual(e, fn, args);
}
}  // namespace

TEST_CASE("dual_evaluator_test: products, quotients and sqrt by the chain rule") {
  const double x = 0.25, y = 0.5;
  const ir::Dual r = grad(&f_poly, {0.25f, 0.5f})[0];
  CHECK(r.v == doctest::Approx(x * y + std::sqrt(x) / y));
  CHECK(r.d[0] == doctest::Approx(y + 0.5 / (std::sqrt(x) * y)));  // d/dx
  CHECK(r.d[1] == doctest::Approx(x - std::sqrt(x) / (y * y)));    // d/dy
  CHECK(r.d[2] == 0);
}

TEST_CASE("dual_evaluator_test: pow, exp2 and log") {
  const double x = 0.75, y = 1.5;
  const ir::Dual r = grad(&f_trans, {0.75f, 1.5f})[0];
  CHECK(r.v == doctest::Approx(std::pow(x, y) + std::exp2(x) * std::log(y)));
  CHECK(r.d[0] == doctest::Approx(y * std::pow(x, y - 1) + std::exp2(x) * std::numbers::ln2 * std::log(y)));
  CHECK(r.d[1] == doctest::Approx(std::pow(x, y) * std::log(x) + std::exp2(x) / y));
}

TEST_CASE("dual_evaluator_test: min, max and select take the derivative of the branch the value takes") {
  // x < y: max = y, min = x, select = x: f = y·x + x, df/dx = y + 1, df/dy = x.
  const ir::Dual a = grad(&f_branch, {0.25f, 0.5f})[0];
  CHECK(a.d[0] == doctest::Approx(1.5));
  CHECK(a.d[1] == doctest::Approx(0.25));
  // x > y: f = x·y + y², df/dx = y, df/dy = x + 2y.
  const ir::Dual b = grad(&f_branch, {0.5f, 0.25f})[0];
  CHECK(b.d[0] == doctest::Approx(0.25));
  CHECK(b.d[1] == doctest::Approx(1.0));
}

TEST_CASE("dual_evaluator_test: a float3 parameter seeds three inputs") {
  // f = v.x / |v| · s at v = (3, 4, 0), s = 2: df/dv.x = s·(1/|v| − v.x²/|v|³) = 2·(1/5 − 9/125) = 0.256.
  const ir::Dual r = grad(&f_vec, {3, 4, 0, 2})[0];
  CHECK(r.v == doctest::Approx(1.2));
  CHECK(r.d[0] == doctest::Approx(0.256));
  CHECK(r.d[1] == doctest::Approx(2 * (-3.0 * 4.0 / 125)));
  CHECK(r.d[2] == 0);
  CHECK(r.d[3] == doctest::Approx(0.6));
}

TEST_CASE("dual_evaluator_test: D_GGX's gradient as derived by hand") {
  const spec::Term& t = *spec::find_terms(spec::Profile::Ue5, "D_GGX").at(0);  // D_GGX(a2, NoH)
  ir::Module m;
  const uint32_t fn = t.trace(m);
  ir::DualEvaluator e(m);
  const double a2 = 0.0625, noh = 0.875;
  const ir::Dual r = ir::evaluate_dual(e, fn, std::vector<float>{0.0625f, 0.875f})[0];
  const double d = (noh * a2 - noh) * noh + 1, pi = static_cast<float>(std::numbers::pi);
  CHECK(r.v == doctest::Approx(a2 / (pi * d * d)));
  CHECK(r.d[0] == doctest::Approx(1 / (pi * d * d) - 2 * a2 * noh * noh / (pi * d * d * d)));
  CHECK(r.d[1] == doctest::Approx(-2 * a2 * (2 * noh * (a2 - 1)) / (pi * d * d * d)));
}
