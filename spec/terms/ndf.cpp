// spec/terms/ndf.cpp — normal distribution functions: GGX, Blinn, Beckmann, anisotropic GGX, the inverted
// (cloth) distributions and Charlie. ue4 takes perceptual roughness, ue5 takes a2 (or the two alphas);
// each distribution's math is written once, over a2, and the ue4 form derives a2 as Unreal does.
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

namespace brdf::spec {
namespace {
using namespace brdf::dsl;
using namespace helpers;

// a = r·r; a2 = a·a, named as Unreal names them (|m| for the inverted distributions).
Float a2_from_roughness(Float Roughness, const char* a_name, const char* a2_name) {
  Float a = let(a_name, Roughness * Roughness);
  return let(a2_name, a * a);
}

Float d_ggx(Float a2, Float NoH) {
  Float d = let("d", (NoH * a2 - NoH) * NoH + 1);  // 2 mad
  return a2 / (PI * d * d);                        // 4 mul, 1 rcp
}
Float d_ggx_ue4(Float Roughness, Float NoH) { return d_ggx(a2_from_roughness(Roughness, "a", "a2"), NoH); }

// D_GGX's stable variant: d = 1 − NoH²·(1 − a2) with 1 − NoH² as (1 − NoH)(1 + NoH) (exact 1 − NoH for
// NoH ≥ 0.5), as Filament does from N × H. Unreal's (NoH·a2 − NoH)·NoH + 1 rounds NoH·a2 − NoH to −NoH at
// NoH → 1 with a small a2, so d cancels to 0 and the result is +inf where the exact value is 1/(π·a2).
// Then (a2/d)/(π·d), not a2/(π·d·d): d·d underflows where d = a2 < 2^-63 (Roughness < 2^-16 at NoH = 1).
Float d_ggx_stable(Float a2, Float NoH) {
  Float d = let("d", (1 - NoH) * (1 + NoH) + NoH * NoH * a2);
  return a2 / d / (PI * d);
}
Float d_ggx_stable_ue4(Float Roughness, Float NoH) {
  return d_ggx_stable(a2_from_roughness(Roughness, "a", "a2"), NoH);
}

// No stable variant of D_GGX at a subnormal roughness: a2 = r⁴ underflows to 0 in any evaluation from r,
// and a2/(π·d²) is 0/0 where the exact value overflows. Nor of D_Blinn, D_Beckmann, D_GGXaniso, the inverted
// distributions and D_Charlie (issue 13 item 5): their unstable regions lie at subnormal roughness or NoH,
// where a product underflows (n = 2/a2 − 2 → inf, then inf·0), not at a cancellation.
Float d_blinn(Float a2, Float NoH) {
  Float n = let("n", 2 / a2 - 2);
  return (n + 2) / (2 * PI) * PhongShadingPow(NoH, n);  // 1 mad, 1 exp, 1 mul, 1 log
}
Float d_blinn_ue4(Float Roughness, Float NoH) { return d_blinn(a2_from_roughness(Roughness, "a", "a2"), NoH); }

Float d_beckmann(Float a2, Float NoH) {
  Float NoH2 = let("NoH2", NoH * NoH);
  return exp((NoH2 - 1) / (a2 * NoH2)) / (PI * a2 * NoH2 * NoH2);
}
Float d_beckmann_ue4(Float Roughness, Float NoH) { return d_beckmann(a2_from_roughness(Roughness, "a", "a2"), NoH); }

Float d_inv_blinn(Float m2, Float NoH) {
  Float A = let("A", 4.0f);
  Float Cos2h = let("Cos2h", NoH * NoH);
  return rcp(PI * (1 + A * m2)) * (1 + A * exp(-Cos2h / m2));
}
Float d_inv_blinn_ue4(Float Roughness, Float NoH) { return d_inv_blinn(a2_from_roughness(Roughness, "m", "m2"), NoH); }

Float d_inv_beckmann(Float m2, Float NoH) {
  Float A = let("A", 4.0f);
  Float Cos2h = let("Cos2h", NoH * NoH);
  Float Sin2h = let("Sin2h", 1 - Cos2h);
  Float Sin4h = let("Sin4h", Sin2h * Sin2h);
  return rcp(PI * (1 + A * m2) * Sin4h) * (Sin4h + A * exp(-Cos2h / (m2 * Sin2h)));
}
Float d_inv_beckmann_ue4(Float Roughness, Float NoH) {
  return d_inv_beckmann(a2_from_roughness(Roughness, "m", "m2"), NoH);
}

Float d_inv_ggx(Float a2, Float NoH) {
  Float A = let("A", 4.0f);
  Float d = let("d", (NoH - a2 * NoH) * NoH + a2);
  return rcp(PI * (1 + A * a2)) * (1 + 4 * a2 * a2 / (d * d));
}
Float d_inv_ggx_ue4(Float Roughness, Float NoH) { return d_inv_ggx(a2_from_roughness(Roughness, "a", "a2"), NoH); }

// [Burley 2012]; the seed article's "h−x" is the dot product h·x.
Float d_ggx_aniso_ue4(Float RoughnessX, Float RoughnessY, Float NoH, Float3 H, Float3 X, Float3 Y) {
  Float ax = let("ax", RoughnessX * RoughnessX);
  Float ay = let("ay", RoughnessY * RoughnessY);
  Float XoH = let("XoH", dot(X, H));
  Float YoH = let("YoH", dot(Y, H));
  Float d = let("d", XoH * XoH / (ax * ax) + YoH * YoH / (ay * ay) + NoH * NoH);
  return 1 / (PI * ax * ay * d * d);
}

Float d_ggx_aniso_ue5(Float ax, Float ay, Float NoH, Float XoH, Float YoH) {
  Float a2 = let("a2", ax * ay);
  Float3 V = let("V", Float3(ay * XoH, ax * YoH, a2 * NoH));
  Float S = let("S", dot(V, V));
  return (1 / PI) * a2 * Square(a2 / S);
}

Float d_charlie(Float Roughness, Float NoH) {
  Float invR = let("invR", 1 / Roughness);
  Float cos2h = let("cos2h", NoH * NoH);
  Float sin2h = let("sin2h", 1 - cos2h);
  return (2 + invR) * pow(sin2h, invR * 0.5f) / (2 * PI);
}

const ParamInfo kNoH = cosine("NoH", Semantic::NoH);

}  // namespace

void add_ndf_terms(std::vector<Term>& terms) {
  const TermFamily ndf{Family::Ndf};
  const char* walter = "[Walter et al. 2007, \"Microfacet models for refraction through rough surfaces\"]";
  const char* blinn = "[Blinn 1977, \"Models of light reflection for computer synthesized pictures\"]";
  const char* beckmann = "[Beckmann 1963, \"The scattering of electromagnetic waves from rough surfaces\"]";
  const char* burley = "[Burley 2012, \"Physically-Based Shading at Disney\"]";
  const char* charlie = "[Estevez and Kulla 2017, \"Production Friendly Microfacet Sheen BRDF\"]";
  for (Profile p : {Profile::Ue4, Profile::Ue5}) {
    bool ue4 = p == Profile::Ue4;
    ParamInfo r = ue4 ? roughness("Roughness") : alpha2("a2");
    terms.push_back(define_term(ndf("D_GGX", {p}, {r, kNoH}, walter), ue4 ? &d_ggx_ue4 : &d_ggx));
    terms.push_back(define_term(stable_variant(terms.back().info,
                                               "1 - NoH^2 as (1 - NoH)(1 + NoH): d keeps a2 where "
                                               "Unreal's d cancels to 0 (NoH -> 1, small a2); (a2 / d) / (PI * d): "
                                               "d * d would underflow"),
                                ue4 ? &d_ggx_stable_ue4 : &d_ggx_stable));
    terms.push_back(define_term(ndf("D_Blinn", {p}, {r, kNoH}, blinn, "D_Beckmann"), ue4 ? &d_blinn_ue4 : &d_blinn));
    terms.push_back(define_term(ndf("D_Beckmann", {p}, {r, kNoH}, beckmann), ue4 ? &d_beckmann_ue4 : &d_beckmann));
    if (ue4) {
      terms.push_back(define_term(
          ndf("D_GGXaniso", {p},
              {roughness("RoughnessX"), roughness("RoughnessY"), kNoH, unit_vector("H", Semantic::HalfVector),
               unit_vector("X", Semantic::TangentX), unit_vector("Y", Semantic::TangentY)},
              burley),
          &d_ggx_aniso_ue4));
    } else {
      terms.push_back(define_term(
          ndf("D_GGXaniso", {p},
              {alpha("ax"), alpha("ay"), kNoH, projection("XoH", Semantic::XoH), projection("YoH", Semantic::YoH)},
              burley),
          &d_ggx_aniso_ue5));
    }
    terms.push_back(define_term(ndf("D_InvBlinn", {p}, {r, kNoH}, ""), ue4 ? &d_inv_blinn_ue4 : &d_inv_blinn));
    terms.push_back(define_term(ndf("D_InvBeckmann", {p}, {r, kNoH}, ""), ue4 ? &d_inv_beckmann_ue4 : &d_inv_beckmann));
    terms.push_back(define_term(ndf("D_InvGGX", {p}, {r, kNoH}, ""), ue4 ? &d_inv_ggx_ue4 : &d_inv_ggx));
  }
  terms.push_back(define_term(ndf("D_Charlie", {Profile::Ue5}, {roughness("Roughness"), kNoH}, charlie), &d_charlie));
}

}  // namespace brdf::spec
