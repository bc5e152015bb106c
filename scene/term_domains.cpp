// scene/term_domains.cpp — a term's parameter domains narrowed to a scene (see term_domains.h).
#include "scene/term_domains.h"

#include <algorithm>
#include <cmath>

#include "gen/ir/float_bounds.h"

namespace brdf::scene {
namespace {

std::optional<int> power_of(spec::Semantic s) {
  switch (s) {
    case spec::Semantic::Roughness: return 1;
    case spec::Semantic::Alpha: return 2;
    case spec::Semantic::Alpha2: return 4;
    default: return std::nullopt;
  }
}

}  // namespace

spec::Term with_scene_domains(const spec::Term& term, const std::optional<Range>& roughness) {
  spec::Term narrowed = term;
  if (!roughness) return narrowed;
  for (spec::ParamInfo& p : narrowed.info.params) {
    const std::optional<int> k = power_of(p.semantic);
    if (!k || p.domain.kind != spec::Domain::Interval) continue;
    // Roughness is never negative (glTF's valid range is [0, 1]), so the powers keep the order.
    const float lo = float_below(std::pow(std::max(roughness->lo, 0.0), *k));
    const float hi = float_above(std::pow(std::max(roughness->hi, 0.0), *k));
    p.domain.lo = std::clamp(lo, p.domain.lo, p.domain.hi);
    p.domain.hi = std::clamp(hi, p.domain.lo, p.domain.hi);
  }
  return narrowed;
}

}  // namespace brdf::scene
