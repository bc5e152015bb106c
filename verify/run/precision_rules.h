// verify/run/precision_rules.h — what a run's precision (spec::Precision) changes in the verifier, in one
// place: the table of the Vulkan intervals (fp32, fp16, or relaxed: their union operation by operation),
// the grid inputs are drawn on and ULPs are counted on (half for fp16 and relaxed), and whether the GPU
// backends need the device's shaderFloat16 (fp16 only: relaxed code is fp32 code a device may narrow).
#pragma once
#include <stdexcept>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "spec/registry.h"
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

// Whether the C++ target emits fp16 (brdf::half, the fp16-emit work; it refuses the precision until then).
inline bool cpp_emits_fp16() {
  static const bool emits = [] {
    emit::EmitOptions o{emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false};
    o.precision = spec::Precision::Fp16;
    try {
      emit::emit_terms({spec::terms_in_profile(spec::Profile::Ue4).front()}, o);
      return true;
    } catch (const std::invalid_argument&) {
      return false;
    }
  }();
  return emits;
}

// The precision of the C++ a run compiles: C++ has no relaxed type (emit refuses it), so a relaxed run's
// C++ is the float emission, held to the IEEE float evaluation: one of the results relaxed allows. fp16
// is brdf::half where the C++ target has it; until then the float emission stands in as the reference
// of the GPU statistics and of the as-shipped budget, and the cpp backend is reported skipped.
inline spec::Precision cpp_precision(spec::Precision p) {
  if (p == spec::Precision::Relaxed || (p == spec::Precision::Fp16 && !cpp_emits_fp16())) return spec::Precision::Fp32;
  return p;
}
// The IR's evaluation that compiled C++ of precision |cpp| (cpp_precision) is held to bit for bit: IEEE
// float, or the C++ target's half semantics in fp16 (ir::evaluate_half_streams).
inline std::vector<std::vector<float>> ieee_streams(const ir::Module& m, uint32_t fn,
                                                    const std::vector<std::vector<float>>& inputs, size_t n,
                                                    spec::Precision cpp) {
  if (cpp == spec::Precision::Fp16) return ir::evaluate_half_streams(m, fn, inputs, n);
  ir::FloatEvaluator e(m);
  return ir::evaluate_float_streams(e, fn, inputs, n);
}

// Whether exact-op mode has a form in |p|: fp32 and fp16 (each with its software helpers, spec/exact_ops.h),
// not relaxed, whose operations a device may compute in fp16 or fp32 as it likes (no bits to agree on).
inline bool has_exact_ops(spec::Precision p) { return p != spec::Precision::Relaxed; }

// The float C++ stands in for the fp16 C++ (see cpp_precision): the cpp backend is skipped, not passed.
inline bool cpp_stands_in(spec::Precision p) { return cpp_precision(p) != p && p == spec::Precision::Fp16; }

}  // namespace brdf::verify
