// spec/terms/fresnel.cpp — Fresnel: none, Schlick (and its F0/F90 overload), Schlick's spherical-Gaussian
// form, and the exact unpolarised dielectric Fresnel with the index derived from F0.
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;
using namespace helpers;

Float3 f_none(Float3 SpecularColor) { return SpecularColor; }

// Anything less than 2% is physically impossible and is instead considered to be shadowing.
Float3 schlick_blend(Float3 SpecularColor, Float Fc) {
  return saturate(50.0f * SpecularColor.g()) * Fc + (1 - Fc) * SpecularColor;
}
Float3 f_schlick(Float3 SpecularColor, Float VoH) {
  Float Fc = let("Fc", Pow5(1 - VoH));  // 1 sub, 3 mul
  return schlick_blend(SpecularColor, Fc);
}
Float3 f_schlick_sg(Float3 SpecularColor, Float VoH) {
  Float Fc = let("Fc", exp2((-5.55473f * VoH - 6.98316f) * VoH));
  return schlick_blend(SpecularColor, Fc);
}
Float3 f_schlick_f90(Float3 F0, Float3 F90, Float VoH) {
  Float Fc = let("Fc", Pow5(1 - VoH));
  return F90 * Fc + (1 - Fc) * F0;
}

Float3 f_fresnel(Float3 SpecularColor, Float VoH) {
  Float3 SpecularColorSqrt = let("SpecularColorSqrt", sqrt(clamp(SpecularColor, 0, 0.99f)));
  Float3 n = let("n", (1 + SpecularColorSqrt) / (1 - SpecularColorSqrt));
  Float3 g = let("g", sqrt(n * n + VoH * VoH - 1));
  return 0.5f * Square((g - VoH) / (g + VoH)) * (1 + Square(((g + VoH) * VoH - 1) / ((g - VoH) * VoH + 1)));
}

}  // namespace

void add_fresnel_terms(std::vector<Term>& terms) {
  const std::vector<Profile> both{Profile::Ue4, Profile::Ue5};
  const char* schlick = "[Schlick 1994, \"An Inexpensive BRDF Model for Physically-Based Rendering\"]";
  const char* exact = "F_Fresnel without the 0.99 clamp";
  const TermFamily fresnel{Family::Fresnel, "", {0, 1}};  // a reflectance
  const ParamInfo VoH = cosine("VoH", Semantic::VoH);
  terms.push_back(
      define_term(fresnel("F_None", both, {colour("SpecularColor", Semantic::SpecularColor)}, "", exact), &f_none));
  terms.push_back(define_term(
      fresnel("F_Schlick", both, {colour("SpecularColor", Semantic::SpecularColor), VoH}, schlick, exact), &f_schlick));
  terms.push_back(
      define_term(fresnel("F_Schlick", {Profile::Ue5},
                          {colour("F0", Semantic::SpecularColor), colour("F90", Semantic::F90), VoH}, schlick, exact),
                  &f_schlick_f90));
  terms.push_back(define_term(
      fresnel("F_SchlickSG", both, {colour("SpecularColor", Semantic::SpecularColor), VoH},
              "[Lagarde 2012, \"Spherical Gaussian approximation for Blinn-Phong, Phong and Fresnel\"]", exact),
      &f_schlick_sg));
  terms.push_back(define_term(
      fresnel("F_Fresnel", both, {colour("SpecularColor", Semantic::SpecularColor), VoH}, "", ""), &f_fresnel));
}

}  // namespace brdf::spec
