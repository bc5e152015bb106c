// tests/gen/half_test.cpp — gen/ir/half.h against GCC's own _Float16 conversions (libgcc's, an independent
// implementation): every one of the 65,536 halves to float, and float -> half on every float whose low 8
// bits are 0 plus every float within 64 of each half's midpoint neighbours (the ties and their neighbours).
// round_to_half (which never leaves float) against the same, NaN payloads included. The portable conversions
// are checked so; half_from_float and half_to_float (F16C's instructions in this build, -march=x86-64-v3)
// against the portable ones, bit for bit.
#include "gen/ir/half.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

using namespace brdf;

namespace {
uint16_t gcc_half(float f) { return std::bit_cast<uint16_t>(static_cast<_Float16>(f)); }
float gcc_float(uint16_t h) { return static_cast<float>(std::bit_cast<_Float16>(h)); }
bool same(float a, float b) {
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}
}  // namespace

TEST_CASE("half_test: every half converts to the float GCC's _Float16 gives, and back to itself") {
  size_t wrong = 0;
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float f = half_to_float_portable(static_cast<uint16_t>(h));
    wrong += !same(f, gcc_float(static_cast<uint16_t>(h)));
    const bool nan = (h & 0x7c00u) == 0x7c00u && (h & 0x3ffu) != 0;
    if (!nan) wrong += half_from_float_portable(f) != h;
  }
  CHECK(wrong == 0);
  CHECK(half_to_float(0x0001) == std::ldexp(1.0f, -24));  // the smallest subnormal
  CHECK(half_to_float(0x7bff) == 65504.0f);               // the largest finite half
}

TEST_CASE("half_test: float to half rounds as GCC's _Float16 does, ties and subnormals included") {
  size_t wrong = 0, checked = 0;
  for (uint64_t x = 0; x < (uint64_t{1} << 32); x += 256) {
    const float f = std::bit_cast<float>(static_cast<uint32_t>(x));
    if (std::isnan(f)) continue;  // (NaN payloads: below)
    wrong += half_from_float_portable(f) != gcc_half(f), ++checked;
  }
  for (uint32_t h = 0; h < 0x7c00; ++h) {  // around the midpoint between half h and h + 1, both signs
    const float lo = half_to_float(static_cast<uint16_t>(h)), hi = half_to_float(static_cast<uint16_t>(h + 1));
    const uint32_t mid = std::bit_cast<uint32_t>(static_cast<float>((static_cast<double>(lo) + hi) / 2));
    for (uint32_t d = mid - 64; d <= mid + 64; ++d)
      for (uint32_t s : {0u, 0x80000000u}) {
        const float f = std::bit_cast<float>(d | s);
        wrong += half_from_float_portable(f) != gcc_half(f), ++checked;
      }
  }
  CHECK(checked > 20000000);
  CHECK(wrong == 0);
  CHECK(half_from_float(65519.996f) == 0x7bff);  // below the midpoint to 65536: 65504
  CHECK(half_from_float(65520.0f) == 0x7c00);    // the tie goes to the even 65536: infinity
  CHECK(half_from_float(std::ldexp(1.0f, -25)) == 0);
  CHECK(half_from_float(std::nextafter(std::ldexp(1.0f, -25), 1.0f)) == 1);
  CHECK(std::isnan(half_to_float(half_from_float(std::nanf("")))));
  CHECK((half_from_float(-std::numeric_limits<float>::quiet_NaN()) & 0x8000u) == 0x8000u);  // the sign stays
}

TEST_CASE("half_test: round_to_half is the float of the half GCC's _Float16 rounds to, NaNs bit for bit") {
  size_t wrong = 0, checked = 0;
  auto check = [&](float f) {
    const uint32_t want = std::bit_cast<uint32_t>(gcc_float(gcc_half(f)));
    wrong += std::bit_cast<uint32_t>(round_to_half(f)) != want, ++checked;
  };
  for (uint64_t x = 0; x < (uint64_t{1} << 32); x += 255) check(std::bit_cast<float>(static_cast<uint32_t>(x)));
  for (uint32_t h = 0; h < 0x7c00; ++h) {  // around every midpoint, both signs
    const float lo = half_to_float(static_cast<uint16_t>(h)), hi = half_to_float(static_cast<uint16_t>(h + 1));
    const uint32_t mid = std::bit_cast<uint32_t>(static_cast<float>((static_cast<double>(lo) + hi) / 2));
    for (uint32_t d = mid - 8; d <= mid + 8; ++d)
      for (uint32_t s : {0u, 0x80000000u}) check(std::bit_cast<float>(d | s));
  }
  CHECK(checked > 16000000);
  CHECK(wrong == 0);
  CHECK(std::bit_cast<uint32_t>(round_to_half(65520.0f)) == 0x7f800000u);
  CHECK(std::bit_cast<uint32_t>(round_to_half(-std::ldexp(1.0f, -25))) == 0x80000000u);
}

TEST_CASE("half_test: half_from_float and half_to_float give the portable conversions' bits (F16C where built)") {
  size_t wrong = 0, checked = 0;
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float a = half_to_float(static_cast<uint16_t>(h)), b = half_to_float_portable(static_cast<uint16_t>(h));
    const bool nan = (h & 0x7c00u) == 0x7c00u && (h & 0x3ffu) != 0;
    // A signalling half NaN (quiet bit clear) may come back quieted; no half brdfgen makes is one.
    const bool signalling = nan && !(h & 0x200u);
    wrong += !signalling && std::bit_cast<uint32_t>(a) != std::bit_cast<uint32_t>(b), ++checked;
  }
  for (uint64_t x = 0; x < (uint64_t{1} << 32); x += 253) {
    const float f = std::bit_cast<float>(static_cast<uint32_t>(x));
    wrong += half_from_float(f) != half_from_float_portable(f), ++checked;
  }
  for (uint32_t h = 0; h < 0x7c00; ++h) {  // around every midpoint, both signs
    const float lo = half_to_float(static_cast<uint16_t>(h)), hi = half_to_float(static_cast<uint16_t>(h + 1));
    const uint32_t mid = std::bit_cast<uint32_t>(static_cast<float>((static_cast<double>(lo) + hi) / 2));
    for (uint32_t d = mid - 4; d <= mid + 4; ++d)
      for (uint32_t s : {0u, 0x80000000u}) {
        const float f = std::bit_cast<float>(d | s);
        wrong += half_from_float(f) != half_from_float_portable(f), ++checked;
      }
  }
  CHECK(checked > 17000000);
  CHECK(wrong == 0);
}
