// gen/ir/half.h — IEEE 754 binary16 ("half", fp16) encodings and their conversions to and from float:
// the basis of everything brdfgen does in half precision. float -> half rounds to nearest, ties to even
// (as every GPU's and C++'s conversion does), with subnormal halves, overflow to infinity at 65520 and
// NaN kept quiet with its sign. Header-only and free of other brdfgen code: the emitted fp16 C++ carries
// the text between the PRELUDE markers (emit/CMakeLists.txt), before gen/ir/half_semantics.h's.
#pragma once
#include <cstdint>
#include <cstring>

namespace brdf {
// ---- PRELUDE BEGIN ----
inline uint16_t half_from_float(float f) {
  uint32_t x;
  std::memcpy(&x, &f, sizeof x);
  const uint16_t sign = static_cast<uint16_t>((x >> 16) & 0x8000u);
  const uint32_t a = x & 0x7fffffffu;
  if (a > 0x7f800000u) return static_cast<uint16_t>(sign | 0x7e00u | ((a >> 13) & 0x3ffu));  // NaN: quiet
  if (a >= 0x477ff000u) return static_cast<uint16_t>(sign | 0x7c00u);  // >= 65520 (and inf): infinity
  if (a >= 0x38800000u) {  // >= 2^-14: a normal half; rebias the exponent, round 23 bits of fraction to 10
    const uint32_t m = a - ((127u - 15u) << 23);
    return static_cast<uint16_t>(sign | ((m + 0xfffu + ((m >> 13) & 1u)) >> 13));
  }
  if (a <= 0x33000000u) return sign;  // <= 2^-25: rounds to zero (2^-25 itself ties to the even 0)
  // A subnormal half: the value in units of 2^-24, rounded to nearest even (may round up to 2^-14).
  const uint32_t e = a >> 23, significand = (a & 0x7fffffu) | 0x800000u, shift = 126u - e;
  uint32_t q = significand >> shift;
  const uint32_t rest = significand & ((1u << shift) - 1u), halfway = 1u << (shift - 1u);
  if (rest > halfway || (rest == halfway && (q & 1u))) ++q;
  return static_cast<uint16_t>(sign | q);
}

inline float half_to_float(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16, e = (h >> 10) & 0x1fu;
  uint32_t m = h & 0x3ffu, x;
  if (e == 0x1fu) {
    x = sign | 0x7f800000u | (m << 13);  // infinity, NaN
  } else if (e != 0) {
    x = sign | ((e + 112u) << 23) | (m << 13);
  } else if (m == 0) {
    x = sign;  // signed zero
  } else {     // subnormal: m * 2^-24, normalized
    uint32_t shift = 0;
    while (!(m & 0x400u)) m <<= 1, ++shift;
    x = sign | ((113u - shift) << 23) | ((m & 0x3ffu) << 13);
  }
  float f;
  std::memcpy(&f, &x, sizeof f);
  return f;
}

// |f| rounded to half and back: the float value a half holds.
inline float round_to_half(float f) { return half_to_float(half_from_float(f)); }
// ---- PRELUDE END ----

}  // namespace brdf
