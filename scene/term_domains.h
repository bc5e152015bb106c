// scene/term_domains.h — a term's parameter domains narrowed to a scene: each parameter whose meaning the
// scene determines (roughness, and the colours of role_ranges.h) takes the range the scene's materials give
// the roles the term fills, so that `brdfgen verify --scene` draws its inputs (and judges "in domain") over
// what the scene can pass. The other parameters (cosines, vectors, weights) keep their declared domains.
#pragma once
#include "scene/role_ranges.h"
#include "spec/term.h"

namespace brdf::scene {

// |term| with each parameter narrowed by its semantic: Roughness to |ranges|.roughness, Alpha to its square
// and Alpha2 to its fourth power, a colour to its colour's range (every channel); each computed in double,
// rounded outward to float and intersected with the declared domain. A parameter without a range is unchanged.
spec::Term with_scene_domains(const spec::Term& term, const TermRanges& ranges);

}  // namespace brdf::scene
