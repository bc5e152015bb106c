// tests/emit/table_sample_test.cpp — a term that reads a parameter from a table (EnvBRDF's AB from
// PreIntegratedGF): each target's signature and sample statement, the file-scope declarations of the
// unreal frame, the C++ form with AB an input, and the verifier's form whose arithmetic is the shipped text.
#include <doctest/doctest.h>

#include <string>

#include "emit/emit.h"
#include "spec/registry.h"

using namespace brdf;

namespace {

const spec::Term* env_brdf() {
  auto t = spec::find_terms(spec::Profile::Ue4, "EnvBRDF");
  REQUIRE(t.size() == 1);
  return t[0];
}

// The function EnvBRDF as emitted for |o| (from its citation to its closing brace).
std::string function_text(emit::EmitOptions o) {
  std::string file = emit::emit_terms({env_brdf()}, o);
  size_t begin = file.find("// [Karis 2013"), end = file.find("}\n", begin);
  REQUIRE(begin != std::string::npos);
  return file.substr(begin, end + 2 - begin);
}

std::string signature_text(const emit::EmitOptions& o) {
  std::string s;
  for (const emit::EmittedParam& p : emit::emitted_signature(env_brdf()->info, o))
    s += (s.empty() ? "" : ", ") + (p.kind == emit::EmittedParam::Value ? ir::to_string(p.type) : p.type_name) + " " +
         p.name;
  return s;
}

const char* kCitation = "// [Karis 2013, \"Real Shading in Unreal Engine 4\"]\n";

}  // namespace

TEST_CASE("table_sample_test: HLSL in Unreal's frame samples the file's table with Texture2DSampleLevel") {
  // Spelled half, as Unreal 4.19 declares it (TermInfo::unreal_spelling); the body is float (on desktop
  // Unreal, half is float).
  const emit::EmitOptions o{emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, false};
  CHECK(function_text(o) == std::string(kCitation) +
                                "half3 EnvBRDF(half3 SpecularColor, half Roughness, half NoV)\n{\n"
                                "\tfloat2 AB = Texture2DSampleLevel(PreIntegratedGF, PreIntegratedGFSampler, "
                                "float2(NoV, Roughness), 0.0).rg;\n"
                                "\tfloat3 GF = SpecularColor * AB.x + saturate(50.0 * SpecularColor.y) * AB.y;\n"
                                "\treturn GF;\n}\n");
  const std::string file = emit::emit_terms({env_brdf()}, o);
  CHECK(file.find("Texture2D PreIntegratedGF;\nSamplerState PreIntegratedGFSampler;\n\n// [Karis") !=
        std::string::npos);
  // emitted_signature gives the parameters' IR types (half is only how Unreal spells float there).
  CHECK(signature_text(o) == "float3 SpecularColor, float Roughness, float NoV");
}

TEST_CASE("table_sample_test: standalone HLSL and GLSL take the table as a parameter") {
  const emit::EmitOptions hlsl{emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Standalone, false};
  CHECK(function_text(hlsl) ==
        std::string(kCitation) +
            "float3 EnvBRDF(float3 SpecularColor, Texture2D PreIntegratedGF, SamplerState PreIntegratedGFSampler, "
            "float Roughness, float NoV)\n{\n"
            "\tfloat2 AB = PreIntegratedGF.SampleLevel(PreIntegratedGFSampler, float2(NoV, Roughness), 0.0).rg;\n"
            "\tfloat3 GF = SpecularColor * AB.x + saturate(50.0 * SpecularColor.y) * AB.y;\n"
            "\treturn GF;\n}\n");
  CHECK(emit::emit_terms({env_brdf()}, hlsl).find("Texture2D PreIntegratedGF;") == std::string::npos);
  const emit::EmitOptions glsl{emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, false};
  CHECK(function_text(glsl) ==
        std::string(kCitation) +
            "vec3 EnvBRDF(vec3 SpecularColor, sampler2D PreIntegratedGF, float Roughness, "
            "float NoV)\n{\n"
            "\tvec2 AB = textureLod(PreIntegratedGF, vec2(NoV, Roughness), 0.0).rg;\n"
            "\tvec3 GF = SpecularColor * AB.x + clamp(50.0 * SpecularColor.y, 0.0, 1.0) * AB.y;\n"
            "\treturn GF;\n}\n");
  CHECK(signature_text(glsl) == "float3 SpecularColor, sampler2D PreIntegratedGF, float Roughness, float NoV");
}

TEST_CASE("table_sample_test: C++ takes the sampled pair AB, and says what it is") {
  const emit::EmitOptions o{emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false};
  CHECK(function_text(o) ==
        std::string(kCitation) +
            "// AB: PreIntegratedGF sampled at (NoV, Roughness), mip 0, .rg; the caller samples the "
            "table.\ninline float3 EnvBRDF(float3 SpecularColor, float2 AB)\n{\n"
            "\tfloat3 GF = SpecularColor * AB.x + saturate(50.0f * SpecularColor.y) * AB.y;\n"
            "\treturn GF;\n}\n");
  CHECK(signature_text(o) == "float3 SpecularColor, float2 AB");
}

// The verifier runs the form with AB an input: its arithmetic is, line for line, the shipped function's
// after the sample statement, plain and precise (the sample itself is no arithmetic: never precise).
TEST_CASE("table_sample_test: the sampled-as-inputs form is the shipped arithmetic without the sample") {
  for (emit::Target target : {emit::Target::Hlsl, emit::Target::Glsl})
    for (bool precise : {false, true}) {
      CAPTURE(emit::to_string(target));
      CAPTURE(precise);
      emit::EmitOptions shipped{target, spec::Profile::Ue4, emit::Frame::Standalone, precise};
      emit::EmitOptions inputs = shipped;
      inputs.sampled_as_inputs = true;
      const std::string a = function_text(shipped), b = function_text(inputs);
      const size_t sample = a.find("\t", a.find("{\n")), after = a.find('\n', sample) + 1;
      CHECK(a.substr(sample, after - sample).find("precise") == std::string::npos);
      CHECK(a.substr(after) == b.substr(b.find("{\n") + 2));
      CHECK(b.find(target == emit::Target::Glsl ? "vec2 AB)" : "float2 AB)") != std::string::npos);
      CHECK(b.find("PreIntegratedGF sampled at (NoV, Roughness), mip 0, .rg") != std::string::npos);
      CHECK(signature_text(inputs) == "float3 SpecularColor, float2 AB");
    }
}
