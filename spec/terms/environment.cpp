// spec/terms/environment.cpp — the split-sum environment BRDF: read from Unreal's pre-integrated table
// (EnvBRDF), and its analytic approximations [Lazarov 2013].
#include <utility>

#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;

// Importance sampled preintegrated G * F: AB is PreIntegratedGF's (scale, bias) at (NoV, Roughness), the
// table sample the emitted shader makes first (add_environment_terms).
Float3 env_brdf(Float3 SpecularColor, Float2 AB) {
  // Anything less than 2% is physically impossible and is instead considered to be shadowing.
  return let("GF", SpecularColor * AB.x() + saturate(50.0f * SpecularColor.g()) * AB.y());
}

// Adaptation to fit Unreal's G term.
Float3 env_brdf_approx(Float3 SpecularColor, Float Roughness, Float NoV) {
  Float4 c0 = let("c0", Float4(-1, -0.0275f, -0.572f, 0.022f));
  Float4 c1 = let("c1", Float4(1, 0.0425f, 1.04f, -0.04f));
  Float4 r = let("r", Roughness * c0 + c1);
  Float a004 = let("a004", min(r.x() * r.x(), exp2(-9.28f * NoV)) * r.x() + r.y());
  Float2 AB = let("AB", Float2(-1.04f, 1.04f) * a004 + r.zw());
  // Anything less than 2% is physically impossible and is instead considered to be shadowing.
  Float ABy = let("ABy", AB.y() * saturate(50.0f * SpecularColor.g()));
  return SpecularColor * AB.x() + ABy;
}

// Same as EnvBRDFApprox(0.04, Roughness, NoV).
Float env_brdf_approx_nonmetal(Float Roughness, Float NoV) {
  Float2 c0 = let("c0", Float2(-1, -0.0275f));
  Float2 c1 = let("c1", Float2(1, 0.0425f));
  Float2 r = let("r", Roughness * c0 + c1);
  return min(r.x() * r.x(), exp2(-9.28f * NoV)) * r.x() + r.y();
}

}  // namespace

void add_environment_terms(std::vector<Term>& terms) {
  const std::vector<Profile> both{Profile::Ue4, Profile::Ue5};
  const char* lazarov = "[Lazarov 2013, \"Getting More Physical in Call of Duty: Black Ops II\"]";
  // The split-sum pair scales F0 and adds a bias: the result is a reflectance, in [0, 1].
  const TermFamily environment{Family::Environment, "split-sum pre-integrated GGX Smith Schlick", {0, 1}};
  const ParamInfo NoV = cosine("NoV", Semantic::NoV);
  // Unreal's table sample, as 4.19's BRDF.ush writes it; its entries are a scale and a bias in [0, 1].
  TermInfo table = environment("EnvBRDF", both, {colour("SpecularColor", Semantic::SpecularColor), sampled("AB")},
                               "[Karis 2013, \"Real Shading in Unreal Engine 4\"]", "");
  table.samples = {{.param = "AB",
                    .texture = "PreIntegratedGF",
                    .sampler = "PreIntegratedGFSampler",
                    .inputs = {roughness("Roughness"), NoV},
                    .uv = {"NoV", "Roughness"},
                    .channels = "rg",
                    .lod = 0}};
  table.unreal_spelling = Precision::Fp16;  // half3 EnvBRDF(half3 SpecularColor, half Roughness, half NoV)
  table.output = {0, 2};  // SpecularColor * A + B: a real table keeps A + B <= 1, its declared domain does not
  terms.push_back(define_term(std::move(table), &env_brdf));
  // Unreal declares both with half (4.19's BRDF.ush).
  TermInfo approx = environment(
      "EnvBRDFApprox", both, {colour("SpecularColor", Semantic::SpecularColor), roughness("Roughness"), NoV}, lazarov);
  approx.unreal_spelling = Precision::Fp16;
  terms.push_back(define_term(std::move(approx), &env_brdf_approx));
  TermInfo nonmetal = environment("EnvBRDFApproxNonmetal", both, {roughness("Roughness"), NoV}, lazarov);
  nonmetal.unreal_spelling = Precision::Fp16;
  terms.push_back(define_term(std::move(nonmetal), &env_brdf_approx_nonmetal));
}

}  // namespace brdf::spec
