// bench/reference/brdf_reference.h — hand-written C++ port of Unreal's BRDF.ush terms (ue4 profile), the baseline of
// cpp_speed_bench. Written from shared/spec/TERMS.md the obvious way: own small vec3, <cmath>/<algorithm> intrinsics,
// same math and evaluation order as Unreal's HLSL. Build with -ffp-contract=off for Unreal's rounding.
#pragma once

#include <algorithm>
#include <cmath>

namespace brdf_ref {

struct vec3 {
  float x, y, z;
};
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(vec3 a, vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline vec3 operator/(vec3 a, vec3 b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
inline vec3 operator+(vec3 a, float s) { return {a.x + s, a.y + s, a.z + s}; }
inline vec3 operator-(vec3 a, float s) { return {a.x - s, a.y - s, a.z - s}; }
inline vec3 operator*(vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 operator/(vec3 a, float s) { return {a.x / s, a.y / s, a.z / s}; }
inline vec3 operator+(float s, vec3 a) { return {s + a.x, s + a.y, s + a.z}; }
inline vec3 operator-(float s, vec3 a) { return {s - a.x, s - a.y, s - a.z}; }
inline vec3 operator*(float s, vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 sqrt(vec3 v) { return {std::sqrt(v.x), std::sqrt(v.y), std::sqrt(v.z)}; }
inline vec3 clamp(vec3 v, float lo, float hi) {
  return {std::clamp(v.x, lo, hi), std::clamp(v.y, lo, hi), std::clamp(v.z, lo, hi)};
}

constexpr float PI = 3.1415926535897932f;

inline float saturate(float x) { return std::clamp(x, 0.0f, 1.0f); }
inline float rcp(float x) { return 1.0f / x; }
inline float Square(float x) { return x * x; }
inline vec3 Square(vec3 x) { return x * x; }
inline float Pow5(float x) {
  float xx = x * x;
  return xx * xx * x;
}
inline float ClampedPow(float X, float Y) { return std::pow(std::max(std::abs(X), 0.000001f), Y); }
inline float PhongShadingPow(float X, float Y) { return ClampedPow(X, Y); }

// ---- Diffuse ----------------------------------------------------------------------------------------
inline vec3 Diffuse_Lambert(vec3 DiffuseColor) { return DiffuseColor * (1.0f / PI); }

// [Burley 2012]
inline vec3 Diffuse_Burley(vec3 DiffuseColor, float Roughness, float NoV, float NoL, float VoH) {
  float FD90 = 0.5f + 2.0f * VoH * VoH * Roughness;
  float FdV = 1.0f + (FD90 - 1.0f) * Pow5(1.0f - NoV);
  float FdL = 1.0f + (FD90 - 1.0f) * Pow5(1.0f - NoL);
  return DiffuseColor * ((1.0f / PI) * FdV * FdL);
}

// [Gotanda 2012]
inline vec3 Diffuse_OrenNayar(vec3 DiffuseColor, float Roughness, float NoV, float NoL, float VoH) {
  float a = Roughness * Roughness;
  float s = a;
  float s2 = s * s;
  float VoL = 2.0f * VoH * VoH - 1.0f;  // double angle identity
  float Cosri = VoL - NoV * NoL;
  float C1 = 1.0f - 0.5f * s2 / (s2 + 0.33f);
  float C2 = 0.45f * s2 / (s2 + 0.09f) * Cosri * (Cosri >= 0.0f ? rcp(std::max(NoL, NoV)) : 1.0f);
  return DiffuseColor / PI * (C1 + C2) * (1.0f + Roughness * 0.5f);
}

// ---- Normal distribution ----------------------------------------------------------------------------
// [Walter et al. 2007]
inline float D_GGX(float Roughness, float NoH) {
  float a = Roughness * Roughness;
  float a2 = a * a;
  float d = (NoH * a2 - NoH) * NoH + 1.0f;
  return a2 / (PI * d * d);
}

// [Blinn 1977]
inline float D_Blinn(float Roughness, float NoH) {
  float a = Roughness * Roughness;
  float a2 = a * a;
  float n = 2.0f / a2 - 2.0f;
  return (n + 2.0f) / (2.0f * PI) * PhongShadingPow(NoH, n);
}

// [Beckmann 1963]
inline float D_Beckmann(float Roughness, float NoH) {
  float a = Roughness * Roughness;
  float a2 = a * a;
  float NoH2 = NoH * NoH;
  return std::exp((NoH2 - 1.0f) / (a2 * NoH2)) / (PI * a2 * NoH2 * NoH2);
}

// [Burley 2012] Anisotropic GGX.
inline float D_GGXaniso(float RoughnessX, float RoughnessY, float NoH, vec3 H, vec3 X, vec3 Y) {
  float ax = RoughnessX * RoughnessX;
  float ay = RoughnessY * RoughnessY;
  float XoH = dot(X, H);
  float YoH = dot(Y, H);
  float d = XoH * XoH / (ax * ax) + YoH * YoH / (ay * ay) + NoH * NoH;
  return 1.0f / (PI * ax * ay * d * d);
}

// ---- Visibility -------------------------------------------------------------------------------------
// [Schlick 1994]
inline float Vis_Schlick(float Roughness, float NoV, float NoL) {
  float k = Square(Roughness) * 0.5f;
  float Vis_SchlickV = NoV * (1.0f - k) + k;
  float Vis_SchlickL = NoL * (1.0f - k) + k;
  return 0.25f / (Vis_SchlickV * Vis_SchlickL);
}

// [Heitz 2014]
inline float Vis_SmithJointApprox(float Roughness, float NoV, float NoL) {
  float a = Square(Roughness);
  float Vis_SmithV = NoL * (NoV * (1.0f - a) + a);
  float Vis_SmithL = NoV * (NoL * (1.0f - a) + a);
  return 0.5f * rcp(Vis_SmithV + Vis_SmithL);
}

// [Kelemen 2001]
inline float Vis_Kelemen(float VoH) { return rcp(4.0f * VoH * VoH + 1e-5f); }

// ---- Fresnel ----------------------------------------------------------------------------------------
// [Schlick 1994] Green channel under 2% counts as shadowing.
inline vec3 F_Schlick(vec3 SpecularColor, float VoH) {
  float Fc = Pow5(1.0f - VoH);
  return saturate(50.0f * SpecularColor.y) * Fc + (1.0f - Fc) * SpecularColor;
}

// [Lagarde 2012]
inline vec3 F_SchlickSG(vec3 SpecularColor, float VoH) {
  float Fc = std::exp2((-5.55473f * VoH - 6.98316f) * VoH);
  return saturate(50.0f * SpecularColor.y) * Fc + (1.0f - Fc) * SpecularColor;
}

// Exact unpolarised dielectric Fresnel, index of refraction derived from F0.
inline vec3 F_Fresnel(vec3 SpecularColor, float VoH) {
  vec3 SpecularColorSqrt = sqrt(clamp(SpecularColor, 0.0f, 0.99f));
  vec3 n = (1.0f + SpecularColorSqrt) / (1.0f - SpecularColorSqrt);
  vec3 g = sqrt(n * n + VoH * VoH - 1.0f);
  return 0.5f * Square((g - VoH) / (g + VoH)) * (1.0f + Square(((g + VoH) * VoH - 1.0f) / ((g - VoH) * VoH + 1.0f)));
}

// ---- Environment ------------------------------------------------------------------------------------
// [Lazarov 2013]
inline vec3 EnvBRDFApprox(vec3 SpecularColor, float Roughness, float NoV) {
  const float c0[4] = {-1.0f, -0.0275f, -0.572f, 0.022f};
  const float c1[4] = {1.0f, 0.0425f, 1.04f, -0.04f};
  float r[4];
  for (int i = 0; i < 4; ++i) r[i] = Roughness * c0[i] + c1[i];
  float a004 = std::min(r[0] * r[0], std::exp2(-9.28f * NoV)) * r[0] + r[1];
  float ABx = -1.04f * a004 + r[2];
  float ABy = 1.04f * a004 + r[3];
  ABy *= saturate(50.0f * SpecularColor.y);
  return SpecularColor * ABx + ABy;
}

}  // namespace brdf_ref
