// verify/device/fp16_support.h — what a Vulkan device offers half-precision kernels: shaderFloat16
// (VkPhysicalDeviceShaderFloat16Int8Features), the 16-bit storage features (VkPhysicalDevice16BitStorageFeatures)
// and the fp16 denormal and rounding modes (VkPhysicalDeviceFloatControlsProperties), read at start-up.
// brdfgen's fp16 kernels keep 32-bit buffers and convert at the call (verify/backends/kernel_source.h), so
// shaderFloat16 is all they need; relaxed kernels (RelaxedPrecision) need nothing.
#pragma once
#include <vulkan/vulkan.h>

#include <string>

#include <nlohmann/json.hpp>

namespace brdf::verify {

struct Fp16Support {
  bool shader_float16 = false;                // fp16 arithmetic in shaders (Float16 capability)
  bool storage_buffer_16bit = false;          // storageBuffer16BitAccess
  bool uniform_storage_16bit = false;         // uniformAndStorageBuffer16BitAccess
  bool push_constant_16bit = false;           // storagePushConstant16
  bool input_output_16bit = false;            // storageInputOutput16
  bool float_controls_known = false;          // VkPhysicalDeviceFloatControlsProperties was read (Vulkan 1.2 or
                                              // VK_KHR_shader_float_controls); the fields below are false otherwise
  bool denorm_preserve = false;               // shaderDenormPreserveFloat16
  bool denorm_flush_to_zero = false;          // shaderDenormFlushToZeroFloat16
  bool rounding_rte = false;                  // shaderRoundingModeRTEFloat16
  bool rounding_rtz = false;                  // shaderRoundingModeRTZFloat16
  bool signed_zero_inf_nan_preserve = false;  // shaderSignedZeroInfNanPreserveFloat16

  // Whether fp16 kernels can run (the fp16 backends are skipped, not passed, where they cannot).
  bool runs_fp16() const { return shader_float16; }
};

// Reads the features and properties of |device| (|api_version| its VkPhysicalDeviceProperties::apiVersion;
// below 1.2 only through the KHR extensions |has_float16_int8|, |has_16bit_storage|, |has_float_controls|).
Fp16Support query_fp16_support(VkPhysicalDevice device, uint32_t api_version, bool has_float16_int8,
                               bool has_16bit_storage, bool has_float_controls);

// One line for the run's header: "fp16: shaderFloat16 yes, 16-bit storage buffers yes, push constants no,
// input/output no; fp16 denormals preserve (flush to zero: no), rounding RTE yes, RTZ no" — or, without
// shaderFloat16, "fp16: the device has no shaderFloat16: the fp16 backends are skipped".
std::string describe(const Fp16Support& s);
nlohmann::json to_json(const Fp16Support& s);

}  // namespace brdf::verify
