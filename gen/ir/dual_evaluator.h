// gen/ir/dual_evaluator.h — the IR evaluated over dual numbers: each value carries its partial derivatives
// with respect to every scalar input (forward-mode automatic differentiation, in double), so one run gives
// a term's value and gradient at a point. What condition numbers are made of (verify/stability/condition.h).
// Derivatives of the piecewise ops follow the branch the value takes (min, max, clamp, abs, select); at a
// kink the chosen side's derivative is used, and a derivative through a pole is ±inf, as the math says.
#pragma once
#include <array>
#include <span>
#include <vector>

#include "gen/ir/evaluator.h"

namespace brdf::ir {

// Up to this many scalar inputs (a float3 counts three); D_GGXaniso has 12, the most of any term.
inline constexpr int kMaxDualInputs = 16;

struct Dual {
  double v = 0;
  std::array<double, kMaxDualInputs> d{};
};

struct DualOps {
  using T = Dual;
  using B = bool;
  static Dual constant(float v) { return {v, {}}; }
  static bool bool_constant(bool v) { return v; }
  static Dual neg(const Dual& a);
  static Dual add(const Dual& a, const Dual& b);
  static Dual sub(const Dual& a, const Dual& b);
  static Dual mul(const Dual& a, const Dual& b);
  static Dual div(const Dual& a, const Dual& b);
  static bool lt(const Dual& a, const Dual& b) { return a.v < b.v; }
  static bool le(const Dual& a, const Dual& b) { return a.v <= b.v; }
  static bool eq(const Dual& a, const Dual& b) { return a.v == b.v; }
  static bool ne(const Dual& a, const Dual& b) { return a.v != b.v; }
  static Dual select(bool c, const Dual& a, const Dual& b) { return c ? a : b; }
  static Dual min(const Dual& a, const Dual& b) { return b.v < a.v ? b : a; }  // as the prelude's min
  static Dual max(const Dual& a, const Dual& b) { return a.v < b.v ? b : a; }
  static Dual clamp(const Dual& x, const Dual& lo, const Dual& hi) { return min(max(x, lo), hi); }
  static Dual saturate(const Dual& a);
  static Dual abs(const Dual& a) { return a.v < 0 ? neg(a) : a; }
  static Dual sqrt(const Dual& a);
  static Dual rsqrt(const Dual& a);
  static Dual rcp(const Dual& a);
  static Dual pow(const Dual& a, const Dual& b);
  static Dual exp(const Dual& a);
  static Dual exp2(const Dual& a);
  static Dual log(const Dual& a);
  static Dual log2(const Dual& a);
  static Dual lerp(const Dual& a, const Dual& b, const Dual& t);
};

using DualEvaluator = Evaluator<DualOps>;

// Function |fn| at |args| (flattened as evaluate_float takes them: a float3 is three floats), each scalar
// input seeded with its own unit derivative: one Dual per result component.
std::vector<Dual> evaluate_dual(DualEvaluator& e, uint32_t fn, std::span<const float> args);

}  // namespace brdf::ir
