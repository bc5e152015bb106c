// gen/ir/half_evaluator.h — the IR evaluated in fp16 with the C++ target's half semantics
// (gen/ir/half_semantics.h: every operation rounds to half), so it agrees bit for bit with the compiled
// emitted fp16 C++. Constants round to half where they are read, as the emitted literals do.
#pragma once
#include <vector>

#include "gen/ir/evaluator.h"
#include "gen/ir/half_semantics.h"

namespace brdf::ir {

// Each op is the half prelude's function or operator of the same name, computed on the float value a
// half holds (T is a float on the half grid, so that the lanes run without converting to 16 bits and
// back at every step): the float operation rounded once to half, exactly what brdf::half's operators do.
// The emitted fp16 C++ is held to this bit for bit (tests/verify/backends/cpp_fp16_backend_test.cpp).
struct HalfOps {
  using T = float;
  using B = bool;
  static float r(float v) { return round_to_half(v); }
  static float constant(float v) { return r(v); }
  static bool bool_constant(bool v) { return v; }
  static float neg(float a) { return -a; }
  static float add(float a, float b) { return r(a + b); }
  static float sub(float a, float b) { return r(a - b); }
  static float mul(float a, float b) { return r(a * b); }
  static float div(float a, float b) { return r(a / b); }
  static bool lt(float a, float b) { return a < b; }
  static bool le(float a, float b) { return a <= b; }
  static bool eq(float a, float b) { return a == b; }
  static bool ne(float a, float b) { return a != b; }
  static float select(bool c, float a, float b) { return c ? a : b; }
  static float min(float a, float b) { return b < a ? b : a; }
  static float max(float a, float b) { return a < b ? b : a; }
  static float clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }
  static float saturate(float a) { return clamp(a, 0.0f, 1.0f); }
  static float abs(float a) { return std::fabs(a); }
  static float sqrt(float a) { return r(std::sqrt(a)); }
  static float rcp(float a) { return r(1.0f / a); }
  static float rsqrt(float a) { return rcp(sqrt(a)); }
  static float pow(float a, float b) { return r(std::pow(a, b)); }
  static float exp(float a) { return r(std::exp(a)); }
  static float exp2(float a) { return r(std::exp2(a)); }
  static float log(float a) { return r(std::log(a)); }
  static float log2(float a) { return r(std::log2(a)); }
  static float lerp(float a, float b, float t) { return add(a, mul(sub(b, a), t)); }
};

// Batch form over structure-of-arrays float streams (one per parameter component, |n| elements): each
// input rounds to half (the emitted C++'s half(x)); returns one float stream per result component.
std::vector<std::vector<float>> evaluate_half_streams(const Module& m, uint32_t fn,
                                                      const std::vector<std::vector<float>>& inputs, size_t n);

}  // namespace brdf::ir
