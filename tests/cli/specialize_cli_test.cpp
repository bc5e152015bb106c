// tests/cli/specialize_cli_test.cpp — `--specialize` on a sample scene: Gotanda's roughness guards removed
// over CompareRoughness's [0, 0.5] and listed in manifest.json with why, an empty list for the other terms,
// the guards gone from the emitted GLSL, and verify --scene --specialize passing with its comparison lines.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"

using namespace brdf;
using test::brdfgen;
using test::has;

namespace {
const std::string kScene = test::source_path("tests/fixtures/scenes/CompareRoughness.gltf");
const std::string kProfile = test::source_path("tests/fixtures/profiles/unreal_gotanda.json");
}  // namespace

TEST_CASE("specialize_cli_test: emit --scene --specialize lists each removal in manifest.json and drops it") {
  test::TempDir dir;
  const std::string out = dir.path.string() + "/";
  auto r = brdfgen({"emit", "--scene", kScene, "--profile", kProfile, "--specialize", "--target", "glsl", "-o", out});
  REQUIRE(r.status == 0);
  CHECK(has(r.output,
            "specialized Diffuse_Gotanda(float3,float,float,float,float): min((2 * a), 1) -> (2 * a): "
            "(2 * a) in [-0, 0.5] is never above 1 over the scene\n"));
  // Every material is a dielectric (metallic 0) of ior 1.5: F0 is 0.04 throughout, so F_Schlick's
  // saturate(50 * SpecularColor.y) is 1 (50 * float(0.04) = 1.99999996).
  CHECK(has(r.output,
            "specialized F_Schlick(float3,float): saturate((50 * SpecularColor.y)) -> 1: it takes the one value 1 "
            "over the scene\n"));
  CHECK(has(r.output, "specialized 5 terms: 3 changes\n"));
  const auto manifest = nlohmann::json::parse(test::read_file(out + "manifest.json"));
  size_t gotanda = 0;
  for (const auto& t : manifest["terms"]) {
    INFO(t["name"]);
    REQUIRE(t.contains("specialized"));
    if (t["name"] == "F_Schlick") {
      REQUIRE(t["specialized"].size() == 1);
      CHECK(t["specialized"][0]["removed"] == "saturate((50 * SpecularColor.y)) -> 1");
      CHECK(t["specialized"][0]["why"] == "it takes the one value 1 over the scene");
      continue;
    }
    if (t["name"] != "Diffuse_Gotanda") {
      CHECK(t["specialized"] == nlohmann::json::array());
      continue;
    }
    ++gotanda;
    REQUIRE(t["specialized"].size() == 2);
    CHECK(t["specialized"][0]["signature"] ==
          "float3 Diffuse_Gotanda(float3 DiffuseColor, float Roughness, float NoV, float NoL, float VoH)");
    CHECK(t["specialized"][0]["removed"] == "min((2 * a), 1) -> (2 * a)");
    CHECK(t["specialized"][1]["removed"] == "max((1 - (2 * a)), 0) -> (1 - (2 * a))");
    CHECK(t["specialized"][1]["why"] == "(1 - (2 * a)) in [0.5, 1] is never below 0 over the scene");
  }
  CHECK(gotanda == 1);
  const std::string specialized = test::read_file(out + "brdf.glsl");
  CHECK_FALSE(has(specialized, "max("));
  CHECK_FALSE(has(specialized, "min("));
  // Without --specialize the guards are there.
  REQUIRE(brdfgen({"emit", "--scene", kScene, "--profile", kProfile, "--target", "glsl", "-o", out}).status == 0);
  const std::string plain = test::read_file(out + "brdf.glsl");
  CHECK(has(plain, "max("));
  CHECK(has(plain, "min("));
  CHECK(nlohmann::json::parse(test::read_file(out + "manifest.json"))["terms"][0].contains("specialized") == false);
}

TEST_CASE("specialize_cli_test: verify --scene --specialize verifies the specialized terms and compares them") {
  test::TempDir dir;
  const std::string json = (dir.path / "run.json").string();
  auto r = brdfgen(
      {"verify", "--scene", kScene, "--profile", kProfile, "--specialize", "--samples", "2048", "--json", json});
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(has(r.output, "5 terms: 5 passed, 0 failed"));
  CHECK(has(r.output, "specialization Diffuse_Gotanda(float3,float,float,float,float): pass ("));
  CHECK(has(r.output, "samples inside the ranges agree bit for bit with the unspecialized term)"));
  const auto j = nlohmann::json::parse(test::read_file(json));
  REQUIRE(j["specialization"].size() == 5);
  CHECK(j["specialization"][0]["term"] == "Diffuse_Gotanda(float3,float,float,float,float)");
  for (const auto& c : j["specialization"]) {
    CHECK(c["verdict"] == "pass");
    CHECK(c["differing"] == 0);
    CHECK(c["compared"].get<size_t>() > 1024);
  }
  // A shard compares only its own terms (positions 1 and 3 of 5 for 1/2).
  auto shard = brdfgen({"verify", "--scene", kScene, "--profile", kProfile, "--specialize", "--samples", "256",
                        "--shard", "1/2", "--json", json});
  CHECK(shard.status == 0);
  const auto js = nlohmann::json::parse(test::read_file(json));
  REQUIRE(js["specialization"].size() == 2);
  CHECK(js["specialization"][0]["term"] == j["specialization"][1]["term"]);
  CHECK(js["specialization"][1]["term"] == j["specialization"][3]["term"]);
}

TEST_CASE("specialize_cli_test: --specialize needs --scene") {
  auto r = brdfgen({"emit", "--specialize", "-o", "/dev/null"});
  CHECK(r.status == 2);
  CHECK(has(r.output, "--specialize requires --scene"));
}
