// scene/term_domains.cpp — a term's parameter domains narrowed to a scene (see term_domains.h).
#include "scene/term_domains.h"

#include <algorithm>
#include <cmath>

#include "gen/ir/float_bounds.h"

namespace brdf::scene {
namespace {

// The power of roughness a parameter of |s| is (Alpha = r², Alpha2 = r⁴); 1 for the colours.
int power_of(spec::Semantic s) {
  switch (s) {
    case spec::Semantic::Alpha: return 2;
    case spec::Semantic::Alpha2: return 4;
    default: return 1;
  }
}

}  // namespace

spec::Term with_scene_domains(const spec::Term& term, const TermRanges& ranges) {
  spec::Term narrowed = term;
  for (spec::ParamInfo& p : narrowed.info.params) {
    const std::optional<Range> r = range_for(ranges, p.semantic);
    if (!r || (p.domain.kind != spec::Domain::Interval && p.domain.kind != spec::Domain::Color)) continue;
    // Roughness and the colours are never negative (glTF's valid ranges), so the powers keep the order.
    const int k = power_of(p.semantic);
    const float lo = float_below(std::pow(std::max(r->lo, 0.0), k));
    const float hi = float_above(std::pow(std::max(r->hi, 0.0), k));
    p.domain.lo = std::clamp(lo, p.domain.lo, p.domain.hi);
    p.domain.hi = std::clamp(hi, p.domain.lo, p.domain.hi);
  }
  return narrowed;
}

}  // namespace brdf::scene
