// tests/gen/specialize_pass_test.cpp — the specialize pass on small traced functions: which guards go, which
// stay (a NaN-possible operand, zeros of different signs), decided selects, folded constants, the recorded
// reasons, and that the rewritten function agrees bit for bit with the original over the ranges.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/printer.h"
#include "gen/passes/specialize_pass.h"
#include "spec/define.h"

using namespace brdf;
using namespace brdf::dsl;
using passes::ValueRange;

namespace {
Float guarded(Float x) { return max(x, 1e-5f); }
Float saturated(Float x) { return saturate(x) * 3; }
Float selected(Float x) { return select(x > 0.5f, x * 2, x - 1); }
Float zero_times(Float x) { return x * 0 + 1; }
Float nan_guarded(Float x) { return max(sqrt(x) + 1, 1e-5f); }
Float zero_guard(Float x) { return max(x, 0); }
Float abs_zero_guard(Float x) { return max(abs(x), 0); }

struct Specialized {
  ir::Module before, after;
  uint32_t fn = 0;
  passes::Status status{};
  std::vector<passes::Specialization> changes;
};

Specialized specialize(Float (*f)(Float), float lo, float hi) {
  Specialized s;
  s.fn = trace_function(s.before, "f", {"x"}, f, ir::Origin::Term);
  trace_function(s.after, "f", {"x"}, f, ir::Origin::Term);
  passes::SpecializePass pass(s.fn, {ValueRange::of(lo, hi)});
  s.status = pass.run(s.after);
  s.changes = pass.changes();
  return s;
}

// Every float of [lo, hi] stepped through 4096 points, both ends and -0 where 0 is inside: the same bits.
void check_same_results(const Specialized& s, float lo, float hi) {
  ir::FloatEvaluator a(s.before), b(s.after);
  std::vector<float> xs{lo, hi};
  for (int i = 1; i < 4096; ++i) xs.push_back(lo + (hi - lo) * static_cast<float>(i) / 4096);
  if (lo <= 0 && 0 <= hi) xs.push_back(-0.0f);
  for (float x : xs) {
    const float ra = ir::evaluate_float(a, s.fn, std::vector<float>{x})[0];
    const float rb = ir::evaluate_float(b, s.fn, std::vector<float>{x})[0];
    INFO("x = " << x);
    CHECK(std::bit_cast<uint32_t>(ra) == std::bit_cast<uint32_t>(rb));
  }
}

bool has(const std::string& ir, const std::string& s) { return ir.find(s) != std::string::npos; }
}  // namespace

TEST_CASE("specialize_pass_test: max(x, 1e-5) goes where x >= 0.5, stays where x may be 0") {
  Specialized s = specialize(&guarded, 0.5f, 1);
  CHECK(s.status == passes::Status::Changed);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].function == "f");
  CHECK(s.changes[0].what == "max(x, 1e-05) -> x");
  CHECK(s.changes[0].why == "x in [0.5, 1] is never below 1e-05 over the input ranges");
  CHECK_FALSE(has(ir::print_module(s.after), "max"));
  check_same_results(s, 0.5f, 1);

  Specialized k = specialize(&guarded, 0, 1);
  CHECK(k.status == passes::Status::Unchanged);
  CHECK(k.changes.empty());
  CHECK(has(ir::print_module(k.after), "max"));
}

TEST_CASE("specialize_pass_test: saturate goes inside [0, 1], stays where it clamps") {
  Specialized s = specialize(&saturated, 0.25f, 0.75f);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].what == "saturate(x) -> x");
  CHECK(s.changes[0].why == "x in [0.25, 0.75] lies within [0, 1] over the input ranges");
  CHECK_FALSE(has(ir::print_module(s.after), "saturate"));
  check_same_results(s, 0.25f, 0.75f);
  CHECK(specialize(&saturated, 0.5f, 2).changes.empty());
}

TEST_CASE("specialize_pass_test: a decided select takes its side") {
  Specialized s = specialize(&selected, 0.75f, 1);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].what == "((x > 0.5) ? (x * 2) : (x - 1)) -> (x * 2)");
  CHECK(s.changes[0].why == "(x > 0.5) is always true (x in [0.75, 1]; 0.5) over the input ranges");
  const std::string ir = ir::print_module(s.after);
  CHECK_FALSE(has(ir, "select"));
  CHECK_FALSE(has(ir, "sub"));
  check_same_results(s, 0.75f, 1);
  Specialized f = specialize(&selected, 0, 0.25f);
  REQUIRE(f.changes.size() == 1);
  CHECK(f.changes[0].what == "((x > 0.5) ? (x * 2) : (x - 1)) -> (x - 1)");
  check_same_results(f, 0, 0.25f);
  CHECK(specialize(&selected, 0, 1).changes.empty());
}

TEST_CASE("specialize_pass_test: a node of one value becomes that literal") {
  // x * 0 is +0 for every finite positive x, so x * 0 + 1 is 1; for x that may be negative it is -0 or +0.
  Specialized s = specialize(&zero_times, 0.5f, 1);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].what == "((x * 0) + 1) -> 1");
  CHECK(s.changes[0].why == "it takes the one value 1 over the input ranges");
  CHECK(ir::print_function(s.after, s.fn) ==
        "func f(float %x) -> float\n  %0 = param 0 : float  ; x\n"
        "  %1 = const 1 : float\n  return %1\n");
  check_same_results(s, 0.5f, 1);
  // Over [-1, 1] the sum is still 1 (-0 + 1 = +0 + 1 = 1): folded as well, since 1 has one sign.
  CHECK(specialize(&zero_times, -1, 1).changes.size() == 1);
}

TEST_CASE("specialize_pass_test: a guard over a NaN-possible operand stays") {
  // sqrt(x) + 1 lies in [1, 3] where it is a number, but is NaN for x < 0: max(NaN, c) is not NaN everywhere.
  CHECK(specialize(&nan_guarded, -1, 4).changes.empty());
  Specialized s = specialize(&nan_guarded, 0, 4);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].what == "max((sqrt(x) + 1), 1e-05) -> (sqrt(x) + 1)");
  check_same_results(s, 0, 4);
}

TEST_CASE("specialize_pass_test: -0 against +0") {
  // x in [0, 1] may be -0: max(-0, +0) is -0 on the C++ but either on a GPU, so the guard stays ...
  CHECK(specialize(&zero_guard, 0, 1).changes.empty());
  // ... and abs(x) is never -0: max(abs(x), 0) is abs(x).
  Specialized s = specialize(&abs_zero_guard, -1, 1);
  REQUIRE(s.changes.size() == 1);
  CHECK(s.changes[0].what == "max(abs(x), 0) -> abs(x)");
  CHECK(s.changes[0].why == "abs(x) in [0, 1] is never below 0 over the input ranges");
  check_same_results(s, -1, 1);
}
