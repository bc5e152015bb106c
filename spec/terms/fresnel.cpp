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

// F_Schlick's stable variants (both overloads): 1 − Fc = 1 − y⁵ with y = 1 − VoH, as VoH·(1 + y + y² + y³ + y⁴),
// whose terms are all ≥ 0. Unreal's 1 − Fc cancels as VoH → 0: at VoH = 2^-14 it keeps about 13 bits, below
// 2^-24 none (F0's share of the result is lost). No variant of F_SchlickSG: its 1 − exp2(...) needs expm1,
// which the DSL does not have; its unstable regions lie at VoH ≤ 2^-126 (an error below 1e-37).
Float one_minus_pow5(Float VoH, Float y) { return let("OneMinusFc", VoH * (1 + y * (1 + y * (1 + y * (1 + y))))); }
Float3 f_schlick_stable(Float3 SpecularColor, Float VoH) {
  Float y = let("y", 1 - VoH);
  Float Fc = let("Fc", Pow5(y));
  return saturate(50.0f * SpecularColor.g()) * Fc + one_minus_pow5(VoH, y) * SpecularColor;
}
Float3 f_schlick_f90_stable(Float3 F0, Float3 F90, Float VoH) {
  Float y = let("y", 1 - VoH);
  Float Fc = let("Fc", Pow5(y));
  return F90 * Fc + one_minus_pow5(VoH, y) * F0;
}

Float3 f_fresnel(Float3 SpecularColor, Float VoH) {
  Float3 SpecularColorSqrt = let("SpecularColorSqrt", sqrt(clamp(SpecularColor, 0, 0.99f)));
  Float3 n = let("n", (1 + SpecularColorSqrt) / (1 - SpecularColorSqrt));
  Float3 g = let("g", sqrt(n * n + VoH * VoH - 1));
  return 0.5f * Square((g - VoH) / (g + VoH)) * (1 + Square(((g + VoH) * VoH - 1) / ((g - VoH) * VoH + 1)));
}

// F_Fresnel's stable variant. With s = sqrt(F0) small, n = (1 + s)/(1 − s) is near 1 and n·n − 1 cancels
// (F0 < 2^-48 leaves 0: g = VoH, and the result 1 at VoH → 0 where the exact value is F0-small, NaN at
// VoH = 0), then g − VoH cancels. Here n² − 1 = 4s/(1 − s)² and g − VoH = (n² − 1)/(g + VoH), exactly.
Float3 f_fresnel_stable(Float3 SpecularColor, Float VoH) {
  Float3 SpecularColorSqrt = let("SpecularColorSqrt", sqrt(clamp(SpecularColor, 0, 0.99f)));
  Float3 n2m1 = let("n2m1", 4 * SpecularColorSqrt / Square(1 - SpecularColorSqrt));  // n·n − 1
  Float3 g = let("g", sqrt(n2m1 + VoH * VoH));
  Float3 gmv = let("gmv", n2m1 / (g + VoH));  // g − VoH
  return 0.5f * Square(gmv / (g + VoH)) * (1 + Square(((g + VoH) * VoH - 1) / (gmv * VoH + 1)));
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
  const char* one_minus_fc = "1 - Fc as VoH*(1 + y + y^2 + y^3 + y^4), y = 1 - VoH: no cancellation as VoH -> 0";
  terms.push_back(define_term(stable_variant(terms.back().info, one_minus_fc), &f_schlick_stable));
  terms.push_back(
      define_term(fresnel("F_Schlick", {Profile::Ue5},
                          {colour("F0", Semantic::SpecularColor), colour("F90", Semantic::F90), VoH}, schlick, exact),
                  &f_schlick_f90));
  terms.push_back(define_term(stable_variant(terms.back().info, one_minus_fc), &f_schlick_f90_stable));
  terms.push_back(define_term(
      fresnel("F_SchlickSG", both, {colour("SpecularColor", Semantic::SpecularColor), VoH},
              "[Lagarde 2012, \"Spherical Gaussian approximation for Blinn-Phong, Phong and Fresnel\"]", exact),
      &f_schlick_sg));
  terms.push_back(define_term(
      fresnel("F_Fresnel", both, {colour("SpecularColor", Semantic::SpecularColor), VoH}, "", ""), &f_fresnel));
  terms.push_back(define_term(stable_variant(terms.back().info,
                                             "n*n - 1 as 4s/(1 - s)^2 and g - VoH as "
                                             "(n*n - 1)/(g + VoH): no cancellation at small F0"),
                              &f_fresnel_stable));
}

}  // namespace brdf::spec
