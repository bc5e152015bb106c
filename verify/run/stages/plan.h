// verify/run/stages/plan.h — the plan stage of a conformance run: which terms this shard checks, their
// traced modules (as emitted and in exact-op mode), which an earlier run of the process already verified
// (the cache), and, for the others, what the reference pipeline prepares for each.
#pragma once
#include <string>
#include <vector>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/run/conformance_run.h"
#include "verify/run/reference_pipeline.h"

namespace brdf::verify {

// One term of the shard.
struct PlannedTerm {
  const spec::Term* term = nullptr;
  uint32_t fn = 0;        // in RunPlan::traced
  uint32_t exact_fn = 0;  // in RunPlan::exact (exact-op mode only)
  // Its exact-op form calls a software helper. Otherwise it differs from the emitted form only by
  // composites spelled out as the C++ prelude defines them (tests/gen/exact_op_pass_test.cpp holds the two
  // to the same bits), so its C++ results are the emitted C++'s and are not computed again; the IR's
  // evaluation of the rewritten term still checks them (cpp/exact-op).
  bool calls_exact_helpers = false;
  std::string cache_key;                       // RunCache::key; empty when not caching
  size_t slot = kReused;                       // in the reference pipeline and the compiled C++
  static constexpr size_t kReused = SIZE_MAX;  // an earlier run's result is taken instead
  bool reused() const { return slot == kReused; }
};

struct RunPlan {
  std::vector<PlannedTerm> terms;
  bool gpu = true;         // the GPU backends run (not: fp16 on a device without shaderFloat16)
  bool exact_ops = false;  // exact-op mode runs (the device's basic operations are correctly rounded)
  bool caching = false;
  spec::TracedModule traced;  // the shard's terms as emitted
  spec::TracedModule exact;   // the same terms in exact-op mode (emit::prepare_terms); empty without it
  // The terms that run ("fresh"), in order: their slots count them.
  std::vector<const spec::Term*> fresh;
  std::vector<uint32_t> fresh_functions, fresh_exact_functions;
  std::vector<PipelineTerm> pipeline_terms;  // per fresh term, for the ReferencePipeline
};

// The terms this shard checks (VerifyOptions::shard_index of shard_count), in order.
std::vector<const spec::Term*> shard_terms(const VerifyOptions& options);

// |device| names the run's device (for the cache keys); |exact_ops| whether exact-op mode runs; |gpu|
// whether the GPU backends do (without them no shader program is compiled).
RunPlan make_plan(const VerifyOptions& options, const std::string& device, bool exact_ops, bool gpu = true);

// The C++ emission of exact-op mode in |precision| (fp32 or fp16): the compiled exact-op C++, and the
// plan's exact module.
emit::EmitOptions exact_cpp_options(spec::Profile profile, spec::Precision precision = spec::Precision::Fp32);

// The next term after |k| that runs (not reused), or plan.terms.size().
size_t next_fresh(const RunPlan& plan, size_t k);

}  // namespace brdf::verify
