// tests/verify/stability/classify_test.cpp — the classifier on functions of known behaviour (issue 13):
// (1 + x) − 1 near 0 is unstable; 1/x near 0 is ill-conditioned but stable; x·y is neither; a formula
// that is NaN at one point only is found there (random inputs miss it) and classified.
#include "verify/stability/classify.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <random>

#include "gen/ir/float_evaluator.h"
#include "spec/define.h"
#include "spec/registry.h"
#include "verify/numbers/exact_reference.h"
#include "verify/stability/singular_points.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
Float cancel(Float x) { return (1.0f + x) - 1.0f; }
Float reciprocal(Float NoV) { return 1.0f / NoV; }
Float product(Float x, Float y) { return x * y; }
Float removable(Float x) { return (x - 0.3f) / (x - 0.3f); }

const spec::TermFamily kTest{spec::Family::Diffuse};

struct Probe {
  spec::Term term;
  ir::Module m;
  uint32_t fn;
  explicit Probe(spec::Term t) : term(std::move(t)), fn(term.trace(m)) {}
  verify::StabilityVerdict at(std::vector<float> args) {
    ir::FloatEvaluator fe(m);
    ir::DualEvaluator de(m);
    verify::ExactReference exact(m);
    const float computed = ir::evaluate_float(fe, fn, args)[0];
    const verify::Condition c = verify::condition_numbers(de, fn, term.info, args)[0];
    return verify::classify(computed, exact.evaluate(fn, args).value[0], c, verify::rounding_operations(m, fn), true);
  }
};
}  // namespace

TEST_CASE("classify_test: (1 + x) - 1 near 0 is unstable, away from 0 it is fine") {
  Probe p(spec::define_term(kTest("cancel", {}, {spec::weight("x", -1, 1)}), &cancel));
  const verify::StabilityVerdict near = p.at({1e-8f});  // 1 + 1e-8 rounds to 1: the result is 0, the exact 1e-8
  CHECK(near.classification == verify::Classification::Unstable);
  CHECK(near.error_ulps > 100000000);
  CHECK(near.explained_ulps == 3);  // two roundings, κ_rel = 1, and the final rounding
  CHECK(p.at({0.75f}).classification == verify::Classification::None);
}

TEST_CASE("classify_test: 1/NoV near 0 is ill-conditioned but stable") {
  Probe p(spec::define_term(kTest("reciprocal", {}, {spec::cosine("NoV", spec::Semantic::NoV)}), &reciprocal));
  const verify::StabilityVerdict near = p.at({1e-6f});
  CHECK(near.classification == verify::Classification::IllConditioned);
  CHECK(near.error_ulps == 0);  // IEEE division is correctly rounded
  CHECK_FALSE(near.unstable);
  ir::DualEvaluator de(p.m);
  const verify::Condition c = verify::condition_numbers(de, p.fn, p.term.info, std::vector<float>{1e-6f})[0];
  CHECK(c.relative == doctest::Approx(1));    // relative to its own rounding, 1/x is benign
  CHECK(c.renderer == doctest::Approx(1e6));  // an absolute error of one rounding of 1 in NoV is not
  CHECK(p.at({0.5f}).classification == verify::Classification::None);
}

TEST_CASE("classify_test: x * y is neither, near 0 too") {
  Probe p(spec::define_term(kTest("product", {}, {spec::weight("x", 0, 1), spec::weight("y", 0, 1)}), &product));
  for (const std::vector<float>& args : {std::vector<float>{0.3f, 0.7f}, {1e-6f, 0.5f}, {1e-30f, 1e-8f}}) {
    CAPTURE(args[0]);
    const verify::StabilityVerdict v = p.at(args);
    CHECK(v.classification == verify::Classification::None);
    CHECK(v.error_ulps == 0);
  }
}

TEST_CASE("classify_test: a formula that is NaN at one float only is found there, not by random inputs") {
  Probe p(spec::define_term(kTest("removable", {}, {spec::weight("x", 0, 1)}), &removable));
  ir::FloatEvaluator fe(p.m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1);
  int nans = 0;
  for (int i = 0; i < 65536; ++i) nans += std::isnan(ir::evaluate_float(fe, p.fn, std::vector<float>{u(rng)})[0]);
  CHECK(nans == 0);
  const std::vector<verify::SingularPoint> points = verify::singular_points(p.term, std::vector<float>{0.5f});
  REQUIRE(points.size() == 1);
  CHECK(std::bit_cast<uint32_t>(points[0].args[0]) == std::bit_cast<uint32_t>(0.3f));  // x - 0.3f is 0 there
  CHECK(points[0].operand == "divisor of /");
  const verify::StabilityVerdict v = p.at(points[0].args);
  CHECK(v.classification == verify::Classification::IllConditioned);  // 0/0: the formula has no value there
  CHECK(std::isnan(ir::evaluate_float(fe, p.fn, points[0].args)[0]));
}

TEST_CASE("classify_test: a term's guarded operands: Vis_Neumann's divisor and D_GGX's are where they should be") {
  // D_GGX (ue5: a2, NoH): d = (NoH·a2 − NoH)·NoH + 1 is never 0 in the domain (it is a2 at NoH = 1): no point.
  const spec::Term& d_ggx = *spec::find_terms(spec::Profile::Ue5, "D_GGX").at(0);
  CHECK(verify::singular_points(d_ggx, std::vector<float>{0.0625f, 0.5f}).empty());
  // ...but with a2 = 0 it is 0 at NoH = 1, the domain's end.
  const std::vector<verify::SingularPoint> at_zero = verify::singular_points(d_ggx, std::vector<float>{0.0f, 0.5f});
  REQUIRE(at_zero.size() == 1);
  CHECK(at_zero[0].args == std::vector<float>{0.0f, 1.0f});
}

TEST_CASE("classify_test: in fp16 (unit roundoff 2^-11) κ = 200 leaves under 4 bits: ill-conditioned, in fp32 not") {
  // 1/NoV at NoV = 1/200: the renderer's κ is 200 (an absolute error of one rounding of 1 in NoV).
  verify::Condition c;
  c.value = 200, c.relative = 1, c.renderer = 200;
  verify::StabilityLimits fp16;
  fp16.unit_roundoff = 0x1p-11;
  const verify::StabilityVerdict half = verify::classify(200, 200, c, 1, true, fp16, true);
  CHECK(half.classification == verify::Classification::IllConditioned);
  CHECK(verify::classify(200, 200, c, 1, true).classification == verify::Classification::None);  // fp32's 2^-24
  // Halves in [128, 256) are 0.125 apart, floats 2^-16: 200.125 is one half ULP from 200, and 8192 float ULPs.
  CHECK(verify::classify(200.125f, 200, c, 1, true, fp16, true).error_ulps == 1);
  CHECK(verify::classify(200.125f, 200, c, 1, true).error_ulps == 8192);
}
