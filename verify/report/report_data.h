// verify/report/report_data.h — what `brdfgen report` measures for each term (issue 13): numeric error per
// backend against the term's exact value (a conformance run), static cost from the optimized SPIR-V, device
// time per evaluation, the emitted C++'s CPU time at -O2 and -O3 -march=native, error against its reference
// model, and its stability findings; per precision asked for (fp32, fp16, relaxed), each the precision's own:
// its conformance run (half ULPs in fp16 and relaxed), its kernels' cost and time, its emitted C++ (fp16:
// brdf::half, a software type; relaxed: C++ has no relaxed type, so the float C++, whose times are fp32's),
// its model error (reference_model.h: fp16 and relaxed evaluated as fp16) and its sweep (sweep.h: fp16 with
// half semantics; relaxed swept as fp16). Rendered by report_render.h.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spec/term.h"
#include "verify/backends/cpp_timing.h"
#include "verify/device/fp16_support.h"
#include "verify/device/kernel_timing.h"
#include "verify/device/spirv_cost.h"
#include "verify/device/vulkan_context.h"
#include "verify/model/reference_model.h"
#include "verify/numbers/ulp_stats.h"
#include "verify/stability/sweep.h"

namespace brdf::verify {

struct ReportOptions {
  std::vector<spec::Profile> profiles{spec::Profile::Ue4};
  std::vector<spec::Precision> precisions{spec::Precision::Fp32};  // in the order the report lists them
  std::vector<std::vector<const spec::Term*>> terms;               // per profile
  size_t samples = size_t{1} << 16;  // random inputs per term for the error (plus the extreme set)
  uint64_t seed = 1;
  DeviceSelector device;
  size_t timing_elements = size_t{1} << 18;  // per timed dispatch and per CPU batch
  // Per CPU batch of the fp16 C++: brdf::half is software (about 20 times float's time per evaluation) and
  // compute-bound, so a smaller batch measures it as well and keeps the report's C++ timing short.
  size_t half_cpu_elements = size_t{1} << 15;
  int timing_runs = 5;
  bool cpu_timing = true;
  size_t model_samples = 2048;
  // The device's half-precision features as the report takes them: the device's own when empty; set by tests to
  // stand for a device without shaderFloat16 (its fp16 GPU rows and device time are marked skipped).
  std::optional<Fp16Support> fp16_support;
};

struct BackendError {
  std::string backend;            // "glsl/shipped/optimized", "cpp", ...
  UlpSummary in_domain, extreme;  // ULPs of the precision's grid: half ULPs in fp16 and relaxed
  std::string skipped;            // why it did not run ("no shaderFloat16 on the device"); empty: it ran
};

struct TermData {
  spec::Profile profile;
  const spec::Term* term = nullptr;
  std::string key;
  spec::Precision precision = spec::Precision::Fp32;
  std::vector<BackendError> backends;  // every backend of the conformance run
  SpirvCost glsl_cost, hlsl_cost;      // the as-shipped kernels of the precision after spirv-opt
  KernelTime device_time;              // the as-shipped GLSL kernel, optimized (none when |device_skipped|)
  std::string device_skipped;          // why there is no device time (fp16 without shaderFloat16); empty: timed
  std::vector<CpuTime> cpu;            // -O2, then -O3 -march=native (empty without cpu_timing)
  std::optional<ModelError> model;
  std::vector<Finding>
      findings;  // the C++ semantics' in the precision (the sweep), each naming the stable variant that fixes it
};

// Wall seconds per part of gather_report (the render's are the caller's).
struct ReportTimes {
  double conformance = 0;       // the conformance runs
  double compile = 0;           // emission, SPIR-V compilation and optimization, static cost
  double device = 0;            // the kernels' timed dispatches (with their pipeline creation)
  double cpu_compile = 0;       // the emitted C++'s timing programs: their compiles (during the conformance runs)
  double cpu = 0;               // and their runs
  double model = 0, sweep = 0;  // model error and stability sweep (on every worker thread together)
  double total = 0;
};

struct ReportData {
  std::string device;
  bool device_is_cpu = false;  // lavapipe: its "device" times are this machine's CPU's
  std::vector<spec::Precision> precisions;
  std::vector<TermData> terms;  // by precision, then profile, then term
  ReportTimes times;
};

// "conformance 12.3 s, compile 1.2 s, device timing 3.4 s, C++ compile 4.5 s, C++ timing 5.6 s, model 0.7 s,
// sweep 2.1 s": the
// parts, on one line (|total| is the caller's to add, with its rendering).
std::string describe(const ReportTimes& t);

// Throws what the conformance run and the compiler throw (VulkanUnavailable, CompileError, CppBackendError).
ReportData gather_report(const ReportOptions& options);

// The as-shipped backends a chart shows for each term (the code a user ships): GLSL and HLSL after spirv-opt,
// and the C++.
inline constexpr const char* kChartBackends[] = {"glsl/shipped/optimized", "hlsl/shipped/optimized", "cpp"};

}  // namespace brdf::verify
