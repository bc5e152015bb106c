// tests/cli/verify_precision_cli_test.cpp — `brdfgen verify --precision`: a comma list runs each precision in turn
// (fp32's header and JSON as before, the others naming theirs with the device's fp16 line), and a bad or
// repeated value is one line with exit status 2.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"

using namespace brdf;
using test::brdfgen;
using test::has;

TEST_CASE("verify_precision_cli_test: verify --precision fp32,relaxed runs both, each with its header and JSON") {
  test::TempDir dir;
  const std::string json = (dir.path / "r.json").string();
  auto r =
      brdfgen({"verify", "--terms", "Vis_Kelemen", "--samples", "64", "--precision", "fp32,relaxed", "--json", json});
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "brdfgen verify: profile ue4, device llvmpipe"));
  CHECK(has(r.output, "brdfgen verify: profile ue4, precision relaxed, device llvmpipe"));
  CHECK(has(r.output, "\nfp16: shaderFloat16 yes; 16-bit storage buffers yes,"));
  CHECK(has(r.output,
            "\nexact ops: exact-op mode has no relaxed form (each operation may be fp16 or fp32: no bits to agree on); "
            "the exact-op backends are skipped\n"));
  const nlohmann::json j = nlohmann::json::parse(test::read_file(json));
  REQUIRE(j["runs"].size() == 2);
  CHECK_FALSE(j["runs"][0].contains("precision"));  // fp32: the JSON it always had
  CHECK(j["runs"][1]["precision"] == "relaxed");
  CHECK(j["runs"][1]["fp16"]["shader_float16"] == true);
  CHECK(j["runs"][1]["skipped_backends"] == 0);
}

TEST_CASE("verify_precision_cli_test: an unknown or repeated precision is one line and exit status 2") {
  auto unknown = brdfgen({"verify", "--precision", "fp8"});
  CHECK(unknown.status == 2);
  CHECK(unknown.output ==
        "brdfgen: error: --precision: unknown value 'fp8' (expected fp32, fp16 or relaxed) (see brdfgen --help)\n");
  auto twice = brdfgen({"verify", "--precision", "fp16,relaxed,fp16"});
  CHECK(twice.status == 2);
  CHECK(twice.output == "brdfgen: error: --precision names 'fp16' twice\n");
}
