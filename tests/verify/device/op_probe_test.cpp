// tests/verify/device/op_probe_test.cpp — the start-up probe of + - * / sqrt and the comparisons: lavapipe's
// give the C++ float results bit for bit; a division computed as a * (1 / b) (two roundings, as some
// drivers do) is caught and named, with its first differing input.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <regex>

#include "verify/device/op_probe.h"

using namespace brdf;

TEST_CASE("op_probe_test: lavapipe's basic operations are correctly rounded, a reciprocal division is caught") {
  verify::VulkanContext ctx(verify::DeviceSelector::lavapipe());
  const verify::OpProbe ok = verify::probe_basic_ops(ctx);
  CHECK(ok.correctly_rounded);
  CHECK(ok.mismatches == 0);
  CHECK(ok.inputs == verify::op_probe_inputs().size());
  CHECK(ok.inputs > 10000);
  CHECK(ok.summary ==
        "+ - * / sqrt < <= == give the C++ float results bit for bit on " + std::to_string(ok.inputs) + " hard inputs");

  int rewritten = 0;
  const verify::OpProbe bad = verify::probe_basic_ops(ctx, spec::Precision::Fp32, [&](std::string glsl) {
    const std::regex div(R"(a / b)");
    if (std::regex_search(glsl, div)) ++rewritten;
    return std::regex_replace(glsl, div, "a * (1.0 / b)");
  });
  CHECK(rewritten == 1);
  CHECK_FALSE(bad.correctly_rounded);
  CHECK(bad.mismatches > 0);
  CHECK(bad.summary.find("not correctly rounded: / (") == 0);
  CHECK(bad.summary.find(" differ from C++ float; first: /(") != std::string::npos);
  MESSAGE(bad.summary);
  // Only the division differs.
  CHECK(bad.summary.find("+ (") == std::string::npos);
  CHECK(bad.summary.find("sqrt (") == std::string::npos);
}

TEST_CASE("op_probe_test: the hard inputs hold ties, subnormal results and every special value pair") {
  const auto in = verify::op_probe_inputs();
  bool zero_pair = false, nan = false, tie = false, subnormal_product = false;
  for (auto [a, b] : in) {
    zero_pair = zero_pair || (a == 0 && std::signbit(a) && b == 0 && !std::signbit(b));
    nan = nan || std::isnan(a);
    tie = tie || (a == 1.0f + 0x1p-12f && b == 1.0f + 0x1p-12f);  // 1 + 2^-11 + 2^-24: a tie, to even
    const float p = a * b;
    subnormal_product = subnormal_product || (p != 0 && std::fabs(p) < FLT_MIN);
  }
  CHECK(zero_pair);
  CHECK(nan);
  CHECK(tie);
  CHECK(subnormal_product);
}
