// tests/emit/precision_emit_test.cpp — emit --precision fp16 and relaxed for HLSL and GLSL: every term of
// every profile compiles (fp16 HLSL with 16-bit types, in both frames) into SPIR-V that SPIRV-Tools
// validates, with the precision's types (Float16 in fp16; RelaxedPrecision on every float operation in
// relaxed); files of several precisions can be included together; literals print their half value
// with a comment where it changes; Unreal's frame spells EnvBRDFApprox(Nonmetal) in half.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "emit/emit.h"
#include "spec/dsl.h"
#include "spec/registry.h"
#include "tests/support/precision_kernel.h"
#include "tests/support/test_support.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;
using spec::Precision;

namespace {

emit::EmitOptions options(emit::Target t, spec::Profile p, emit::Frame f, Precision precision, bool precise = false) {
  emit::EmitOptions o{t, p, f, precise};
  o.precision = precision;
  o.sampled_as_inputs = true;  // the test kernels pass a sampled value (EnvBRDF's AB) in from their buffers
  return o;
}

std::vector<uint32_t> compile(test::Language lang, const std::string& src, const std::string& name, Precision p,
                              bool legalize = true) {
  verify::CompileOptions co;
  co.hlsl_16bit_types = p == Precision::Fp16;
  co.hlsl_legalize = legalize;
  return verify::compile_to_spirv(
      src, lang == test::Language::Glsl ? verify::ShaderLanguage::Glsl : verify::ShaderLanguage::Hlsl, name, co);
}

// Compiles every term of |profile| in |o|'s target, frame and precision; returns each term's SPIR-V.
std::map<std::string, std::vector<uint32_t>> compile_all(const emit::EmitOptions& o, bool legalize = true) {
  auto terms = spec::terms_in_profile(o.profile);
  for (const spec::Term* t : spec::terms_in_profile(o.profile, spec::Variant::Stable)) terms.push_back(t);
  std::string library = emit::emit_terms(terms, o);
  if (o.target == emit::Target::Hlsl && o.frame == emit::Frame::Unreal)
    library = test::read_file(test::source_path("tests/fixtures/unreal_common.ush")) + library;
  const test::Language lang = o.target == emit::Target::Glsl ? test::Language::Glsl : test::Language::Hlsl;
  spec::TracedModule tm = spec::trace_terms(terms);
  std::map<std::string, std::vector<uint32_t>> out;
  for (uint32_t fn : tm.term_functions) {
    const ir::Function& f = tm.module.at(fn);
    std::string name = fmt::format("{}/{}/{}/{}", spec::to_string(o.profile), emit::to_string(o.target),
                                   spec::to_string(o.precision), f.key());
    CAPTURE(name);
    std::vector<uint32_t> spirv;
    REQUIRE_NOTHROW(
        spirv = compile(lang, test::precision_kernel(lang, library, f, o.precision), name, o.precision, legalize));
    CHECK(verify::validate_spirv(spirv) == std::nullopt);
    out[name] = std::move(spirv);
  }
  return out;
}

bool has_float16(const std::vector<uint32_t>& spirv) {
  for (size_t at = 5; at < spirv.size(); at += spirv[at] >> 16)
    if ((spirv[at] & 0xffff) == 22 /* OpTypeFloat */ && spirv[at + 2] == 16) return true;
  return false;
}

// The float operations (OpF*, OpExtInst, OpDot, ...) of the module's functions other than the kernel's
// entry point that lack a RelaxedPrecision decoration, by disassembly: "%21 = OpFMul %float %19 %20".
struct RelaxedCount {
  size_t operations = 0;
  std::vector<std::string> undecorated;
};
RelaxedCount relaxed_operations(const std::vector<uint32_t>& spirv) {
  std::istringstream text(verify::disassemble_spirv(spirv));
  std::set<std::string> relaxed;
  std::vector<std::pair<std::string, std::string>> ops;  // result id, line
  static const std::regex decoration(R"(OpDecorate (%\S+) RelaxedPrecision)");
  static const std::regex function(R"((%\S+) = OpFunction )");
  static const std::regex op(
      R"((%\S+) = (OpF(Add|Sub|Mul|Div|Negate)|OpExtInst|OpDot|OpVectorTimesScalar) %(v\d)?float)");
  std::string line, current;
  std::smatch m;
  while (std::getline(text, line)) {
    if (std::regex_search(line, m, decoration)) relaxed.insert(m[1]);
    if (std::regex_search(line, m, function)) current = m[1];
    if (current != "%main" && current.rfind("%_main", 0) != 0 && std::regex_search(line, m, op))
      ops.emplace_back(m[1], line);
  }
  RelaxedCount c;
  c.operations = ops.size();
  for (auto& [id, l] : ops)
    if (!relaxed.count(id)) c.undecorated.push_back(l);
  return c;
}

ir::Module one_function(dsl::Float (*body)(dsl::Float), uint32_t& fn) {
  ir::Module m;
  fn = dsl::trace_function(m, "f", {"x"}, body, ir::Origin::Term);
  return m;
}

}  // namespace

TEST_CASE("precision_emit_test: every fp16 GLSL and HLSL term compiles to Float16 SPIR-V that validates") {
  using emit::Frame;
  using emit::Target;
  for (auto p : spec::kProfiles) {
    for (auto& v : {options(Target::Glsl, p, Frame::Standalone, Precision::Fp16),
                    options(Target::Glsl, p, Frame::Standalone, Precision::Fp16, true),
                    options(Target::Hlsl, p, Frame::Standalone, Precision::Fp16),
                    options(Target::Hlsl, p, Frame::Unreal, Precision::Fp16)})
      for (auto& [name, spirv] : compile_all(v)) CHECK_MESSAGE(has_float16(spirv), name);
  }
}

TEST_CASE("precision_emit_test: every fp16 exact-op GLSL and HLSL term compiles to Float16 SPIR-V that validates") {
  // The half helpers (spec/exact_ops.h) in every file, through glslang 12's fp16 HLSL front end too.
  using emit::Frame;
  using emit::Target;
  for (auto p : spec::kProfiles) {
    for (auto v : {options(Target::Glsl, p, Frame::Standalone, Precision::Fp16),
                   options(Target::Hlsl, p, Frame::Standalone, Precision::Fp16),
                   options(Target::Hlsl, p, Frame::Unreal, Precision::Fp16)}) {
      v.exact_ops = true;
      const std::string library = emit::emit_terms(spec::terms_in_profile(p), v);
      CHECK(library.find(" ExactPow(") != std::string::npos);
      for (auto& [name, spirv] : compile_all(v)) CHECK_MESSAGE(has_float16(spirv), name);
    }
  }
}

TEST_CASE("precision_emit_test: relaxed GLSL and HLSL put RelaxedPrecision on every float operation") {
  using emit::Frame;
  using emit::Target;
  for (auto p : spec::kProfiles)
    for (auto& v : {options(Target::Glsl, p, Frame::Standalone, Precision::Relaxed),
                    options(Target::Hlsl, p, Frame::Standalone, Precision::Relaxed),
                    options(Target::Hlsl, p, Frame::Unreal, Precision::Relaxed)})
    // HLSL before legalization, which inlines the functions into main (the decorations go with them).
    {
      size_t operations = 0;
      for (auto& [name, spirv] : compile_all(v, /*legalize=*/false)) {
        CAPTURE(name);
        RelaxedCount c = relaxed_operations(spirv);
        operations += c.operations;
        for (const std::string& l : c.undecorated) FAIL_CHECK("not RelaxedPrecision: " << l);
        CHECK_FALSE(has_float16(spirv));
      }
      CHECK(operations > 100);
    }
}

TEST_CASE("precision_emit_test: the check sees an fp32 operation in relaxed code") {
  // The same term emitted fp32 and compiled: every operation undecorated.
  auto terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  std::string fp32 = emit::emit_terms(
      terms, options(emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, Precision::Fp32));
  spec::TracedModule tm = spec::trace_terms(terms);
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  RelaxedCount c = relaxed_operations(compile(test::Language::Glsl,
                                              test::precision_kernel(test::Language::Glsl, fp32, f, Precision::Fp32),
                                              "D_GGX", Precision::Fp32));
  CHECK(c.operations > 0);
  CHECK(c.undecorated.size() == c.operations);
}

TEST_CASE("precision_emit_test: files of every precision are included together without a collision") {
  using emit::Frame;
  using emit::Target;
  for (auto p : spec::kProfiles) {
    auto terms = spec::terms_in_profile(p);
    spec::TracedModule tm = spec::trace_terms(terms);
    const ir::Function& f = tm.module.at(tm.term_functions[0]);
    std::string glsl;
    for (Precision q : spec::kPrecisions)
      glsl += emit::emit_terms(terms, options(Target::Glsl, p, Frame::Standalone, q));
    CAPTURE(spec::to_string(p));
    for (Precision q : spec::kPrecisions)
      CHECK_NOTHROW(compile(test::Language::Glsl, test::precision_kernel(test::Language::Glsl, glsl, f, q), "glsl", q));
    // HLSL: fp16 needs 16-bit types and relaxed needs them off, so fp32 goes with each.
    for (Precision q : {Precision::Fp16, Precision::Relaxed}) {
      std::string hlsl = emit::emit_terms(terms, options(Target::Hlsl, p, Frame::Standalone, Precision::Fp32)) +
                         emit::emit_terms(terms, options(Target::Hlsl, p, Frame::Standalone, q));
      CHECK_NOTHROW(compile(test::Language::Hlsl, test::precision_kernel(test::Language::Hlsl, hlsl, f, q), "hlsl", q));
      CHECK_NOTHROW(compile(test::Language::Hlsl,
                            test::precision_kernel(test::Language::Hlsl, hlsl, f, Precision::Fp32), "hlsl", q));
    }
  }
}

TEST_CASE("precision_emit_test: fp16 literals are half values, with a comment where the spec's value changes") {
  auto kelemen = spec::find_terms(spec::Profile::Ue4, "Vis_Kelemen");
  std::string glsl = emit::emit_terms(
      kelemen, options(emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, Precision::Fp16));
  CHECK(glsl.find("float16_t Vis_Kelemen(float16_t VoH)\n{\n"
                  "\treturn (1.0hf / (4.0hf * VoH * VoH + 1.001358e-05hf)); "
                  "// 1e-05 is 1.001358e-05 in half (subnormal in half)\n}") != std::string::npos);
  std::string hlsl =
      emit::emit_terms(spec::find_terms(spec::Profile::Ue4, "D_GGX"),
                       options(emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, Precision::Fp16));
  CHECK(hlsl.find("static const half PI_fp16 = 3.140625h; // 3.1415927 is 3.140625 in half (rounded)\n") !=
        std::string::npos);
  CHECK(hlsl.find("\thalf d = (NoH * a2 - NoH) * NoH + 1.0h;\n\treturn a2 / (PI_fp16 * d * d);\n") !=
        std::string::npos);
  // Relaxed keeps the spec's value (a device may run fp32) and says what fp16 would make of it.
  std::string relaxed = emit::emit_terms(
      kelemen, options(emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, Precision::Relaxed));
  CHECK(relaxed.find("mediump float Vis_Kelemen_relaxed(mediump float VoH)\n{\n"
                     "\treturn (1.0 / (4.0 * VoH * VoH + 1e-05)); "
                     "// 1e-05 may be 1.001358e-05 in half (subnormal in half)\n}") != std::string::npos);
  // Above 65504 a half is inf: the literal is printed as written, the compiler rounds it, the comment says so.
  uint32_t fn = 0;
  ir::Module m = one_function([](dsl::Float x) { return x * 70000.0f; }, fn);
  emit::EmitOptions o = options(emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Standalone, Precision::Fp16);
  std::string big = emit::make_emitter(o.target)->emit_file({&m, {fn}, {nullptr}}, o);
  CHECK(big.find("\treturn x * 70000.0h; // 70000.0 is inf in half (overflows to inf)\n") != std::string::npos);
}

TEST_CASE("precision_emit_test: the unreal frame spells EnvBRDFApprox and EnvBRDFApproxNonmetal in half") {
  for (auto p : {spec::Profile::Ue4, spec::Profile::Ue5}) {
    CAPTURE(spec::to_string(p));
    auto terms = spec::terms_in_profile(p);
    std::string unreal = emit::emit_terms(terms, options(emit::Target::Hlsl, p, emit::Frame::Unreal, Precision::Fp32));
    CHECK(unreal.find("\nhalf3 EnvBRDFApprox(half3 SpecularColor, half Roughness, half NoV)\n{\n\tfloat4 c0") !=
          std::string::npos);
    CHECK(unreal.find("\nhalf EnvBRDFApproxNonmetal(half Roughness, half NoV)\n{\n\tfloat2 c0") != std::string::npos);
    CHECK(unreal.find("\nfloat D_GGX(float ") != std::string::npos);
    // Standalone HLSL and GLSL are not Unreal's file: float.
    std::string standalone =
        emit::emit_terms(terms, options(emit::Target::Hlsl, p, emit::Frame::Standalone, Precision::Fp32));
    CHECK(standalone.find("\nfloat3 EnvBRDFApprox(float3 SpecularColor, float Roughness, float NoV)\n") !=
          std::string::npos);
  }
}

TEST_CASE("precision_emit_test: C++ has no relaxed precision, and exact-op mode no relaxed form") {
  auto terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  CHECK_THROWS_WITH_AS(emit::emit_terms(terms, options(emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone,
                                                       Precision::Relaxed)),
                       "this target has no relaxed precision", std::invalid_argument);
  emit::EmitOptions exact =
      options(emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, Precision::Relaxed);
  exact.exact_ops = true;
  CHECK_THROWS_WITH_AS(emit::emit_terms(terms, exact),
                       "exact-op mode has no relaxed form (fp32 and fp16 only): relaxed lets a device compute each "
                       "operation in fp16 or fp32, so there are no bits to agree on",
                       std::invalid_argument);
}
