// tests/spec/gltf_terms_test.cpp — the gltf profile: its twelve terms and their metadata, and each term's
// float evaluation against a hand computation of TERMS.md's formula in double at one or two inputs. The
// expected values were computed from the formulas as TERMS.md writes them (Python, double, math.pi and
// the decimal constants), not from the spec's code; the inputs are dyadic, so exact in float. The float
// evaluation agrees to float rounding: within 1e-6 relative (about 16 ULP; the largest seen is V_Sheen's
// 2.3e-7, where l(x)'s sum cancels), so that a constant wrong in its fifth digit fails.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"

using namespace brdf;

namespace {
// The float evaluation of the gltf term |name| (its only overload) at |args| (components flattened).
std::vector<float> evaluate(const std::string& name, const std::vector<float>& args) {
  const std::vector<const spec::Term*> terms = spec::find_terms(spec::Profile::Gltf, name);
  REQUIRE_MESSAGE(terms.size() == 1, name);
  spec::TracedModule tm = spec::trace_terms(terms);
  ir::FloatEvaluator e(tm.module);
  return ir::evaluate_float(e, tm.term_functions[0], args);
}

void check_close(const std::string& name, const std::vector<float>& args, const std::vector<double>& expected) {
  const std::vector<float> got = evaluate(name, args);
  REQUIRE(got.size() == expected.size());
  for (size_t c = 0; c < got.size(); ++c) {
    CAPTURE(name);
    CAPTURE(c);
    CAPTURE(got[c]);
    CHECK(std::fabs(got[c] - expected[c]) <= 1e-6 * std::fabs(expected[c]));
  }
}
}  // namespace

TEST_CASE("gltf_terms_test: the gltf profile holds Diffuse_Lambert and the twelve glTF terms, in TERMS.md's order") {
  std::vector<std::string> names;
  for (const spec::Term* t : spec::terms_in_profile(spec::Profile::Gltf)) {
    names.push_back(t->info.name);
    if (t->info.name == "Diffuse_Lambert") continue;  // glTF's core diffuse, shared with the Unreal profiles
    CHECK_MESSAGE(t->info.profiles == std::vector<spec::Profile>{spec::Profile::Gltf}, t->info.name);
  }
  CHECK(spec::find_terms(spec::Profile::Gltf, "Diffuse_Lambert").at(0)->info.profiles ==
        std::vector<spec::Profile>{spec::Profile::Ue4, spec::Profile::Ue5, spec::Profile::Gltf});
  CHECK(names == std::vector<std::string>{"Diffuse_Lambert", "F_SchlickF90", "V_GGXCorrelated", "D_GGXalpha",
                                          "D_GGXAnisotropic", "V_GGXAnisotropic", "D_CharlieSheen", "V_Sheen",
                                          "V_Kelemen", "D_GGXFilament", "V_SmithGGXCorrelatedFast", "V_Neubelt",
                                          "Fd_Wrap"});
  CHECK(spec::to_string(spec::Profile::Gltf) == "gltf");
  CHECK_FALSE(spec::is_unreal(spec::Profile::Gltf));
  CHECK(spec::is_unreal(spec::Profile::Ue4));
}

TEST_CASE("gltf_terms_test: signatures, families and reference models as TERMS.md gives them") {
  struct Row {
    const char* name;
    const char* signature;
    spec::Family family;
    const char* reference;
  };
  const char* smith = "Vis_SmithJoint";
  const Row rows[] = {
      {"F_SchlickF90", "float3 F_SchlickF90(float3 F0, float3 F90, float VoH)", spec::Family::Fresnel,
       "F_Fresnel without the 0.99 clamp"},
      {"V_GGXCorrelated", "float V_GGXCorrelated(float NoL, float NoV, float alpha)", spec::Family::Visibility, ""},
      {"D_GGXalpha", "float D_GGXalpha(float NoH, float alpha)", spec::Family::Ndf, ""},
      {"D_GGXAnisotropic", "float D_GGXAnisotropic(float NoH, float ToH, float BoH, float at, float ab)",
       spec::Family::Ndf, ""},
      {"V_GGXAnisotropic",
       "float V_GGXAnisotropic(float NoL, float NoV, float ToV, float BoV, float ToL, float BoL, float at, float ab)",
       spec::Family::Visibility, ""},
      {"D_CharlieSheen", "float D_CharlieSheen(float sheenRoughness, float NoH)", spec::Family::Ndf, ""},
      {"V_Sheen", "float V_Sheen(float NoL, float NoV, float sheenRoughness)", spec::Family::Visibility, ""},
      {"V_Kelemen", "float V_Kelemen(float LoH)", spec::Family::Visibility, smith},
      {"D_GGXFilament", "float D_GGXFilament(float alpha, float NoH)", spec::Family::Ndf, ""},
      {"V_SmithGGXCorrelatedFast", "float V_SmithGGXCorrelatedFast(float alpha, float NoV, float NoL)",
       spec::Family::Visibility, smith},
      {"V_Neubelt", "float V_Neubelt(float NoV, float NoL)", spec::Family::Visibility, ""},
      {"Fd_Wrap", "float Fd_Wrap(float NoL, float w)", spec::Family::Diffuse, ""},
  };
  for (const Row& r : rows) {
    CAPTURE(r.name);
    const std::vector<const spec::Term*> t = spec::find_terms(spec::Profile::Gltf, r.name);
    REQUIRE(t.size() == 1);
    CHECK(t[0]->info.signature() == r.signature);
    CHECK(t[0]->info.family == r.family);
    CHECK(t[0]->info.reference == r.reference);
    CHECK(t[0]->info.precisions == std::vector<spec::Precision>{spec::Precision::Fp32, spec::Precision::Fp16});
  }
  // Geometric parameters are sampled from N, V, L, T = X, B = Y; the alphas and sheen roughness in [0, 1].
  const spec::TermInfo& v = spec::find_terms(spec::Profile::Gltf, "V_GGXAnisotropic")[0]->info;
  CHECK(v.params[2].semantic == spec::Semantic::XoV);
  CHECK(v.params[5].semantic == spec::Semantic::YoL);
  CHECK(v.params[2].domain.lo == -1);
  CHECK(v.params[6].semantic == spec::Semantic::Alpha);
  const spec::TermInfo& w = spec::find_terms(spec::Profile::Gltf, "Fd_Wrap")[0]->info;
  CHECK(w.params[1].semantic == spec::Semantic::Weight);
  CHECK((w.params[1].domain.lo == 0 && w.params[1].domain.hi == 1));
}

TEST_CASE("gltf_terms_test: each term's value matches a hand computation of its formula") {
  check_close("F_SchlickF90", {0.04f, 0.5f, 1, 1, 1, 0.5f, 0.25f}, {0.26781250000000001, 0.61865234375, 0.88134765625});
  check_close("V_GGXCorrelated", {0.5f, 0.75f, 0.25f}, {0.63079288254201038});
  check_close("V_GGXCorrelated", {0.125f, 1, 0.875f}, {0.49895711100998769});
  check_close("D_GGXalpha", {0.875f, 0.25f}, {0.24976660601454612});
  check_close("D_GGXalpha", {1, 0.5f}, {1.2732395447351628});  // 1/(π·α²)
  check_close("D_GGXAnisotropic", {0.875f, 0.25f, -0.375f, 0.5f, 0.125f}, {0.050770799090103721});
  check_close("D_GGXAnisotropic", {1, 0, 0, 0.25f, 0.25f}, {5.0929581789406511});  // 1/(π·at·ab)
  check_close("V_GGXAnisotropic", {0.5f, 0.75f, 0.25f, -0.5f, -0.375f, 0.625f, 0.5f, 0.125f}, {0.63595551005134532});
  check_close("D_CharlieSheen", {0.5f, 0.625f}, {0.35460156510171797});
  check_close("D_CharlieSheen", {0.875f, 0.25f}, {0.5044691276938178});
  // Both branches of Λ: NoV < 0.5 takes exp(l(cos)), NoL ≥ 0.5 takes exp(2·l(0.5) − l(1 − cos)).
  check_close("V_Sheen", {0.75f, 0.25f, 0.5f}, {0.26013064691464471});
  check_close("V_Sheen", {0.875f, 0.375f, 0.875f}, {0.32854305429726699});
  check_close("V_Kelemen", {0.625f}, {0.64});
  check_close("D_GGXFilament", {0.25f, 0.875f}, {0.24976660601454612});  // the same GGX as D_GGXalpha
  check_close("V_SmithGGXCorrelatedFast", {0.25f, 0.75f, 0.5f}, {0.5714285714285714});
  check_close("V_Neubelt", {0.75f, 0.5f}, {0.2857142857142857});
  check_close("Fd_Wrap", {0.25f, 0.5f}, {0.33333333333333331});
  check_close("Fd_Wrap", {0.625f, 0.25f}, {0.56});
  CHECK(evaluate("Fd_Wrap", {-0.75f, 0.5f}) == std::vector<float>{0.0f});  // saturate's lower end
}
