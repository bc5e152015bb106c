// tests/gen/half_semantics_test.cpp — brdf::half rounds after every operation (not once at the end, as
// float arithmetic rounded to half would, or GCC's _Float16 with excess precision may), and the IR's fp16
// evaluator is the same arithmetic.
#include <doctest/doctest.h>

#include <cmath>

#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "spec/dsl.h"

using namespace brdf;

namespace {
dsl::Float sum3(dsl::Float a, dsl::Float b, dsl::Float c) { return a + b + c; }
}  // namespace

TEST_CASE("half_semantics_test: every operation rounds to half, ties to even") {
  // 1 + 2^-11 is a tie between 1 and 1 + 2^-10: it rounds to the even 1, twice; in float then rounded
  // once, 1 + 2^-11 + 2^-11 is 1 + 2^-10 exactly.
  const float u = std::ldexp(1.0f, -11);
  const half one(1.0f), h(u);
  CHECK(float(one + h) == 1.0f);
  CHECK(float(one + h + h) == 1.0f);
  CHECK(round_to_half(1.0f + u + u) == 1.0f + 2 * u);
  // A product: (1 + 2^-10)^2 = 1 + 2^-9 + 2^-20 rounds to 1 + 2^-9.
  const half a(1.0f + 2 * u);
  CHECK(float(a * a) == 1.0f + 4 * u);
  // Division and sqrt are the correctly rounded half results; overflow gives inf, tiny values subnormals.
  CHECK(float(half(1.0f) / half(3.0f)) == round_to_half(1.0f / 3.0f));
  CHECK(float(sqrt(half(2.0f))) == round_to_half(std::sqrt(2.0f)));
  CHECK(float(half(256.0f) * half(256.0f)) == INFINITY);
  CHECK(float(half(std::ldexp(1.0f, -14)) * half(0.5f)) == std::ldexp(1.0f, -15));
  // Composites round after each step: rsqrt(x) = rcp(sqrt(x)), lerp = a + (b - a) * t.
  CHECK(float(rsqrt(half(3.0f))) == round_to_half(1.0f / round_to_half(std::sqrt(3.0f))));
  // lerp(0.030929565, 1.0341797, 0.036132812): (b - a) * t rounds before the sum; once in float, 0.067199707.
  CHECK(float(lerp(half(0.0309295654f), half(1.03417969f), half(0.0361328125f))) == 0.0671386719f);
  // Sign operations are exact; comparisons see the half values.
  CHECK(float(-half(0.0f)) == 0.0f);
  CHECK(std::signbit(float(-half(0.0f))));
  CHECK(float(abs(half(-2.5f))) == 2.5f);
  CHECK_FALSE(half(0.1f) < half(0.09999f));  // (the same half: 0.099975586)
  CHECK(half(0.1f) == half(0.09999f));
}

TEST_CASE("half_semantics_test: the IR fp16 evaluator rounds after every operation as brdf::half does") {
  ir::Module m;
  const uint32_t fn = dsl::trace_function(m, "sum3", {"a", "b", "c"}, &sum3, ir::Origin::Term);
  const float u = std::ldexp(1.0f, -11);
  const std::vector<std::vector<float>> in{{1.0f, 1.0f}, {u, 0.1f}, {u, 0.2f}};
  const auto out = ir::evaluate_half_streams(m, fn, in, 2);
  CHECK(out[0][0] == 1.0f);  // not 1 + 2^-10
  CHECK(out[0][1] == float(half(1.0f) + half(0.1f) + half(0.2f)));
}
