// tests/verify/device/kernel_timing_test.cpp — verify/device/kernel_timing.h on lavapipe: timestamp timing,
// the statistics' order, and a kernel with 64 more exp2 per element measured slower than one without.
#include "verify/device/kernel_timing.h"

#include <doctest/doctest.h>

#include <string>

#include "verify/device/shader_compiler.h"
#include "verify/device/vulkan_context.h"

using namespace brdf::verify;

namespace {
std::string kernel(const std::string& body) {
  return "#version 450\nlayout(local_size_x_id = 0) in;\n"
         "layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };\n"
         "layout(set = 0, binding = 1, std430) writeonly buffer Out0 { float out0[]; };\n"
         "layout(push_constant, std430) uniform Params { uint count; uint offset; } params;\n"
         "void main() {\n  uint i = gl_GlobalInvocationID.x;\n  if (i >= params.count) return;\n"
         "  float x = in0[i];\n" +
         body + "  out0[i] = x;\n}\n";
}
}  // namespace

// Timing: the least disturbed of the 5 runs is compared (lavapipe's threads share the machine with the other
// tests ctest runs beside this one), and only in the release preset (a sanitizer build's parallel tests made the
// median of a copy kernel 411 ns per element once).
TEST_CASE("kernel_timing_test: timestamps on lavapipe, 64 exp2 per element cost more than none [release only]") {
  VulkanContext context(DeviceSelector::lavapipe(), true);
  const size_t n = size_t{1} << 18;
  std::vector<std::vector<float>> in(1, std::vector<float>(n));
  for (size_t i = 0; i < n; ++i) in[0][i] = static_cast<float>(i % 1000) / 1000.0f;
  ComputeKernel light(context, compile_to_spirv(kernel(""), ShaderLanguage::Glsl, "light"), 1, 1);
  ComputeKernel heavy(context,
                      compile_to_spirv(kernel("  for (int k = 0; k < 64; ++k) x = exp2(x * 0.5 - 0.25);\n"),
                                       ShaderLanguage::Glsl, "heavy"),
                      1, 1);
  const KernelInputs inputs(context, in, n, light.chunk_elements());
  const KernelTime a = time_kernel(light, inputs), b = time_kernel(heavy, inputs);
  CHECK(a.device_timing);  // lavapipe has timestamp queries on the compute queue
  CHECK(a.runs == 5);
  CHECK(a.elements == n);
  CHECK(a.min_ns <= a.median_ns);
  CHECK(a.median_ns <= a.max_ns);
  CHECK(a.median_ns > 0);
  CHECK(b.min_ns > 2 * a.min_ns);
  CHECK_THROWS_AS(time_kernel(light, inputs, 0), std::invalid_argument);
}
