// tests/verify/backends/gpu_backend_test.cpp — verify/backends/gpu_backend.h: the variants in report order,
// each found by its name, and an unknown name refused with that name.
#include "verify/backends/gpu_backend.h"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using namespace brdf::verify;

TEST_CASE("gpu_backend: every variant is found by its name, in report order") {
  const auto& variants = gpu_variants();
  REQUIRE(variants.size() == 10);
  CHECK(variants[0].name() == "glsl/pinned/emitted");
  CHECK(variants[3].name() == "glsl/shipped/optimized");
  CHECK(variants[4].name() == "hlsl/pinned/emitted");
  CHECK(variants[8].name() == "glsl/exact-op");
  CHECK(variants[9].name() == "hlsl/exact-op");
  for (size_t v = 0; v < variants.size(); ++v) CHECK(variant_index(variants[v].name()) == v);
  CHECK(variant_index("hlsl/shipped/emitted") == 6);
}

TEST_CASE("gpu_backend: an unknown variant name is refused, naming it") {
  CHECK_THROWS_WITH_AS(variant_index("glsl/pinned"), "no GPU variant named 'glsl/pinned'", std::out_of_range);
  CHECK_THROWS_AS(variant_index(""), std::out_of_range);
}
