// tests/cli/report_cli_test.cpp — `brdfgen report` end to end on lavapipe: the files it writes and what is in
// them, --strict on a term with an unstable in-domain finding, --precision fp32,fp16,relaxed, and its usage and
// output errors. (The whole report, every term in fp32 and fp16: tests/verify/report/report_data_test.cpp.)
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"

using namespace brdf;
using test::brdfgen;
using test::has;

TEST_CASE("report_cli_test: D_GGX (with D_GGX_Stable beside it) and Vis_Neumann: page, Markdown, JSON, charts") {
  test::TempDir dir;
  const std::string out = (dir.path / "r").string();
  const std::vector<std::string> args = {
      "report", "--terms", "D_GGX,Vis_Neumann", "--samples", "2048", "--no-cpu-timing", "--out", out};
  auto r = brdfgen(args);
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "report: 3 terms on llvmpipe"));  // D_GGX, its stable variant, Vis_Neumann
  CHECK(has(r.output, "wrote " + out + "/report.html\n"));
  for (const char* f : {"report.html", "report.md", "report.json", "ndf.svg", "visibility.svg"})
    CHECK_MESSAGE(std::filesystem::exists(out + "/" + f), f);
  const auto j = nlohmann::json::parse(test::read_file(out + "/report.json"));
  REQUIRE(j["terms"].size() == 3);
  CHECK(j["terms"][0]["term"] == "D_GGX(float,float)");
  CHECK(j["terms"][1]["term"] == "D_GGX_Stable(float,float)");
  CHECK(j["terms"][0]["cost"]["glsl"] == 11);  // tests/verify/device/spirv_cost_test.cpp works it out
  CHECK(j["terms"][0]["device_time_ns"]["timestamps"] == true);
  CHECK(j["terms"][2]["model"]["model"] == "Vis_SmithJoint");
  bool zero_over_zero = false, fixed = false;
  for (const auto& f : j["findings"]) {
    zero_over_zero = zero_over_zero || (f["term"] == "D_GGX(float,float)" && f["kind"] == "nan" &&
                                        f["classification"] == "ill-conditioned" && f["inputs"]["Roughness"] == 0.0);
    // The overflow at roughness 2^-14, NoH = 1: D_GGX_Stable's sweep over the region finds it stable.
    if (f["term"] == "D_GGX(float,float)" && f["kind"] == "inf" && f["classification"] == "unstable")
      fixed = f["stable_variant"] == "D_GGX_Stable";
  }
  CHECK(zero_over_zero);
  CHECK(fixed);
  const std::string md = test::read_file(out + "/report.md");
  CHECK(has(md, "| term | api | precision | backend | max ULP | p99.9 ULP | mean ULP | bits | extreme bits |"));
  CHECK(has(md, "| D_GGX(float,float) | ue4 | fp32 | glsl/shipped/optimized | "));
  CHECK(has(md, "| D_GGX_Stable(float,float) (stable variant of D_GGX) | ue4 | fp32 | glsl/shipped/optimized | "));
  CHECK(has(md, "| samples | stable variant |"));
  CHECK(has(md, "lavapipe runs on this machine's CPU"));
  const std::string html = test::read_file(out + "/report.html");
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(has(html, "<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_FALSE(has(html, "<script src"));  // nothing fetched: one self-contained file
  CHECK_FALSE(has(html, "<link "));
  // Each family in its own section; under its table, the per-term paragraph (verify/report/term_summary.h) and
  // why a term has no model error.
  CHECK(has(html, "<section class=\"family\" id=\"family-ndf\">\n<h2>ndf</h2>\n<svg"));
  CHECK(has(html, "<h3>Where it breaks</h3>\n<p class=\"summary\">D_GGX(float,float) breaks in "));
  CHECK(has(html,
            "<p class=\"model-note\">No model error (\"-\"): D_GGX(float,float): no reference model "
            "in the spec; D_GGX_Stable(float,float): no reference model in the spec.</p>"));
  CHECK(has(md, "\n### Where it breaks\n\nD_GGX(float,float) breaks in "));
  // --strict: D_GGX's underflow at roughness 2^-14 (inf where the exact value is 2.3e16) is unstable in domain.
  std::vector<std::string> strict = args;
  strict.push_back("--strict");
  CHECK(brdfgen(strict).status == 1);
}

TEST_CASE("report_cli_test: an unknown or repeated precision, and an output it cannot write") {
  auto r = brdfgen({"report", "--precision", "fp64", "--terms", "D_GGX"});
  CHECK(r.status == 2);
  CHECK(has(r.output, "--precision: unknown value 'fp64' (expected fp32, fp16 or relaxed)"));
  auto twice = brdfgen({"report", "--precision", "fp16,fp32,fp16", "--terms", "D_GGX"});
  CHECK(twice.status == 2);
  CHECK(has(twice.output, "--precision names 'fp16' twice"));
  test::TempDir dir;
  const std::string file = (dir.path / "plain").string();
  { std::ofstream(file) << "x"; }
  auto w = brdfgen({"report", "--terms", "Vis_Implicit", "--samples", "64", "--no-cpu-timing", "--out", file});
  CHECK(w.status == 4);
  CHECK(has(w.output, file + ": cannot create the directory"));
}

TEST_CASE("report_cli_test: --scene reports only the terms the scene needs, in its profile's API") {
  test::TempDir dir;
  const std::string out = (dir.path / "r").string();
  auto r = brdfgen({"report", "--scene", test::source_path("tests/fixtures/scenes/CompareRoughness.gltf"), "--samples",
                    "1024", "--no-cpu-timing", "--out", out});
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "profile unreal (ue5): 4 terms needed"));
  const auto j = nlohmann::json::parse(test::read_file(out + "/report.json"));
  std::vector<std::string> terms;
  for (const auto& t : j["terms"]) {
    terms.push_back(t["term"]);
    CHECK(t["api"] == "ue5");
  }
  CHECK(terms == std::vector<std::string>{"Diffuse_Lambert(float3)", "D_GGX(float,float)",
                                          "Vis_SmithJointApprox(float,float,float)", "F_Schlick(float3,float)",
                                          "F_Schlick(float3,float3,float)"});
  auto bad =
      brdfgen({"report", "--scene", test::source_path("tests/fixtures/scenes/CompareRoughness.gltf"), "--api", "ue4"});
  CHECK(bad.status == 2);
  CHECK(has(bad.output, "--api excludes --scene"));
}

TEST_CASE("report_cli_test: --precision fp32,fp16,relaxed: a row per precision, half ULPs, the time split") {
  test::TempDir dir;
  const std::string out = (dir.path / "r").string();
  auto r = brdfgen({"report", "--terms", "D_GGX", "--variant", "shipped", "--precision", "fp32,fp16,relaxed",
                    "--samples", "1024", "--no-cpu-timing", "--out", out});
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "report: 3 terms on llvmpipe"));
  CHECK(has(r.output, " in fp32, fp16, relaxed;"));
  CHECK(has(r.output, "\ntime: conformance "));
  CHECK(has(r.output, " s, render "));
  CHECK(has(r.output, " s (model and sweep: thread-seconds"));
  const auto j = nlohmann::json::parse(test::read_file(out + "/report.json"));
  REQUIRE(j["terms"].size() == 3);
  std::vector<std::string> precisions, units;
  for (const auto& t : j["terms"]) precisions.push_back(t["precision"]), units.push_back(t["ulp"]);
  CHECK(precisions == std::vector<std::string>{"fp32", "fp16", "relaxed"});
  CHECK(units == std::vector<std::string>{"float", "half", "half"});
  // The fp16 kernel is another program than the fp32 one: 16-bit arithmetic has its own static cost.
  CHECK(j["terms"][1]["cost"]["glsl"] != nullptr);
  CHECK(j["terms"][1]["device_time_ns"]["timestamps"] == true);
  bool fp16_finding = false;
  for (const auto& f : j["findings"]) fp16_finding = fp16_finding || f["precision"] == "fp16";
  CHECK(fp16_finding);
  const std::string md = test::read_file(out + "/report.md");
  CHECK(has(md, "| D_GGX(float,float) | ue4 | fp16 | glsl/shipped/optimized | "));
  CHECK(has(md, "| D_GGX(float,float) | ue4 | relaxed | cpp | "));
  const std::string svg = test::read_file(out + "/ndf.svg");
  CHECK(has(svg, ">D_GGX fp16</text>"));
  CHECK(has(svg, ">D_GGX relaxed</text>"));
}

// The split-sum model the environment approximations are measured against, written as a table an engine can
// load: PreIntegratedGF.dds, 128 x 128 R32G32_FLOAT (u = NoV, v = Roughness), only when such a term is reported.
TEST_CASE("report_cli_test: an environment approximation writes PreIntegratedGF.dds, others do not") {
  test::TempDir dir;
  const std::string out = (dir.path / "r").string(), other = (dir.path / "o").string();
  auto r = brdfgen({"report", "--terms", "EnvBRDFApproxNonmetal", "--samples", "256", "--no-cpu-timing", "--out", out});
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(has(r.output, "wrote " + out + "/PreIntegratedGF.dds"));
  const std::string dds = test::read_file(out + "/PreIntegratedGF.dds");
  REQUIRE(dds.size() == 4 + 124 + 20 + 128 * 128 * 8);  // magic, DDS_HEADER, DX10 header, the texels
  CHECK(dds.substr(0, 4) == "DDS ");
  auto texel = [&](int i, int j, int c) {
    float v;
    std::memcpy(&v, dds.data() + 148 + (static_cast<size_t>(j) * 128 + i) * 8 + c * 4, sizeof v);
    return v;
  };
  // Near the mirror (Roughness 0.5/128) at NoV = 127.5/128: A -> 1 - (1 - NoV)^5 = 1, B -> (1 - NoV)^5 = 0.
  CHECK(texel(127, 0, 0) > 0.99f);
  CHECK(texel(127, 0, 1) < 0.01f);
  // Every texel a directional albedo: A, B >= 0 and A + B <= 1 (up to the integration's noise).
  size_t bad = 0;
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i)
      bad += !(texel(i, j, 0) >= 0 && texel(i, j, 1) >= 0 && texel(i, j, 0) + texel(i, j, 1) <= 1.001f);
  CHECK(bad == 0);
  auto d = brdfgen({"report", "--terms", "Vis_Neumann", "--samples", "256", "--no-cpu-timing", "--out", other});
  REQUIRE(d.status == 0);
  CHECK_FALSE(std::filesystem::exists(other + "/PreIntegratedGF.dds"));
}
