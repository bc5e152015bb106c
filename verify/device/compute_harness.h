// verify/device/compute_harness.h — runs a float-stream compute kernel (N inputs -> M outputs per element) on a
// VulkanContext in chunks, with wall and timestamp-query timing, and picks a workgroup size.
#pragma once

#include "verify/device/vulkan_context.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace brdf::verify {

// The kernel interface a wrapper must emit (for `inputs` = I and `outputs` = O):
//
//   set 0, binding i, 0 <= i < I:   readonly  storage buffer, std430, one runtime array of float
//   set 0, binding I + j, 0 <= j < O: writeonly storage buffer, std430, one runtime array of float
//   push constant block, std430:    { uint count; uint offset; }   (8 bytes)
//   workgroup size:                 x = specialization constant id 0, y = z = 1; entry point "main"
//
// One invocation per element: i = global invocation id x; return if i >= count; read in_k[i], write
// out_k[i]. Buffers hold this chunk only; offset + i is the element's index in the whole run.
//
// GLSL (450):
//   layout(local_size_x_id = 0) in;
//   layout(set = 0, binding = 0, std430) readonly buffer In0 { float in0[]; };
//   layout(set = 0, binding = 1, std430) writeonly buffer Out0 { float out0[]; };
//   layout(push_constant, std430) uniform Params { uint count; uint offset; } params;
//   void main() { uint i = gl_GlobalInvocationID.x; if (i >= params.count) return; out0[i] = f(in0[i]); }
//
// HLSL (glslang front end):
//   [[vk::binding(0, 0)]] StructuredBuffer<float> in0;
//   [[vk::binding(1, 0)]] RWStructuredBuffer<float> out0;
//   struct Params { uint count; uint offset; };
//   [[vk::push_constant]] ConstantBuffer<Params> params;
//   [numthreads(64, 1, 1)]
//   void main(uint3 id : SV_DispatchThreadID) { uint i = id.x; if (i >= params.count) return; ... }
//
// glslang's HLSL front end cannot take a specialization constant in [numthreads] (glslang 12 crashes on
// `[[vk::constant_id(0)]] const uint N = 64; [numthreads(N, 1, 1)]`): write a literal. The
// kernel rewrites such a module with make_workgroup_size_x_specializable() (shader_compiler.h), so the
// chosen workgroup size applies to HLSL too. Do not use specialization constant id 0 for anything else.
// HLSL has no write-only buffer: outputs are RWStructuredBuffer. Where results must match C++ bit for bit,
// pin expressions with `precise` (both languages): unpinned a*b+c may legally be fused into an fma.
// Buffers are host-visible, host-coherent memory mapped once (on a discrete GPU that is system memory,
// so device_ms includes bus traffic); the inputs are copied in once per KernelInputs (one chunk a buffer)
// and the outputs out per chunk.
// The example kernels in tests/verify/device/compute_harness_test.cpp (kExampleGlslKernel, kExampleHlslKernel)
// are compiled and run there.

struct KernelOptions {
  uint32_t workgroup_size = 64;   // local size x, passed as specialization constant 0
  size_t max_chunk_elements = 0;  // 0: only the device limits below bound a chunk
};

// Timing of the last run(). Wall times are host steady_clock around vkQueueSubmit..fence wait (they
// include submission and fence latency, not the host copies in and out of the mapped buffers).
struct RunTiming {
  double first_dispatch_ms = 0;  // wall time of this run's first chunk; on a kernel's first run it includes
                                 // the driver's shader compile (lavapipe compiles LLVM at first dispatch)
  double dispatch_ms = 0;        // wall time summed over all chunks, the first included
  double device_ms = 0;          // timestamp-query time summed over chunks (0 when unsupported)
  bool device_timing = false;    // whether device_ms was measured
  size_t chunks = 0;
};

// A buffer of host-visible, host-coherent memory, mapped for its lifetime.
struct HostBuffer {
  DeviceHandle<VkDeviceMemory> memory;  // declared first: destroyed after the buffer bound to it
  DeviceHandle<VkBuffer> buffer;
  void* mapped = nullptr;
};
// A storage buffer of |bytes| (cached memory preferred when |cached|: the host reads it back).
HostBuffer make_host_buffer(VulkanContext& context, size_t bytes, bool cached);

// Input streams copied once into device-visible memory, in segments of |chunk_elements| (a kernel's
// chunk_elements()), so that any number of kernels with those chunks read them without another copy:
// every variant of a term reads the same inputs. Throws std::invalid_argument on a stream shorter than
// n or chunk_elements == 0, VulkanError on device failure.
class KernelInputs {
 public:
  KernelInputs(VulkanContext& context, const std::vector<std::vector<float>>& inputs, size_t n, size_t chunk_elements);
  size_t size() const { return n_; }
  uint32_t streams() const { return streams_; }
  size_t chunk_elements() const { return chunk_; }

 private:
  friend class ComputeKernel;
  size_t n_ = 0, chunk_ = 0;
  uint32_t streams_ = 0;
  std::vector<std::vector<HostBuffer>> segments_;  // [chunk][stream]
};

class ComputeKernel {
 public:
  // Throws CompileError (module rewrite), VulkanError (pipeline creation) or std::invalid_argument
  // (no outputs, or a workgroup size over the device's limits).
  ComputeKernel(VulkanContext& context, std::vector<uint32_t> spirv, uint32_t inputs, uint32_t outputs,
                KernelOptions options = {});
  ~ComputeKernel();
  ComputeKernel(const ComputeKernel&) = delete;
  ComputeKernel& operator=(const ComputeKernel&) = delete;

  // Evaluates n elements; inputs.size() must equal the input count and each stream hold >= n floats.
  // Returns `outputs` streams of n floats. Splits into chunks of chunk_elements(); the output buffers
  // are allocated for min(n, chunk_elements()) elements and reused by later chunks, and by later runs
  // when they hold at most 4096 elements (larger ones are freed at the end of the run). The inputs are
  // copied in for this run alone (KernelInputs).
  // Throws std::invalid_argument on mismatched inputs or n >= 2^32, VulkanError on device failure.
  std::vector<std::vector<float>> run(const std::vector<std::vector<float>>& inputs, size_t n);
  // The same over inputs already in device memory; they must have this kernel's input count and chunks.
  std::vector<std::vector<float>> run(const KernelInputs& inputs);

  // Dispatches one element of zeros and returns without waiting for it, so that the driver's compile at
  // the first dispatch (lavapipe: LLVM, on its queue thread) overlaps the caller's own work. Its result is
  // dropped. run() and wait_primed() wait for it first; while it is in flight, prime() does nothing.
  void prime();
  // Waits for a prime() dispatch; returns the milliseconds waited (0 when none was in flight).
  double wait_primed();

  const RunTiming& last_timing() const { return timing_; }
  // Elements per chunk: min(option, min(maxStorageBufferRange, 128 MiB) / 4,
  // maxComputeWorkGroupCount[0] * workgroup size).
  size_t chunk_elements() const { return chunk_elements_; }
  uint32_t workgroup_size() const { return options_.workgroup_size; }
  // Elements the output buffers hold now (0: none allocated; see run()).
  size_t output_capacity() const { return capacity_; }

  // Builds the kernel with each candidate workgroup size (empty: {32, 64, 128, 256}) that the device
  // allows (maxComputeWorkGroupSize[0], maxComputeWorkGroupInvocations), runs it once on n
  // elements to trigger the driver's compile, then three more times, and returns the candidate with the
  // smallest best-of-three time (device timestamps when supported, wall time otherwise); ties keep the
  // earlier candidate. Inputs are a deterministic pseudo-random fill in [0, 1): choose n large enough
  // that a dispatch is not dominated by launch overhead (the default, 2^16, is on lavapipe).
  static uint32_t choose_workgroup_size(VulkanContext& context, const std::vector<uint32_t>& spirv, uint32_t inputs,
                                        uint32_t outputs, size_t n = size_t{1} << 16,
                                        std::span<const uint32_t> candidates = {});

 private:
  // Throws std::invalid_argument unless |streams| is the input count and n fits the 32-bit index.
  void check_shape(size_t streams, size_t n) const;
  void ensure_capacity(size_t elements);
  void release_outputs();
  // The constructor's steps, in order.
  void create_pipeline(std::vector<uint32_t> spirv);
  void create_descriptor_set();
  void create_commands();
  static constexpr size_t kKeptOutputElements = 4096;  // run() releases larger output buffers after use
  void bind_inputs(const std::vector<HostBuffer>& segment);
  void submit(uint32_t count, uint32_t offset);
  double submit_and_wait(uint32_t count, uint32_t offset, double* device_ms);

  VulkanContext& context_;
  uint32_t inputs_;
  uint32_t outputs_;
  KernelOptions options_;
  size_t chunk_elements_ = 0;
  size_t capacity_ = 0;
  RunTiming timing_;
  bool primed_ = false;  // a prime() dispatch is in flight
  std::vector<HostBuffer> outputs_buffers_;
  std::unique_ptr<KernelInputs> prime_inputs_;  // the one element of a prime() in flight
  DeviceHandle<VkShaderModule> module_;
  DeviceHandle<VkDescriptorSetLayout> set_layout_;
  DeviceHandle<VkPipelineLayout> pipeline_layout_;
  DeviceHandle<VkPipeline> pipeline_;
  DeviceHandle<VkDescriptorPool> descriptor_pool_;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;
  DeviceHandle<VkCommandPool> command_pool_;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;
  DeviceHandle<VkFence> fence_;
  DeviceHandle<VkQueryPool> query_pool_;
};

}  // namespace brdf::verify
