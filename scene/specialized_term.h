// scene/specialized_term.h — a term specialized to its (scene-narrowed) parameter domains: the same name,
// signature and metadata, traced as the original and then rewritten by the specialize pass
// (gen/passes/specialize_pass.h) over the ranges those domains give, with what the pass changed and why.
#pragma once
#include <vector>

#include "gen/passes/specialize_pass.h"
#include "spec/term.h"

namespace brdf::scene {

// One range per parameter component of |info|: its domain's [lo, hi] (a colour's [0, 1], a unit vector's
// [-1, 1] per component), as the verifier's in-domain test reads it.
std::vector<passes::ValueRange> domain_ranges(const spec::TermInfo& info);

struct SpecializedTerm {
  spec::Term term;                              // |info| as given; trace: the original trace, then the pass
  std::vector<passes::Specialization> changes;  // empty: the specialized term is the original
};

// |term| specialized over domain_ranges(term.info). |fault| injects a wrong rule (tests only).
SpecializedTerm specialize_term(const spec::Term& term, passes::SpecializeFault fault = passes::SpecializeFault::None);

}  // namespace brdf::scene
