// scene/term_domains.h — a term's parameter domains narrowed to a scene: the roughness parameters take the
// range the scene's materials give the role the term fills, so that `brdfgen verify --scene` draws its
// inputs (and judges "in domain") over what the scene can pass. The other parameters (colours, cosines,
// vectors) keep their declared domains.
#pragma once
#include <optional>

#include "scene/range.h"
#include "spec/term.h"

namespace brdf::scene {

// |term| with each parameter of semantic Roughness narrowed to |roughness|, Alpha to its square and
// Alpha2 to its fourth power (computed in double, rounded outward to float), each intersected with the
// declared domain; without a range, |term| unchanged.
spec::Term with_scene_domains(const spec::Term& term, const std::optional<Range>& roughness);

}  // namespace brdf::scene
