// tests/emit/shader_compile_test.cpp — every emitted GLSL and HLSL term of both profiles, wrapped in a
// compute shader, compiles with glslang (as a library) into SPIR-V that SPIRV-Tools validates; the
// unreal frame compiles after a stand-in for Unreal's Common.ush, the standalone frame on its own.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "emit/emit.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;

namespace {

struct Variant {
  emit::Target target;
  emit::Frame frame;
  bool precise;
};

void compile_all(spec::Profile profile, Variant v) {
  auto terms = spec::terms_in_profile(profile);
  for (const spec::Term* t : spec::terms_in_profile(profile, spec::Variant::Stable)) terms.push_back(t);  // beside
  emit::EmitOptions o{v.target, profile, v.frame, v.precise};
  std::string library = emit::emit_terms(terms, o);
  if (v.target == emit::Target::Hlsl && v.frame == emit::Frame::Unreal)
    library = test::read_file(test::source_path("tests/fixtures/unreal_common.ush")) + library;
  spec::TracedModule tm = spec::trace_terms(terms);
  for (size_t i = 0; i < terms.size(); ++i) {
    const ir::Function& f = tm.module.at(tm.term_functions[i]);
    std::string name = fmt::format("{}/{}/{}{}", spec::to_string(profile), emit::to_string(v.target), f.key(),
                                   v.precise ? "/precise" : "");
    CAPTURE(name);
    bool glsl = v.target == emit::Target::Glsl;
    // Called as emitted: a term that samples a table takes it (standalone) or reads the file's (unreal).
    const std::vector<emit::EmittedParam> params = emit::emitted_signature(terms[i]->info, o);
    std::string src = glsl ? verify::glsl_kernel(library, f, params) : verify::hlsl_kernel(library, f, params);
    std::vector<uint32_t> spirv;
    REQUIRE_NOTHROW(spirv = verify::compile_to_spirv(
                        src, glsl ? verify::ShaderLanguage::Glsl : verify::ShaderLanguage::Hlsl, name));
    CHECK(verify::validate_spirv(spirv) == std::nullopt);
    CHECK(verify::validate_spirv(verify::optimize_spirv(spirv)) == std::nullopt);
  }
}

}  // namespace

TEST_CASE("shader_compile_test: every GLSL term compiles and validates") {
  for (auto p : spec::kProfiles)
    for (bool precise : {false, true}) compile_all(p, {emit::Target::Glsl, emit::Frame::Standalone, precise});
}

TEST_CASE("shader_compile_test: every HLSL term compiles in the unreal frame after Common.ush") {
  for (auto p : spec::kProfiles) compile_all(p, {emit::Target::Hlsl, emit::Frame::Unreal, false});
}

TEST_CASE("shader_compile_test: every HLSL term compiles standalone, plain and precise") {
  for (auto p : spec::kProfiles)
    for (bool precise : {false, true}) compile_all(p, {emit::Target::Hlsl, emit::Frame::Standalone, precise});
}

TEST_CASE("shader_compile_test: the unreal frame defines nothing Common.ush defines") {
  std::string ush = emit::emit_terms(spec::terms_in_profile(spec::Profile::Ue5),
                                     {emit::Target::Hlsl, spec::Profile::Ue5, emit::Frame::Unreal, false});
  for (const char* name :
       {"float Pow5(", "float Square(", "float3 Square(", "ClampedPow(float", "PhongShadingPow(float", "PI ="})
    CHECK_MESSAGE(ush.find(name) == std::string::npos, name);
  // ...but the BRDF file's own helper is there.
  CHECK(ush.find("float Vis_Charlie_L(float x, float r)") != std::string::npos);
  // The standalone frame alone (no fixture) must also compile, so it must define them.
  std::string standalone = emit::emit_terms(spec::terms_in_profile(spec::Profile::Ue5),
                                            {emit::Target::Hlsl, spec::Profile::Ue5, emit::Frame::Standalone, false});
  CHECK(standalone.find("static const float PI = 3.1415927;") != std::string::npos);
  CHECK(standalone.find("float Pow5(float x)") != std::string::npos);
}
