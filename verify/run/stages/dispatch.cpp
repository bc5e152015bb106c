// verify/run/stages/dispatch.cpp — the dispatch stage (see dispatch.h).
#include "verify/run/stages/dispatch.h"

namespace brdf::verify {

GpuResults dispatch_variants(VulkanContext& ctx, GpuKernels& kernels, const InputSet& inputs, DispatchTimes& times) {
  const size_t variants = kernels.kernels.size(), n = inputs.n;
  GpuResults r;
  r.same_as.resize(variants);
  r.batches.reserve(variants);
  const KernelInputs device_inputs(ctx, inputs.streams, n, kernels.kernel(0).chunk_elements());
  for (size_t v = 0; v < variants; ++v) {
    const size_t program = kernels.module_of[v];
    if (program != v || !kernels.kernels[v]) {  // an earlier variant's program, or not compiled
      r.same_as[v] = program == v ? v : r.same_as[program];
      r.batches.emplace_back();
      continue;
    }
    ComputeKernel& kernel = *kernels.kernels[v];
    times.first_dispatch += kernel.wait_primed() / 1000;
    r.batches.push_back(kernel.run(device_inputs));
    times.dispatch += kernel.last_timing().dispatch_ms / 1000;
    r.same_as[v] = v;
    for (size_t u = 0; u < v && r.same_as[v] == v; ++u)
      if (r.same_as[u] == u && !r.batches[u].empty() && same_bits(r.batches[u], r.batches[v], n)) r.same_as[v] = u;
    if (r.same_as[v] != v) r.batches[v] = {};
  }
  return r;
}

}  // namespace brdf::verify
