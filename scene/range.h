// scene/range.h — a closed interval of parameter values, [lo, hi], and the hull of two.
#pragma once
#include <algorithm>

namespace brdf::scene {

struct Range {
  double lo = 0, hi = 0;
  bool operator==(const Range&) const = default;
};

inline Range hull(Range a, Range b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

}  // namespace brdf::scene
