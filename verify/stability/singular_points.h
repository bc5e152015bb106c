// verify/stability/singular_points.h — where a term's formula has no value or a pole: the inputs at which an
// operand that must not be zero (a divisor; the argument of rcp, rsqrt, sqrt, log, log2; pow's base) is zero
// or changes sign, found along each scalar input axis through a base point. A random sample almost never
// lands on such a float (one in 2^30 of [0, 1]); the stability sweep evaluates these points directly.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::verify {

struct SingularPoint {
  std::vector<float> args;  // flattened, as evaluate_float takes them
  int axis = 0;             // the flattened input that was moved off the base point
  std::string operand;      // "divisor of /", "argument of sqrt", ...
};

// Along each scalar input of |term| whose domain is an interval (a unit vector's components are not moved
// alone), from |base| (flattened): |grid| + 1 evenly spaced values over the domain are evaluated, and each
// sign change of a guarded operand between neighbours is narrowed by bisection on the float line to the
// float where the operand is zero, or to the two adjacent floats it changes sign between. The term's own
// body only (helpers such as Pow5 have no guarded operands). Distinct points, in the order found.
std::vector<SingularPoint> singular_points(const spec::Term& term, std::span<const float> base, int grid = 64);

}  // namespace brdf::verify
