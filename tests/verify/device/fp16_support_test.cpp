// tests/verify/device/fp16_support_test.cpp — the device's half-precision features as read at start-up
// (lavapipe, Mesa 22.3.6: measured), and the one line and the JSON that report them.
#include <doctest/doctest.h>

#include "verify/device/fp16_support.h"
#include "verify/device/vulkan_context.h"

using namespace brdf;

TEST_CASE("fp16_support_test: lavapipe's half-precision features and float controls") {
  verify::VulkanContext ctx;
  const verify::Fp16Support& s = ctx.fp16_support();
  CHECK(ctx.float16_enabled());
  CHECK(s.runs_fp16());
  CHECK(verify::describe(s) ==
        "fp16: shaderFloat16 yes; 16-bit storage buffers yes, uniform buffers yes, push constants yes, input/output "
        "no; fp16 denormal preserve no, flush to zero no; rounding modes RTE yes, RTZ no; signed zero/inf/NaN "
        "preserve yes");
  const nlohmann::json j = verify::to_json(s);
  CHECK(j["shader_float16"] == true);
  CHECK(j["storage_buffer_16bit_access"] == true);
  CHECK(j["storage_input_output_16"] == false);
  CHECK(j["float_controls_known"] == true);
  CHECK(j["denorm_flush_to_zero_float16"] == false);
  CHECK(j["rounding_mode_rte_float16"] == true);
}

TEST_CASE("fp16_support_test: a device without shaderFloat16 is one line saying its fp16 backends are skipped") {
  verify::Fp16Support s;
  s.storage_buffer_16bit = true;
  CHECK_FALSE(s.runs_fp16());
  CHECK(verify::describe(s) ==
        "fp16: the device has no shaderFloat16, so the fp16 GPU backends are skipped (16-bit storage buffers yes, "
        "uniform buffers no, push constants no, input/output no; fp16 float controls not reported)");
  CHECK(verify::to_json(s).contains("rounding_mode_rte_float16") == false);  // not reported: not in the JSON
}
