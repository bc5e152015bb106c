// verify/stability/classify.cpp — the classification rule of classify.h.
#include "verify/stability/classify.h"

#include <algorithm>
#include <cmath>

#include "verify/numbers/ulp.h"

namespace brdf::verify {

std::string_view to_string(Classification c) {
  switch (c) {
    case Classification::None: return "none";
    case Classification::IllConditioned: return "ill-conditioned";
    case Classification::Unstable: return "unstable";
    case Classification::OutOfDomain: return "out-of-domain";
    case Classification::Model: return "model";
    case Classification::Device: return "device";
  }
  return "?";
}

StabilityVerdict classify(float computed, float exact, const Condition& c, uint64_t rounding_ops, bool in_domain,
                          const StabilityLimits& limits, bool half) {
  StabilityVerdict v;
  v.error_ulps = ulp_distance(computed, exact, half);
  // NaN κ (the value is NaN in double) counts as no bound; the +1 is the final rounding.
  const double kappa_rel = std::isnan(c.relative) ? 0 : c.relative;
  v.explained_ulps = static_cast<double>(rounding_ops) * std::max(1.0, kappa_rel) + 1;
  v.unstable = static_cast<double>(v.error_ulps) > v.explained_ulps;
  v.ill_conditioned = std::isnan(exact) || !(c.renderer <= limits.ill_conditioned) ||  // NaN κ: no finite bound
                      c.renderer * limits.unit_roundoff > limits.few_bits;
  if (!in_domain && (v.unstable || v.ill_conditioned))
    v.classification = Classification::OutOfDomain;
  else if (v.unstable)
    v.classification = Classification::Unstable;
  else if (v.ill_conditioned)
    v.classification = Classification::IllConditioned;
  return v;
}

}  // namespace brdf::verify
