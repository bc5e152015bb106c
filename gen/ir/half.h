// gen/ir/half.h — IEEE 754 binary16 ("half", fp16) encodings and their conversions to and from float:
// the basis of everything brdfgen does in half precision. float -> half rounds to nearest, ties to even
// (as every GPU's and C++'s conversion does), with subnormal halves, overflow to infinity at 65520 and
// NaN kept quiet with its sign. Header-only and free of other brdfgen code: the emitted fp16 C++ carries
// the text between the PRELUDE markers (emit/CMakeLists.txt), before gen/ir/half_semantics.h's.
#pragma once
#include <cstdint>
#include <cstring>
#if defined(__F16C__)
#include <immintrin.h>
#endif

namespace brdf {
// ---- PRELUDE BEGIN ----
// The portable conversions: branch-free (selects of values computed for every case), exact (half -> float)
// or correctly rounded (float -> half) for every input. half_from_float and half_to_float below are these,
// or the F16C instructions where the compiler targets them (-mf16c, -march=x86-64-v3): the same bits.
inline uint16_t half_from_float_portable(float f) {
  uint32_t x;
  std::memcpy(&x, &f, sizeof x);
  const uint32_t sign = (x >> 16) & 0x8000u, a = x & 0x7fffffffu;
  // |f| >= 2^-14, a normal half: rebias the exponent and round 23 bits of fraction to 10, to nearest even
  // (a carry out of the fraction moves up the exponent; from 65520 up it reaches infinity's).
  const uint32_t normal = (a - ((127u - 15u) << 23) + 0xfffu + ((a >> 13) & 1u)) >> 13;
  // |f| < 2^-14: a subnormal half or zero, in units of 2^-24. |f| + 0.5 has exactly those units in its
  // last place, so the float addition rounds to them, to nearest even; the sum's low bits are the count
  // (up to 2^10, which is 2^-14, the smallest normal half's encoding).
  float biased, magnitude;
  std::memcpy(&magnitude, &a, sizeof a);
  biased = magnitude + 0.5f;
  uint32_t b;
  std::memcpy(&b, &biased, sizeof b);
  const uint32_t subnormal = b - 0x3f000000u;
  uint32_t h = a < 0x38800000u ? subnormal : normal;
  h = a >= 0x47800000u ? 0x7c00u : h;                          // >= 65536 (and inf): infinity
  h = a > 0x7f800000u ? (0x7e00u | ((a >> 13) & 0x3ffu)) : h;  // NaN: quiet, the payload's top bits kept
  return static_cast<uint16_t>(sign | h);
}

inline float half_to_float_portable(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16, a = h & 0x7fffu;
  // A normal half: rebias the exponent. A subnormal one (or zero): its count of 2^-24, exactly in float.
  const uint32_t normal = a >= 0x7c00u ? 0x7f800000u | ((a & 0x3ffu) << 13) : (a << 13) + ((127u - 15u) << 23);
  const float small = static_cast<float>(a) * 0x1p-24f;
  uint32_t s;
  std::memcpy(&s, &small, sizeof s);
  const uint32_t x = sign | (a < 0x400u ? s : normal);
  float f;
  std::memcpy(&f, &x, sizeof f);
  return f;
}

#if defined(__F16C__)
inline uint16_t half_from_float(float f) { return static_cast<uint16_t>(_cvtss_sh(f, _MM_FROUND_TO_NEAREST_INT)); }
inline float half_to_float(uint16_t h) { return _cvtsh_ss(h); }
#else
inline uint16_t half_from_float(float f) { return half_from_float_portable(f); }
inline float half_to_float(uint16_t h) { return half_to_float_portable(h); }
#endif

// |f| rounded to half and back: the float value a half holds, half_to_float(half_from_float(f)), computed
// without leaving float: the fraction rounded to 10 bits (nearest even) for a normal half, |f| + 0.5 - 0.5
// (units of 2^-24) for a subnormal one, infinity from 65520 up, a NaN made quiet with its top payload bits.
inline float round_to_half(float f) {
  uint32_t x;
  std::memcpy(&x, &f, sizeof x);
  const uint32_t sign = x & 0x80000000u, a = x & 0x7fffffffu;
  const uint32_t normal = (a + 0xfffu + ((a >> 13) & 1u)) & ~0x1fffu;
  float magnitude;
  std::memcpy(&magnitude, &a, sizeof a);
  const float tiny = (magnitude + 0.5f) - 0.5f;
  uint32_t t;
  std::memcpy(&t, &tiny, sizeof t);
  uint32_t r = a < 0x38800000u ? t : normal;
  r = a >= 0x477ff000u ? 0x7f800000u : r;
  r = a > 0x7f800000u ? 0x7fc00000u | (a & 0x007fe000u) : r;
  r |= sign;
  float out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}
// ---- PRELUDE END ----

}  // namespace brdf
