// verify/device/compute_harness.cpp — ComputeKernel: pipeline with specialized workgroup size, chunked dispatch
// over persistently mapped host-visible buffers, wall and timestamp timing, workgroup-size selection.
#include "verify/device/compute_harness.h"

#include "verify/device/shader_compiler.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace brdf::verify {
namespace {

constexpr size_t kMaxBufferBytes = size_t{128} << 20;  // lavapipe's per-storage-buffer ceiling
constexpr uint64_t kFenceTimeoutNs = 300'000'000'000ull;

bool workgroup_size_allowed(const VkPhysicalDeviceLimits& limits, uint32_t size) {
  return size > 0 && size <= limits.maxComputeWorkGroupSize[0] && size <= limits.maxComputeWorkGroupInvocations;
}

template <typename Handle>
DeviceHandle<Handle> own(VkDevice device, Handle handle, typename DeviceHandle<Handle>::Destroy destroy) {
  return DeviceHandle<Handle>(device, handle, destroy);
}

}  // namespace

ComputeKernel::ComputeKernel(VulkanContext& context, std::vector<uint32_t> spirv, uint32_t inputs, uint32_t outputs,
                             KernelOptions options)
    : context_(context), inputs_(inputs), outputs_(outputs), options_(options) {
  const VkPhysicalDeviceLimits& limits = context_.limits();
  if (outputs_ == 0) throw std::invalid_argument("compute kernel needs at least one output stream");
  if (!workgroup_size_allowed(limits, options_.workgroup_size))
    throw std::invalid_argument(
        fmt::format("workgroup size {} is outside this device's limits (max {}, {} invocations)",
                    options_.workgroup_size, limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations));
  const size_t buffer_bytes = std::min<size_t>(limits.maxStorageBufferRange, kMaxBufferBytes);
  chunk_elements_ =
      std::min(buffer_bytes / sizeof(float), size_t{limits.maxComputeWorkGroupCount[0]} * options_.workgroup_size);
  if (options_.max_chunk_elements != 0) chunk_elements_ = std::min(chunk_elements_, options_.max_chunk_elements);

  create_pipeline(std::move(spirv));
  create_descriptor_set();
  create_commands();
}

// The shader module (workgroup size x made specialization constant 0), the set layout of one storage
// buffer per stream, the push constants (count, offset) and the compute pipeline.
void ComputeKernel::create_pipeline(std::vector<uint32_t> spirv) {
  const VkDevice device = context_.device();
  spirv = make_workgroup_size_x_specializable(spirv, 0);
  auto module_info = vk_struct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  module_info.codeSize = spirv.size() * sizeof(uint32_t);
  module_info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  check_vk(vkCreateShaderModule(device, &module_info, nullptr, &module), "vkCreateShaderModule");
  module_ = own(device, module, vkDestroyShaderModule);

  const uint32_t bindings = inputs_ + outputs_;
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings(bindings);
  for (uint32_t i = 0; i < bindings; ++i)
    layout_bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  auto set_info = vk_struct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  set_info.bindingCount = bindings;
  set_info.pBindings = layout_bindings.data();
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  check_vk(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  set_layout_ = own(device, set_layout, vkDestroyDescriptorSetLayout);

  const VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 2 * sizeof(uint32_t)};
  auto layout_info = vk_struct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push_range;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  check_vk(vkCreatePipelineLayout(device, &layout_info, nullptr, &pipeline_layout), "vkCreatePipelineLayout");
  pipeline_layout_ = own(device, pipeline_layout, vkDestroyPipelineLayout);

  const VkSpecializationMapEntry entry{0, 0, sizeof(uint32_t)};
  const VkSpecializationInfo spec{1, &entry, sizeof(uint32_t), &options_.workgroup_size};
  auto pipeline_info = vk_struct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
  pipeline_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                         nullptr,
                         0,
                         VK_SHADER_STAGE_COMPUTE_BIT,
                         module,
                         "main",
                         &spec};
  pipeline_info.layout = pipeline_layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  check_vk(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline),
           "vkCreateComputePipelines");
  pipeline_ = own(device, pipeline, vkDestroyPipeline);
}

// One descriptor set for the kernel's buffers, from a pool of its own.
void ComputeKernel::create_descriptor_set() {
  const VkDevice device = context_.device();
  const uint32_t bindings = inputs_ + outputs_;
  VkDescriptorSetLayout set_layout = set_layout_.get();
  const VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindings};
  auto pool_info = vk_struct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  check_vk(vkCreateDescriptorPool(device, &pool_info, nullptr, &descriptor_pool), "vkCreateDescriptorPool");
  descriptor_pool_ = own(device, descriptor_pool, vkDestroyDescriptorPool);
  VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, descriptor_pool, 1,
                                        &set_layout};
  check_vk(vkAllocateDescriptorSets(device, &set_alloc, &descriptor_set_), "vkAllocateDescriptorSets");
}

// The command buffer, the fence a submission waits on, and the timestamp queries where the queue has them.
void ComputeKernel::create_commands() {
  const VkDevice device = context_.device();
  auto command_pool_info = vk_struct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  command_pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  command_pool_info.queueFamilyIndex = context_.queue_family();
  VkCommandPool command_pool = VK_NULL_HANDLE;
  check_vk(vkCreateCommandPool(device, &command_pool_info, nullptr, &command_pool), "vkCreateCommandPool");
  command_pool_ = own(device, command_pool, vkDestroyCommandPool);
  VkCommandBufferAllocateInfo command_alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, command_pool,
                                            VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  check_vk(vkAllocateCommandBuffers(device, &command_alloc, &command_buffer_), "vkAllocateCommandBuffers");

  auto fence_info = vk_struct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  VkFence fence = VK_NULL_HANDLE;
  check_vk(vkCreateFence(device, &fence_info, nullptr, &fence), "vkCreateFence");
  fence_ = own(device, fence, vkDestroyFence);

  if (context_.timestamps_supported()) {
    auto query_info = vk_struct<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
    query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    query_info.queryCount = 2;
    VkQueryPool query_pool = VK_NULL_HANDLE;
    check_vk(vkCreateQueryPool(device, &query_info, nullptr, &query_pool), "vkCreateQueryPool");
    query_pool_ = own(device, query_pool, vkDestroyQueryPool);
  }
}

ComputeKernel::~ComputeKernel() {
  // run() waits for every submission; this only matters when a wait failed and left work in flight.
  vkQueueWaitIdle(context_.queue());
}

HostBuffer make_host_buffer(VulkanContext& context, size_t bytes, bool cached) {
  const VkDevice device = context.device();
  HostBuffer out;
  auto buffer_info = vk_struct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  buffer_info.size = bytes;
  buffer_info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  check_vk(vkCreateBuffer(device, &buffer_info, nullptr, &buffer), "vkCreateBuffer");
  out.buffer = own(device, buffer, vkDestroyBuffer);
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  auto alloc = vk_struct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = context.find_memory_type(
      requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
      cached ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check_vk(vkAllocateMemory(device, &alloc, nullptr, &memory),
           fmt::format("vkAllocateMemory({} bytes)", requirements.size));
  out.memory = own(device, memory, vkFreeMemory);
  check_vk(vkBindBufferMemory(device, buffer, memory, 0), "vkBindBufferMemory");
  check_vk(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &out.mapped), "vkMapMemory");
  return out;
}

KernelInputs::KernelInputs(VulkanContext& context, const std::vector<std::vector<float>>& inputs, size_t n,
                           size_t chunk_elements)
    : n_(n), chunk_(chunk_elements), streams_(static_cast<uint32_t>(inputs.size())) {
  if (chunk_elements == 0) throw std::invalid_argument("kernel inputs: chunk_elements must be positive");
  for (size_t k = 0; k < inputs.size(); ++k)
    if (inputs[k].size() < n)
      throw std::invalid_argument(
          fmt::format("input stream {} holds {} floats, fewer than n = {}", k, inputs[k].size(), n));
  for (size_t offset = 0; offset < n; offset += chunk_) {
    const size_t count = std::min(chunk_, n - offset);
    std::vector<HostBuffer>& segment = segments_.emplace_back();
    for (const std::vector<float>& stream : inputs) {
      segment.push_back(make_host_buffer(context, count * sizeof(float), false));
      std::memcpy(segment.back().mapped, stream.data() + offset, count * sizeof(float));
    }
  }
}

void ComputeKernel::ensure_capacity(size_t elements) {
  if (elements <= capacity_) return;
  outputs_buffers_.clear();
  std::vector<VkDescriptorBufferInfo> infos(outputs_);
  std::vector<VkWriteDescriptorSet> writes(outputs_);
  for (uint32_t k = 0; k < outputs_; ++k) {
    outputs_buffers_.push_back(make_host_buffer(context_, elements * sizeof(float), true));
    infos[k] = {outputs_buffers_[k].buffer.get(), 0, VK_WHOLE_SIZE};
    writes[k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, descriptor_set_, inputs_ + k, 0, 1,
                 VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,      nullptr, &infos[k],       nullptr};
  }
  vkUpdateDescriptorSets(context_.device(), outputs_, writes.data(), 0, nullptr);
  capacity_ = elements;
}

void ComputeKernel::release_outputs() {
  outputs_buffers_.clear();  // (the descriptor set is rewritten by ensure_capacity before its next use)
  capacity_ = 0;
}

void ComputeKernel::bind_inputs(const std::vector<HostBuffer>& segment) {
  std::vector<VkDescriptorBufferInfo> infos(inputs_);
  std::vector<VkWriteDescriptorSet> writes(inputs_);
  for (uint32_t k = 0; k < inputs_; ++k) {
    infos[k] = {segment[k].buffer.get(), 0, VK_WHOLE_SIZE};
    writes[k] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, descriptor_set_, k,      0, 1,
                 VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,      nullptr, &infos[k],       nullptr};
  }
  vkUpdateDescriptorSets(context_.device(), inputs_, writes.data(), 0, nullptr);
}

void ComputeKernel::submit(uint32_t count, uint32_t offset) {
  const VkDevice device = context_.device();
  check_vk(vkResetCommandBuffer(command_buffer_, 0), "vkResetCommandBuffer");
  auto begin = vk_struct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check_vk(vkBeginCommandBuffer(command_buffer_, &begin), "vkBeginCommandBuffer");
  const VkQueryPool queries = query_pool_.get();
  if (queries != VK_NULL_HANDLE) {
    vkCmdResetQueryPool(command_buffer_, queries, 0, 2);
    vkCmdWriteTimestamp(command_buffer_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
  }
  vkCmdBindPipeline(command_buffer_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  vkCmdBindDescriptorSets(command_buffer_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout_.get(), 0, 1,
                          &descriptor_set_, 0, nullptr);
  const uint32_t push[2] = {count, offset};
  vkCmdPushConstants(command_buffer_, pipeline_layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), push);
  vkCmdDispatch(command_buffer_, (count + options_.workgroup_size - 1) / options_.workgroup_size, 1, 1);
  if (queries != VK_NULL_HANDLE) vkCmdWriteTimestamp(command_buffer_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_ACCESS_HOST_READ_BIT};
  vkCmdPipelineBarrier(command_buffer_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &to_host, 0, nullptr, 0, nullptr);
  check_vk(vkEndCommandBuffer(command_buffer_), "vkEndCommandBuffer");

  VkFence fence = fence_.get();
  check_vk(vkResetFences(device, 1, &fence), "vkResetFences");
  auto submit = vk_struct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &command_buffer_;
  check_vk(vkQueueSubmit(context_.queue(), 1, &submit, fence), "vkQueueSubmit");
}

double ComputeKernel::submit_and_wait(uint32_t count, uint32_t offset, double* device_ms) {
  const VkDevice device = context_.device();
  wait_primed();
  const auto start = std::chrono::steady_clock::now();
  submit(count, offset);
  VkFence fence = fence_.get();
  const VkQueryPool queries = query_pool_.get();
  check_vk(vkWaitForFences(device, 1, &fence, VK_TRUE, kFenceTimeoutNs), "vkWaitForFences");
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (queries != VK_NULL_HANDLE) {
    uint64_t stamps[2] = {0, 0};
    check_vk(vkGetQueryPoolResults(device, queries, 0, 2, sizeof(stamps), stamps, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
             "vkGetQueryPoolResults");
    const uint32_t bits = context_.timestamp_valid_bits();
    const uint64_t mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
    *device_ms = static_cast<double>((stamps[1] - stamps[0]) & mask) * context_.timestamp_period() / 1e6;
  }
  return wall_ms;
}

void ComputeKernel::prime() {
  if (primed_) return;
  prime_inputs_ = std::make_unique<KernelInputs>(
      context_, std::vector<std::vector<float>>(inputs_, std::vector<float>(1, 0.0f)), 1, chunk_elements_);
  ensure_capacity(1);
  if (inputs_ > 0) bind_inputs(prime_inputs_->segments_[0]);
  submit(1, 0);
  primed_ = true;
}

double ComputeKernel::wait_primed() {
  if (!primed_) return 0;
  const auto start = std::chrono::steady_clock::now();
  VkFence fence = fence_.get();
  primed_ = false;
  check_vk(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, kFenceTimeoutNs), "vkWaitForFences");
  prime_inputs_.reset();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void ComputeKernel::check_shape(size_t streams, size_t n) const {
  if (streams != inputs_)
    throw std::invalid_argument(fmt::format("kernel takes {} input streams, got {}", inputs_, streams));
  if (n > std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument(fmt::format("n = {} exceeds the 32-bit element index of the kernel interface", n));
}

std::vector<std::vector<float>> ComputeKernel::run(const std::vector<std::vector<float>>& inputs, size_t n) {
  check_shape(inputs.size(), n);  // before anything is uploaded
  return run(KernelInputs(context_, inputs, n, chunk_elements_));
}

std::vector<std::vector<float>> ComputeKernel::run(const KernelInputs& inputs) {
  check_shape(inputs.streams(), inputs.size());
  if (inputs.chunk_elements() != chunk_elements_)
    throw std::invalid_argument(fmt::format("kernel inputs in chunks of {} elements, the kernel's are {}",
                                            inputs.chunk_elements(), chunk_elements_));
  const size_t n = inputs.size();

  timing_ = RunTiming{};
  timing_.device_timing = query_pool_.get() != VK_NULL_HANDLE;
  std::vector<std::vector<float>> outputs(outputs_);
  if (n == 0) return outputs;
  for (auto& stream : outputs) stream.reserve(n);  // filled chunk by chunk from the mapped buffers
  wait_primed();                                   // before the descriptor set and the buffers it uses change
  ensure_capacity(std::min(n, chunk_elements_));
  for (size_t c = 0; c < inputs.segments_.size(); ++c) {
    const size_t offset = c * chunk_elements_, count = std::min(chunk_elements_, n - offset);
    if (inputs_ > 0) bind_inputs(inputs.segments_[c]);
    double device_ms = 0;
    const double wall_ms = submit_and_wait(static_cast<uint32_t>(count), static_cast<uint32_t>(offset), &device_ms);
    if (timing_.chunks == 0) timing_.first_dispatch_ms = wall_ms;
    timing_.dispatch_ms += wall_ms;
    timing_.device_ms += device_ms;
    ++timing_.chunks;
    for (uint32_t k = 0; k < outputs_; ++k) {
      const float* mapped = static_cast<const float*>(outputs_buffers_[k].mapped);
      outputs[k].insert(outputs[k].end(), mapped, mapped + count);
    }
  }
  // The output buffers of a large run go back to the allocator now, not when the kernel is destroyed:
  // the next kernel's run takes the same pages, already faulted in (a page fault is dear on a VM). A
  // small run (a prime, a reproducer) keeps them.
  if (capacity_ > kKeptOutputElements) release_outputs();
  return outputs;
}

uint32_t ComputeKernel::choose_workgroup_size(VulkanContext& context, const std::vector<uint32_t>& spirv,
                                              uint32_t inputs, uint32_t outputs, size_t n,
                                              std::span<const uint32_t> candidates) {
  static constexpr uint32_t kDefaultCandidates[] = {32, 64, 128, 256};
  if (candidates.empty()) candidates = kDefaultCandidates;
  std::vector<std::vector<float>> data(inputs, std::vector<float>(n));
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (auto& stream : data)
    for (float& v : stream) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      v = static_cast<float>(state >> 40) * 0x1p-24f;
    }
  uint32_t best_size = 0;
  double best_ms = std::numeric_limits<double>::infinity();
  for (uint32_t size : candidates) {
    if (!workgroup_size_allowed(context.limits(), size)) continue;
    ComputeKernel kernel(context, spirv, inputs, outputs, KernelOptions{size, 0});
    kernel.run(data, n);  // driver compile (lavapipe: at first dispatch)
    double ms = std::numeric_limits<double>::infinity();
    for (int repeat = 0; repeat < 3; ++repeat) {
      kernel.run(data, n);
      const RunTiming& t = kernel.last_timing();
      ms = std::min(ms, t.device_timing ? t.device_ms : t.dispatch_ms);
    }
    if (ms < best_ms) {
      best_ms = ms;
      best_size = size;
    }
  }
  if (best_size == 0) throw std::invalid_argument("no candidate workgroup size fits this device's limits");
  return best_size;
}

}  // namespace brdf::verify
