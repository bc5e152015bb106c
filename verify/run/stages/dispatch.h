// verify/run/stages/dispatch.h — the dispatch stage: every GPU variant of one term on its inputs, which go to
// device memory once for all kernels (all have the run's workgroup size, so the same chunks).
#pragma once
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

struct DispatchTimes {
  double first_dispatch = 0;  // waits for the driver's compile at the primed first dispatch
  double dispatch = 0;        // the steady-state dispatches (device timestamps)
};

// Runs each distinct program once; a variant that shares another's program, or whose results turn out bit
// for bit an earlier variant's, keeps none of its own (its memory serves the next). Kernels not compiled
// (exact-op mode skipped) give no results.
GpuResults dispatch_variants(VulkanContext& ctx, GpuKernels& kernels, const InputSet& inputs, DispatchTimes& times);

}  // namespace brdf::verify
