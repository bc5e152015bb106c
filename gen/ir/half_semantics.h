// gen/ir/half_semantics.h — the C++ target's fp16 semantics: brdf::half, half2/3/4 and their intrinsics,
// shared by the IR's fp16 evaluator (gen/ir/half_evaluator.h) and the emitted fp16 C++ (copied between the
// PRELUDE markers, after gen/ir/half.h's conversions), as gen/ir/float_semantics.h is for fp32.
// C++17, standard library only; not GCC's _Float16, which may keep float precision between operations.
#pragma once
#include <cmath>
#include <cstdint>

#include "gen/ir/half.h"

namespace brdf {
// ---- PRELUDE BEGIN ----
// brdf::half: IEEE binary16, stored in 16 bits. Every operation converts its operands to float (exact),
// computes in float and rounds the result once to the nearest half, ties to even. For + - * / and sqrt
// that is the correctly rounded half result (float's 24 bits are at least 2 * 11 + 2, so rounding twice
// is innocuous). pow, exp, exp2, log and log2 are the float library's function rounded once to half:
// within the library's float error of the correctly rounded half. Composites round after each step, as
// the fp32 prelude's do: rsqrt = rcp(sqrt), lerp = a + (b - a) * t, dot sums products left to right,
// length = sqrt(dot), normalize = v * rsqrt(dot). Negation and abs flip or clear the sign; min, max and
// the clamps compare and pick. Conversions to and from float are explicit.
struct half {
  uint16_t bits;
  half() = default;
  explicit half(float f) : bits(half_from_float(f)) {}
  explicit operator float() const { return half_to_float(bits); }
};
inline half half_from_bits(uint16_t b) {
  half h;
  h.bits = b;
  return h;
}
inline half operator-(half a) { return half_from_bits(static_cast<uint16_t>(a.bits ^ 0x8000u)); }
inline half operator+(half a, half b) { return half(float(a) + float(b)); }
inline half operator-(half a, half b) { return half(float(a) - float(b)); }
inline half operator*(half a, half b) { return half(float(a) * float(b)); }
inline half operator/(half a, half b) { return half(float(a) / float(b)); }
inline bool operator<(half a, half b) { return float(a) < float(b); }
inline bool operator<=(half a, half b) { return float(a) <= float(b); }
inline bool operator>(half a, half b) { return float(a) > float(b); }
inline bool operator>=(half a, half b) { return float(a) >= float(b); }
inline bool operator==(half a, half b) { return float(a) == float(b); }
inline bool operator!=(half a, half b) { return float(a) != float(b); }

struct half2 {
  half x, y;
  half2(half x_, half y_) : x(x_), y(y_) {}
};
struct half3 {
  half x, y, z;
  half3(half x_, half y_, half z_) : x(x_), y(y_), z(z_) {}
};
struct half4 {
  half x, y, z, w;
  half4(half x_, half y_, half z_, half w_) : x(x_), y(y_), z(z_), w(w_) {}
};
// Component-wise operators; a half operand broadcasts over a vector, as in HLSL and GLSL.
#define BRDF_HALF_OPS(op)                                                                                 \
  inline half2 operator op(half2 a, half2 b) { return {a.x op b.x, a.y op b.y}; }                         \
  inline half3 operator op(half3 a, half3 b) { return {a.x op b.x, a.y op b.y, a.z op b.z}; }             \
  inline half4 operator op(half4 a, half4 b) { return {a.x op b.x, a.y op b.y, a.z op b.z, a.w op b.w}; } \
  inline half2 operator op(half2 a, half s) { return {a.x op s, a.y op s}; }                              \
  inline half3 operator op(half3 a, half s) { return {a.x op s, a.y op s, a.z op s}; }                    \
  inline half4 operator op(half4 a, half s) { return {a.x op s, a.y op s, a.z op s, a.w op s}; }          \
  inline half2 operator op(half s, half2 a) { return {s op a.x, s op a.y}; }                              \
  inline half3 operator op(half s, half3 a) { return {s op a.x, s op a.y, s op a.z}; }                    \
  inline half4 operator op(half s, half4 a) { return {s op a.x, s op a.y, s op a.z, s op a.w}; }
BRDF_HALF_OPS(+)
BRDF_HALF_OPS(-)
BRDF_HALF_OPS(*)
BRDF_HALF_OPS(/)
#undef BRDF_HALF_OPS
inline half2 operator-(half2 a) { return {-a.x, -a.y}; }
inline half3 operator-(half3 a) { return {-a.x, -a.y, -a.z}; }
inline half4 operator-(half4 a) { return {-a.x, -a.y, -a.z, -a.w}; }

// Scalar intrinsics, with HLSL's names; min/max follow GLSL's definition (min(x, y) = y < x ? y : x).
inline half min(half x, half y) { return y < x ? y : x; }
inline half max(half x, half y) { return x < y ? y : x; }
inline half clamp(half x, half lo, half hi) { return min(max(x, lo), hi); }
inline half saturate(half x) { return clamp(x, half(0.0f), half(1.0f)); }
inline half abs(half x) { return half_from_bits(static_cast<uint16_t>(x.bits & 0x7fffu)); }
inline half sqrt(half x) { return half(std::sqrt(float(x))); }
inline half rcp(half x) { return half(1.0f) / x; }
inline half rsqrt(half x) { return rcp(sqrt(x)); }
inline half pow(half x, half y) { return half(std::pow(float(x), float(y))); }
inline half exp(half x) { return half(std::exp(float(x))); }
inline half exp2(half x) { return half(std::exp2(float(x))); }
inline half log(half x) { return half(std::log(float(x))); }
inline half log2(half x) { return half(std::log2(float(x))); }
inline half lerp(half a, half b, half t) { return a + (b - a) * t; }

// Component-wise forms.
#define BRDF_HALF_MAP1(f)                                      \
  inline half2 f(half2 a) { return {f(a.x), f(a.y)}; }         \
  inline half3 f(half3 a) { return {f(a.x), f(a.y), f(a.z)}; } \
  inline half4 f(half4 a) { return {f(a.x), f(a.y), f(a.z), f(a.w)}; }
BRDF_HALF_MAP1(saturate)
BRDF_HALF_MAP1(abs)
BRDF_HALF_MAP1(sqrt)
BRDF_HALF_MAP1(rsqrt)
BRDF_HALF_MAP1(rcp)
BRDF_HALF_MAP1(exp)
BRDF_HALF_MAP1(exp2)
BRDF_HALF_MAP1(log)
BRDF_HALF_MAP1(log2)
#undef BRDF_HALF_MAP1
#define BRDF_HALF_MAP2(f)                                                                           \
  inline half2 f(half2 a, half2 b) { return {f(a.x, b.x), f(a.y, b.y)}; }                           \
  inline half3 f(half3 a, half3 b) { return {f(a.x, b.x), f(a.y, b.y), f(a.z, b.z)}; }              \
  inline half4 f(half4 a, half4 b) { return {f(a.x, b.x), f(a.y, b.y), f(a.z, b.z), f(a.w, b.w)}; } \
  inline half2 f(half2 a, half s) { return {f(a.x, s), f(a.y, s)}; }                                \
  inline half3 f(half3 a, half s) { return {f(a.x, s), f(a.y, s), f(a.z, s)}; }                     \
  inline half4 f(half4 a, half s) { return {f(a.x, s), f(a.y, s), f(a.z, s), f(a.w, s)}; }
BRDF_HALF_MAP2(min)
BRDF_HALF_MAP2(max)
BRDF_HALF_MAP2(pow)
#undef BRDF_HALF_MAP2
inline half2 clamp(half2 x, half lo, half hi) { return min(max(x, lo), hi); }
inline half3 clamp(half3 x, half lo, half hi) { return min(max(x, lo), hi); }
inline half4 clamp(half4 x, half lo, half hi) { return min(max(x, lo), hi); }
inline half2 lerp(half2 a, half2 b, half t) { return a + (b - a) * t; }
inline half3 lerp(half3 a, half3 b, half t) { return a + (b - a) * t; }
inline half4 lerp(half4 a, half4 b, half t) { return a + (b - a) * t; }
inline half dot(half2 a, half2 b) { return a.x * b.x + a.y * b.y; }
inline half dot(half3 a, half3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline half dot(half4 a, half4 b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline half length(half2 v) { return sqrt(dot(v, v)); }
inline half length(half3 v) { return sqrt(dot(v, v)); }
inline half length(half4 v) { return sqrt(dot(v, v)); }
inline half2 normalize(half2 v) { return v * rsqrt(dot(v, v)); }
inline half3 normalize(half3 v) { return v * rsqrt(dot(v, v)); }
inline half4 normalize(half4 v) { return v * rsqrt(dot(v, v)); }
// ---- PRELUDE END ----
}  // namespace brdf
