// tests/cli/variant_cli_test.cpp — --variant on the command line: the stable variants are emitted, listed
// and verified only where asked for, and a selection left without a term is one line with status 2.
#include <doctest/doctest.h>

#include <algorithm>

#include "tests/support/cli_process.h"

using namespace brdf;
using test::brdfgen;
using test::has;

TEST_CASE("variant_cli_test: emit --variant stable prints the variants, each naming its original, default has none") {
  const auto shipped = brdfgen({"emit", "--target", "hlsl"});
  REQUIRE(shipped.status == 0);
  CHECK_FALSE(has(shipped.output, "_Stable"));
  const auto stable = brdfgen({"emit", "--target", "hlsl", "--variant", "stable"});
  REQUIRE(stable.status == 0);
  CHECK(has(stable.output,
            "// The stable variant of D_GGX (the same mathematics, evaluated otherwise): 1 - NoH^2 as "
            "(1 - NoH)(1 + NoH)"));
  CHECK(has(stable.output, "float D_GGX_Stable(float Roughness, float NoH)\n{\n"));
  CHECK(has(stable.output, "float3 F_Fresnel_Stable(float3 SpecularColor, float VoH)\n"));
  CHECK_FALSE(has(stable.output, "float D_GGX(float"));
  const auto both = brdfgen(
      {"emit", "--target", "glsl", "--api", "ue5", "--terms", "D_GGX", "--variant", "shipped,stable", "--precise"});
  REQUIRE(both.status == 0);
  CHECK(has(both.output, "float D_GGX(float a2, float NoH)"));
  CHECK(has(both.output, "float D_GGX_Stable(float a2, float NoH)"));
  CHECK(both.output.find("float D_GGX(") < both.output.find("float D_GGX_Stable("));
  const auto named = brdfgen({"emit", "--target", "cpp", "--terms", "D_GGX_Stable", "--exact-ops"});
  REQUIRE(named.status == 0);
  CHECK(has(named.output, "inline float D_GGX_Stable(float Roughness, float NoH)"));
}

TEST_CASE("variant_cli_test: a term without the variant asked for is one line with status 2") {
  const auto r = brdfgen({"emit", "--variant", "stable", "--terms", "D_Blinn"});
  CHECK(r.status == 2);
  CHECK(r.output ==
        "brdfgen: error: no stable variant of D_Blinn in the ue4 profile (the terms that have one: D_GGX, F_Schlick, "
        "F_Fresnel)\n");
  const auto bad = brdfgen({"emit", "--variant", "fast"});
  CHECK(bad.status == 2);
  CHECK(has(bad.output, "unknown value 'fast' (expected shipped or stable)"));
}

TEST_CASE("variant_cli_test: list shows the variants only with --variant stable") {
  const auto plain = brdfgen({"list"});
  REQUIRE(plain.status == 0);
  CHECK_FALSE(has(plain.output, "_Stable"));
  const auto stable = brdfgen({"list", "--variant", "stable"});
  REQUIRE(stable.status == 0);
  CHECK(std::count(stable.output.begin(), stable.output.end(), '\n') == 1 + 6);  // header, six variants
  CHECK(has(stable.output, "float D_GGX_Stable(float a2, float NoH)"));
  CHECK(has(stable.output, "stable variant of F_Fresnel: n*n - 1 as 4s/(1 - s)^2"));
}

TEST_CASE("variant_cli_test: verify --variant stable checks the variants on the device like every term") {
  const auto r = brdfgen({"verify", "--variant", "stable", "--samples", "512"});
  CHECK(r.status == 0);
  CHECK(has(r.output, "D_GGX_Stable(float,float)"));
  CHECK(has(r.output, "F_Fresnel_Stable(float3,float)"));
  CHECK(has(r.output, "F_Schlick_Stable(float3,float)"));
  CHECK(has(r.output, "3 terms: 3 passed, 0 failed"));
}
