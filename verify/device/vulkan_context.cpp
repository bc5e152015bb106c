// verify/device/vulkan_context.cpp — instance/device creation, device listing and selection, validation capture.
#include "verify/device/vulkan_context.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>

namespace brdf::verify {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDriver =
    "no Vulkan driver found: install one (Debian: apt-get install mesa-vulkan-drivers) or pass --device";

// The two-call enumeration idiom: call(&count, nullptr), then call(&count, data). Empty on failure.
template <typename T, typename Call>
std::vector<T> enumerate(Call call) {
  uint32_t count = 0;
  if (call(&count, nullptr) != VK_SUCCESS) return {};
  std::vector<T> list(count);
  if (VkResult r = call(&count, list.data()); r != VK_SUCCESS && r != VK_INCOMPLETE) return {};
  list.resize(count);
  return list;
}

bool has_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  return enumerate<VkExtensionProperties>(
      [&](uint32_t* n, VkExtensionProperties* p) { return vkEnumerateInstanceExtensionProperties(layer, n, p); });
}

std::vector<VkExtensionProperties> device_extensions(VkPhysicalDevice device) {
  return enumerate<VkExtensionProperties>([&](uint32_t* n, VkExtensionProperties* p) {
    return vkEnumerateDeviceExtensionProperties(device, nullptr, n, p);
  });
}

bool layer_present(const char* name) {
  const auto layers = enumerate<VkLayerProperties>(vkEnumerateInstanceLayerProperties);
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

// Headless instance: no surface extensions; portability enumeration where the loader offers it.
VkInstance create_instance(bool validation, const VkDebugUtilsMessengerCreateInfoEXT* messenger_info) {
  uint32_t loader_version = VK_API_VERSION_1_0;
  vkEnumerateInstanceVersion(&loader_version);
  if (loader_version < VK_API_VERSION_1_1)
    throw VulkanUnavailable(fmt::format("the Vulkan loader supports only Vulkan {}; brdfgen needs 1.1",
                                        format_api_version(loader_version)));
  std::vector<const char*> extensions, layers;
  const auto available = instance_extensions(nullptr);
  VkInstanceCreateFlags flags = 0;
  if (has_extension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
  if (validation) {
    if (!layer_present(kValidationLayer))
      throw VulkanUnavailable(
          fmt::format("validation requested but {} is not installed (Debian: apt-get "
                      "install vulkan-validationlayers)",
                      kValidationLayer));
    layers.push_back(kValidationLayer);
    if (!has_extension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !has_extension(instance_extensions(kValidationLayer), VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
      throw VulkanUnavailable("validation requested but VK_EXT_debug_utils is not available");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  auto app = vk_struct<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "brdfgen";
  app.pEngineName = "brdfgen";
  app.apiVersion = std::min<uint32_t>(loader_version, VK_API_VERSION_1_3);
  auto info = vk_struct<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  info.pNext = messenger_info;
  info.flags = flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER) throw VulkanUnavailable(kNoDriver);
  check_vk(result, "vkCreateInstance");
  return instance;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
  auto devices = enumerate<VkPhysicalDevice>(
      [&](uint32_t* n, VkPhysicalDevice* p) { return vkEnumeratePhysicalDevices(instance, n, p); });
  if (devices.empty()) throw VulkanUnavailable(kNoDriver);
  return devices;
}

DeviceInfo describe_device(VkPhysicalDevice device, uint32_t index) {
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(device, &props);
  DeviceInfo info;
  info.index = index;
  info.name = props.deviceName;
  info.api_version = props.apiVersion;
  info.type = props.deviceType;
  if (props.apiVersion >= VK_API_VERSION_1_2 ||
      has_extension(device_extensions(device), VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
    auto driver = vk_struct<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    auto props2 = vk_struct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver);
    vkGetPhysicalDeviceProperties2(device, &props2);
    info.driver_name = driver.driverName;
    info.driver_info = driver.driverInfo;
    info.driver_id = driver.driverID;
  }
  info.is_lavapipe = info.driver_id == VK_DRIVER_ID_MESA_LLVMPIPE;
  return info;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string available_list(const std::vector<DeviceInfo>& infos) {
  std::string out;
  for (const DeviceInfo& d : infos) out += fmt::format("{}[{}] {}", out.empty() ? "" : ", ", d.index, d.name);
  return out;
}

size_t select_device(const std::vector<DeviceInfo>& infos, const DeviceSelector& selector) {
  std::vector<size_t> hits;
  switch (selector.kind) {
    case DeviceSelector::Kind::Lavapipe:
      for (size_t i = 0; i < infos.size(); ++i)
        if (infos[i].is_lavapipe) return i;
      break;
    case DeviceSelector::Kind::Index:
      if (selector.index < infos.size()) return selector.index;
      break;
    case DeviceSelector::Kind::Name: {
      for (size_t i = 0; i < infos.size(); ++i)
        if (infos[i].name == selector.name) return i;
      const std::string wanted = lower(selector.name);
      for (size_t i = 0; i < infos.size(); ++i)
        if (!wanted.empty() && lower(infos[i].name).find(wanted) != std::string::npos) hits.push_back(i);
      if (hits.size() == 1) return hits[0];
      if (hits.size() > 1)
        throw VulkanUnavailable(fmt::format("{} is ambiguous: it matches several devices; available devices: {}",
                                            selector.describe(), available_list(infos)));
      break;
    }
  }
  throw VulkanUnavailable(fmt::format("{} not found; available devices: {}{}", selector.describe(),
                                      available_list(infos),
                                      selector.kind == DeviceSelector::Kind::Lavapipe
                                          ? " (Debian: apt-get install mesa-vulkan-drivers, or pass --device)"
                                          : ""));
}

}  // namespace

std::string_view vk_result_name(VkResult result) {
#define BRDFGEN_VK_RESULT(r) \
  case r: return #r
  switch (result) {
    BRDFGEN_VK_RESULT(VK_SUCCESS);
    BRDFGEN_VK_RESULT(VK_NOT_READY);
    BRDFGEN_VK_RESULT(VK_TIMEOUT);
    BRDFGEN_VK_RESULT(VK_INCOMPLETE);
    BRDFGEN_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY);
    BRDFGEN_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY);
    BRDFGEN_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED);
    BRDFGEN_VK_RESULT(VK_ERROR_DEVICE_LOST);
    BRDFGEN_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED);
    BRDFGEN_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT);
    BRDFGEN_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT);
    BRDFGEN_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT);
    BRDFGEN_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER);
    BRDFGEN_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS);
    BRDFGEN_VK_RESULT(VK_ERROR_INVALID_SHADER_NV);
    default: return "VkResult(unknown)";
  }
#undef BRDFGEN_VK_RESULT
}

void check_vk(VkResult result, std::string_view what) {
  if (result == VK_SUCCESS) return;
  if (vk_result_name(result) == "VkResult(unknown)")
    throw VulkanError(fmt::format("{} failed: VkResult {}", what, static_cast<int>(result)));
  throw VulkanError(fmt::format("{} failed: {}", what, vk_result_name(result)));
}

std::string format_api_version(uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v), VK_API_VERSION_PATCH(v));
}

DeviceSelector DeviceSelector::parse(std::string_view text) {
  if (text.empty() || lower(text) == "lavapipe") return lavapipe();
  if (std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }) && text.size() < 10)
    return by_index(static_cast<uint32_t>(std::stoul(std::string(text))));
  return by_name(std::string(text));
}

std::string DeviceSelector::describe() const {
  switch (kind) {
    case Kind::Lavapipe: return "lavapipe (driver id VK_DRIVER_ID_MESA_LLVMPIPE)";
    case Kind::Index: return fmt::format("device index {}", index);
    case Kind::Name: return fmt::format("device \"{}\"", name);
  }
  return "device";
}

std::vector<DeviceInfo> VulkanContext::list_devices() {
  VkInstance instance = create_instance(false, nullptr);
  std::vector<DeviceInfo> infos;
  try {
    const auto devices = physical_devices(instance);
    for (size_t i = 0; i < devices.size(); ++i) infos.push_back(describe_device(devices[i], static_cast<uint32_t>(i)));
  } catch (...) {
    vkDestroyInstance(instance, nullptr);
    throw;
  }
  vkDestroyInstance(instance, nullptr);
  return infos;
}

VulkanContext::VulkanContext(const DeviceSelector& selector, bool enable_validation) {
  try {
    create(selector, enable_validation);
  } catch (...) {
    destroy();
    throw;
  }
}

VulkanContext::~VulkanContext() { destroy(); }

namespace {

std::vector<VkQueueFamilyProperties> queue_families(VkPhysicalDevice device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  return families;
}

// A queue family with compute, preferably one with timestamps; none when there is no compute family.
std::optional<uint32_t> compute_queue_family(VkPhysicalDevice device) {
  const auto families = queue_families(device);
  for (int pass = 0; pass < 2; ++pass)
    for (uint32_t i = 0; i < families.size(); ++i)
      if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && (pass == 1 || families[i].timestampValidBits != 0))
        return i;
  return std::nullopt;
}

}  // namespace

void VulkanContext::create(const DeviceSelector& selector, bool enable_validation) {
  auto messenger_info =
      vk_struct<VkDebugUtilsMessengerCreateInfoEXT>(VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT);
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &VulkanContext::debug_callback;
  messenger_info.pUserData = this;
  instance_ = create_instance(enable_validation, enable_validation ? &messenger_info : nullptr);
  if (enable_validation) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create_messenger == nullptr) throw VulkanUnavailable("vkCreateDebugUtilsMessengerEXT is not available");
    check_vk(create_messenger(instance_, &messenger_info, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }

  const auto devices = physical_devices(instance_);
  std::vector<DeviceInfo> infos;
  for (size_t i = 0; i < devices.size(); ++i) infos.push_back(describe_device(devices[i], static_cast<uint32_t>(i)));
  const size_t chosen = select_device(infos, selector);
  physical_device_ = devices[chosen];
  info_ = infos[chosen];
  if (info_.api_version < VK_API_VERSION_1_1)
    throw VulkanUnavailable(fmt::format("device \"{}\" supports only Vulkan {}; brdfgen needs 1.1", info_.name,
                                        format_api_version(info_.api_version)));
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(physical_device_, &props);
  limits_ = props.limits;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_);

  const std::optional<uint32_t> family = compute_queue_family(physical_device_);
  if (!family) throw VulkanUnavailable(fmt::format("device \"{}\" has no compute queue", info_.name));
  queue_family_ = *family;
  timestamp_valid_bits_ = queue_families(physical_device_)[*family].timestampValidBits;

  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(physical_device_, &features);
  std::vector<const char*> extensions;
  const bool core12 = info_.api_version >= VK_API_VERSION_1_2;
  const auto available = device_extensions(physical_device_);
  const bool f16_ext = has_extension(available, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  fp16_ = query_fp16_support(physical_device_, info_.api_version, f16_ext,
                             has_extension(available, VK_KHR_16BIT_STORAGE_EXTENSION_NAME),
                             has_extension(available, VK_KHR_SHADER_FLOAT_CONTROLS_EXTENSION_NAME));
  if (!core12 && fp16_.shader_float16) extensions.push_back(VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  // glslang's HLSL output (hlsl_functionality1) declares SPV_GOOGLE_hlsl_functionality1, which needs these.
  for (const char* name : {VK_GOOGLE_HLSL_FUNCTIONALITY_1_EXTENSION_NAME, VK_GOOGLE_DECORATE_STRING_EXTENSION_NAME})
    if (has_extension(available, name)) extensions.push_back(name);
  hlsl_functionality1_ = has_extension(available, VK_GOOGLE_HLSL_FUNCTIONALITY_1_EXTENSION_NAME) &&
                         has_extension(available, VK_GOOGLE_DECORATE_STRING_EXTENSION_NAME);
  float64_ = features.shaderFloat64 == VK_TRUE;
  float16_ = fp16_.shader_float16;
  auto enable_f16 = vk_struct<VkPhysicalDeviceShaderFloat16Int8Features>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES);
  enable_f16.shaderFloat16 = float16_ ? VK_TRUE : VK_FALSE;
  auto enable = vk_struct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                                     float16_ ? &enable_f16 : nullptr);
  enable.features.shaderFloat64 = float64_ ? VK_TRUE : VK_FALSE;

  const float priority = 1.0f;
  auto queue_info = vk_struct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  auto device_info = vk_struct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enable);
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  device_info.ppEnabledExtensionNames = extensions.data();
  check_vk(vkCreateDevice(physical_device_, &device_info, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
}

void VulkanContext::destroy() noexcept {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy_messenger != nullptr) destroy_messenger(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_ != VK_NULL_HANDLE) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                             VkDebugUtilsMessageTypeFlagsEXT types,
                                                             const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                             void* user) {
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  // Loader chatter (GENERAL warnings, e.g. about ICDs for absent hardware) is not a validation finding.
  if (types == VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT && !error) return VK_FALSE;
  auto* self = static_cast<VulkanContext*>(user);
  std::string text = fmt::format("{}: {}", error ? "error" : "warning",
                                 data != nullptr && data->pMessage != nullptr ? data->pMessage : "(no message)");
  std::lock_guard lock(self->messages_mutex_);
  self->messages_.push_back(std::move(text));
  return VK_FALSE;
}

std::vector<std::string> VulkanContext::validation_messages() const {
  std::lock_guard lock(messages_mutex_);
  return messages_;
}

void VulkanContext::clear_validation_messages() {
  std::lock_guard lock(messages_mutex_);
  messages_.clear();
}

uint32_t VulkanContext::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                         VkMemoryPropertyFlags preferred) const {
  for (VkMemoryPropertyFlags want : {required | preferred, required})
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
  throw VulkanError(fmt::format("no memory type with flags {:#x} on \"{}\"", required, info_.name));
}

}  // namespace brdf::verify
