// gen/ir/float_semantics.h — the C++ target's vector types and intrinsics: the float semantics that the
// IR's float evaluator and the emitted C++ share, in the lowest layer that uses them. Copied verbatim into every
// emitted C++ header (between the two PRELUDE markers) and included by the IR's float evaluator, so that the float
// semantics of the C++ target are written once. Defined for -ffp-contract=off.
#pragma once
#include <cmath>

namespace brdf {
// ---- PRELUDE BEGIN ----
// Vector types. To use your own, define BRDF_USER_VECTOR_TYPES and provide brdf::float2, float3 and float4
// with members x, y(, z(, w)), a constructor from that many floats, and the operators below.
#ifndef BRDF_USER_VECTOR_TYPES
struct float2 {
  float x, y;
  constexpr float2(float x_, float y_) : x(x_), y(y_) {}
};
struct float3 {
  float x, y, z;
  constexpr float3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
};
struct float4 {
  float x, y, z, w;
  constexpr float4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
};
inline float2 operator+(float2 a, float2 b) { return {a.x + b.x, a.y + b.y}; }
inline float2 operator-(float2 a, float2 b) { return {a.x - b.x, a.y - b.y}; }
inline float2 operator*(float2 a, float2 b) { return {a.x * b.x, a.y * b.y}; }
inline float2 operator/(float2 a, float2 b) { return {a.x / b.x, a.y / b.y}; }
inline float3 operator+(float3 a, float3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline float3 operator-(float3 a, float3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline float3 operator*(float3 a, float3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline float3 operator/(float3 a, float3 b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
inline float4 operator+(float4 a, float4 b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline float4 operator-(float4 a, float4 b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline float4 operator*(float4 a, float4 b) { return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w}; }
inline float4 operator/(float4 a, float4 b) { return {a.x / b.x, a.y / b.y, a.z / b.z, a.w / b.w}; }
#endif
// A scalar operand broadcasts over a vector, as in HLSL and GLSL.
inline float2 splat2(float s) { return {s, s}; }
inline float3 splat3(float s) { return {s, s, s}; }
inline float4 splat4(float s) { return {s, s, s, s}; }
#define BRDF_BROADCAST(V, S, op)                           \
  inline V operator op(V a, float s) { return a op S(s); } \
  inline V operator op(float s, V a) { return S(s) op a; }
#define BRDF_BROADCAST_ALL(V, S) \
  BRDF_BROADCAST(V, S, +) BRDF_BROADCAST(V, S, -) BRDF_BROADCAST(V, S, *) BRDF_BROADCAST(V, S, /)
BRDF_BROADCAST_ALL(float2, splat2)
BRDF_BROADCAST_ALL(float3, splat3)
BRDF_BROADCAST_ALL(float4, splat4)
#undef BRDF_BROADCAST_ALL
#undef BRDF_BROADCAST
inline float2 operator-(float2 a) { return {-a.x, -a.y}; }
inline float3 operator-(float3 a) { return {-a.x, -a.y, -a.z}; }
inline float4 operator-(float4 a) { return {-a.x, -a.y, -a.z, -a.w}; }

// Scalar intrinsics, with HLSL's names. min/max follow GLSL's definition (min(x, y) = y < x ? y : x).
inline float min(float x, float y) { return y < x ? y : x; }
inline float max(float x, float y) { return x < y ? y : x; }
inline float clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }
inline float saturate(float x) { return clamp(x, 0.0f, 1.0f); }
inline float abs(float x) { return std::fabs(x); }
inline float sqrt(float x) { return std::sqrt(x); }
inline float rsqrt(float x) { return 1.0f / std::sqrt(x); }
inline float rcp(float x) { return 1.0f / x; }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float exp(float x) { return std::exp(x); }
inline float exp2(float x) { return std::exp2(x); }
inline float log(float x) { return std::log(x); }
inline float log2(float x) { return std::log2(x); }
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// Component-wise forms.
// clang-format off
#define BRDF_MAP1(f)                                             \
  inline float2 f(float2 a) { return {f(a.x), f(a.y)}; }         \
  inline float3 f(float3 a) { return {f(a.x), f(a.y), f(a.z)}; } \
  inline float4 f(float4 a) { return {f(a.x), f(a.y), f(a.z), f(a.w)}; }
BRDF_MAP1(saturate)
BRDF_MAP1(abs) BRDF_MAP1(sqrt) BRDF_MAP1(rsqrt) BRDF_MAP1(rcp) BRDF_MAP1(exp) BRDF_MAP1(exp2) BRDF_MAP1(log)
    BRDF_MAP1(log2)
#undef BRDF_MAP1
#define BRDF_MAP2(f)                                                                                   \
  inline float2 f(float2 a, float2 b) { return {f(a.x, b.x), f(a.y, b.y)}; }                           \
  inline float3 f(float3 a, float3 b) { return {f(a.x, b.x), f(a.y, b.y), f(a.z, b.z)}; }              \
  inline float4 f(float4 a, float4 b) { return {f(a.x, b.x), f(a.y, b.y), f(a.z, b.z), f(a.w, b.w)}; } \
  inline float2 f(float2 a, float s) { return f(a, splat2(s)); }                                       \
  inline float3 f(float3 a, float s) { return f(a, splat3(s)); }                                       \
  inline float4 f(float4 a, float s) { return f(a, splat4(s)); }
        BRDF_MAP2(min) BRDF_MAP2(max) BRDF_MAP2(pow)
#undef BRDF_MAP2
    // clang-format on
    inline float2 clamp(float2 x, float lo, float hi) {
  return min(max(x, lo), hi);
}
inline float3 clamp(float3 x, float lo, float hi) { return min(max(x, lo), hi); }
inline float4 clamp(float4 x, float lo, float hi) { return min(max(x, lo), hi); }
inline float2 lerp(float2 a, float2 b, float t) { return a + (b - a) * t; }
inline float3 lerp(float3 a, float3 b, float t) { return a + (b - a) * t; }
inline float4 lerp(float4 a, float4 b, float t) { return a + (b - a) * t; }
// Dot products sum left to right.
inline float dot(float2 a, float2 b) { return a.x * b.x + a.y * b.y; }
inline float dot(float3 a, float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float dot(float4 a, float4 b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline float length(float2 v) { return std::sqrt(dot(v, v)); }
inline float length(float3 v) { return std::sqrt(dot(v, v)); }
inline float length(float4 v) { return std::sqrt(dot(v, v)); }
inline float2 normalize(float2 v) { return v * rsqrt(dot(v, v)); }
inline float3 normalize(float3 v) { return v * rsqrt(dot(v, v)); }
inline float4 normalize(float4 v) { return v * rsqrt(dot(v, v)); }
// ---- PRELUDE END ----
}  // namespace brdf
