// spec/terms/helpers.h — Unreal's Common.ush helpers as DSL functions. A call stays a call in the IR,
// so the output keeps Unreal's shape (Pow5(1 - VoH)) and the closure of what a term needs is known.
#pragma once
#include "spec/dsl.h"

namespace brdf::spec::helpers {
using namespace brdf::dsl;

template <class T>
T square_body(T x) {
  return x * x;
}
// Square(x) = x·x
template <class T>
T Square(T x) {
  return call_helper(ir::Origin::CommonHelper, "Square", {"x"}, &square_body<T>, x);
}

inline Float pow5_body(Float x) {
  Float xx = let("xx", x * x);
  return xx * xx * x;
}
// Pow5(x) = (x·x)·(x·x)·x, in exactly this order.
inline Float Pow5(Float x) { return call_helper(ir::Origin::CommonHelper, "Pow5", {"x"}, &pow5_body, x); }

inline Float clamped_pow_body(Float X, Float Y) { return pow(max(abs(X), 0.000001f), Y); }
// ClampedPow(X, Y) = pow(max(abs(X), 0.000001), Y)
inline Float ClampedPow(Float X, Float Y) {
  return call_helper(ir::Origin::CommonHelper, "ClampedPow", {"X", "Y"}, &clamped_pow_body, X, Y);
}

inline Float phong_shading_pow_body(Float X, Float Y) { return ClampedPow(X, Y); }
// PhongShadingPow(X, Y) = ClampedPow(X, Y)
inline Float PhongShadingPow(Float X, Float Y) {
  return call_helper(ir::Origin::CommonHelper, "PhongShadingPow", {"X", "Y"}, &phong_shading_pow_body, X, Y);
}

}  // namespace brdf::spec::helpers
