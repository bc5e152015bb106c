// tests/verify/device/vulkan_context_test.cpp — device listing and selection (lavapipe by default), validation
// layer capture, and the one-line VulkanUnavailable messages.
#include "verify/device/vulkan_context.h"

#include <doctest/doctest.h>

#include <string>

using namespace brdf::verify;

namespace {

std::string unavailable_message(const DeviceSelector& selector) {
  try {
    VulkanContext context(selector, false);
  } catch (const VulkanUnavailable& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("verify: list_devices reports lavapipe by driver id") {
  const std::vector<DeviceInfo> devices = VulkanContext::list_devices();
  REQUIRE(!devices.empty());
  int lavapipes = 0;
  for (size_t i = 0; i < devices.size(); ++i) {
    CHECK(devices[i].index == i);
    CHECK(!devices[i].name.empty());
    CHECK(devices[i].is_lavapipe == (devices[i].driver_id == VK_DRIVER_ID_MESA_LLVMPIPE));
    if (devices[i].is_lavapipe) {
      ++lavapipes;
      CHECK(devices[i].driver_name == "llvmpipe");
      CHECK(devices[i].name.find("llvmpipe") != std::string::npos);
      CHECK(devices[i].api_version >= VK_API_VERSION_1_1);
      CHECK(devices[i].type == VK_PHYSICAL_DEVICE_TYPE_CPU);
    }
  }
  CHECK(lavapipes >= 1);
}

TEST_CASE("verify: the default context is lavapipe with validation capture") {
  VulkanContext context(DeviceSelector::lavapipe(), true);
  CHECK(context.device_info().is_lavapipe);
  CHECK(context.device_info().driver_id == VK_DRIVER_ID_MESA_LLVMPIPE);
  CHECK(context.validation_enabled());
  CHECK(context.device() != VK_NULL_HANDLE);
  CHECK(context.queue() != VK_NULL_HANDLE);
  CHECK(context.timestamps_supported());
  CHECK(context.hlsl_functionality1_enabled());
  CHECK(context.timestamp_period() > 0.0f);
  CHECK(context.limits().maxComputeWorkGroupCount[0] >= 65535u);
  CHECK(context.limits().maxStorageBufferRange >= (1u << 27));
  CHECK(context.validation_messages().empty());

  // The messenger records what the layer reports: an undefined VkFenceCreateFlags bit is invalid usage.
  auto bad = vk_struct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  bad.flags = 0x100;
  VkFence fence = VK_NULL_HANDLE;
  if (vkCreateFence(context.device(), &bad, nullptr, &fence) == VK_SUCCESS)
    vkDestroyFence(context.device(), fence, nullptr);
  const std::vector<std::string> messages = context.validation_messages();
  REQUIRE(messages.size() >= 1);
  CHECK(messages[0].rfind("error: ", 0) == 0);
  CHECK(messages[0].find("VUID-VkFenceCreateInfo-flags-parameter") != std::string::npos);
  context.clear_validation_messages();
  CHECK(context.validation_messages().empty());
}

TEST_CASE("verify: devices can be selected by name substring and by index") {
  const std::vector<DeviceInfo> devices = VulkanContext::list_devices();
  uint32_t lavapipe_index = 0;
  for (const DeviceInfo& d : devices)
    if (d.is_lavapipe) lavapipe_index = d.index;
  VulkanContext by_index(DeviceSelector::by_index(lavapipe_index));
  CHECK(by_index.device_info().is_lavapipe);
  CHECK(!by_index.validation_enabled());
  CHECK(by_index.validation_messages().empty());
  VulkanContext by_name(DeviceSelector::by_name("LLVMPIPE"));  // case-insensitive substring
  CHECK(by_name.device_info().is_lavapipe);
  VulkanContext exact(DeviceSelector::by_name(devices[lavapipe_index].name));
  CHECK(exact.device_info().index == lavapipe_index);
}

TEST_CASE("verify: a device that is not present gives a one-line VulkanUnavailable naming it") {
  const std::string message = unavailable_message(DeviceSelector::by_name("NoSuchGPU 9000"));
  CHECK(message.find("\"NoSuchGPU 9000\"") != std::string::npos);
  CHECK(message.find("not found") != std::string::npos);
  CHECK(message.find("llvmpipe") != std::string::npos);  // the available devices are listed
  CHECK(message.find('\n') == std::string::npos);

  const std::string index_message = unavailable_message(DeviceSelector::by_index(999));
  CHECK(index_message.find("device index 999 not found") != std::string::npos);
  CHECK(index_message.find("llvmpipe") != std::string::npos);
  CHECK_THROWS_AS(VulkanContext(DeviceSelector::by_name("NoSuchGPU")), VulkanUnavailable);
}

TEST_CASE("verify: DeviceSelector::parse reads a --device argument") {
  CHECK(DeviceSelector::parse("").kind == DeviceSelector::Kind::Lavapipe);
  CHECK(DeviceSelector::parse("Lavapipe").kind == DeviceSelector::Kind::Lavapipe);
  const DeviceSelector index = DeviceSelector::parse("2");
  CHECK(index.kind == DeviceSelector::Kind::Index);
  CHECK(index.index == 2);
  const DeviceSelector name = DeviceSelector::parse("RTX 4090");
  CHECK(name.kind == DeviceSelector::Kind::Name);
  CHECK(name.name == "RTX 4090");
  CHECK(name.describe() == "device \"RTX 4090\"");
  CHECK(format_api_version(VK_MAKE_API_VERSION(0, 1, 3, 230)) == "1.3.230");
}

TEST_CASE("verify: check_vk names the call and the result") {
  CHECK_NOTHROW(check_vk(VK_SUCCESS, "vkFoo"));
  try {
    check_vk(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory");
    FAIL("check_vk did not throw");
  } catch (const VulkanError& e) {
    CHECK(std::string(e.what()) == "vkAllocateMemory failed: VK_ERROR_OUT_OF_DEVICE_MEMORY");
  }
}
