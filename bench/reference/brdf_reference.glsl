// bench/reference/brdf_reference.glsl — hand-written GLSL port of Unreal BRDF.ush terms (ue4), spirv_size_bench baseline.
// Written from shared/spec/TERMS.md the way one ports Unreal's HLSL by hand: same math, same evaluation
// order, GLSL spellings (vec3, clamp for saturate, 1.0 / x for rcp). Include after a #version line.

const float PI = 3.1415926535897932;

float saturate(float x) { return clamp(x, 0.0, 1.0); }
float rcp(float x) { return 1.0 / x; }
float Square(float x) { return x * x; }
vec3 Square(vec3 x) { return x * x; }

float Pow5(float x)
{
	float xx = x * x;
	return xx * xx * x;
}

float ClampedPow(float X, float Y) { return pow(max(abs(X), 0.000001), Y); }
float PhongShadingPow(float X, float Y) { return ClampedPow(X, Y); }

// ---- Diffuse ---------------------------------------------------------------------------------------

vec3 Diffuse_Lambert(vec3 DiffuseColor)
{
	return DiffuseColor * (1.0 / PI);
}

// [Burley 2012]
vec3 Diffuse_Burley(vec3 DiffuseColor, float Roughness, float NoV, float NoL, float VoH)
{
	float FD90 = 0.5 + 2.0 * VoH * VoH * Roughness;
	float FdV = 1.0 + (FD90 - 1.0) * Pow5(1.0 - NoV);
	float FdL = 1.0 + (FD90 - 1.0) * Pow5(1.0 - NoL);
	return DiffuseColor * ((1.0 / PI) * FdV * FdL);
}

// [Gotanda 2012]
vec3 Diffuse_OrenNayar(vec3 DiffuseColor, float Roughness, float NoV, float NoL, float VoH)
{
	float a = Roughness * Roughness;
	float s = a;
	float s2 = s * s;
	float VoL = 2.0 * VoH * VoH - 1.0;  // double angle identity
	float Cosri = VoL - NoV * NoL;
	float C1 = 1.0 - 0.5 * s2 / (s2 + 0.33);
	float C2 = 0.45 * s2 / (s2 + 0.09) * Cosri * (Cosri >= 0.0 ? rcp(max(NoL, NoV)) : 1.0);
	return DiffuseColor / PI * (C1 + C2) * (1.0 + Roughness * 0.5);
}

// ---- Normal distribution ---------------------------------------------------------------------------

// [Walter et al. 2007]
float D_GGX(float Roughness, float NoH)
{
	float a = Roughness * Roughness;
	float a2 = a * a;
	float d = (NoH * a2 - NoH) * NoH + 1.0;  // 2 mad
	return a2 / (PI * d * d);                // 4 mul, 1 rcp
}

// [Blinn 1977]
float D_Blinn(float Roughness, float NoH)
{
	float a = Roughness * Roughness;
	float a2 = a * a;
	float n = 2.0 / a2 - 2.0;
	return (n + 2.0) / (2.0 * PI) * PhongShadingPow(NoH, n);
}

// [Beckmann 1963]
float D_Beckmann(float Roughness, float NoH)
{
	float a = Roughness * Roughness;
	float a2 = a * a;
	float NoH2 = NoH * NoH;
	return exp((NoH2 - 1.0) / (a2 * NoH2)) / (PI * a2 * NoH2 * NoH2);
}

// [Burley 2012] Anisotropic GGX.
float D_GGXaniso(float RoughnessX, float RoughnessY, float NoH, vec3 H, vec3 X, vec3 Y)
{
	float ax = RoughnessX * RoughnessX;
	float ay = RoughnessY * RoughnessY;
	float XoH = dot(X, H);
	float YoH = dot(Y, H);
	float d = XoH * XoH / (ax * ax) + YoH * YoH / (ay * ay) + NoH * NoH;
	return 1.0 / (PI * ax * ay * d * d);
}

// ---- Visibility ------------------------------------------------------------------------------------

// [Schlick 1994]
float Vis_Schlick(float Roughness, float NoV, float NoL)
{
	float k = Square(Roughness) * 0.5;
	float Vis_SchlickV = NoV * (1.0 - k) + k;
	float Vis_SchlickL = NoL * (1.0 - k) + k;
	return 0.25 / (Vis_SchlickV * Vis_SchlickL);
}

// [Heitz 2014] Approximation of the joint Smith term for GGX.
float Vis_SmithJointApprox(float Roughness, float NoV, float NoL)
{
	float a = Square(Roughness);
	float Vis_SmithV = NoL * (NoV * (1.0 - a) + a);
	float Vis_SmithL = NoV * (NoL * (1.0 - a) + a);
	return 0.5 * rcp(Vis_SmithV + Vis_SmithL);
}

// [Kelemen 2001]
float Vis_Kelemen(float VoH)
{
	return rcp(4.0 * VoH * VoH + 1e-5);
}

// ---- Fresnel ---------------------------------------------------------------------------------------

// [Schlick 1994] Anything under 2% reflectance is treated as shadowing (green channel only).
vec3 F_Schlick(vec3 SpecularColor, float VoH)
{
	float Fc = Pow5(1.0 - VoH);  // 1 sub, 3 mul
	return saturate(50.0 * SpecularColor.g) * Fc + (1.0 - Fc) * SpecularColor;
}

// [Lagarde 2012] Spherical-Gaussian approximation of Pow5(1 - VoH).
vec3 F_SchlickSG(vec3 SpecularColor, float VoH)
{
	float Fc = exp2((-5.55473 * VoH - 6.98316) * VoH);
	return saturate(50.0 * SpecularColor.g) * Fc + (1.0 - Fc) * SpecularColor;
}

// Exact unpolarised dielectric Fresnel, index of refraction derived from F0.
vec3 F_Fresnel(vec3 SpecularColor, float VoH)
{
	vec3 SpecularColorSqrt = sqrt(clamp(SpecularColor, vec3(0.0), vec3(0.99)));
	vec3 n = (1.0 + SpecularColorSqrt) / (1.0 - SpecularColorSqrt);
	vec3 g = sqrt(n * n + VoH * VoH - 1.0);
	return 0.5 * Square((g - VoH) / (g + VoH)) * (1.0 + Square(((g + VoH) * VoH - 1.0) / ((g - VoH) * VoH + 1.0)));
}

// ---- Environment -----------------------------------------------------------------------------------

// [Lazarov 2013] Analytic fit of the pre-integrated split-sum (scale, bias).
vec3 EnvBRDFApprox(vec3 SpecularColor, float Roughness, float NoV)
{
	const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
	const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
	vec4 r = Roughness * c0 + c1;
	float a004 = min(r.x * r.x, exp2(-9.28 * NoV)) * r.x + r.y;
	vec2 AB = vec2(-1.04, 1.04) * a004 + r.zw;
	AB.y *= saturate(50.0 * SpecularColor.g);
	return SpecularColor * AB.x + AB.y;
}
