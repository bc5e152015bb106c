// tests/emit/golden_test.cpp — the default set (every term of ue4, ue5 and gltf) in each target and frame, and the
// stable variants, compared byte for byte with tests/golden/. Refresh after an intended change with
//   BRDFGEN_GOLDEN=collect build/tests/brdfgen_tests -tc='golden_test*'
// and review the diff. Emitting twice gives identical bytes. The fp32 files do not change with --precision's
// arrival except where Unreal's frame spells EnvBRDFApprox(Nonmetal) in half, as Unreal does.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <cstdlib>
#include <fstream>

#include "emit/emit.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"

using namespace brdf;

namespace {

struct Golden {
  const char* file;
  emit::EmitOptions options;
};

const Golden kGoldens[] = {
    {"ue4_unreal.ush", {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, false}},
    {"ue4_standalone.ush", {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Standalone, false}},
    {"ue4.glsl", {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Unreal, false}},
    {"ue4.h", {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Unreal, false}},
    {"ue4_precise.glsl", {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Unreal, true}},
    {"ue5_unreal.ush", {emit::Target::Hlsl, spec::Profile::Ue5, emit::Frame::Unreal, false}},
    {"ue5.glsl", {emit::Target::Glsl, spec::Profile::Ue5, emit::Frame::Unreal, false}},
    {"ue5.h", {emit::Target::Cpp, spec::Profile::Ue5, emit::Frame::Unreal, false}},
    // gltf: standalone HLSL, its default frame (emit::default_frame).
    {"gltf_standalone.ush", {emit::Target::Hlsl, spec::Profile::Gltf, emit::Frame::Standalone, false}},
    {"gltf.glsl", {emit::Target::Glsl, spec::Profile::Gltf, emit::Frame::Standalone, false}},
    {"gltf.h", {emit::Target::Cpp, spec::Profile::Gltf, emit::Frame::Standalone, false}},
    // --precision fp16 and relaxed (ue4; the other profiles print the same way).
    {"ue4_fp16_unreal.ush",
     {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, false, false, spec::Precision::Fp16}},
    {"ue4_fp16.h",
     {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false, false, spec::Precision::Fp16}},
    {"ue4_fp16.glsl",
     {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Unreal, false, false, spec::Precision::Fp16}},
    {"ue4_relaxed_standalone.ush",
     {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Standalone, false, false, spec::Precision::Relaxed}},
    {"ue4_relaxed.glsl",
     {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Unreal, false, false, spec::Precision::Relaxed}},
};

}  // namespace

TEST_CASE("golden_test: the default sets match tests/golden byte for byte") {
  const char* mode = std::getenv("BRDFGEN_GOLDEN");
  bool collect = mode && std::string(mode) == "collect";
  for (const Golden& g : kGoldens) {
    CAPTURE(g.file);
    std::string text = emit::emit_terms(spec::terms_in_profile(g.options.profile), g.options);
    std::string path = test::source_path(std::string("tests/golden/") + g.file);
    if (collect) {
      std::ofstream(path, std::ios::binary) << text;
      continue;
    }
    std::string expected = test::read_file(path);
    REQUIRE_MESSAGE(!expected.empty(), "missing golden file " << path << " (run with BRDFGEN_GOLDEN=collect)");
    CHECK(text == expected);
  }
}

TEST_CASE("golden_test: emitting twice gives identical bytes") {
  for (const Golden& g : kGoldens) {
    auto terms = spec::terms_in_profile(g.options.profile);
    CHECK(emit::emit_terms(terms, g.options) == emit::emit_terms(terms, g.options));
  }
}

TEST_CASE("golden_test: the stable variants (emit --variant stable) match tests/golden byte for byte") {
  const Golden variants[] = {
      {"ue4_stable_unreal.ush", {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, false}},
      {"ue5_stable.glsl", {emit::Target::Glsl, spec::Profile::Ue5, emit::Frame::Unreal, false}},
      {"ue4_stable.h", {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Unreal, false}},
  };
  const char* mode = std::getenv("BRDFGEN_GOLDEN");
  bool collect = mode && std::string(mode) == "collect";
  for (const Golden& g : variants) {
    CAPTURE(g.file);
    std::string text = emit::emit_terms(spec::terms_in_profile(g.options.profile, spec::Variant::Stable), g.options);
    std::string path = test::source_path(std::string("tests/golden/") + g.file);
    if (collect) {
      std::ofstream(path, std::ios::binary) << text;
      continue;
    }
    std::string expected = test::read_file(path);
    REQUIRE_MESSAGE(!expected.empty(), "missing golden file " << path << " (run with BRDFGEN_GOLDEN=collect)");
    CHECK(text == expected);
  }
}
