// gen/ir/float_bounds.h — the floats on either side of a double: for rounding a range outward to float
// (range analysis, a scene's parameter domains), so that the float range holds every value of the exact one.
#pragma once
#include <cmath>

namespace brdf {

// The largest float <= x and the smallest float >= x (x not NaN; beyond the float range, -inf / +inf).
inline float float_below(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}
inline float float_above(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
}

}  // namespace brdf
