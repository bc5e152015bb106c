// tests/gen/exact_op_pass_test.cpp — the exact-op rewrite: every inexact op becomes a call of its helper
// (per component for vectors), every composite is spelled out in the C++ target's order, nothing else
// changes, and the spelled-out forms give the C++ prelude's results bit for bit, signed zeros and NaN
// included.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <random>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/printer.h"
#include "gen/passes/exact_op_pass.h"
#include "spec/define.h"
#include "spec/exact_ops.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
Float inexact(Float x, Float y) { return pow(x, y) + exp(x) + exp2(y) + log(x) + log2(y) + rsqrt(x); }
Float3 vector_pow(Float3 v, Float y) { return pow(v, Float3(y, y, y)) + exp2(v); }
// The composites the pass spells out, without any inexact op: one each, so that a signed zero or a NaN
// reaches the result.
Float c_min(Float x, Float y) { return min(x, y); }
Float c_max(Float x, Float y) { return max(x, y); }
Float c_clamp(Float x, Float y) { return clamp(x, -0.0f, y); }
Float c_saturate(Float x, Float) { return saturate(x); }
Float c_lerp(Float x, Float y) { return lerp(x, y, 0.25f); }
Float c_dot(Float x, Float y) { return dot(Float3(x, y, x * y), Float3(y, x, 2.0f)); }
Float c_length(Float x, Float y) { return length(Float2(x, y)); }
Float c_rcp(Float x, Float) { return rcp(x); }
Float c_normalize(Float x, Float y) { return normalize(Float3(x, y, 1.0f)).x(); }
Float c_vector_max(Float x, Float y) { return max(Float2(x, y), 0.0f).y(); }
Float plain(Float x, Float y) { return abs(x) * y - sqrt(x) / (y + 1) + select(x < y, x, y); }

template <class F>
uint32_t add(ir::Module& m, const char* name, F f) {
  return dsl::trace_function(m, name, {"x", "y"}, f, ir::Origin::Term);
}
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = 0; (at = s.find(what, at)) != std::string::npos; at += what.size()) ++n;
  return n;
}
bool same_bits(float a, float b) {
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}
}  // namespace

TEST_CASE("exact_op_pass_test: inexact ops become calls of their helpers, per component") {
  ir::Module m;
  const passes::ExactOpFunctions helpers = spec::add_exact_op_helpers(m);
  const uint32_t f = add(m, "f", &inexact), g = add(m, "g", &vector_pow);
  CHECK(passes::ExactOpPass(helpers).run(m) == passes::Status::Changed);
  const std::string ir_f = ir::print_function(m, f), ir_g = ir::print_function(m, g);
  for (const char* op : {"= pow ", "= exp ", "= exp2 ", "= log ", "= log2 ", "= rsqrt "}) {
    CAPTURE(op);
    CHECK(count(ir_f, op) == 0);
    CHECK(count(ir_g, op) == 0);
  }
  for (const char* call : {"@ExactPow", "@ExactExp ", "@ExactExp2", "@ExactLog ", "@ExactLog2", "@ExactRsqrt"}) {
    CAPTURE(call);
    CHECK(count(ir_f + " ", call) == 1);
  }
  // A float3 pow and exp2: three scalar calls each, over swizzles, rebuilt by a construct.
  CHECK(count(ir_g, "@ExactPow") == 3);
  CHECK(count(ir_g, "@ExactExp2") == 3);
  CHECK(count(ir_g, "= construct") >= 2);
  // Running it again changes nothing: the helpers contain no op the pass replaces.
  CHECK(passes::ExactOpPass(helpers).run(m) == passes::Status::Unchanged);
}

TEST_CASE("exact_op_pass_test: a missing helper is a failure, and plain arithmetic is left alone") {
  ir::Module m;
  add(m, "f", &inexact);
  passes::ExactOpFunctions none;
  CHECK(passes::ExactOpPass(none).run(m) == passes::Status::Failure);
  ir::Module p;
  const uint32_t fn = add(p, "plain", &plain);
  const std::string before = ir::print_function(p, fn);
  CHECK(passes::ExactOpPass(none).run(p) == passes::Status::Unchanged);
  CHECK(ir::print_function(p, fn) == before);
}

TEST_CASE("exact_op_pass_test: spelled-out composites give the C++ prelude's bits, -0 and NaN included") {
  using Fn = Float (*)(Float, Float);
  const std::pair<const char*, Fn> composites[] = {{"min", &c_min},
                                                   {"max", &c_max},
                                                   {"clamp", &c_clamp},
                                                   {"saturate", &c_saturate},
                                                   {"lerp", &c_lerp},
                                                   {"dot", &c_dot},
                                                   {"length", &c_length},
                                                   {"rcp", &c_rcp},
                                                   {"normalize", &c_normalize},
                                                   {"vector max", &c_vector_max}};
  const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, NAN, INFINITY, -INFINITY, 1e-40f, 0.5f, 2.0f};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::vector<std::pair<float, float>> inputs;
  for (float x : specials)
    for (float y : specials) inputs.emplace_back(x, y);
  for (int i = 0; i < 2000; ++i) inputs.emplace_back(u(rng), u(rng));
  for (const auto& [name, fn] : composites) {
    CAPTURE(name);
    ir::Module original, rewritten;
    const uint32_t a = add(original, name, fn);
    const passes::ExactOpFunctions helpers = spec::add_exact_op_helpers(rewritten);
    const uint32_t b = add(rewritten, name, fn);
    REQUIRE(passes::ExactOpPass(helpers).run(rewritten) == passes::Status::Changed);
    const std::string ir_b = ir::print_function(rewritten, b);
    for (const char* op :
         {"= min ", "= max ", "= clamp ", "= saturate ", "= lerp ", "= dot ", "= length ", "= rcp ", "= normalize "})
      CHECK(count(ir_b, op) == 0);
    ir::FloatEvaluator ea(original), eb(rewritten);
    int differ = 0;
    for (auto [x, y] : inputs) {
      const float want = ir::evaluate_float(ea, a, std::vector<float>{x, y})[0];
      const float got = ir::evaluate_float(eb, b, std::vector<float>{x, y})[0];
      if (same_bits(got, want)) continue;
      if (++differ <= 3) CHECK_MESSAGE(false, name << "(" << x << ", " << y << ") = " << got << ", prelude " << want);
    }
    CHECK(differ == 0);
  }
}
