// verify/stability/classify.h — why a result at one input is poor, in the three classes of issue 13's
// findings: "unstable" (the formula loses accuracy its mathematics does not: the error exceeds what a
// backward-stable evaluation reaches, n · max(1, κ_rel) ULPs for n rounding operations), "ill-conditioned"
// (the mathematics itself amplifies a renderer's input errors: κ above the limit, or no value at all: the
// exact value is NaN or the gradient infinite), "out-of-domain" (an input a renderer does not pass).
// Unstable wins over ill-conditioned (it is the fixable one); out-of-domain over both. A fourth class, beyond
// the three, is for a result outside the term's declared range that the exact mathematics gives too
// (in domain): no numerical fault at all, the approximation's own ("model"; sweep.h).
#pragma once
#include <cstdint>
#include <string_view>

#include "verify/stability/condition.h"

namespace brdf::verify {

enum class Classification { None, IllConditioned, Unstable, OutOfDomain, Model, Device };
// "none", "ill-conditioned", "unstable", "out-of-domain", "model", "device" (a known deviation of the device
// that a conformance run met: verify/run/deviation_waiver.h)
std::string_view to_string(Classification c);

struct StabilityLimits {
  // κ (renderer) above 2^10: one rounding of the inputs costs the result more than 10 bits.
  double ill_conditioned = 1024;
  // The evaluation's unit roundoff: 2^-24 (fp32) or 2^-11 (fp16). κ · u above |few_bits| (2^-4) is also
  // ill-conditioned: the inputs' rounding leaves the result fewer than 4 correct bits. In fp32 that needs
  // κ > 2^20, past the first limit already; in fp16 it is κ > 2^7, where 10 lost bits would leave one.
  double unit_roundoff = 0x1p-24;
  double few_bits = 0x1p-4;
};

struct StabilityVerdict {
  Classification classification = Classification::None;
  bool unstable = false;
  bool ill_conditioned = false;
  uint64_t error_ulps = 0;    // computed against the exact value (the maximum for NaN against a number)
  double explained_ulps = 0;  // n · max(1, κ_rel): what a backward-stable evaluation may be off by
};

// One result component: |computed| (a backend's float), |exact| (the correctly rounded exact value),
// |c| its condition numbers, |rounding_ops| the evaluation's rounding operations (rounding_operations()).
// |half|: |computed| and |exact| are halves and the error is counted in half ULPs (an fp16 evaluation).
StabilityVerdict classify(float computed, float exact, const Condition& c, uint64_t rounding_ops, bool in_domain,
                          const StabilityLimits& limits = {}, bool half = false);

}  // namespace brdf::verify
