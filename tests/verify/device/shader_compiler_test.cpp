// tests/verify/device/shader_compiler_test.cpp — glslang compilation, SPIRV-Tools validation/optimization,
// error messages, instruction counts and the workgroup-size specialization rewrite.
#include "verify/device/shader_compiler.h"

#include <doctest/doctest.h>

#include <string>

using namespace brdf::verify;

namespace {

constexpr const char* kGlsl = R"(#version 450
layout(local_size_x_id = 0) in;
layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Out0 { float out0[]; };
layout(push_constant, std430) uniform Params { uint count; uint offset; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  out0[i] = sqrt(in0[i]) * 0.5;
}
)";

constexpr const char* kHlsl = R"([[vk::binding(0, 0)]] StructuredBuffer<float> in0;
[[vk::binding(1, 0)]] RWStructuredBuffer<float> out0;
struct Params { uint count; uint offset; };
[[vk::push_constant]] ConstantBuffer<Params> params;
[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID) {
  uint i = id.x;
  if (i >= params.count) return;
  out0[i] = rsqrt(in0[i]) + saturate(in0[i]);
}
)";

// Locals, repeated subexpressions, a constant-trip loop and dead code: plenty for spirv-opt to remove.
constexpr const char* kRedundantGlsl = R"(#version 450
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Out0 { float out0[]; };
float twice(float v) { float t = v; t = t + v; return t; }
void main() {
  uint i = gl_GlobalInvocationID.x;
  float x = in0[i];
  float a = twice(x);
  float b = twice(x);
  float unused = a * b * 3.0;
  float acc = 0.0;
  for (int k = 0; k < 4; ++k) acc += 1.0;
  out0[i] = a + b + acc;
}
)";

std::string compile_error(std::string_view source, ShaderLanguage lang, std::string_view name) {
  try {
    compile_to_spirv(source, lang, name);
  } catch (const CompileError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("verify: GLSL and HLSL compute kernels compile to valid SPIR-V 1.3") {
  for (auto [source, lang] : {std::pair{kGlsl, ShaderLanguage::Glsl}, std::pair{kHlsl, ShaderLanguage::Hlsl}}) {
    CAPTURE(to_string(lang));
    const std::vector<uint32_t> spirv = compile_to_spirv(source, lang, "kernel");
    REQUIRE(spirv.size() > 5);
    CHECK(spirv[0] == 0x07230203u);
    CHECK(spirv[1] == 0x00010300u);  // SPIR-V 1.3
    CHECK(validate_spirv(spirv) == std::nullopt);
    const std::string text = disassemble_spirv(spirv);
    CHECK(text.find("OpEntryPoint GLCompute %main \"main\"") != std::string::npos);
  }
}

TEST_CASE("verify: hlsl_functionality1 and legalization are options of the HLSL compile") {
  const std::string with = disassemble_spirv(compile_to_spirv(kHlsl, ShaderLanguage::Hlsl, "k"));
  CHECK(with.find("SPV_GOOGLE_hlsl_functionality1") != std::string::npos);
  CompileOptions plain;
  plain.hlsl_functionality1 = false;
  const std::vector<uint32_t> without_ext = compile_to_spirv(kHlsl, ShaderLanguage::Hlsl, "k", plain);
  CHECK(disassemble_spirv(without_ext).find("SPV_GOOGLE") == std::string::npos);
  CHECK(validate_spirv(without_ext) == std::nullopt);
  plain.hlsl_legalize = false;
  const std::vector<uint32_t> unlegalized = compile_to_spirv(kHlsl, ShaderLanguage::Hlsl, "k", plain);
  CHECK(count_instructions_detailed(unlegalized).in_functions > count_instructions_detailed(without_ext).in_functions);
}

TEST_CASE("verify: a syntax error gives one line naming the file and language and line") {
  const std::string glsl =
      "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {\n  float x = 1.0\n  x = 2.0;\n}\n";
  const std::string message = compile_error(glsl, ShaderLanguage::Glsl, "bad.glsl");
  CHECK(message.rfind("bad.glsl: GLSL compile error at line 5: ", 0) == 0);
  CHECK(message.find('\n') == std::string::npos);
  CHECK(message.find("syntax error") != std::string::npos);

  const std::string hlsl = "[numthreads(1, 1, 1)]\nvoid main() {\n  float x = undefined_name;\n}\n";
  const std::string hlsl_message = compile_error(hlsl, ShaderLanguage::Hlsl, "bad.hlsl");
  CHECK(hlsl_message.rfind("bad.hlsl: HLSL compile error at line 3: ", 0) == 0);
  CHECK(hlsl_message.find("undefined_name") != std::string::npos);
  CHECK(hlsl_message.find('\n') == std::string::npos);
}

TEST_CASE("verify: of several errors the first is reported") {
  const std::string glsl =
      "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {\n  float a = first_missing;\n"
      "  float b = 1.0;\n  float c = second_missing;\n}\n";
  const std::string message = compile_error(glsl, ShaderLanguage::Glsl, "two.glsl");
  CHECK(message.rfind("two.glsl: GLSL compile error at line 4: ", 0) == 0);
  CHECK(message.find("first_missing") != std::string::npos);
  CHECK(message.find("second_missing") == std::string::npos);
}

TEST_CASE("verify: a missing entry point is a one-line error without a line number") {
  const std::string message =
      compile_error("#version 450\nlayout(local_size_x = 1) in;\nvoid other() {}\n", ShaderLanguage::Glsl, "e.glsl");
  CHECK(message.rfind("e.glsl: GLSL compile error", 0) == 0);
  CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("verify: optimization keeps modules valid and lowers the count of a redundant shader") {
  for (auto [source, lang] : {std::pair{kGlsl, ShaderLanguage::Glsl}, std::pair{kHlsl, ShaderLanguage::Hlsl}}) {
    const auto optimized = optimize_spirv(compile_to_spirv(source, lang, "kernel"));
    CHECK(validate_spirv(optimized) == std::nullopt);
  }
  const std::vector<uint32_t> plain = compile_to_spirv(kRedundantGlsl, ShaderLanguage::Glsl, "redundant.glsl");
  const std::vector<uint32_t> optimized = optimize_spirv(plain);
  CHECK(validate_spirv(optimized) == std::nullopt);
  const InstructionCount before = count_instructions_detailed(plain);
  const InstructionCount after = count_instructions_detailed(optimized);
  CHECK(before.in_functions > 0);
  CHECK(before.total > before.in_functions);
  CHECK(count_instructions(plain) == before.total);
  CHECK(after.in_functions > 0);
  CHECK(after.in_functions < before.in_functions);
  CHECK(after.total < before.total);
  // the helper is inlined, locals became SSA values, the dead product is gone
  const std::string plain_text = disassemble_spirv(plain);
  const std::string text = disassemble_spirv(optimized);
  CHECK(plain_text.find("OpFunctionCall") != std::string::npos);
  CHECK(plain_text.find("OpFMul") != std::string::npos);
  CHECK(text.find("OpFunctionCall") == std::string::npos);
  CHECK(text.find("OpFMul") == std::string::npos);
  CHECK(text.find("OpVariable %_ptr_Function") == std::string::npos);
}

TEST_CASE("verify: instruction counting walks the word stream exactly") {
  // header + OpCapability Shader + OpMemoryModel Logical GLSL450 + a 3-instruction function body
  // (OpFunction, OpLabel, OpReturn, OpFunctionEnd); types are not needed for counting.
  const std::vector<uint32_t> words = {0x07230203u,
                                       0x00010300u,
                                       0,
                                       10,
                                       0,
                                       (2u << 16) | 17u,
                                       1u,
                                       (3u << 16) | 14u,
                                       0u,
                                       1u,
                                       (5u << 16) | 54u,
                                       1u,
                                       2u,
                                       0u,
                                       3u,
                                       (2u << 16) | 248u,
                                       4u,
                                       (1u << 16) | 253u,
                                       (1u << 16) | 56u};
  const InstructionCount count = count_instructions_detailed(words);
  CHECK(count.total == 6);
  CHECK(count.in_functions == 2);
  std::vector<uint32_t> truncated = words;
  truncated.pop_back();
  truncated.back() = (7u << 16) | 253u;  // claims more words than remain
  CHECK_THROWS_AS(count_instructions(truncated), CompileError);
  CHECK_THROWS_AS(count_instructions({1, 2, 3}), CompileError);
}

TEST_CASE("verify: HLSL modules get a specializable workgroup size while GLSL local_size_x_id is kept") {
  const std::vector<uint32_t> hlsl = compile_to_spirv(kHlsl, ShaderLanguage::Hlsl, "kernel.hlsl");
  const std::vector<uint32_t> patched = make_workgroup_size_x_specializable(hlsl, 0);
  CHECK(patched.size() == hlsl.size() + 8 + 4 * 3 + 6);  // 2 decorations, 3 constants, 1 composite
  CHECK(patched[3] == hlsl[3] + 4);                      // uint and uvec3 types are reused
  CHECK(validate_spirv(patched) == std::nullopt);
  const std::string text = disassemble_spirv(patched);
  CHECK(text.find("SpecId 0") != std::string::npos);
  CHECK(text.find("BuiltIn WorkgroupSize") != std::string::npos);
  CHECK(text.find("OpSpecConstant %uint 64") != std::string::npos);
  CHECK(validate_spirv(optimize_spirv(patched)) == std::nullopt);

  const std::vector<uint32_t> glsl = compile_to_spirv(kGlsl, ShaderLanguage::Glsl, "kernel.glsl");
  CHECK(make_workgroup_size_x_specializable(glsl, 0) == glsl);
  CHECK_THROWS_AS(make_workgroup_size_x_specializable(glsl, 3), CompileError);
}

TEST_CASE("verify: modules that differ only in debug names are one program, a changed constant is another") {
  std::string renamed = kGlsl;
  for (auto [from, to] : {std::pair<std::string, std::string>{"in0", "source"}, {"out0", "result"}, {"Params", "Push"}})
    for (size_t at; (at = renamed.find(from)) != std::string::npos;) renamed.replace(at, from.size(), to);
  std::string changed = kGlsl;
  changed.replace(changed.find("0.5"), 3, "0.25");
  const auto a = compile_to_spirv(kGlsl, ShaderLanguage::Glsl, "a.glsl");
  const auto b = compile_to_spirv(renamed, ShaderLanguage::Glsl, "b.glsl");
  const auto c = compile_to_spirv(changed, ShaderLanguage::Glsl, "c.glsl");
  CHECK(a != b);                                                          // the names are in the module...
  CHECK(without_debug_instructions(a) == without_debug_instructions(b));  // ...and nowhere in the program
  CHECK(without_debug_instructions(a) != without_debug_instructions(c));
  CHECK(count_instructions(without_debug_instructions(a)) < count_instructions(a));
  CHECK_FALSE(validate_spirv(without_debug_instructions(a)).has_value());
  CHECK_THROWS_AS(without_debug_instructions(std::vector<uint32_t>{1, 2, 3}), CompileError);
}
