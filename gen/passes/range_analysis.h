// gen/passes/range_analysis.h — interval range analysis: given closed ranges of a function's parameter
// components, a sound enclosure of every node's float value over all inputs in them, for the C++ float
// semantics and for the GPU's. Bounds are doubles rounded outward to floats; flags say whether a value may
// be NaN and which zeros (-0, +0) it may be. GPU results of / sqrt rsqrt pow exp exp2 log log2 are only
// within some ULPs of the C++ ones: those results are widened by kGpuMargin (relative; log and log2 also by
// an absolute 2^-18), so that a comparison is decided only with a wide margin. Results below the smallest
// normal float are taken to include 0 (a GPU may flush denormals). min/max with a possible NaN operand may
// return either operand (the GPU's FMin/FMax are undefined there). A call is analysed through the callee with
// its argument ranges (ir::Evaluator over RangeOps): nothing gives up to "anything" except pow where the GPU
// leaves it undefined (a base that may be negative, or 0^0).
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gen/ir/evaluator.h"
#include "gen/ir/module.h"

namespace brdf::passes {

inline constexpr double kGpuMargin = 1.0 / 1024;  // 2^-10, relative

// The float values a node may take.
struct ValueRange {
  double lo = 1.0 / 0.0, hi = -1.0 / 0.0;   // the non-NaN values lie in [lo, hi]; lo > hi: there are none
  bool nan = false;                         // may be NaN
  bool neg_zero = false, pos_zero = false;  // may be -0 / +0 (only where lo <= 0 <= hi)

  // Every float of [lo, hi] (both zeros where 0 lies inside), no NaN: an input range.
  static ValueRange of(float lo, float hi);
  static ValueRange point(float v);  // exactly |v| (its zero's sign kept); NaN gives the NaN-only range
  static ValueRange anything();      // [-inf, inf], both zeros, NaN
  bool has_values() const { return lo <= hi; }
  // The one float this range holds (not NaN; a zero of one known sign), if it is one.
  std::optional<float> single() const;
  ValueRange join(const ValueRange& o) const;
  // "[0.0625, 1]", "[-0, 1]" (when only -0 is possible at 0 it is written -0), "+NaN" appended when possible.
  std::string to_string() const;
};

// Which values a Bool may take.
struct BoolRange {
  bool can_false = false, can_true = false;
  bool decided() const { return can_false != can_true; }
};

// ir::Evaluator's Ops policy over ranges: each member encloses the op of ops.def of the same name.
struct RangeOps {
  using T = ValueRange;
  using B = BoolRange;
  static T constant(float v) { return T::point(v); }
  // A named symbol (PI): a target may spell it in more digits than the float holds (Unreal's PI), so it is
  // the floats either side of its value, never one value to fold with.
  static T symbol(float v) { return T::of(std::nextafter(v, -INFINITY), std::nextafter(v, INFINITY)); }
  static B bool_constant(bool v) { return {!v, v}; }
  static T neg(const T& a);
  static T add(const T& a, const T& b);
  static T sub(const T& a, const T& b);
  static T mul(const T& a, const T& b);
  static T div(const T& a, const T& b);
  static B lt(const T& a, const T& b);
  static B le(const T& a, const T& b);
  static B eq(const T& a, const T& b);
  static B ne(const T& a, const T& b);
  static T select(const B& c, const T& a, const T& b);
  static T min(const T& a, const T& b);
  static T max(const T& a, const T& b);
  static T clamp(const T& x, const T& lo, const T& hi);
  static T saturate(const T& a);
  static T abs(const T& a);
  static T sqrt(const T& a);
  static T rsqrt(const T& a);
  static T rcp(const T& a);
  static T pow(const T& a, const T& b);
  static T exp(const T& a);
  static T exp2(const T& a);
  static T log(const T& a);
  static T log2(const T& a);
  static T lerp(const T& a, const T& b, const T& t);
  // A component of normalize(v), |dot| = dot(v, v): x * rsqrt(dot), and also within [-1, 1] (widened).
  static T normalize_component(const T& x, const T& dot);
};

using RangeValue = ir::Value<ValueRange, BoolRange>;

// The range of every node of function |fn| of |m| (indexed by NodeId; a node the result does not reach
// gets its range too), given |params|: one range per parameter component, in parameter order (a float3
// takes three), as ir::evaluate_float's arguments.
std::vector<RangeValue> analyse_ranges(const ir::Module& m, uint32_t fn, std::span<const ValueRange> params);

}  // namespace brdf::passes
