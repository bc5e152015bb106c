// verify/run/precision_rules.h — what a run's precision (spec::Precision) changes in the verifier, in one
// place: the table of the Vulkan intervals (fp32, fp16, or relaxed: their union operation by operation),
// the grid inputs are drawn on and ULPs are counted on (half for fp16 and relaxed), and whether the GPU
// backends need the device's shaderFloat16 (fp16 only: relaxed code is fp32 code a device may narrow).
#pragma once
#include "gen/ir/half.h"
#include "spec/term.h"
#include "verify/numbers/vulkan_interval.h"

namespace brdf::verify {

inline VulkanIntervalOps interval_ops(spec::Precision p) {
  VulkanIntervalOps ops;
  ops.fp16 = p == spec::Precision::Fp16;
  ops.relaxed = p == spec::Precision::Relaxed;
  return ops;
}

// fp16 and relaxed: inputs are half values and ULPs are half ULPs.
inline bool on_half_grid(spec::Precision p) { return p != spec::Precision::Fp32; }

// |x| on the precision's grid: rounded to the nearest half (ties to even) for fp16 and relaxed.
inline float to_grid(spec::Precision p, float x) { return on_half_grid(p) ? round_to_half(x) : x; }

inline bool needs_shader_float16(spec::Precision p) { return p == spec::Precision::Fp16; }

}  // namespace brdf::verify
