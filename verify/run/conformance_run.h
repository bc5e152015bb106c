// verify/run/conformance_run.h — the conformance run behind `brdfgen verify`: for every term, generate inputs,
// run every GPU variant and the compiled C++, compute the exact value and the Vulkan acceptance interval,
// compare, and collect statistics, failures (with shrunk reproducers) and where the time went.
#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"
#include "verify/backends/gpu_backend.h"
#include "verify/device/device_deviation.h"
#include "verify/device/fp16_support.h"
#include "verify/device/op_probe.h"
#include "verify/device/vulkan_context.h"
#include "verify/numbers/ulp_stats.h"
#include "verify/run/deviation_waiver.h"

namespace brdf::verify {

class RunCache;

struct VerifyOptions {
  spec::Profile profile = spec::Profile::Ue4;
  // The precision the terms are emitted and verified in (verify/run/precision_rules.h): fp32; fp16 (inputs
  // and ULPs on the half grid, the fp16 column of the Vulkan table); relaxed (half inputs and ULPs, each
  // operation within the union of its fp16 and fp32 intervals).
  spec::Precision precision = spec::Precision::Fp32;
  // The device's half-precision features as the run takes them: the device's own when empty; set by tests
  // to stand for another device (a device without shaderFloat16 skips the fp16 GPU backends).
  std::optional<Fp16Support> fp16_support;
  std::vector<const spec::Term*> terms;  // in order; empty: none
  size_t samples = size_t{1} << 16;      // random inputs per term (the extreme set comes on top)
  // A run of more samples than this streams them in chunks of this many (verify/run/chunked_run.h): peak
  // memory does not grow with |samples|. A multiple of kIntervalStride.
  size_t chunk_samples = size_t{1} << 21;
  // Set by the chunked run for each chunk: the index of its first random sample in the whole set, whether
  // the extreme set is in it, and that the results keep their histograms for merging.
  uint64_t first_sample = 0;
  bool extremes = true;
  bool keep_statistics = false;
  std::filesystem::path cpp_work_dir;  // where the C++ backend builds (CppBackendOptions::work_dir); empty: its own
  uint64_t seed = 1;
  DeviceSelector device;
  bool validation = false;                    // Khronos validation layer; its messages fail the run
  uint32_t shard_index = 0, shard_count = 1;  // this run checks the terms with (position % count) == index
  size_t max_failures = 3;                    // reproducers kept per backend
  bool shrink = true;
  // Exact-op mode (gpu_variants()): false leaves its backends out, reported as skipped.
  bool exact_ops = true;
  SourceMutator mutate_source;  // fault injection (tests); never cached
  // What a reproducer line names instead of `--api PROFILE` (`--scene FILE --profile P`: the terms' domains
  // are the scene's); empty: the profile.
  std::string reproduce_with;
  // Known device deviations (verify/device_deviation.h): the entries that apply to the run's device waive
  // the failing samples they cover (verify/deviation_waiver.h). Default: the built-in ones.
  std::vector<DeviceDeviation> deviations = builtin_deviations();
  // Shared by the runs of one process (one per profile): a term whose emitted code, inputs, options and
  // device equal an earlier run's takes that run's result instead of running again (verify/run/run_cache.h).
  RunCache* cache = nullptr;
  // Called at each step, or null: |done| of |total| terms are finished and |step| is what runs now.
  std::function<void(size_t done, size_t total, const std::string& step)> progress;
};

// One backend of one term: a GPU variant ("glsl/pinned/emitted", "glsl/exact-op"), "cpp", or "cpp/exact-op"
// (the C++ of the exact-op emission, held to the IR's evaluation of the rewritten term in the run's
// precision, IEEE float or fp16's half, on every 64th sample and on every sample where an exact-op GPU
// result differs from it).
struct BackendResult {
  std::string backend;
  std::string check;   // "interval" (pinned), "budget" (as shipped), "ieee" (C++), "exact" (exact-op GPU)
  size_t samples = 0;  // compared
  // Split by input class (InputClass: in-domain, extreme), as every statistic below that is per class.
  ByClass<size_t> defined{};  // of which the result is defined: a bounded interval, or where no interval was
                              // needed (RunResult::intervals_computed), an exact and a C++ value that are not NaN
  size_t failures = 0;
  ByClass<size_t> failures_by_class{};
  ByClass<UlpSummary> to_cpp;    // over defined samples
  ByClass<UlpSummary> to_exact;  // over defined samples
  // Their histograms, kept only under VerifyOptions::keep_statistics (a run streamed in chunks merges them).
  ByClass<std::shared_ptr<const UlpStats>> to_cpp_stats, to_exact_stats;
  ByClass<uint64_t> worst_ulp{};  // the distance of |worst_to_exact|
  uint64_t bound_ulp = 0;         // the largest derived bound: how far from the C++ the Vulkan rules allow, in ULPs
                                  // (over the samples whose interval was evaluated)
  uint32_t budget = 0;            // as shipped: the term's ULP budget on top of the derived bound
  uint64_t beyond_bound = 0;      // as shipped: the most ULPs a result went past the derived bound (over the
                                  // samples with an interval; the others were within the budget)
  std::vector<std::string> reproducers;        // every backend's value (JSON, JUnit)
  std::vector<std::string> brief_reproducers;  // the same lines naming only the GPU variants that differ
                                               // from the C++ (the text)
  ByClass<std::string> worst_to_exact;         // the defined sample farthest from the exact value, as a reproducer line
  std::string brief_worst_to_exact;  // the in-domain one, naming only the GPU variants that differ from the C++
  // A GPU variant whose SPIR-V is an earlier variant's program (GpuKernels): that variant, whose dispatch
  // gave both results. Empty when it ran its own.
  std::string same_program_as;
  bool pass = true;

  // Failing samples that known device deviations cover: they do not fail the backend, and |failures| does
  // not count them. |waivers| holds the first few (VerifyOptions::max_failures).
  size_t waived = 0;
  std::vector<Waiver> waivers;
  // As shipped: samples with an input outside its declared domain whose result the budget would fail
  // (ScanReference::outside_domain): reported, not failed; the first few as reproducer lines.
  size_t outside_domain = 0;
  std::vector<std::string> outside_domain_reproducers;
  // "fail"; "waived" when it passes only because of waivers; "pass".
  std::string_view verdict() const { return !pass ? "fail" : waived > 0 ? "waived" : "pass"; }

  // Exact-op backends on a device whose basic operations are not correctly rounded (RunResult::op_probe):
  // not run, and not passed either: the report says skipped. |pass| stays true (nothing failed).
  bool skipped = false;
};

struct TermResult {
  std::string key;            // "D_GGX(float,float)"
  size_t samples = 0;         // random + extreme
  size_t extremes = 0;        // of which the extreme set
  ByClass<size_t> classes{};  // of which in each input class
  std::vector<BackendResult> backends;
  uint64_t rewrite_glsl = 0;  // max ULPs between as shipped and pinned GLSL (emitted SPIR-V), same device
  uint64_t rewrite_hlsl = 0;
  bool pass = true;
  double seconds = 0;        // wall time of this term, input generation to the last comparison, plus the
                             // making and priming of its kernels during the previous term (not the
                             // previous term's seconds), less that of the next term's during this one
  double setup_seconds = 0;  // of which shader compilation and the wait for the driver's compile at first
                             // dispatch (primed while the previous term ran: see RunTimes)
  std::string reused_from;   // the profile of the earlier run this result was taken from (VerifyOptions::cache)
};

// Wall seconds per phase. Inputs, exact values and the IR's IEEE float values (which the C++ is held to)
// come from a background thread a few terms ahead (verify/run/reference_pipeline.h): |inputs| and |reference|
// are only the waits for them, |inputs_busy| and |reference_busy| the thread-seconds they took in all
// (overlapping compile and dispatch). The same thread compiles the terms' shader programs when it gets
// to them first (|compile_busy|); |compile| is the caller's wait for them and its pipeline creation. |cpp| runs the
// compiled C++ (a separate process). |intervals| is the Vulkan acceptance intervals, evaluated after the backends ran
// and only where they can matter (RunResult::intervals_computed). The driver compiles a pipeline at its first
// dispatch (lavapipe: LLVM): each kernel's one-element first dispatch is submitted a term ahead, as soon as that
// term's programs are ready, and not waited for (ComputeKernel::prime), so the driver's thread compiles it while
// this term's C++, intervals and comparisons run; |first_dispatch| is only the wait for what was left of it (at
// the next term's first dispatch, and when this term's kernels are destroyed, which waits for the queue).
struct RunTimes {
  double inputs = 0, compile = 0, first_dispatch = 0, dispatch = 0, cpp = 0, reference = 0, intervals = 0, compare = 0,
         total = 0;
  double reference_busy = 0, inputs_busy = 0, compile_busy = 0;
};

struct RunResult {
  std::string device;
  spec::Precision precision = spec::Precision::Fp32;
  Fp16Support fp16;  // the device's half-precision features (VerifyOptions::fp16_support when given)
  // fp16 on a device without shaderFloat16: no GPU backend ran; each is reported skipped, and counted here.
  bool gpu_skipped = false;
  size_t skipped_backends = 0;  // backends reported skipped for that reason, over every term
  OpProbe op_probe;  // measured at the start of the run: whether exact-op mode can hold the device to the C++
  uint32_t workgroup_size = 0;  // measured at the start of the run (ComputeKernel::choose_workgroup_size)
  spec::Profile profile = spec::Profile::Ue4;
  uint64_t seed = 0;
  size_t samples = 0;
  std::vector<TermResult> terms;
  std::vector<std::string> validation_messages;
  std::vector<DeviceDeviation> deviations;  // the entries of VerifyOptions::deviations that apply to the device
  RunTimes times;
  // Samples whose acceptance interval was evaluated: every 64th, and every one where a pinned GPU result
  // is not bit for bit the C++ value, an as-shipped one is farther than the budget from it, or the C++ is
  // not its operations' IEEE value. Elsewhere the checks pass without it (see backend_scan.h).
  size_t intervals_computed = 0;
  bool pass = true;
};

// Throws VulkanUnavailable (no device), CompileError (a term does not compile) or CppBackendError. A run
// of more than |chunk_samples| samples streams them (verify/run/chunked_run.h).
RunResult run_conformance(const VerifyOptions& options);
// One chunk (or a whole run below one chunk): every sample in memory at once.
RunResult run_conformance_chunk(const VerifyOptions& options);

}  // namespace brdf::verify
