// verify/run/specialization_check.h — a specialized term held to its unspecialized term: both evaluated with
// the IR float evaluator (the C++ target's semantics, after the emitter's passes) on every input sample of the
// run that lies in the specialized term's domains, and required to agree bit for bit (NaN matching NaN).
// Samples outside those domains (most of the extreme set) are not compared: there the specialization
// promises nothing.
#pragma once
#include <cstddef>
#include <string>

#include "spec/term.h"
#include "verify/run/input_generator.h"

namespace brdf::verify {

struct SpecializationCheck {
  std::string key;         // "D_GGX(float,float)"
  size_t samples = 0;      // generated (random + extreme)
  size_t compared = 0;     // of which in the domains
  size_t differing = 0;    // of which the two results differ
  std::string reproducer;  // the first differing sample, one line; empty when none
  bool pass() const { return differing == 0; }
};

// |specialized| against |original| (the same signature) over generate_inputs(specialized.info, |inputs|),
// streamed in chunks of |chunk| samples. |reproduce_with| is appended to the reproducer line.
SpecializationCheck check_specialization(const spec::Term& specialized, const spec::Term& original,
                                         const InputOptions& inputs, const std::string& reproduce_with = "",
                                         size_t chunk = size_t{1} << 20);

}  // namespace brdf::verify
