// verify/device/kernel_timing.cpp — median per-evaluation time over timed runs (see kernel_timing.h).
#include "verify/device/kernel_timing.h"

#include <algorithm>
#include <stdexcept>

namespace brdf::verify {

KernelTime time_kernel(ComputeKernel& kernel, const KernelInputs& inputs, int runs) {
  if (runs < 1) throw std::invalid_argument("time_kernel: at least one timed run");
  kernel.run(inputs);  // the driver's compile at the first dispatch, untimed
  std::vector<double> ns;
  KernelTime t;
  t.elements = inputs.size();
  t.device_timing = true;
  for (int r = 0; r < runs; ++r) {
    kernel.run(inputs);
    const RunTiming& timing = kernel.last_timing();
    t.device_timing = t.device_timing && timing.device_timing;
    const double ms = timing.device_timing ? timing.device_ms : timing.dispatch_ms;
    ns.push_back(ms * 1e6 / static_cast<double>(inputs.size()));
  }
  std::sort(ns.begin(), ns.end());
  t.runs = runs;
  t.min_ns = ns.front();
  t.max_ns = ns.back();
  t.median_ns = ns.size() % 2 ? ns[ns.size() / 2] : (ns[ns.size() / 2 - 1] + ns[ns.size() / 2]) / 2;
  return t;
}

}  // namespace brdf::verify
