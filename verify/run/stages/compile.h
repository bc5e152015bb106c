// verify/run/stages/compile.h — the compile stage: the run's workgroup size, and each term's GPU kernels,
// made from the programs the reference pipeline compiled and primed a term ahead, so that the driver's
// compile at the first dispatch (lavapipe: LLVM) overlaps the previous term's C++, intervals and scans.
// (The C++ is compiled once for the whole run: CompiledCpp, cpp_run.h.)
#pragma once
#include <exception>
#include <optional>

#include "verify/device/vulkan_context.h"
#include "verify/run/reference_pipeline.h"
#include "verify/run/stages/plan.h"

namespace brdf::verify {

// The workgroup size for the whole run, measured once on |term|'s pinned GLSL kernel.
uint32_t choose_workgroup_size(VulkanContext& ctx, const spec::Term& term, spec::Profile profile);

class KernelPrimer {
 public:
  // The time prime_next spends making kernels is added to |compile_seconds| (take's is the caller's).
  KernelPrimer(VulkanContext& ctx, ReferencePipeline& pipeline, const RunPlan& plan, double& compile_seconds)
      : ctx_(ctx), pipeline_(pipeline), plan_(plan), compile_seconds_(compile_seconds) {}

  // Term k's kernels, primed: those made during the previous term (their making time is |carried|, and
  // a failure then is thrown now, as if it happened here), or made now.
  GpuKernels take(size_t k, uint32_t workgroup_size, double& carried);
  // Makes and primes the next fresh term's kernels once its programs (|wait_for_programs|: its inputs,
  // then its programs whatever they cost) are ready; the seconds it took, 0 if not now.
  double prime_next(size_t k, bool wait_for_programs, uint32_t workgroup_size);
  // Time spent on the next term's kernels while this term ends: counted as the next term's.
  void carry(double seconds) { next_.seconds += seconds; }

 private:
  VulkanContext& ctx_;
  ReferencePipeline& pipeline_;
  const RunPlan& plan_;
  double& compile_seconds_;
  struct Next {
    size_t slot = PlannedTerm::kReused;
    std::optional<GpuKernels> kernels;
    std::exception_ptr error;
    double seconds = 0;
  } next_;
};

}  // namespace brdf::verify
