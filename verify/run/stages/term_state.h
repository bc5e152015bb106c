// verify/run/stages/term_state.h — what the stages of one term's conformance run hand each other: the term,
// its inputs, every backend's results, the reference values and the intervals, filled stage by stage.
#pragma once
#include <cstring>
#include <vector>

#include "verify/backends/gpu_backend.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/backend_scan.h"
#include "verify/run/conformance_run.h"
#include "verify/run/input_generator.h"
#include "verify/run/stages/plan.h"

namespace brdf::verify {

using Streams = std::vector<std::vector<float>>;  // one stream per parameter or result component

// Whether two batches hold the same bits in their first |n| elements (NaN payloads and zero signs count).
inline bool same_bits(const Streams& a, const Streams& b, size_t n) {
  if (a.size() != b.size()) return false;
  for (size_t c = 0; c < a.size(); ++c)
    if (std::memcmp(a[c].data(), b[c].data(), n * sizeof(float)) != 0) return false;
  return true;
}
// The streams of a few samples (one row of inputs each), and one sample's row of a batch.
Streams streams_of(const std::vector<std::vector<float>>& samples);
std::vector<float> row(const Streams& s, size_t i);
// Per input stream, its parameter's domain (for shrinking a failing sample).
void stream_domains(const spec::TermInfo& info, std::vector<float>& lo, std::vector<float>& hi);

// The dispatch stage's results. Variants whose results are bit for bit an earlier variant's (the same
// program, or another program that computed the same floats: pinned GLSL and HLSL, emitted and optimized,
// often do) share the first one's batch.
struct GpuResults {
  std::vector<Streams> batches;  // per variant (gpu_variants()); empty where shared or not run
  std::vector<size_t> same_as;   // per variant: the variant whose batch it has
  const Streams& of(size_t v) const { return batches[same_as[v]]; }
  bool ran(size_t v) const { return !of(v).empty(); }  // (exact-op variants do not when the mode is skipped)
};

// The intervals stage's results: where the Vulkan acceptance interval was evaluated and what it is, and
// from it each sample's derived bound and definedness (derive_bounds).
struct TermIntervals {
  std::vector<char> computed;
  std::vector<std::vector<FloatInterval>> allowed;
  std::vector<std::vector<uint64_t>> bound;
  std::vector<char> defined;
};

struct TermState {
  const VerifyOptions& options;
  const RunPlan& plan;
  const PlannedTerm& planned;
  const InputSet& inputs;
  GpuKernels kernels;
  GpuResults gpu;
  Streams cpp;           // the compiled C++ as emitted
  Streams cpp_exact_op;  // the compiled C++ of the exact-op emission (empty when the mode is skipped)
  Streams exact;         // correctly rounded exact values
  Streams own;           // the IEEE float evaluation of the term's operations, which the C++ is held to
  TermIntervals intervals;
  std::vector<char> outside_domain;  // per sample: some input outside its declared domain (the scan stage)

  const spec::Term& term() const { return *planned.term; }
  const ir::Module& module() const { return plan.traced.module; }
  uint32_t fn() const { return planned.fn; }
  size_t n() const { return inputs.n; }
  int width() const { return module().at(fn()).result_type.width; }
};

// The variants whose results the interval and budget checks hold (pinned and as shipped), and the
// exact-op ones, each in report order.
const std::vector<size_t>& checked_variants();
const std::vector<size_t>& exact_op_variants();

// Pinned results are held to the Vulkan interval, as-shipped ones to the derived bound plus the budget,
// exact-op ones to the exact-op C++ bit for bit.
Check check_for(const GpuVariant& v);
inline bool is_exact_op(const GpuVariant& v) { return v.form == Form::ExactOp; }

}  // namespace brdf::verify
