// spec/terms/gltf.cpp — the terms glTF 2.0 scenes need (the Khronos glTF spec's Appendix B, the
// KHR_materials_sheen and KHR_materials_anisotropy extensions, and Filament's clear-coat and cloth
// terms), in the profile-independent API profile gltf. α is the glTF alpha, roughness².
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;
using namespace helpers;

Float3 f_schlick_f90(Float3 F0, Float3 F90, Float VoH) { return F0 + (F90 - F0) * Pow5(1 - VoH); }

// The exact height-correlated Smith term over alpha (glTF core).
Float v_ggx_correlated(Float NoL, Float NoV, Float alpha) {
  Float a2 = let("a2", alpha * alpha);
  Float GV = let("GV", NoL * sqrt(NoV * NoV * (1 - a2) + a2));
  Float GL = let("GL", NoV * sqrt(NoL * NoL * (1 - a2) + a2));
  return 0.5f / (GV + GL);
}

Float d_ggx_alpha(Float NoH, Float alpha) {
  Float a2 = let("a2", alpha * alpha);
  Float f = let("f", NoH * NoH * (a2 - 1) + 1);
  return a2 / (PI * f * f);
}

// D_GGXalpha's stable variant: f = NoH²(a2 − 1) + 1 cancels to 0 as NoH → 1 with a small a2 (as Unreal's
// D_GGX's d does), giving +inf where the exact value is 1/(π·a2). 1 − NoH² as (1 − NoH)(1 + NoH) keeps a2, and
// (a2/f)/(π·f) avoids f·f's underflow; the same form as D_GGX_Stable, in glTF's parameter order.
Float d_ggx_alpha_stable(Float NoH, Float alpha) {
  Float a2 = let("a2", alpha * alpha);
  Float f = let("f", (1 - NoH) * (1 + NoH) + NoH * NoH * a2);
  return a2 / f / (PI * f);
}

// KHR_materials_anisotropy: |at| along the tangent T, |ab| along the bitangent B.
Float d_ggx_anisotropic(Float NoH, Float ToH, Float BoH, Float at, Float ab) {
  Float a2 = let("a2", at * ab);
  Float3 f = let("f", Float3(ab * ToH, at * BoH, a2 * NoH));
  Float w2 = let("w2", a2 / dot(f, f));
  return a2 * w2 * w2 / PI;
}

Float v_ggx_anisotropic(Float NoL, Float NoV, Float ToV, Float BoV, Float ToL, Float BoL, Float at, Float ab) {
  Float GV = let("GV", NoL * length(Float3(at * ToV, ab * BoV, NoV)));
  Float GL = let("GL", NoV * length(Float3(at * ToL, ab * BoL, NoL)));
  return 0.5f / (GV + GL);
}

// KHR_materials_sheen: Charlie over αg = sheenRoughness².
Float d_charlie_sheen(Float sheenRoughness, Float NoH) {
  Float alphaG = let("alphaG", sheenRoughness * sheenRoughness);
  Float invR = let("invR", 1 / alphaG);
  Float sin2h = let("sin2h", 1 - NoH * NoH);
  return (2 + invR) * pow(sin2h, invR * 0.5f) / (2 * PI);
}

// l(x) of the sheen visibility fit, over t = (1 − αg)²: a/(1 + b·pow(x, c)) + d·x + e.
Float v_sheen_l_body(Float x, Float t) {
  Float a = let("a", lerp(21.5473f, 25.3245f, t));
  Float b = let("b", lerp(3.82987f, 3.32435f, t));
  Float c = let("c", lerp(0.19823f, 0.16801f, t));
  Float d = let("d", lerp(-1.97760f, -1.27393f, t));
  Float e = let("e", lerp(-4.32054f, -4.85967f, t));
  return a / (1 + b * pow(x, c)) + d * x + e;
}
Float V_Sheen_L(Float x, Float t) {
  return call_helper(ir::Origin::LocalHelper, "V_Sheen_L", {"x", "t"}, &v_sheen_l_body, x, t);
}
// Λ(cos) = |cos| < 0.5 ? exp(l(cos)) : exp(2·l(0.5) − l(1 − cos)).
Float sheen_lambda(Float cos_theta, Float t) {
  Float TwoL_half = let("TwoL_half", 2 * V_Sheen_L(0.5f, t));
  return select(abs(cos_theta) < 0.5f, exp(V_Sheen_L(cos_theta, t)), exp(TwoL_half - V_Sheen_L(1 - cos_theta, t)));
}
Float v_sheen(Float NoL, Float NoV, Float sheenRoughness) {
  Float alphaG = let("alphaG", sheenRoughness * sheenRoughness);
  Float t = let("t", Square(1 - alphaG));
  Float LambdaV = let("LambdaV", sheen_lambda(NoV, t));
  Float LambdaL = let("LambdaL", sheen_lambda(NoL, t));
  return 1 / ((1 + LambdaV + LambdaL) * (4 * NoV * NoL));
}

// Clear coat, Filament's choice.
Float v_kelemen(Float LoH) { return 0.25f / (LoH * LoH); }

// Filament's form of GGX over alpha.
Float d_ggx_filament(Float alpha, Float NoH) {
  Float o = let("o", 1 - NoH * NoH);
  Float q = let("q", NoH * alpha);
  Float k = let("k", alpha / (o + q * q));
  return k * k * (1 / PI);
}

Float v_smith_ggx_correlated_fast(Float alpha, Float NoV, Float NoL) {
  return 0.5f / lerp(2 * NoL * NoV, NoL + NoV, alpha);
}

// Filament's cloth visibility: Vis_Cloth's mathematics, spelt with a division.
Float v_neubelt(Float NoV, Float NoL) { return 1 / (4 * (NoL + NoV - NoL * NoV)); }

// Energy-conserving wrapped diffuse (Filament's cloth); the caller multiplies by the diffuse colour / π.
Float fd_wrap(Float NoL, Float w) { return saturate((NoL + w) / Square(1 + w)); }

const ParamInfo kNoV = cosine("NoV", Semantic::NoV);
const ParamInfo kNoL = cosine("NoL", Semantic::NoL);
const ParamInfo kNoH = cosine("NoH", Semantic::NoH);

}  // namespace

void add_gltf_terms(std::vector<Term>& terms) {
  const std::vector<Profile> gltf{Profile::Gltf};
  const TermFamily diffuse{Family::Diffuse};
  const TermFamily ndf{Family::Ndf};
  const TermFamily vis{Family::Visibility, "Vis_SmithJoint"};
  const TermFamily fresnel{Family::Fresnel, "F_Fresnel without the 0.99 clamp", {0, 1}};  // a reflectance
  const char* walter = "[Walter et al. 2007, \"Microfacet models for refraction through rough surfaces\"]";
  const char* heitz = "[Heitz 2014, \"Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs\"]";
  const char* charlie = "[Estevez and Kulla 2017, \"Production Friendly Microfacet Sheen BRDF\"]";
  const ParamInfo at = alpha("at"), ab = alpha("ab");
  terms.push_back(define_term(
      fresnel("F_SchlickF90", gltf,
              {colour("F0", Semantic::SpecularColor), colour("F90", Semantic::F90), cosine("VoH", Semantic::VoH)},
              "[Schlick 1994, \"An Inexpensive BRDF Model for Physically-Based Rendering\"]"),
      &f_schlick_f90));
  terms.push_back(
      define_term(vis("V_GGXCorrelated", gltf, {kNoL, kNoV, alpha("alpha")}, heitz, ""), &v_ggx_correlated));
  terms.push_back(define_term(ndf("D_GGXalpha", gltf, {kNoH, alpha("alpha")}, walter), &d_ggx_alpha));
  terms.push_back(define_term(stable_variant(terms.back().info,
                                             "1 - NoH^2 as (1 - NoH)(1 + NoH): f keeps a2 where glTF's f cancels "
                                             "to 0 (NoH -> 1, small alpha); (a2 / f) / (PI * f): f * f would "
                                             "underflow"),
                              &d_ggx_alpha_stable));
  terms.push_back(define_term(
      ndf("D_GGXAnisotropic", gltf, {kNoH, projection("ToH", Semantic::XoH), projection("BoH", Semantic::YoH), at, ab},
          "[Burley 2012, \"Physically-Based Shading at Disney\"]"),
      &d_ggx_anisotropic));
  terms.push_back(define_term(vis("V_GGXAnisotropic", gltf,
                                  {kNoL, kNoV, projection("ToV", Semantic::XoV), projection("BoV", Semantic::YoV),
                                   projection("ToL", Semantic::XoL), projection("BoL", Semantic::YoL), at, ab},
                                  heitz, ""),
                              &v_ggx_anisotropic));
  terms.push_back(
      define_term(ndf("D_CharlieSheen", gltf, {roughness("sheenRoughness"), kNoH}, charlie), &d_charlie_sheen));
  terms.push_back(define_term(vis("V_Sheen", gltf, {kNoL, kNoV, roughness("sheenRoughness")}, charlie, ""), &v_sheen));
  terms.push_back(define_term(
      vis("V_Kelemen", gltf, {cosine("LoH", Semantic::LoH)},
          "[Kelemen 2001, \"A microfacet based coupled specular-matte BRDF model with importance sampling\"]"),
      &v_kelemen));
  terms.push_back(define_term(ndf("D_GGXFilament", gltf, {alpha("alpha"), kNoH}, walter), &d_ggx_filament));
  terms.push_back(define_term(vis("V_SmithGGXCorrelatedFast", gltf, {alpha("alpha"), kNoV, kNoL},
                                  "[Hammon 2017, \"PBR Diffuse Lighting for GGX+Smith Microsurfaces\"]"),
                              &v_smith_ggx_correlated_fast));
  terms.push_back(
      define_term(vis("V_Neubelt", gltf, {kNoV, kNoL},
                      "[Neubelt and Pettineo 2013, \"Crafting a Next-Gen Material Pipeline for The Order: 1886\"]", ""),
                  &v_neubelt));
  terms.push_back(define_term(diffuse("Fd_Wrap", gltf, {kNoL, weight("w", 0, 1)}), &fd_wrap));
}

}  // namespace brdf::spec
