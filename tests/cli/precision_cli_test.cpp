// tests/cli/precision_cli_test.cpp — brdfgen emit --precision: a comma list into a directory (one file per
// target and precision), its one-line errors with status 2, and fp32 output unchanged by the option.
#include <doctest/doctest.h>

#include <filesystem>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"

using namespace brdf;
using test::brdfgen;
using test::has;
namespace fs = std::filesystem;

TEST_CASE("precision_cli_test: a bad --precision, relaxed C++ and relaxed exact ops are one line with status 2") {
  auto bad = brdfgen({"emit", "--precision", "fp8"});
  CHECK(bad.status == 2);
  CHECK(bad.output ==
        "brdfgen: error: --precision: unknown value 'fp8' (expected fp32, fp16 or relaxed) (see brdfgen --help)\n");
  auto cpp = brdfgen({"emit", "--target", "cpp", "--precision", "relaxed"});
  CHECK(cpp.status == 2);
  CHECK(cpp.output ==
        "brdfgen: error: --precision relaxed --target cpp: C++ has no relaxed type (emit C++ in fp32 or fp16)\n");
  auto exact = brdfgen({"emit", "--target", "glsl", "--precision", "fp16,relaxed", "--exact-ops"});
  CHECK(exact.status == 2);
  CHECK(exact.output ==
        "brdfgen: error: --exact-ops --precision relaxed: exact-op mode has no relaxed form (a device may compute "
        "each relaxed operation in fp16 or fp32: there are no bits to agree on)\n");
  auto several = brdfgen({"emit", "--target", "glsl", "--precision", "fp32,fp16"});
  CHECK(several.status == 2);
  CHECK(several.output == "brdfgen: error: several --precision values need -o DIRECTORY\n");
}

TEST_CASE("precision_cli_test: a comma list writes one file per target and precision, fp32 is the default") {
  test::TempDir dir;
  auto r = brdfgen({"emit", "--target", "hlsl,glsl", "--precision", "fp32,fp16,relaxed", "--terms", "D_GGX", "-o",
                    dir.path.string()});
  REQUIRE(r.status == 0);
  for (const char* f :
       {"brdf.ush", "brdf.glsl", "brdf_fp16.ush", "brdf_fp16.glsl", "brdf_relaxed.ush", "brdf_relaxed.glsl"}) {
    CAPTURE(f);
    CHECK(fs::exists(dir.path / f));
    CHECK(r.output.find((dir.path / f).string() + " (1 terms, ") != std::string::npos);
  }
  CHECK(test::read_file((dir.path / "brdf_fp16.glsl").string()).find("float16_t D_GGX(float16_t Roughness") !=
        std::string::npos);
  // The default is fp32, and asking for it changes nothing.
  CHECK(brdfgen({"emit", "--terms", "D_GGX"}).output ==
        brdfgen({"emit", "--terms", "D_GGX", "--precision", "fp32"}).output);
  CHECK(test::read_file((dir.path / "brdf.ush").string()) == brdfgen({"emit", "--terms", "D_GGX"}).output);
}
