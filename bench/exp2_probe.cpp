// bench/exp2_probe.cpp — how closely the device's exp2 and exp keep the Vulkan fp32 bound of 3 + 2|x| ULP:
// every float x with 2^-8 <= |x| < 8, in one compute dispatch per binade and op against the exact value
// (double, well inside a float ULP), printing per binade how many results lie beyond the bound and the
// worst excess, then per op the range of x beyond it (the smallest and largest such x), their count and
// the worst — what a known-deviation entry records (README, "Known device deviations"). On lavapipe this
// explains the rare pinned-interval failures of exp2-based terms (F_SchlickSG, EnvBRDFApproxNonmetal) at
// 2^20 samples: they are the driver's, not the verifier's.
//   bench_exp2_probe        (exit 0: every result within the bound; 1: some beyond)
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "verify/backends/kernel_source.h"
#include "verify/device/compute_harness.h"
#include "verify/device/device_deviation.h"
#include "verify/device/shader_compiler.h"
#include "verify/device/vulkan_context.h"

namespace {
std::string hex(float x) { return fmt::format("{} ({:#010x})", x, std::bit_cast<uint32_t>(x)); }
}  // namespace

int main() {
  using namespace brdf;
  verify::VulkanContext ctx;
  const verify::DeviceInfo& info = ctx.device_info();
  fmt::print("device: {} (driver {}, {}; version {})\n", info.name, info.driver_name, info.driver_info,
             verify::driver_version(info));
  size_t total_beyond = 0;
  struct Probe {
    const char* op;
    double (*exact)(double);
  };
  const Probe probes[] = {{"exp2", [](double x) { return std::exp2(x); }},
                          {"exp", [](double x) { return std::exp(x); }}};
  for (const Probe& p : probes) {
    ir::Function f;
    f.name = "Probe";
    f.params.push_back({"x", ir::Type{}});
    const std::string library = fmt::format("float Probe(float x) {{ return {}(x); }}\n", p.op);
    verify::ComputeKernel kernel(
        ctx, verify::compile_to_spirv(verify::glsl_kernel(library, f), verify::ShaderLanguage::Glsl, f.name), 1, 1);
    fmt::print("\n{}:\n{:>24} {:>10} {:>10} {:>14} {:>26}\n", p.op, "binade of x", "floats", "beyond", "worst excess",
               "at x");
    size_t op_beyond = 0;
    double op_worst = 0;
    float op_worst_x = 0, op_worst_result = 0;
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;  // the range of x beyond the bound
    for (float sign : {-1.0f, 1.0f})
      for (int e = -8; e < 3; ++e) {
        const float start = sign * std::ldexp(1.0f, e);
        std::vector<std::vector<float>> in(1);
        const uint32_t first = std::bit_cast<uint32_t>(start), count = 1u << 23;
        in[0].resize(count);
        for (uint32_t i = 0; i < count; ++i) in[0][i] = std::bit_cast<float>(first + i);
        const auto out = kernel.run(in, count);
        size_t beyond = 0;
        double worst = 0;
        float worst_x = 0;
        for (uint32_t i = 0; i < count; ++i) {
          const float x = in[0][i];
          const double exact = p.exact(static_cast<double>(x));
          // ulp as the Vulkan interval reads it: the spacing in the binade of the exact value.
          const double ulp = std::ldexp(1.0, std::max(std::ilogb(exact), -126) - 23);
          const double excess = std::fabs(static_cast<double>(out[0][i]) - exact) / ulp - (3.0 + 2.0 * std::fabs(x));
          if (excess > 0) ++beyond, lo = std::min(lo, x), hi = std::max(hi, x);
          if (excess > worst) worst = excess, worst_x = x;
          if (excess > op_worst) op_worst = excess, op_worst_x = x, op_worst_result = out[0][i];
        }
        op_beyond += beyond;
        const std::string binade =
            sign > 0 ? fmt::format("[{}, {})", start, 2 * start) : fmt::format("({}, {}]", 2 * start, start);
        fmt::print("{:>24} {:>10} {:>10} {:>14.4f} {:>26}\n", binade, count, beyond, worst,
                   worst > 0 ? hex(worst_x) : "-");
      }
    total_beyond += op_beyond;
    if (op_beyond == 0) {
      fmt::print("{}: every result within 3 + 2|x| ULP\n", p.op);
      continue;
    }
    fmt::print("{}: {} results beyond 3 + 2|x| ULP, for x in [{}, {}]\n", p.op, op_beyond, hex(lo), hex(hi));
    fmt::print("{}: worst {:.4f} ULP beyond: {:.4f} ULP against the bound {:.4f} at x = {}, result {}\n", p.op,
               op_worst, op_worst + 3.0 + 2.0 * std::fabs(op_worst_x), 3.0 + 2.0 * std::fabs(op_worst_x),
               hex(op_worst_x), hex(op_worst_result));
  }
  fmt::print("\n{} results beyond 3 + 2|x| ULP\n", total_beyond);
  return total_beyond == 0 ? 0 : 1;
}
