// spec/terms/visibility.cpp — the visibility family Vis = G / (4·NoL·NoV): implicit, Neumann, Kelemen,
// Schlick, the Smith family (separable, joint, joint approximation, anisotropic joint), cloth and Charlie.
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;
using namespace helpers;

Float vis_implicit() { return Float(0.25f); }

Float vis_neumann(Float NoV, Float NoL) { return 1 / (4 * max(NoL, NoV)); }

Float vis_kelemen(Float VoH) { return rcp(4 * VoH * VoH + 1e-5f); }

// Schlick's separable form over k; ue4 derives k from Roughness, ue5 from a2.
Float vis_schlick_k(Float k, Float NoV, Float NoL) {
  Float Vis_SchlickV = let("Vis_SchlickV", NoV * (1 - k) + k);
  Float Vis_SchlickL = let("Vis_SchlickL", NoL * (1 - k) + k);
  return 0.25f / (Vis_SchlickV * Vis_SchlickL);
}
Float vis_schlick_ue4(Float Roughness, Float NoV, Float NoL) {
  return vis_schlick_k(let("k", Square(Roughness) * 0.5f), NoV, NoL);
}
Float vis_schlick_ue5(Float a2, Float NoV, Float NoL) { return vis_schlick_k(let("k", sqrt(a2) * 0.5f), NoV, NoL); }

// No stable variants of Vis_Smith, Vis_SmithJoint, Vis_SmithJointApprox (issue 13 item 5): their unstable
// regions lie at a cosine ≤ 2^-126 (NoL·NoL or SV + SL underflows), not at a cancellation; a fix would
// rescale the evaluation, not regroup it.
Float vis_smith(Float a2, Float NoV, Float NoL) {
  Float Vis_SmithV = let("Vis_SmithV", NoV + sqrt(NoV * (NoV - NoV * a2) + a2));
  Float Vis_SmithL = let("Vis_SmithL", NoL + sqrt(NoL * (NoL - NoL * a2) + a2));
  return rcp(Vis_SmithV * Vis_SmithL);
}
Float vis_smith_ue4(Float Roughness, Float NoV, Float NoL) {
  Float a = let("a", Square(Roughness));
  return vis_smith(let("a2", a * a), NoV, NoL);
}

Float vis_smith_joint_approx_a(Float a, Float NoV, Float NoL) {
  Float Vis_SmithV = let("Vis_SmithV", NoL * (NoV * (1 - a) + a));
  Float Vis_SmithL = let("Vis_SmithL", NoV * (NoL * (1 - a) + a));
  // Note: will generate NaNs with Roughness = 0. MinRoughness is used to prevent this.
  return 0.5f * rcp(Vis_SmithV + Vis_SmithL);
}
Float vis_smith_joint_approx_ue4(Float Roughness, Float NoV, Float NoL) {
  return vis_smith_joint_approx_a(let("a", Square(Roughness)), NoV, NoL);
}
Float vis_smith_joint_approx_ue5(Float a2, Float NoV, Float NoL) {
  return vis_smith_joint_approx_a(let("a", sqrt(a2)), NoV, NoL);
}

Float vis_smith_joint(Float a2, Float NoV, Float NoL) {
  Float Vis_SmithV = let("Vis_SmithV", NoL * sqrt(NoV * (NoV - NoV * a2) + a2));
  Float Vis_SmithL = let("Vis_SmithL", NoV * sqrt(NoL * (NoL - NoL * a2) + a2));
  return 0.5f * rcp(Vis_SmithV + Vis_SmithL);
}

Float vis_smith_joint_aniso(Float ax, Float ay, Float NoV, Float NoL, Float XoV, Float XoL, Float YoV, Float YoL) {
  Float Vis_SmithV = let("Vis_SmithV", NoL * length(Float3(ax * XoV, ay * YoV, NoV)));
  Float Vis_SmithL = let("Vis_SmithL", NoV * length(Float3(ax * XoL, ay * YoL, NoL)));
  return 0.5f * rcp(Vis_SmithV + Vis_SmithL);
}

// Vis_Cloth (ue4 and ue5) and Vis_Ashikhmin (ue5) are the same mathematics.
Float vis_cloth(Float NoV, Float NoL) { return rcp(4 * (NoL + NoV - NoL * NoV)); }

// Λ's fit from [Estevez and Kulla 2017], Unreal's grouping: a·rcp((1 + b·pow(x, c)) + d·x + e).
Float vis_charlie_l_body(Float x, Float r) {
  Float InvR = let("InvR", 1 - saturate(r));  // Unreal: r = saturate(r); r = 1 - (1 - r) * (1 - r)
  r = let("rr", 1 - InvR * InvR);
  Float a = let("a", lerp(25.3245f, 21.5473f, r));
  Float b = let("b", lerp(3.32435f, 3.82987f, r));
  Float c = let("c", lerp(0.16801f, 0.19823f, r));
  Float d = let("d", lerp(-1.27393f, -1.97760f, r));
  Float e = let("e", lerp(-4.85967f, -4.32054f, r));
  return a * rcp((1 + b * pow(x, c)) + d * x + e);
}
Float Vis_Charlie_L(Float x, Float r) {
  return call_helper(ir::Origin::LocalHelper, "Vis_Charlie_L", {"x", "r"}, &vis_charlie_l_body, x, r);
}
Float charlie_lambda(Float cos_theta, Float Roughness) {
  Float L_half = let("TwoL_half", 2 * Vis_Charlie_L(0.5f, Roughness));
  return select(cos_theta < 0.5f, exp(Vis_Charlie_L(cos_theta, Roughness)),
                exp(L_half - Vis_Charlie_L(1 - cos_theta, Roughness)));
}
Float vis_charlie(Float Roughness, Float NoV, Float NoL) {
  Float VisV = let("VisV", charlie_lambda(NoV, Roughness));
  Float VisL = let("VisL", charlie_lambda(NoL, Roughness));
  return rcp((1 + VisV + VisL) * (4 * NoV * NoL));
}

const ParamInfo kNoV = cosine("NoV", Semantic::NoV);
const ParamInfo kNoL = cosine("NoL", Semantic::NoL);

}  // namespace

void add_visibility_terms(std::vector<Term>& terms) {
  const std::vector<Profile> both{Profile::Ue4, Profile::Ue5};
  const TermFamily vis{Family::Visibility, "Vis_SmithJoint"};
  const char* schlick = "[Schlick 1994, \"An Inexpensive BRDF Model for Physically-Based Rendering\"]";
  const char* smith = "[Smith 1967, \"Geometrical shadowing of a random rough surface\"]";
  const char* heitz = "[Heitz 2014, \"Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs\"]";
  const Profile ue4 = Profile::Ue4, ue5 = Profile::Ue5;
  terms.push_back(define_term(vis("Vis_Implicit", both, {}, ""), &vis_implicit));
  terms.push_back(define_term(
      vis("Vis_Neumann", both, {kNoV, kNoL}, "[Neumann et al. 1999, \"Compact metallic reflectance models\"]"),
      &vis_neumann));
  terms.push_back(define_term(
      vis("Vis_Kelemen", both, {cosine("VoH", Semantic::VoH)},
          "[Kelemen 2001, \"A microfacet based coupled specular-matte BRDF model with importance sampling\"]"),
      &vis_kelemen));
  terms.push_back(
      define_term(vis("Vis_Schlick", {ue4}, {roughness("Roughness"), kNoV, kNoL}, schlick), &vis_schlick_ue4));
  terms.push_back(define_term(vis("Vis_Schlick", {ue5}, {alpha2("a2"), kNoV, kNoL}, schlick), &vis_schlick_ue5));
  terms.push_back(define_term(vis("Vis_Smith", {ue4}, {roughness("Roughness"), kNoV, kNoL}, smith), &vis_smith_ue4));
  terms.push_back(define_term(vis("Vis_Smith", {ue5}, {alpha2("a2"), kNoV, kNoL}, smith), &vis_smith));
  terms.push_back(define_term(vis("Vis_SmithJointApprox", {ue4}, {roughness("Roughness"), kNoV, kNoL}, heitz),
                              &vis_smith_joint_approx_ue4));
  terms.push_back(
      define_term(vis("Vis_SmithJointApprox", {ue5}, {alpha2("a2"), kNoV, kNoL}, heitz), &vis_smith_joint_approx_ue5));
  terms.push_back(define_term(vis("Vis_SmithJoint", {ue5}, {alpha2("a2"), kNoV, kNoL}, heitz, ""), &vis_smith_joint));
  terms.push_back(define_term(
      vis("Vis_SmithJointAniso", {ue5},
          {alpha("ax"), alpha("ay"), kNoV, kNoL, projection("XoV", Semantic::XoV), projection("XoL", Semantic::XoL),
           projection("YoV", Semantic::YoV), projection("YoL", Semantic::YoL)},
          heitz, ""),
      &vis_smith_joint_aniso));
  terms.push_back(define_term(vis("Vis_Cloth", both, {kNoV, kNoL}, "", ""), &vis_cloth));
  terms.push_back(define_term(vis("Vis_Charlie", {ue5}, {roughness("Roughness"), kNoV, kNoL},
                                  "[Estevez and Kulla 2017, \"Production Friendly Microfacet Sheen BRDF\"]", "V_Sheen"),
                              &vis_charlie));
  terms.push_back(define_term(
      vis("Vis_Ashikhmin", {ue5}, {kNoV, kNoL}, "[Ashikhmin et al. 2000, \"A microfacet-based BRDF generator\"]", ""),
      &vis_cloth));
}

}  // namespace brdf::spec
