// tests/verify/report/report_data_test.cpp — verify/report/report_data.h on lavapipe, one term, few samples: fp16 on a
// device that stands for one without shaderFloat16 marks the GPU rows and the device time skipped (the C++ still
// runs, the kernels are still compiled and costed); fp16 and relaxed take the half evaluation's model error, fp32
// the double one; and the whole report, every term of both profiles in fp32 and fp16, gathered and rendered, its
// forms agreeing ([release only]: 10 to 25 s on lavapipe; the asan test preset leaves it out).
#include "verify/report/report_data.h"

#include <doctest/doctest.h>

#include "spec/registry.h"
#include "tests/support/xml_check.h"
#include "verify/report/report_render.h"

using namespace brdf;
using namespace brdf::verify;

namespace {
ReportOptions options(const char* term, std::vector<spec::Precision> precisions) {
  ReportOptions o;
  o.terms = {{spec::find_terms(spec::Profile::Ue4, term).at(0)}};
  o.precisions = std::move(precisions);
  o.samples = 256;
  o.cpu_timing = false;
  o.timing_elements = 4096;
  o.timing_runs = 1;
  o.model_samples = 256;
  return o;
}
}  // namespace

TEST_CASE("report_data_test: fp16 without shaderFloat16: GPU rows and device time skipped, the C++ measured") {
  ReportOptions o = options("D_GGX", {spec::Precision::Fp16});
  o.fp16_support = Fp16Support{};  // no shaderFloat16
  const ReportData r = gather_report(o);
  REQUIRE(r.terms.size() == 1);
  const TermData& t = r.terms[0];
  CHECK(t.precision == spec::Precision::Fp16);
  CHECK(t.device_skipped == "no shaderFloat16 on the device");
  CHECK(t.glsl_cost.weighted > 0);  // compiled and costed all the same
  size_t gpu = 0;
  for (const BackendError& b : t.backends) {
    CAPTURE(b.backend);
    if (b.backend == "cpp") {
      CHECK(b.skipped == "");
      CHECK(b.in_domain.count > 200);  // it ran: most of the 256 random inputs are in domain
    } else if (b.backend.find("exact-op") == std::string::npos) {
      CHECK(b.skipped == "no shaderFloat16 on the device");
      ++gpu;
    }
  }
  CHECK(gpu == 8);  // glsl and hlsl, pinned and shipped, emitted and optimized
}

TEST_CASE("report_data_test: model error in fp32 (double) and fp16 (half semantics), relaxed taking fp16's") {
  const ReportData r =
      gather_report(options("Vis_Schlick", {spec::Precision::Fp32, spec::Precision::Fp16, spec::Precision::Relaxed}));
  REQUIRE(r.terms.size() == 3);
  REQUIRE(r.terms[0].model);
  REQUIRE(r.terms[1].model);
  REQUIRE(r.terms[2].model);
  CHECK(r.terms[0].model->max_abs != r.terms[1].model->max_abs);
  CHECK(r.terms[2].model->max_abs == r.terms[1].model->max_abs);
  CHECK(r.terms[1].model->max_abs == model_error(*r.terms[1].term, 256, 1, spec::Precision::Fp16)->max_abs);
  CHECK(r.times.conformance > 0);
  CHECK(r.times.total >= r.times.conformance);
}

TEST_CASE("report_data_test: every term of both profiles in fp32 and fp16, gathered and rendered [release only]") {
  ReportOptions o = options("D_GGX", {spec::Precision::Fp32, spec::Precision::Fp16});
  o.profiles = {spec::Profile::Ue4, spec::Profile::Ue5};
  o.terms = {spec::terms_in_profile(spec::Profile::Ue4), spec::terms_in_profile(spec::Profile::Ue5)};
  const ReportData r = gather_report(o);
  const size_t terms = o.terms[0].size() + o.terms[1].size();
  REQUIRE(r.terms.size() == 2 * terms);
  std::map<std::string, size_t> points;  // per family: the chart backends that ran
  for (size_t i = 0; i < r.terms.size(); ++i) {
    const TermData& t = r.terms[i];
    CAPTURE(t.key);
    CHECK(t.precision == (i < terms ? spec::Precision::Fp32 : spec::Precision::Fp16));
    CHECK(t.device_skipped == "");  // lavapipe has shaderFloat16
    if (t.key == "D_GGX(float,float)" && t.profile == spec::Profile::Ue4 && t.precision == spec::Precision::Fp32)
      CHECK(t.glsl_cost.weighted == 11);  // tests/verify/device/spirv_cost_test.cpp works it out
    for (const char* name : kChartBackends)
      for (const BackendError& b : t.backends)
        if (b.backend == name && b.skipped.empty()) ++points[std::string(spec::to_string(t.term->info.family))];
  }
  const nlohmann::ordered_json j = report_json(r);
  CHECK(j["terms"].size() == 2 * terms);
  const std::map<std::string, std::string> charts = family_charts(r);
  CHECK(charts.size() == points.size());
  const std::string md = report_markdown(r), html = report_html(r);
  for (const auto& [family, svg] : charts) {
    CAPTURE(family);
    CHECK(test::xml_problem(svg) == "");
    size_t drawn = 0;
    for (size_t at = svg.find("<g class=\"point\">"); at != std::string::npos;
         at = svg.find("<g class=\"point\">", at + 1))
      ++drawn;
    CHECK(drawn == points[family]);
    CHECK(html.find(svg) != std::string::npos);  // the page inlines the same chart
    CHECK(md.find("![" + family + " chart](" + family + ".svg)") != std::string::npos);
  }
}
