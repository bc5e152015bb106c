// verify/stability/stable_variant.cpp — the variant's sweep over each unstable region (see stable_variant.h).
#include "verify/stability/stable_variant.h"

#include <algorithm>

namespace brdf::verify {

void name_stable_variant(std::vector<Finding>& findings, const spec::Term& variant, const SweepOptions& options) {
  for (Finding& f : findings) {
    if (f.classification != Classification::Unstable || f.members.empty()) continue;
    const std::vector<Finding> there = sweep_samples(variant, f.members, options);
    if (std::none_of(there.begin(), there.end(),
                     [](const Finding& v) { return v.classification == Classification::Unstable; }))
      f.stable_variant = variant.info.name;
  }
}

}  // namespace brdf::verify
