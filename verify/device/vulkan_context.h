// verify/device/vulkan_context.h — headless Vulkan instance + device for compute (lavapipe by default), optional
// Khronos validation whose messages are recorded, device listing and selection, small RAII handle helper.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "verify/device/fp16_support.h"

namespace brdf::verify {

// No usable Vulkan driver/device, or the requested device, layer or feature is not present.
// what() is one line, e.g.
//   "no Vulkan driver found: install one (Debian: apt-get install mesa-vulkan-drivers) or pass --device"
class VulkanUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Vulkan call failed: "vkCreateBuffer failed: VK_ERROR_OUT_OF_DEVICE_MEMORY".
class VulkanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string_view vk_result_name(VkResult result);
// Throws VulkanError "<what> failed: <result name>" unless result is VK_SUCCESS.
void check_vk(VkResult result, std::string_view what);

// A zeroed Vulkan info/feature struct with sType and pNext set (clean under -Wmissing-field-initializers).
template <typename T>
T vk_struct(VkStructureType type, const void* next = nullptr) {
  T value{};
  value.sType = type;
  value.pNext = const_cast<decltype(value.pNext)>(next);
  return value;
}

struct DeviceInfo {
  uint32_t index = 0;        // position in vkEnumeratePhysicalDevices order
  std::string name;          // VkPhysicalDeviceProperties::deviceName
  std::string driver_name;   // VkPhysicalDeviceDriverProperties::driverName ("" if not reported)
  std::string driver_info;   // VkPhysicalDeviceDriverProperties::driverInfo: "Mesa 22.3.6 (LLVM 15.0.6)"
  VkDriverId driver_id{};    // 0 if the driver does not report VkPhysicalDeviceDriverProperties
  uint32_t api_version = 0;  // VK_MAKE_API_VERSION encoded
  VkPhysicalDeviceType type{};
  bool is_lavapipe = false;  // driver_id == VK_DRIVER_ID_MESA_LLVMPIPE
};

// "1.3.230"
std::string format_api_version(uint32_t version);

struct DeviceSelector {
  enum class Kind { Lavapipe, Name, Index };
  Kind kind = Kind::Lavapipe;
  std::string name;    // Kind::Name: an exact device name wins, else a unique case-insensitive substring
  uint32_t index = 0;  // Kind::Index: position in list_devices()

  static DeviceSelector lavapipe() { return {}; }
  static DeviceSelector by_name(std::string name) { return {Kind::Name, std::move(name), 0}; }
  static DeviceSelector by_index(uint32_t index) { return {Kind::Index, {}, index}; }
  // A --device argument: "" or "lavapipe" -> lavapipe, all digits -> index, anything else -> name.
  static DeviceSelector parse(std::string_view text);
  // "lavapipe", "device index 2", "device \"NVIDIA\"".
  std::string describe() const;
};

// Owns one device-level Vulkan object; destroyed with its vkDestroy*/vkFree* function.
template <typename Handle>
class DeviceHandle {
 public:
  using Destroy = void(VKAPI_PTR*)(VkDevice, Handle, const VkAllocationCallbacks*);
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, Handle handle, Destroy destroy) noexcept
      : device_(device), handle_(handle), destroy_(destroy) {}
  DeviceHandle(DeviceHandle&& other) noexcept { *this = std::move(other); }
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = std::exchange(other.destroy_, nullptr);
    }
    return *this;
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  ~DeviceHandle() { reset(); }

  void reset() noexcept {
    if (handle_ != VK_NULL_HANDLE && destroy_ != nullptr) destroy_(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  Handle get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ != VK_NULL_HANDLE; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

// One instance, one physical device, one logical device with one compute queue. Not copyable or
// movable (the validation callback holds its address). All members are safe to read from any thread;
// submitting to queue() is the caller's to serialize.
class VulkanContext {
 public:
  // Throws VulkanUnavailable when no driver/device exists, the selected device is not present (the
  // message names the request and lists the available devices), it lacks Vulkan 1.1 or a compute
  // queue, or validation is requested and VK_LAYER_KHRONOS_validation is not installed.
  explicit VulkanContext(const DeviceSelector& selector = {}, bool enable_validation = false);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  // Every physical device, through a short-lived instance without layers. Throws VulkanUnavailable when
  // there is no driver or no device.
  static std::vector<DeviceInfo> list_devices();

  const DeviceInfo& device_info() const { return info_; }
  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  float timestamp_period() const { return limits_.timestampPeriod; }  // nanoseconds per tick
  bool timestamps_supported() const { return timestamp_valid_bits_ != 0; }
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }
  bool float64_enabled() const { return float64_; }
  bool float16_enabled() const { return float16_; }  // shaderFloat16, enabled where the device has it
  // The device's half-precision features and float controls (read at creation; shaderFloat16 enabled).
  const Fp16Support& fp16_support() const { return fp16_; }
  // VK_GOOGLE_hlsl_functionality1 + VK_GOOGLE_decorate_string are enabled: modules compiled with
  // CompileOptions::hlsl_functionality1 are valid here (when false, compile HLSL without it).
  bool hlsl_functionality1_enabled() const { return hlsl_functionality1_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Warnings and errors from the validation layer (and loader errors), in arrival order, each
  // "error: <message>" or "warning: <message>". Empty when validation is off.
  std::vector<std::string> validation_messages() const;
  void clear_validation_messages();

  // A memory type index with all `required` flags among `type_bits`, preferring one that also has
  // `preferred`. Throws VulkanError when none exists.
  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                            VkMemoryPropertyFlags preferred = 0) const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                       VkDebugUtilsMessageTypeFlagsEXT types,
                                                       const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  void create(const DeviceSelector& selector, bool enable_validation);
  void destroy() noexcept;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  bool float64_ = false;
  bool float16_ = false;
  Fp16Support fp16_;
  bool hlsl_functionality1_ = false;
  DeviceInfo info_;
  VkPhysicalDeviceLimits limits_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  mutable std::mutex messages_mutex_;
  std::vector<std::string> messages_;
};

}  // namespace brdf::verify
