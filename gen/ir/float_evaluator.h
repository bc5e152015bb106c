// gen/ir/float_evaluator.h — the IR evaluated with the C++ target's float semantics (gen/ir/float_semantics.h),
// so it agrees bit for bit with the compiled emitted C++; and in double, for a quick wide reference.
#pragma once
#include <span>
#include <vector>

#include "gen/ir/evaluator.h"

namespace brdf::ir {

// The C++ target's float semantics: each op is the prelude's function of the same name.
struct FloatOps {
  using T = float;
  using B = bool;
  static float constant(float v) { return v; }
  static bool bool_constant(bool v) { return v; }
  static float neg(float a) { return -a; }
  static float add(float a, float b) { return a + b; }
  static float sub(float a, float b) { return a - b; }
  static float mul(float a, float b) { return a * b; }
  static float div(float a, float b) { return a / b; }
  static bool lt(float a, float b) { return a < b; }
  static bool le(float a, float b) { return a <= b; }
  static bool eq(float a, float b) { return a == b; }
  static bool ne(float a, float b) { return a != b; }
  static float select(bool c, float a, float b) { return c ? a : b; }
  static float min(float a, float b);
  static float max(float a, float b);
  static float clamp(float x, float lo, float hi);
  static float saturate(float a);
  static float abs(float a);
  static float sqrt(float a);
  static float rsqrt(float a);
  static float rcp(float a);
  static float pow(float a, float b);
  static float exp(float a);
  static float exp2(float a);
  static float log(float a);
  static float log2(float a);
  static float lerp(float a, float b, float t);
};

using FloatEvaluator = Evaluator<FloatOps>;
using FloatValue = FloatEvaluator::V;

// Flat form: |args| holds each parameter's components in order (a float3 takes three), and so does the
// result (one to four floats).
std::vector<float> evaluate_float(FloatEvaluator& e, uint32_t fn, std::span<const float> args);

// Batch form over structure-of-arrays streams: one input stream per parameter component, |n| elements;
// returns one stream per result component.
std::vector<std::vector<float>> evaluate_float_streams(FloatEvaluator& e, uint32_t fn,
                                                       const std::vector<std::vector<float>>& inputs, size_t n);
// Elements [begin, end) only, into |out| (one stream per result component, each at least |end| long):
// separate calls may fill disjoint ranges concurrently.
void evaluate_float_range(const Module& m, uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin,
                          size_t end, std::vector<std::vector<float>>& out);

}  // namespace brdf::ir
