// tests/verify/device/compute_harness_test.cpp — GLSL and HLSL kernels on lavapipe through ComputeKernel:
// bit-exact against C++ floats, chunk boundaries, workgroup specialization, no validation messages.
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace brdf::verify;

namespace {

// The interface compute_harness.h documents, as a wrapper emits it: two inputs, one output.
// `precise` pins the expression (no contraction into fma), so C++ with -ffp-contract=off is exact.
constexpr const char* kExampleGlslKernel = R"(#version 450
layout(local_size_x_id = 0) in;
layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };
layout(set = 0, binding = 1, std430) readonly buffer In1 { float in1[]; };
layout(set = 0, binding = 2, std430) writeonly buffer Out0 { float out0[]; };
layout(push_constant, std430) uniform Params { uint count; uint offset; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  precise float r = in0[i] * in1[i] + 1.0;
  out0[i] = r;
}
)";

constexpr const char* kExampleHlslKernel = R"([[vk::binding(0, 0)]] StructuredBuffer<float> in0;
[[vk::binding(1, 0)]] StructuredBuffer<float> in1;
[[vk::binding(2, 0)]] RWStructuredBuffer<float> out0;
struct Params { uint count; uint offset; };
[[vk::push_constant]] ConstantBuffer<Params> params;
[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID) {
  uint i = id.x;
  if (i >= params.count) return;
  precise float r = in0[i] * in1[i] + 1.0;
  out0[i] = r;
}
)";

// Writes what the harness controls: the global element index (offset + i) and the workgroup id.
constexpr const char* kIndexGlsl = R"(#version 450
layout(local_size_x_id = 0) in;
layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Out0 { float out0[]; };
layout(set = 0, binding = 2, std430) writeonly buffer Out1 { float out1[]; };
layout(push_constant, std430) uniform Params { uint count; uint offset; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  out0[i] = in0[i] + float(params.offset + i);
  out1[i] = float(gl_WorkGroupID.x * 1000u + gl_WorkGroupSize.x);
}
)";

constexpr const char* kIndexHlsl = R"([[vk::binding(0, 0)]] StructuredBuffer<float> in0;
[[vk::binding(1, 0)]] RWStructuredBuffer<float> out0;
[[vk::binding(2, 0)]] RWStructuredBuffer<float> out1;
struct Params { uint count; uint offset; };
[[vk::push_constant]] ConstantBuffer<Params> params;
[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID, uint3 group : SV_GroupID) {
  uint i = id.x;
  if (i >= params.count) return;
  out0[i] = in0[i] + float(params.offset + i);
  out1[i] = float(group.x * 1000u);
}
)";

VulkanContext& context() {
  static VulkanContext shared(DeviceSelector::lavapipe(), true);
  return shared;
}

void check_no_validation_messages() {
  const std::vector<std::string> messages = context().validation_messages();
  CHECK_MESSAGE(messages.empty(), (messages.empty() ? std::string() : messages.front()));
}

std::vector<float> random_floats(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(-4.0f, 4.0f);
  std::vector<float> v(n);
  for (float& x : v) x = dist(rng);
  return v;
}

float multiply_add(float a, float b) {
  const float p = a * b;  // -ffp-contract=off: two roundings, like the pinned shader
  return p + 1.0f;
}

size_t bit_mismatches(const std::vector<float>& got, const std::vector<float>& a, const std::vector<float>& b) {
  size_t bad = 0;
  for (size_t i = 0; i < got.size(); ++i)
    if (std::bit_cast<uint32_t>(got[i]) != std::bit_cast<uint32_t>(multiply_add(a[i], b[i]))) ++bad;
  return bad;
}

}  // namespace

TEST_CASE("verify: GLSL and HLSL multiply-add kernels are bit-exact with C++ floats over 1e5 elements") {
  context().clear_validation_messages();
  const size_t n = 100000;
  const std::vector<std::vector<float>> in = {random_floats(n, 1), random_floats(n, 2)};
  for (auto [source, lang] :
       {std::pair{kExampleGlslKernel, ShaderLanguage::Glsl}, std::pair{kExampleHlslKernel, ShaderLanguage::Hlsl}}) {
    CAPTURE(to_string(lang));
    for (bool optimized : {false, true}) {
      CAPTURE(optimized);
      std::vector<uint32_t> spirv = compile_to_spirv(source, lang, "multiply_add");
      if (optimized) spirv = optimize_spirv(spirv);
      ComputeKernel kernel(context(), spirv, 2, 1);
      const auto out = kernel.run(in, n);
      REQUIRE(out.size() == 1);
      REQUIRE(out[0].size() == n);
      CHECK(bit_mismatches(out[0], in[0], in[1]) == 0);
      CHECK(out[0][12345] == multiply_add(in[0][12345], in[1][12345]));
      CHECK(kernel.last_timing().chunks == 1);
      CHECK(kernel.last_timing().device_timing);
      CHECK(kernel.last_timing().device_ms > 0.0);
      CHECK(kernel.last_timing().dispatch_ms >= kernel.last_timing().first_dispatch_ms);
    }
  }
  check_no_validation_messages();
}

TEST_CASE("verify: without precise each result is the two-rounding or the fused value") {
  const size_t n = 100000;
  const std::vector<std::vector<float>> in = {random_floats(n, 3), random_floats(n, 4)};
  std::string source = kExampleGlslKernel;
  source.replace(source.find("precise "), 8, "");
  ComputeKernel kernel(context(), compile_to_spirv(source, ShaderLanguage::Glsl, "unpinned"), 2, 1);
  const auto out = kernel.run(in, n);
  size_t fused = 0, other = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t got = std::bit_cast<uint32_t>(out[0][i]);
    const float separate = multiply_add(in[0][i], in[1][i]);
    const float fma = std::fma(in[0][i], in[1][i], 1.0f);
    if (got == std::bit_cast<uint32_t>(separate)) continue;
    if (got == std::bit_cast<uint32_t>(fma))
      ++fused;
    else
      ++other;
  }
  CHECK(other == 0);
  MESSAGE("unpinned multiply-add on " << context().device_info().name << ": " << fused << " of " << n
                                      << " results differ from two roundings and equal fma");
  check_no_validation_messages();
}

TEST_CASE("verify: chunked runs are correct at chunk boundaries and the workgroup size is specialized") {
  context().clear_validation_messages();
  const size_t n = 4567;  // 5 chunks of 1000 (the last 567), not a multiple of any workgroup size
  const std::vector<std::vector<float>> in = {random_floats(n, 5)};
  for (auto [source, lang] :
       {std::pair{kIndexGlsl, ShaderLanguage::Glsl}, std::pair{kIndexHlsl, ShaderLanguage::Hlsl}}) {
    CAPTURE(to_string(lang));
    const uint32_t workgroup = 32;  // differs from the HLSL [numthreads(64, 1, 1)]
    ComputeKernel kernel(context(), compile_to_spirv(source, lang, "index"), 1, 2, KernelOptions{workgroup, 1000});
    CHECK(kernel.chunk_elements() == 1000);
    for (int repeat = 0; repeat < 2; ++repeat) {  // the second run reuses the buffers
      const auto out = kernel.run(in, n);
      CHECK(kernel.last_timing().chunks == 5);
      size_t bad_index = 0, bad_group = 0;
      for (size_t j = 0; j < n; ++j) {
        if (out[0][j] != in[0][j] + static_cast<float>(j)) ++bad_index;
        const size_t local = j % 1000;  // element index within its chunk
        const float group =
            static_cast<float>(local / workgroup * 1000 + (lang == ShaderLanguage::Glsl ? workgroup : 0));
        if (out[1][j] != group) ++bad_group;
      }
      CHECK(bad_index == 0);
      CHECK(bad_group == 0);
      for (size_t j : {size_t{999}, size_t{1000}, size_t{1001}, size_t{3999}, size_t{4000}, size_t{4566}})
        CHECK(out[0][j] == in[0][j] + static_cast<float>(j));
    }
    const auto small = kernel.run(in, 10);  // fewer elements than the buffers hold
    CHECK(small[0].size() == 10);
    CHECK(small[0][9] == in[0][9] + 9.0f);
    CHECK(kernel.last_timing().chunks == 1);
  }
  check_no_validation_messages();
}

TEST_CASE("verify: inputs in device memory serve several kernels, chunk by chunk") {
  context().clear_validation_messages();
  const size_t n = 4567;  // 5 chunks of 1000
  const std::vector<std::vector<float>> in = {random_floats(n, 6)};
  ComputeKernel glsl(context(), compile_to_spirv(kIndexGlsl, ShaderLanguage::Glsl, "index"), 1, 2,
                     KernelOptions{32, 1000});
  ComputeKernel hlsl(context(), compile_to_spirv(kIndexHlsl, ShaderLanguage::Hlsl, "index"), 1, 2,
                     KernelOptions{32, 1000});
  const KernelInputs shared(context(), in, n, glsl.chunk_elements());
  CHECK(shared.size() == n);
  CHECK(shared.streams() == 1);
  for (ComputeKernel* kernel : {&glsl, &hlsl, &glsl}) {  // glsl twice: the inputs are unchanged by a run
    const auto out = kernel->run(shared);
    CHECK(kernel->last_timing().chunks == 5);
    size_t bad = 0;
    for (size_t j = 0; j < n; ++j)
      if (out[0][j] != in[0][j] + static_cast<float>(j)) ++bad;
    CHECK(bad == 0);
  }
  ComputeKernel other(context(), compile_to_spirv(kIndexGlsl, ShaderLanguage::Glsl, "index"), 1, 2,
                      KernelOptions{32, 999});
  CHECK_THROWS_WITH_AS(other.run(shared), "kernel inputs in chunks of 1000 elements, the kernel's are 999",
                       std::invalid_argument);
  const KernelInputs two(context(), {in[0], in[0]}, n, 1000);
  CHECK_THROWS_WITH_AS(glsl.run(two), "kernel takes 1 input streams, got 2", std::invalid_argument);
  CHECK_THROWS_WITH_AS(KernelInputs(context(), in, n + 1, 1000),
                       "input stream 0 holds 4567 floats, fewer than n = 4568", std::invalid_argument);
  check_no_validation_messages();
}

TEST_CASE("verify: a primed kernel compiles without the caller waiting and then runs as before") {
  context().clear_validation_messages();
  const size_t n = 3000;
  const std::vector<std::vector<float>> in = {random_floats(n, 7), random_floats(n, 8)};
  const auto spirv = compile_to_spirv(kExampleGlslKernel, ShaderLanguage::Glsl, "multiply_add");
  {
    ComputeKernel kernel(context(), spirv, 2, 1);
    CHECK(kernel.wait_primed() == 0.0);  // nothing in flight
    kernel.prime();
    kernel.prime();  // in flight already: nothing more
    kernel.wait_primed();
    CHECK(kernel.wait_primed() == 0.0);
    CHECK(bit_mismatches(kernel.run(in, n)[0], in[0], in[1]) == 0);
  }
  {
    ComputeKernel kernel(context(), spirv, 2, 1);
    kernel.prime();  // run() waits for it, then grows the buffers the prime used
    CHECK(bit_mismatches(kernel.run(in, n)[0], in[0], in[1]) == 0);
    CHECK(kernel.wait_primed() == 0.0);
  }
  {
    ComputeKernel kernel(context(), spirv, 2, 1);
    kernel.prime();  // destroyed in flight: the destructor waits
  }
  check_no_validation_messages();
}

TEST_CASE("verify: a large run frees its output buffers, a small one keeps them, and either runs again") {
  context().clear_validation_messages();
  const auto spirv = compile_to_spirv(kExampleGlslKernel, ShaderLanguage::Glsl, "multiply_add");
  ComputeKernel kernel(context(), spirv, 2, 1);
  const size_t large = 100000, small = 4096;
  const std::vector<std::vector<float>> in = {random_floats(large, 9), random_floats(large, 10)};
  const std::vector<std::vector<float>> few = {random_floats(small, 11), random_floats(small, 12)};
  CHECK(bit_mismatches(kernel.run(in, large)[0], in[0], in[1]) == 0);
  CHECK(kernel.output_capacity() == 0);  // back to the allocator for the next kernel
  CHECK(bit_mismatches(kernel.run(few, small)[0], few[0], few[1]) == 0);
  CHECK(kernel.output_capacity() == small);  // kept: a reproducer runs the kernel again and again
  CHECK(bit_mismatches(kernel.run(in, large)[0], in[0], in[1]) == 0);
  kernel.prime();
  CHECK(bit_mismatches(kernel.run(few, small)[0], few[0], few[1]) == 0);
  check_no_validation_messages();
}

TEST_CASE("verify: the chunk size respects the device limits") {
  const auto spirv = compile_to_spirv(kExampleGlslKernel, ShaderLanguage::Glsl, "multiply_add");
  ComputeKernel kernel(context(), spirv, 2, 1, KernelOptions{256, 0});
  const VkPhysicalDeviceLimits& limits = context().limits();
  const size_t by_buffer = std::min<size_t>(limits.maxStorageBufferRange, size_t{128} << 20) / 4;
  const size_t by_groups = size_t{limits.maxComputeWorkGroupCount[0]} * 256;
  CHECK(kernel.chunk_elements() == std::min(by_buffer, by_groups));
  CHECK(kernel.chunk_elements() <= (size_t{128} << 20) / 4);
  CHECK(kernel.workgroup_size() == 256);
}

TEST_CASE("verify: bad arguments are rejected with context") {
  const auto spirv = compile_to_spirv(kExampleGlslKernel, ShaderLanguage::Glsl, "multiply_add");
  ComputeKernel kernel(context(), spirv, 2, 1);
  CHECK_THROWS_AS(kernel.run({std::vector<float>(10)}, 10), std::invalid_argument);
  CHECK_THROWS_AS(kernel.run({std::vector<float>(10), std::vector<float>(5)}, 10), std::invalid_argument);
  const auto empty = kernel.run({{}, {}}, 0);
  REQUIRE(empty.size() == 1);
  CHECK(empty[0].empty());
  CHECK_THROWS_AS(ComputeKernel(context(), spirv, 2, 0), std::invalid_argument);
  CHECK_THROWS_AS(ComputeKernel(context(), spirv, 2, 1, KernelOptions{100000, 0}), std::invalid_argument);
  check_no_validation_messages();
}

TEST_CASE("verify: choose_workgroup_size returns a measured candidate") {
  const auto spirv = compile_to_spirv(kExampleHlslKernel, ShaderLanguage::Hlsl, "multiply_add");
  const uint32_t chosen = ComputeKernel::choose_workgroup_size(context(), spirv, 2, 1, 1 << 14);
  CHECK((chosen == 32 || chosen == 64 || chosen == 128 || chosen == 256));
  const uint32_t only[] = {48, 1u << 20};  // the second exceeds maxComputeWorkGroupSize and is skipped
  CHECK(ComputeKernel::choose_workgroup_size(context(), spirv, 2, 1, 1 << 12, only) == 48);
  const uint32_t none[] = {1u << 20};
  CHECK_THROWS_AS(ComputeKernel::choose_workgroup_size(context(), spirv, 2, 1, 1 << 12, none), std::invalid_argument);
  check_no_validation_messages();
}
