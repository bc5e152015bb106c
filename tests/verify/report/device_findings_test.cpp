// tests/verify/report/device_findings_test.cpp — verify/report/device_findings.h: a run's waived samples become
// one `device` finding per backend (its worst sample, the waived count, the deviation that covered it), and a
// real conformance run of F_SchlickSG on lavapipe meets the built-in exp2 deviation and reports it so.
#include "verify/report/device_findings.h"

#include <doctest/doctest.h>

#include "spec/registry.h"
#include "verify/device/vulkan_context.h"

using namespace brdf;

TEST_CASE("device_findings_test: waived samples as one finding per backend, the worst sample kept") {
  const spec::Term& t = *spec::find_terms(spec::Profile::Ue4, "Vis_Kelemen").at(0);
  verify::TermResult run;
  run.key = t.info.key();
  verify::BackendResult clean, waived;
  clean.backend = "glsl/pinned/emitted";
  waived.backend = "hlsl/shipped/optimized";
  waived.waived = 7;
  verify::DeviceDeviation d;
  d.driver = "llvmpipe", d.op = ir::Op::Exp2, d.lo = -0.25, d.hi = -0.125, d.excess_ulp = 0.5, d.source = "built-in";
  verify::Waiver near, far;
  near.entries = far.entries = {d};
  near.inputs = {0.5f}, near.value = {1.0f}, near.exact = {std::nextafter(1.0f, 2.0f)};
  far.inputs = {0.25f}, far.value = {2.0f}, far.exact = {std::nextafter(std::nextafter(2.0f, 3.0f), 3.0f)};
  waived.waivers = {near, far};
  run.backends = {clean, waived};
  const std::vector<verify::Finding> fs = verify::device_findings(t.info, run);
  REQUIRE(fs.size() == 1);
  const verify::Finding& f = fs[0];
  CHECK(f.kind == verify::FindingKind::Device);
  CHECK(f.classification == verify::Classification::Device);
  CHECK(f.backend == "hlsl/shipped/optimized");
  CHECK(f.samples == 7);
  CHECK(f.inputs == std::vector<float>{0.25f});  // the farther of the two: 2 ULP
  CHECK(f.ulp == 2);
  CHECK(f.lo == std::vector<float>{0.25f});
  CHECK(f.hi == std::vector<float>{0.5f});
  CHECK(f.names == std::vector<std::string>{"VoH"});
  CHECK(f.note == "exp2 on [-0.25, -0.125] (up to 0.5 ULP past its Vulkan bound; built-in)");
}

// A planted device fault: F_SchlickSG's GLSL computes exp2 about 84 ULP low, and a deviation entry (as a user's
// --deviations file gives it) covers exp2 there. The run waives the failing samples, and the report's finding
// says so: the run's own inputs, GPU value and exact value, the entry, the backend.
TEST_CASE("device_findings_test: a run that meets a known exp2 deviation gives a device finding with its sample") {
  verify::VerifyOptions o;
  o.profile = spec::Profile::Ue4;
  o.terms = spec::find_terms(spec::Profile::Ue4, "F_SchlickSG");
  o.samples = 2048;
  o.exact_ops = false;
  o.mutate_source = [](const spec::TermInfo&, verify::ShaderLanguage lang, verify::Form, std::string text) {
    if (lang != verify::ShaderLanguage::Glsl) return text;
    for (size_t at = text.find("exp2("); at != std::string::npos; at = text.find("exp2(", at + 16))
      text.insert(at, "0.99999 * ");
    return text;
  };
  verify::VulkanContext ctx;
  verify::DeviceDeviation d;
  d.driver = ctx.device_info().driver_name;
  d.op = ir::Op::Exp2, d.lo = -13, d.hi = 0, d.excess_ulp = 200, d.note = "planted", d.source = "test";
  o.deviations = {d};
  const verify::RunResult r = verify::run_conformance(o);
  REQUIRE(r.terms.size() == 1);
  const std::vector<verify::Finding> fs = verify::device_findings(o.terms[0]->info, r.terms[0]);
  REQUIRE_FALSE(fs.empty());
  for (const verify::Finding& f : fs) {
    CAPTURE(f.backend);
    CHECK(f.backend.starts_with("glsl/"));
    CHECK(f.kind == verify::FindingKind::Device);
    CHECK(f.note == "exp2 on [-13, 0] (up to 200 ULP past its Vulkan bound; test)");
    CHECK(f.samples > 0);
    REQUIRE(f.inputs.size() == 4);  // SpecularColor.xyz, VoH
    CHECK(f.ulp > 10);              // the planted factor, not rounding
    CHECK(f.value != f.exact);
  }
}
