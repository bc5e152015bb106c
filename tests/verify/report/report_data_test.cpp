// tests/verify/report/report_data_test.cpp — verify/report/report_data.h on lavapipe, one term, few samples: fp16 on a
// device that stands for one without shaderFloat16 marks the GPU rows and the device time skipped (the C++ still
// runs, the kernels are still compiled and costed); fp16 and relaxed take the half evaluation's model error, fp32
// the double one.
#include "verify/report/report_data.h"

#include <doctest/doctest.h>

#include "spec/registry.h"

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

TEST_CASE("report_data_test: model error in fp32 (double) and fp16 (half semantics); relaxed takes fp16's") {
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
