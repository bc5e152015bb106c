// verify/stability/stable_variant.h — which stable variant (spec/term.h) fixes a region of a term's sweep:
// the variant is run over the region's own samples, and named in the finding where it has no unstable
// hazard there (issue 13 item 5: report.json's "stable_variant").
#pragma once
#include <vector>

#include "spec/term.h"
#include "verify/stability/sweep.h"

namespace brdf::verify {

// Sets Finding::stable_variant to |variant|'s name on each unstable in-domain finding of |findings| (a sweep
// of the term |variant| is a variant of) over whose samples |variant|'s own sweep (sweep_samples) finds no
// unstable region. Ill-conditioned, model and out-of-domain findings are left as they are: no evaluation
// of the same mathematics fixes them.
void name_stable_variant(std::vector<Finding>& findings, const spec::Term& variant, const SweepOptions& options = {});

}  // namespace brdf::verify
