// bench/exp2_probe.cpp — how closely the device's exp2 keeps the Vulkan fp32 bound of 3 + 2|x| ULP:
// every float x with 2^-8 <= |x| < 8, in one compute dispatch per binade against the exact 2^x (double,
// well inside a float ULP), printing per binade how many results lie beyond the bound and the worst
// excess. On lavapipe this explains the rare pinned-interval failures of exp2-based terms
// (F_SchlickSG, EnvBRDFApproxNonmetal) at 2^20 samples: they are the driver's, not the verifier's.
//   bench_exp2_probe        (exit 0: every result within the bound; 1: some beyond)
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "verify/backends/kernel_source.h"
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"
#include "verify/device/vulkan_context.h"

int main() {
  using namespace brdf;
  verify::VulkanContext ctx;
  ir::Function f;
  f.name = "Exp2Probe";
  f.params.push_back({"x", ir::Type{}});
  const std::string library = "float Exp2Probe(float x) { return exp2(x); }\n";
  verify::ComputeKernel kernel(
      ctx, verify::compile_to_spirv(verify::glsl_kernel(library, f), verify::ShaderLanguage::Glsl, f.name), 1, 1);
  fmt::print("device: {}\n{:>22} {:>10} {:>10} {:>14} {:>16}\n", ctx.device_info().name, "binade of x", "floats",
             "beyond", "worst excess", "at x");
  size_t total_beyond = 0;
  for (float sign : {-1.0f, 1.0f})
    for (int e = -8; e < 3; ++e) {
      const float lo = sign * std::ldexp(1.0f, e);
      std::vector<std::vector<float>> in(1);
      const uint32_t first = std::bit_cast<uint32_t>(lo), count = 1u << 23;
      in[0].resize(count);
      for (uint32_t i = 0; i < count; ++i) in[0][i] = std::bit_cast<float>(first + i);
      const auto out = kernel.run(in, count);
      size_t beyond = 0;
      double worst = 0;
      float worst_x = 0;
      for (uint32_t i = 0; i < count; ++i) {
        const float x = in[0][i];
        const double exact = std::exp2(static_cast<double>(x));
        const double ulp = std::ldexp(1.0, std::max(std::ilogb(exact), -126) - 23);
        const double excess = std::fabs(static_cast<double>(out[0][i]) - exact) / ulp - (3.0 + 2.0 * std::fabs(x));
        if (excess > 0) ++beyond;
        if (excess > worst) worst = excess, worst_x = x;
      }
      total_beyond += beyond;
      fmt::print("{:>22} {:>10} {:>10} {:>14.4f} {:>16}\n", fmt::format("[{}, {})", lo, 2 * lo), count, beyond, worst,
                 worst > 0 ? fmt::format("{} ({:#010x})", worst_x, std::bit_cast<uint32_t>(worst_x)) : "-");
    }
  fmt::print("{} results beyond 3 + 2|x| ULP\n", total_beyond);
  return total_beyond == 0 ? 0 : 1;
}
