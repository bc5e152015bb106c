// tests/verify/device/spirv_cost_test.cpp — verify/device/spirv_cost.h on compiled GLSL whose float work is
// known by hand: each weight of the table, vectors per component, and a real term's kernel (D_GGX) after
// spirv-opt, whose buffer indexing (integer work) is not counted.
#include "verify/device/spirv_cost.h"

#include <doctest/doctest.h>

#include <string>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;

namespace {
// A compute shader whose only float work is |expr| over x, y, z (floats) and v (a vec3), stored to out.
verify::SpirvCost cost_of(const std::string& type, const std::string& expr, bool optimized = false) {
  const std::string src =
      "#version 450\nlayout(local_size_x = 1) in;\n"
      "layout(std430, binding = 0) buffer B { float x, y, z; vec3 v; " +
      type +
      " out_; };\n"
      "void main() { out_ = " +
      expr + "; }\n";
  const std::vector<uint32_t> words = verify::compile_to_spirv(src, verify::ShaderLanguage::Glsl, "cost.glsl");
  return verify::spirv_cost(optimized ? verify::optimize_spirv(words) : words);
}
}  // namespace

TEST_CASE("spirv_cost_test: each weight of the table") {
  CHECK(cost_of("float", "x * y + z").weighted == 2);
  CHECK(cost_of("float", "x / y").weighted == 4);
  CHECK(cost_of("float", "sqrt(x)").weighted == 4);
  CHECK(cost_of("float", "inversesqrt(x)").weighted == 4);
  CHECK(cost_of("float", "exp2(x)").weighted == 4);
  CHECK(cost_of("float", "exp(x)").weighted == 5);
  CHECK(cost_of("float", "pow(x, y)").weighted == 9);
  CHECK(cost_of("float", "clamp(x, 0.0, 1.0)").weighted == 2);
  CHECK(cost_of("float", "min(x, y)").weighted == 1);
  // glslang compiles ?: over buffer loads to a branch (control flow: not counted), mix over a bool to an
  // OpSelect.
  CHECK(cost_of("float", "x < y ? x : z").weighted == 1);
  CHECK(cost_of("float", "mix(z, x, x < y)").weighted == 2);
  const verify::SpirvCost p = cost_of("float", "pow(x, y) + x");
  CHECK(p.operations == 2);
  CHECK(p.transcendental == 1);
}

TEST_CASE("spirv_cost_test: vectors count per component, dot, length and normalize by their scalar work") {
  CHECK(cost_of("vec3", "v * x + v").weighted == 6);  // OpVectorTimesScalar (3) and OpFAdd (3)
  CHECK(cost_of("float", "dot(v, v)").weighted == 5);
  CHECK(cost_of("float", "length(v)").weighted == 9);
  CHECK(cost_of("vec3", "normalize(v)").weighted == 12);
  CHECK(cost_of("vec3", "sqrt(v)").weighted == 12);
}

TEST_CASE("spirv_cost_test: a malformed stream is an error, not a count") {
  std::vector<uint32_t> words = verify::compile_to_spirv("#version 450\nlayout(local_size_x = 1) in;\nvoid main() {}\n",
                                                         verify::ShaderLanguage::Glsl, "empty.glsl");
  CHECK(verify::spirv_cost(words).weighted == 0);
  words.push_back(0x00050000u | 129);  // an OpFAdd claiming 5 words, with none after it
  CHECK_THROWS_WITH_AS(verify::spirv_cost(words), "SPIR-V: malformed instruction stream", verify::CompileError);
}

TEST_CASE("spirv_cost_test: D_GGX's optimized kernel costs its own float work, 11 by hand") {
  // As emitted: a = r·r, a2 = a·a (2); d = (NoH·a2 − NoH)·NoH + 1 (4); a2 / (PI·d·d): two products and a division (6).
  const auto terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  const std::string library =
      emit::emit_terms(terms, {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, false});
  spec::TracedModule tm = spec::trace_terms(terms);
  const std::vector<uint32_t> spirv = verify::optimize_spirv(verify::compile_to_spirv(
      verify::glsl_kernel(library, tm.module.at(tm.term_functions[0])), verify::ShaderLanguage::Glsl, "D_GGX"));
  const verify::SpirvCost c = verify::spirv_cost(spirv);
  // spirv-opt fuses (NoH·a2 − NoH) and (…)·NoH + 1 into two Fma (a known fact of this toolchain), leaving
  // r·r, a·a, −NoH, two Fma, PI·d, ·d and the division: 7 + 4.
  CHECK(c.weighted == 11);
  CHECK(c.operations == 8);
  CHECK(c.transcendental == 1);
}
