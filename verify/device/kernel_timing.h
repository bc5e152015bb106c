// verify/device/kernel_timing.h — a kernel's time per evaluation on its device, for the report's run-time
// axis (issue 13 item 2): one untimed run first (lavapipe compiles the shader with LLVM at the first
// dispatch; a GPU driver may too), then several timed runs over inputs already in device memory, each timed
// by timestamp queries where the queue has them (wall time around submit and fence otherwise). On lavapipe
// the "device" is this machine's CPU: its times are a CPU's, not a GPU's.
#pragma once
#include <cstddef>
#include <vector>

#include "verify/device/compute_harness.h"

namespace brdf::verify {

struct KernelTime {
  double median_ns = 0;  // per evaluation, the median over the timed runs
  double min_ns = 0, max_ns = 0;
  int runs = 0;
  bool device_timing = false;  // timestamp queries (else wall time)
  size_t elements = 0;         // per run
};

// |runs| timed runs of |kernel| over |inputs| (at least 1). Throws VulkanError on device failure.
KernelTime time_kernel(ComputeKernel& kernel, const KernelInputs& inputs, int runs = 5);

}  // namespace brdf::verify
