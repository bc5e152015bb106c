// verify/report/report_data.h — what `brdfgen report` measures for each term (issue 13): numeric error per
// backend against the term's exact value (a conformance run), static cost from the optimized SPIR-V, device
// time per evaluation, the emitted C++'s CPU time at -O2 and -O3 -march=native, error against its reference
// model, and its stability findings. Rendered by report_render.h.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spec/term.h"
#include "verify/backends/cpp_timing.h"
#include "verify/device/kernel_timing.h"
#include "verify/device/spirv_cost.h"
#include "verify/device/vulkan_context.h"
#include "verify/model/reference_model.h"
#include "verify/numbers/ulp_stats.h"
#include "verify/stability/sweep.h"

namespace brdf::verify {

struct ReportOptions {
  std::vector<spec::Profile> profiles{spec::Profile::Ue4};
  std::vector<std::vector<const spec::Term*>> terms;  // per profile
  size_t samples = size_t{1} << 16;                   // random inputs per term for the error (plus the extreme set)
  uint64_t seed = 1;
  DeviceSelector device;
  size_t timing_elements = size_t{1} << 18;  // per timed dispatch and per CPU batch
  int timing_runs = 5;
  bool cpu_timing = true;
  size_t model_samples = 2048;
};

struct BackendError {
  std::string backend;  // "glsl/shipped/optimized", "cpp", ...
  UlpSummary in_domain, extreme;
};

struct TermData {
  spec::Profile profile;
  const spec::Term* term = nullptr;
  std::string key;
  std::vector<BackendError> backends;  // every backend of the conformance run
  SpirvCost glsl_cost, hlsl_cost;      // the as-shipped kernels after spirv-opt
  KernelTime device_time;              // the as-shipped GLSL kernel, optimized
  std::vector<CpuTime> cpu;            // -O2, then -O3 -march=native (empty without cpu_timing)
  std::optional<ModelError> model;
  std::vector<Finding> findings;  // the C++ semantics' (the sweep), each naming the stable variant that fixes it
};

struct ReportData {
  std::string device;
  bool device_is_cpu = false;  // lavapipe: its "device" times are this machine's CPU's
  std::vector<TermData> terms;
};

// Throws what the conformance run and the compiler throw (VulkanUnavailable, CompileError, CppBackendError).
ReportData gather_report(const ReportOptions& options);

// The as-shipped backends a chart shows for each term (the code a user ships): GLSL and HLSL after spirv-opt,
// and the C++.
inline constexpr const char* kChartBackends[] = {"glsl/shipped/optimized", "hlsl/shipped/optimized", "cpp"};

}  // namespace brdf::verify
