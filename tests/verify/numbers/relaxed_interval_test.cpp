// tests/verify/numbers/relaxed_interval_test.cpp — the relaxed-precision interval (VulkanIntervalOps::relaxed):
// each operation's result may be the fp16 one or the fp32 one, so the interval is the hull of both tables'
// intervals, operation by operation; and ULPs counted on the half grid (ulp.h's half_ulp_distance).
#include <doctest/doctest.h>

#include <limits>

#include "verify/numbers/ulp.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/precision_rules.h"

using namespace brdf;
using verify::FloatInterval;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

TEST_CASE("relaxed_interval_test: exp(12) overflows half: fp16 allows inf only, fp32 e^12, relaxed both") {
  const FloatInterval x = FloatInterval::point(12.0f);  // e^12 = 162754.79
  const FloatInterval f16 = verify::interval_ops(spec::Precision::Fp16).exp(x);
  const FloatInterval f32 = verify::interval_ops(spec::Precision::Fp32).exp(x);
  const FloatInterval relaxed = verify::interval_ops(spec::Precision::Relaxed).exp(x);
  CHECK(f16.lo == kInf);
  CHECK(f16.hi == kInf);
  CHECK(f32.lo > 162754.0f);
  CHECK(f32.hi < 162756.0f);
  CHECK(relaxed.lo == f32.lo);  // the device computed it in fp32
  CHECK(relaxed.hi == kInf);    // or in fp16
  CHECK_FALSE(relaxed.any);
  CHECK_FALSE(f16.contains(162754.79f));  // an fp32 result judged by the fp16 rules fails
  CHECK(relaxed.contains(162754.79f));
}

TEST_CASE("relaxed_interval_test: the union is taken per operation, so a later op sees both") {
  // exp(12) * 2^-8: in fp16 the exp gives inf, and so does the product; in fp32 about 635.76. Relaxed: the
  // product of either exp, in either format.
  const auto ops = verify::interval_ops(spec::Precision::Relaxed);
  const FloatInterval r = ops.mul(ops.exp(FloatInterval::point(12.0f)), FloatInterval::point(0x1p-8f));
  CHECK(r.lo > 635.0f);
  CHECK(r.lo < 636.0f);
  CHECK(r.hi == kInf);
  const FloatInterval f16 = verify::interval_ops(spec::Precision::Fp16)
                                .mul(verify::interval_ops(spec::Precision::Fp16).exp(FloatInterval::point(12.0f)),
                                     FloatInterval::point(0x1p-8f));
  CHECK(f16.lo == kInf);
  // A correctly rounded op on half values: the fp16 interval is [RD, RU] on the half grid, which holds the
  // float one; 1.0009765625^2 = 1 + 2^-9 + 2^-20 exactly (a float, not a half).
  const FloatInterval h = FloatInterval::point(1.0009765625f);
  const FloatInterval sq = ops.mul(h, h);
  CHECK(sq.lo == 1.001953125f);
  CHECK(sq.hi == 1.0029296875f);
  const FloatInterval sq32 = verify::interval_ops(spec::Precision::Fp32).mul(h, h);
  CHECK(sq32.lo == 1.0019540786743164f);
  CHECK(sq32.hi == 1.0019540786743164f);
}

TEST_CASE("relaxed_interval_test: half ULPs") {
  CHECK(verify::half_ulp_distance(1.0f, 1.0009765625f) == 1);
  CHECK(verify::ulp_distance(1.0f, 1.0009765625f) == 8192);
  CHECK(verify::half_ulp_distance(65504.0f, kInf) == 1);
  CHECK(verify::half_ulp_distance(0.0f, -0.0f) == 0);
  CHECK(verify::half_ulp_distance(0x1p-24f, -0x1p-24f) == 2);
  CHECK(verify::half_ulp_distance(0x1p-14f, 0x1p-14f - 0x1p-24f) == 1);
  // A float between two halves counts as its nearest half (relaxed results computed in fp32).
  CHECK(verify::half_ulp_distance(1.0019540786743164f, 1.001953125f) == 0);
  CHECK(verify::half_ulp_distance(std::numeric_limits<float>::quiet_NaN(), 1.0f) ==
        std::numeric_limits<uint64_t>::max());
}
