// tests/gen/range_analysis_test.cpp — the range analysis on small traced functions: known enclosures, the
// NaN flag, zero signs, and calls analysed through the callee.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gen/passes/range_analysis.h"
#include "spec/define.h"
#include "spec/terms/helpers.h"

using namespace brdf;
using namespace brdf::dsl;
using passes::ValueRange;

namespace {
Float affine(Float x) { return x * 2 + 1; }
Float quotient(Float x) { return 1 / x; }
Float root(Float x) { return sqrt(x); }
Float guarded(Float x) { return max(x, 1e-5f); }
Float absolute(Float x) { return abs(x); }
Float square_call(Float x) { return spec::helpers::Square(x); }
Float negated(Float x) { return -x; }
Float minus_half(Float x) { return x - 0.5f; }
Float cube(Float x) { return x * x * x; }
Float exponential(Float x) { return exp2(x); }
Float power(Float x) { return pow(x, 2.5f); }
Float logarithm(Float x) { return log2(x); }
Float unit_x(Float x) { return normalize(Float3(x, 1, 0.5f)).x(); }
Float dot_self(Float x) { return dot(Float2(x, 1), Float2(x, 1)); }

// The range of |f|'s result over x in |x|.
ValueRange result_range(Float (*f)(Float), ValueRange x) {
  ir::Module m;
  const uint32_t fn = trace_function(m, "f", {"x"}, f, ir::Origin::Term);
  const std::vector<passes::RangeValue> r = passes::analyse_ranges(m, fn, std::vector<ValueRange>{x});
  return r[m.at(fn).result].c[0];
}
}  // namespace

TEST_CASE("range_analysis_test: exact enclosures of correctly rounded arithmetic") {
  const ValueRange r = result_range(&affine, ValueRange::of(0.25f, 0.5f));
  CHECK(r.lo == 1.5);
  CHECK(r.hi == 2.0);
  CHECK_FALSE(r.nan);
  CHECK(r.to_string() == "[1.5, 2]");
  // x*x*x over [-1, 2]: the corners give [-2, 4] for x*x (no correlation kept), then [-4, 8].
  const ValueRange c = result_range(&cube, ValueRange::of(-1, 2));
  CHECK(c.lo == -4.0);
  CHECK(c.hi == 8.0);
}

TEST_CASE("range_analysis_test: division and transcendentals are widened by the GPU margin") {
  const ValueRange q = result_range(&quotient, ValueRange::of(2, 4));
  CHECK(q.lo < 0.25);
  CHECK(q.lo >= 0.25 * (1 - 2 * passes::kGpuMargin));
  CHECK(q.hi > 0.5);
  CHECK(q.hi <= 0.5 * (1 + 2 * passes::kGpuMargin));
  const ValueRange e = result_range(&exponential, ValueRange::of(1, 3));
  CHECK(e.lo < 2.0);
  CHECK(e.hi > 8.0);
  CHECK(e.lo > 1.99);
}

TEST_CASE("range_analysis_test: NaN flags") {
  CHECK_FALSE(result_range(&root, ValueRange::of(0, 4)).nan);
  CHECK(result_range(&root, ValueRange::of(-1, 4)).nan);  // sqrt of a negative
  const ValueRange q = result_range(&quotient, ValueRange::of(0, 1));
  CHECK(q.hi == std::numeric_limits<double>::infinity());   // 1/+0
  CHECK(q.lo == -std::numeric_limits<double>::infinity());  // 1/-0
  // max(NaN, c) keeps the NaN on the C++ (NaN < c is false), and a GPU may give either operand.
  ValueRange with_nan = ValueRange::of(0, 1);
  with_nan.nan = true;
  const ValueRange g = result_range(&guarded, with_nan);
  CHECK(g.nan);
  CHECK(g.lo == 0.0);
}

TEST_CASE("range_analysis_test: signed zeros") {
  const ValueRange x = ValueRange::of(0, 1);
  CHECK(x.neg_zero);  // an input range holding 0 holds both zeros
  CHECK(x.pos_zero);
  const ValueRange a = result_range(&absolute, x);
  CHECK_FALSE(a.neg_zero);  // abs clears the sign
  CHECK(a.pos_zero);
  CHECK(result_range(&root, ValueRange::point(-0.0f)).single().has_value());
  // -(+0) is -0, a single value; -0.5 * 2 + 1 cancels exactly to +0.
  CHECK(std::signbit(*result_range(&negated, ValueRange::point(0.0f)).single()));
  CHECK_FALSE(std::signbit(*result_range(&affine, ValueRange::point(-0.5f)).single()));
  const ValueRange n = result_range(&negated, ValueRange::of(0.5f, 1));
  CHECK_FALSE(n.neg_zero);  // no zero in [-1, -0.5]
  CHECK(n.to_string() == "[-1, -0.5]");
  // x - 0.5 cancels to +0 on the C++, but its range holds negative denormals a GPU may flush to -0.
  const ValueRange d = result_range(&minus_half, ValueRange::of(0.25f, 1));
  CHECK(d.neg_zero);
  CHECK(d.to_string() == "[-0.25, 0.5]");
}

TEST_CASE("range_analysis_test: a call is analysed through its callee") {
  const ValueRange r = result_range(&square_call, ValueRange::of(-3, 2));
  // Square(x) = x * x without correlation: [-6, 9].
  CHECK(r.lo == -6.0);
  CHECK(r.hi == 9.0);
}

TEST_CASE("range_analysis_test: pow, log2, normalize and dot") {
  const ValueRange p = result_range(&power, ValueRange::of(1, 4));  // [1, 32], widened
  CHECK(p.lo < 1.0);
  CHECK(p.lo > 0.99);
  CHECK(p.hi > 32.0);
  CHECK(p.hi < 32.1);
  CHECK_FALSE(p.nan);
  // A base that may be negative: the GPU leaves pow undefined, so anything.
  const ValueRange any = result_range(&power, ValueRange::of(-1, 4));
  CHECK(any.nan);
  CHECK(any.lo == -std::numeric_limits<double>::infinity());
  const ValueRange l = result_range(&logarithm, ValueRange::of(0, 8));
  CHECK(l.lo == -std::numeric_limits<double>::infinity());  // log2(0)
  CHECK(l.hi > 3.0);
  CHECK_FALSE(l.nan);
  CHECK(result_range(&logarithm, ValueRange::of(-1, 8)).nan);
  // x * rsqrt(x*x + 1.25) alone would be [-inf, inf] for x in [-2, 2] (no correlation); a normalized
  // component is also within [-1, 1] (widened by the margin).
  const ValueRange u = result_range(&unit_x, ValueRange::of(-2, 2));
  CHECK(u.lo >= -1.0 - 2 * passes::kGpuMargin);
  CHECK(u.hi <= 1.0 + 2 * passes::kGpuMargin);
  const ValueRange d = result_range(&dot_self, ValueRange::of(-1, 2));  // x*x + 1: [-2, 4] + 1
  CHECK(d.lo == -1.0);
  CHECK(d.hi == 5.0);
}
