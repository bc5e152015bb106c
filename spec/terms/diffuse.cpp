// spec/terms/diffuse.cpp — the diffuse family: Lambert, Burley, Oren–Nayar (Gotanda's fit), Gotanda 2014.
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;
using namespace helpers;

Float3 diffuse_lambert(Float3 DiffuseColor) { return DiffuseColor * (1 / PI); }

Float3 diffuse_burley(Float3 DiffuseColor, Float Roughness, Float NoV, Float NoL, Float VoH) {
  Float FD90 = let("FD90", 0.5f + 2 * VoH * VoH * Roughness);
  Float FdV = let("FdV", 1 + (FD90 - 1) * Pow5(1 - NoV));
  Float FdL = let("FdL", 1 + (FD90 - 1) * Pow5(1 - NoL));
  return DiffuseColor * ((1 / PI) * FdV * FdL);
}

Float3 diffuse_oren_nayar(Float3 DiffuseColor, Float Roughness, Float NoV, Float NoL, Float VoH) {
  Float a = let("a", Roughness * Roughness);
  Float s = let("s", a);
  Float s2 = let("s2", s * s);
  Float VoL = let("VoL", 2 * VoH * VoH - 1);  // double angle identity
  Float Cosri = let("Cosri", VoL - NoV * NoL);
  Float C1 = let("C1", 1 - 0.5f * s2 / (s2 + 0.33f));
  Float C2 = let("C2", 0.45f * s2 / (s2 + 0.09f) * Cosri * select(Cosri >= 0, rcp(max(NoL, NoV)), Float(1)));
  return DiffuseColor / PI * (C1 + C2) * (1 + Roughness * 0.5f);
}

// No stable variant (issue 13 item 5): the report's unstable regions lie at NoL → 0 (2^-24, 2^-126), where
// 1 − pow(1 − NoL, e) cancels; its stable form is −expm1(e·log1p(−NoL)), and the DSL has neither expm1
// nor log1p. The result there is below 1e-8 in absolute terms.
Float3 diffuse_gotanda(Float3 DiffuseColor, Float Roughness, Float NoV, Float NoL, Float VoH) {
  Float a = let("a", Roughness * Roughness);
  Float a2 = let("a2", a * a);
  Float F0 = let("F0", 0.04f);
  Float VoL = let("VoL", 2 * VoH * VoH - 1);  // double angle identity
  Float Cosri = let("Cosri", VoL - NoV * NoL);
  Float a2_13 = let("a2_13", a2 + 1.36053f);
  Float Fr = let(
      "Fr", (1 - (0.542026f * a2 + 0.303573f * a) / a2_13) * (1 - pow(1 - NoV, 5 - 4 * a2) / a2_13) *
                ((-0.733996f * a2 * a + 1.50912f * a2 - 1.16402f * a) * pow(1 - NoV, 1 + rcp(39 * a2 * a2 + 1)) + 1));
  Float Lm = let("Lm", (max(1 - 2 * a, 0) * (1 - Pow5(1 - NoL)) + min(2 * a, 1)) * (1 - 0.5f * a * (NoL - 1)) * NoL);
  Float Vd = let("Vd", (a2 / ((a2 + 0.09f) * (1.31072f + 0.995584f * NoV))) *
                           (1 - pow(1 - NoL, (1 - 0.3726732f * NoV * NoV) / (0.188566f + 0.38841f * NoV))));
  Float Bp = let("Bp", select(Cosri < 0, 1.4f * NoV * NoL * Cosri, Cosri));
  Float Lr = let("Lr", (Float(21.0f) / 20.0f) * (1 - F0) * (Fr * Lm + Vd + Bp));
  return DiffuseColor / PI * Lr;
}

const ParamInfo kNoV = cosine("NoV", Semantic::NoV);
const ParamInfo kNoL = cosine("NoL", Semantic::NoL);
const ParamInfo kVoH = cosine("VoH", Semantic::VoH);

}  // namespace

void add_diffuse_terms(std::vector<Term>& terms) {
  const std::vector<Profile> both{Profile::Ue4, Profile::Ue5};
  const TermFamily diffuse{Family::Diffuse};
  const std::vector<ParamInfo> lobe = {colour("DiffuseColor", Semantic::DiffuseColor), roughness("Roughness"), kNoV,
                                       kNoL, kVoH};
  // Lambert is glTF's core diffuse too (Appendix B), so the gltf profile has it: a scene profile's
  // diffuse role in that API (scene/builtin_profiles.cpp) finds it there.
  terms.push_back(define_term(diffuse("Diffuse_Lambert", {Profile::Ue4, Profile::Ue5, Profile::Gltf},
                                      {colour("DiffuseColor", Semantic::DiffuseColor)}),
                              &diffuse_lambert));
  terms.push_back(define_term(
      diffuse("Diffuse_Burley", both, lobe, "[Burley 2012, \"Physically-Based Shading at Disney\"]"), &diffuse_burley));
  terms.push_back(
      define_term(diffuse("Diffuse_OrenNayar", both, lobe,
                          "[Gotanda 2012, \"Beyond a Simple Physically Based Blinn-Phong Model in Real-Time\"]",
                          "Oren-Nayar qualitative model"),
                  &diffuse_oren_nayar));
  terms.push_back(define_term(
      diffuse("Diffuse_Gotanda", both, lobe, "[Gotanda 2014, \"Designing Reflectance Models for New Consoles\"]"),
      &diffuse_gotanda));
}

}  // namespace brdf::spec
