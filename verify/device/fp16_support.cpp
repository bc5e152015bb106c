// verify/device/fp16_support.cpp — the device's half-precision features and float controls (see the header).
#include "verify/device/fp16_support.h"

#include <fmt/format.h>

#include "verify/device/vulkan_context.h"

namespace brdf::verify {

Fp16Support query_fp16_support(VkPhysicalDevice device, uint32_t api_version, bool has_float16_int8,
                               bool has_16bit_storage, bool has_float_controls) {
  Fp16Support s;
  const bool core11 = api_version >= VK_API_VERSION_1_1, core12 = api_version >= VK_API_VERSION_1_2;
  auto f16 = vk_struct<VkPhysicalDeviceShaderFloat16Int8Features>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES);
  auto storage = vk_struct<VkPhysicalDevice16BitStorageFeatures>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES, (core12 || has_float16_int8) ? &f16 : nullptr);
  const void* chain = (core11 || has_16bit_storage)  ? static_cast<const void*>(&storage)
                      : (core12 || has_float16_int8) ? static_cast<const void*>(&f16)
                                                     : nullptr;
  auto features = vk_struct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, chain);
  vkGetPhysicalDeviceFeatures2(device, &features);
  s.shader_float16 = (core12 || has_float16_int8) && f16.shaderFloat16 == VK_TRUE;
  if (core11 || has_16bit_storage) {
    s.storage_buffer_16bit = storage.storageBuffer16BitAccess == VK_TRUE;
    s.uniform_storage_16bit = storage.uniformAndStorageBuffer16BitAccess == VK_TRUE;
    s.push_constant_16bit = storage.storagePushConstant16 == VK_TRUE;
    s.input_output_16bit = storage.storageInputOutput16 == VK_TRUE;
  }
  if (core12 || has_float_controls) {
    auto controls =
        vk_struct<VkPhysicalDeviceFloatControlsProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES);
    auto props = vk_struct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &controls);
    vkGetPhysicalDeviceProperties2(device, &props);
    s.float_controls_known = true;
    s.denorm_preserve = controls.shaderDenormPreserveFloat16 == VK_TRUE;
    s.denorm_flush_to_zero = controls.shaderDenormFlushToZeroFloat16 == VK_TRUE;
    s.rounding_rte = controls.shaderRoundingModeRTEFloat16 == VK_TRUE;
    s.rounding_rtz = controls.shaderRoundingModeRTZFloat16 == VK_TRUE;
    s.signed_zero_inf_nan_preserve = controls.shaderSignedZeroInfNanPreserveFloat16 == VK_TRUE;
  }
  return s;
}

namespace {
const char* yes(bool b) { return b ? "yes" : "no"; }
}  // namespace

std::string describe(const Fp16Support& s) {
  const std::string storage = fmt::format(
      "16-bit storage buffers {}, uniform buffers {}, push constants {}, input/output {}", yes(s.storage_buffer_16bit),
      yes(s.uniform_storage_16bit), yes(s.push_constant_16bit), yes(s.input_output_16bit));
  const std::string controls = s.float_controls_known
                                   ? fmt::format(
                                         "fp16 denormal preserve {}, flush to zero {}; rounding modes RTE {}, RTZ {}; "
                                         "signed zero/inf/NaN preserve {}",
                                         yes(s.denorm_preserve), yes(s.denorm_flush_to_zero), yes(s.rounding_rte),
                                         yes(s.rounding_rtz), yes(s.signed_zero_inf_nan_preserve))
                                   : std::string("fp16 float controls not reported");
  if (!s.shader_float16)
    return fmt::format("fp16: the device has no shaderFloat16, so the fp16 GPU backends are skipped ({}; {})", storage,
                       controls);
  return fmt::format("fp16: shaderFloat16 yes; {}; {}", storage, controls);
}

nlohmann::json to_json(const Fp16Support& s) {
  nlohmann::json j{{"shader_float16", s.shader_float16},
                   {"storage_buffer_16bit_access", s.storage_buffer_16bit},
                   {"uniform_and_storage_buffer_16bit_access", s.uniform_storage_16bit},
                   {"storage_push_constant_16", s.push_constant_16bit},
                   {"storage_input_output_16", s.input_output_16bit},
                   {"float_controls_known", s.float_controls_known}};
  if (s.float_controls_known) {
    j["denorm_preserve_float16"] = s.denorm_preserve;
    j["denorm_flush_to_zero_float16"] = s.denorm_flush_to_zero;
    j["rounding_mode_rte_float16"] = s.rounding_rte;
    j["rounding_mode_rtz_float16"] = s.rounding_rtz;
    j["signed_zero_inf_nan_preserve_float16"] = s.signed_zero_inf_nan_preserve;
  }
  return j;
}

}  // namespace brdf::verify
