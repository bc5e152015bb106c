// verify/stability/condition.h — how sensitive a term's mathematics is at a point: condition numbers from
// its gradient (the dual-number evaluator, gen/ir/dual_evaluator.h), per result component.
//
// Two numbers, for two questions:
// - relative: κ_rel = Σ_i |x_i · ∂f/∂x_i| / |f|, the error the exact inputs' own rounding explains. A
//   backward-stable evaluation of n rounding operations is within about n · max(1, κ_rel) ULPs; more than
//   that is the formula's fault (classify.h's "unstable").
// - renderer: κ = Σ_i |∂f/∂x_i| · s_i / |f|, with the input errors a renderer has: a geometric input (a
//   cosine, a tangent-frame projection, a unit vector's component: a dot product of unit vectors) carries an
//   absolute error of about one rounding of 1, so s_i = max(|x_i|, 1); a stored input (roughness, colour,
//   weight) a relative error of one rounding of itself, s_i = |x_i|. Large κ means the term amplifies those
//   errors: 1/NoV as NoV → 0, D_GGX at NoH → 1 with a small roughness (classify.h's "ill-conditioned").
// Both are 0 where the gradient is 0 and +inf where f is 0 and the gradient is not, or where a partial is
// infinite (a pole); NaN where the value is.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "gen/ir/dual_evaluator.h"
#include "spec/term.h"

namespace brdf::verify {

struct Condition {
  double value = 0;     // f, in double
  double relative = 0;  // κ_rel
  double renderer = 0;  // κ with the renderer's input errors
};

// Each result component of |info|'s function |fn| in |m| at |args| (flattened: a float3 is three floats).
std::vector<Condition> condition_numbers(ir::DualEvaluator& e, uint32_t fn, const spec::TermInfo& info,
                                         std::span<const float> args);

// The rounding operations one evaluation of |fn| performs, helpers' bodies counted at each call (constants,
// parameters and structure excluded; dot, length and normalize by their scalar operations).
uint64_t rounding_operations(const ir::Module& m, uint32_t fn);

}  // namespace brdf::verify
