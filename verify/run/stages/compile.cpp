// verify/run/stages/compile.cpp — the compile stage (see compile.h).
#include "verify/run/stages/compile.h"

#include "emit/emit.h"
#include "verify/backends/kernel_source.h"
#include "verify/run/phase_timer.h"

namespace brdf::verify {
namespace {

// Primes every kernel (ComputeKernel::prime): the driver's compiles begin without anyone waiting.
GpuKernels prime(GpuKernels kernels) {
  for (auto& kernel : kernels.kernels)
    if (kernel) kernel->prime();
  return kernels;
}

}  // namespace

uint32_t choose_workgroup_size(VulkanContext& ctx, const spec::Term& term, spec::Profile profile) {
  spec::TracedModule tm = spec::trace_terms({&term});
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  emit::EmitOptions o{emit::Target::Glsl, profile, emit::Frame::Standalone, true};
  o.sampled_as_inputs = true;  // as the kernels run it (compile_gpu_programs)
  std::string library = emit::emit_terms({&term}, o);
  std::vector<uint32_t> spirv = compile_to_spirv(glsl_kernel(library, f), ShaderLanguage::Glsl, f.name);
  KernelShape shape = kernel_shape(f);
  return ComputeKernel::choose_workgroup_size(ctx, spirv, shape.inputs, shape.outputs);
}

GpuKernels KernelPrimer::take(size_t k, uint32_t workgroup_size, double& carried) {
  const size_t slot = plan_.terms[k].slot;
  if (next_.slot != slot) return prime(make_gpu_kernels(ctx_, pipeline_.programs(slot), workgroup_size));
  if (next_.error) std::rethrow_exception(next_.error);
  GpuKernels kernels = std::move(*next_.kernels);
  carried = next_.seconds;
  next_ = {};
  return kernels;
}

double KernelPrimer::prime_next(size_t k, bool wait_for_programs, uint32_t workgroup_size) {
  const size_t j = next_fresh(plan_, k);
  if (j == plan_.terms.size() || next_.slot == plan_.terms[j].slot) return 0.0;
  const size_t slot = plan_.terms[j].slot;
  if (!(wait_for_programs ? pipeline_.inputs_ready(slot) : pipeline_.programs_ready(slot))) return 0.0;
  PhaseTimer timer(compile_seconds_);
  next_ = {};
  next_.slot = slot;
  try {
    next_.kernels = prime(make_gpu_kernels(ctx_, pipeline_.programs(slot), workgroup_size));
  } catch (...) {
    next_.error = std::current_exception();
  }
  next_.seconds = timer.stop();
  return next_.seconds;
}

}  // namespace brdf::verify
