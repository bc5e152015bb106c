// gen/ir/half_evaluator.h — the IR evaluated in fp16 with the C++ target's half semantics
// (gen/ir/half_semantics.h: every operation rounds to half), so it agrees bit for bit with the compiled
// emitted fp16 C++. Constants round to half where they are read, as the emitted literals do.
#pragma once
#include <vector>

#include "gen/ir/evaluator.h"
#include "gen/ir/half_semantics.h"

namespace brdf::ir {

// Each op is the half prelude's function or operator of the same name.
struct HalfOps {
  using T = brdf::half;
  using B = bool;
  static half constant(float v) { return half(v); }
  static bool bool_constant(bool v) { return v; }
  static half neg(half a) { return -a; }
  static half add(half a, half b) { return a + b; }
  static half sub(half a, half b) { return a - b; }
  static half mul(half a, half b) { return a * b; }
  static half div(half a, half b) { return a / b; }
  static bool lt(half a, half b) { return a < b; }
  static bool le(half a, half b) { return a <= b; }
  static bool eq(half a, half b) { return a == b; }
  static bool ne(half a, half b) { return a != b; }
  static half select(bool c, half a, half b) { return c ? a : b; }
  static half min(half a, half b) { return brdf::min(a, b); }
  static half max(half a, half b) { return brdf::max(a, b); }
  static half clamp(half x, half lo, half hi) { return brdf::clamp(x, lo, hi); }
  static half saturate(half a) { return brdf::saturate(a); }
  static half abs(half a) { return brdf::abs(a); }
  static half sqrt(half a) { return brdf::sqrt(a); }
  static half rsqrt(half a) { return brdf::rsqrt(a); }
  static half rcp(half a) { return brdf::rcp(a); }
  static half pow(half a, half b) { return brdf::pow(a, b); }
  static half exp(half a) { return brdf::exp(a); }
  static half exp2(half a) { return brdf::exp2(a); }
  static half log(half a) { return brdf::log(a); }
  static half log2(half a) { return brdf::log2(a); }
  static half lerp(half a, half b, half t) { return brdf::lerp(a, b, t); }
};

// Batch form over structure-of-arrays float streams (one per parameter component, |n| elements): each
// input rounds to half (the emitted C++'s half(x)); returns one float stream per result component.
std::vector<std::vector<float>> evaluate_half_streams(const Module& m, uint32_t fn,
                                                      const std::vector<std::vector<float>>& inputs, size_t n);

}  // namespace brdf::ir
