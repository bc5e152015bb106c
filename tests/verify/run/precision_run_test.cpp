// tests/verify/run/precision_run_test.cpp — `brdfgen verify --precision fp16|relaxed` on lavapipe: every term
// of ue4 and ue5 in relaxed and in fp16 (2^16 random inputs plus the extreme set, validation on), a fault only
// fp16 exposes (a kernel computed in float judged by the fp16 rules), and a device without shaderFloat16,
// whose fp16 GPU backends are skipped and counted, never passed. BRDFGEN_TEST_SAMPLES lowers the sample count
// (the sanitizer preset sets it).
#include <doctest/doctest.h>
#include <cstdlib>
#include <string>
#include <vector>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"
#include "verify/run/precision_rules.h"
#include "verify/run/run_cache.h"

using namespace brdf;

namespace {

size_t test_samples() {
  const char* s = std::getenv("BRDFGEN_TEST_SAMPLES");
  return s ? std::strtoull(s, nullptr, 10) : size_t{1} << 16;
}

// Every term of ue4 and of ue5 in |precision| (a term the same in both runs once: the cache), validation on.
std::vector<verify::RunResult> run_both_profiles(spec::Precision precision) {
  verify::RunCache cache;
  std::vector<verify::RunResult> runs;
  for (spec::Profile profile : {spec::Profile::Ue4, spec::Profile::Ue5}) {
    verify::VerifyOptions o;
    o.profile = profile;
    o.precision = precision;
    o.terms = spec::terms_in_profile(profile);
    o.samples = test_samples();
    o.validation = true;
    o.cache = &cache;
    runs.push_back(verify::run_conformance(o));
  }
  return runs;
}

void check_all_pass(const std::vector<verify::RunResult>& runs, spec::Precision precision) {
  for (const verify::RunResult& r : runs) {
    CAPTURE(verify::format_table(r));
    MESSAGE(verify::format_times(r));
    CHECK(r.precision == precision);
    CHECK(r.validation_messages.empty());
    CHECK_FALSE(r.gpu_skipped);  // lavapipe has shaderFloat16
    for (const verify::TermResult& t : r.terms) {
      CAPTURE(t.key);
      REQUIRE(t.backends.size() == 12);
      for (const verify::BackendResult& b : t.backends) {
        CAPTURE(b.backend);
        // The exact-op backends are skipped in relaxed (no bits to agree on) and run in fp16 (lavapipe's
        // half operations are correctly rounded), and the C++ is skipped in fp16 while the float C++ would
        // stand in for brdf::half; every other one ran.
        const bool exact_op = b.backend.find("exact-op") != std::string::npos;
        CHECK(b.skipped == ((exact_op && precision == spec::Precision::Relaxed) ||
                            (b.backend == "cpp" && verify::cpp_stands_in(precision))));
        CHECK(b.pass);
      }
    }
    CHECK(r.pass);
  }
}

}  // namespace

TEST_CASE("precision_run_test: every term of ue4 and ue5 passes in relaxed precision on lavapipe, validation on") {
  check_all_pass(run_both_profiles(spec::Precision::Relaxed), spec::Precision::Relaxed);
}

// (Fails today on ue5's Vis_SmithJointAniso in HLSL: glslang 12 folds HLSL length() of a half3 to 0, so the
// four HLSL variants return inf; GLSL passes. README, "--precision".)
TEST_CASE("precision_run_test: every term of ue4 and ue5 passes in fp16 on lavapipe, validation on") {
  check_all_pass(run_both_profiles(spec::Precision::Fp16), spec::Precision::Fp16);
}

TEST_CASE("precision_run_test: a kernel computed in float is caught by the fp16 rules, and passes the fp32 ones") {
  // The fault: the GPU library is the float emission, whatever the precision asked (an emitter that ignored
  // --precision, or every literal and operation left unrounded to half).
  auto as_float = [](const spec::TermInfo& info, verify::ShaderLanguage l, verify::Form form, std::string) {
    emit::EmitOptions o{l == verify::ShaderLanguage::Glsl ? emit::Target::Glsl : emit::Target::Hlsl, spec::Profile::Ue5,
                        emit::Frame::Standalone, form != verify::Form::Shipped};
    return emit::emit_terms(spec::find_terms(spec::Profile::Ue5, info.name), o);
  };
  verify::VerifyOptions o;
  o.profile = spec::Profile::Ue5;
  o.terms = spec::find_terms(spec::Profile::Ue5, "D_Beckmann");
  o.samples = 256;
  o.exact_ops = false;
  o.mutate_source = as_float;
  o.precision = spec::Precision::Fp32;
  const verify::RunResult fp32 = verify::run_conformance(o);
  CAPTURE(verify::format_table(fp32));
  CHECK(fp32.pass);

  o.precision = spec::Precision::Fp16;
  const verify::RunResult fp16 = verify::run_conformance(o);
  const std::string table = verify::format_table(fp16);
  CAPTURE(table);
  REQUIRE(fp16.terms.size() == 1);
  CHECK_FALSE(fp16.pass);
  for (const verify::BackendResult& b : fp16.terms[0].backends) {
    CAPTURE(b.backend);
    if (b.backend.find("/pinned/") == std::string::npos) continue;
    CHECK_FALSE(b.pass);
    REQUIRE_FALSE(b.reproducers.empty());
    // Half inputs (2^-14 and 1 + 2^-9, a half ULP above 1): the exact value overflows half, so the fp16
    // rules allow only inf; the float kernel returns 2.6761447e+31.
    CHECK(b.reproducers.back().find("shrunk: brdfgen verify --api ue5 --terms D_Beckmann --precision fp16 --seed 1") !=
          std::string::npos);
    CHECK(b.reproducers.back().find("a2=0x38800000 (6.1035156e-05) NoH=0x3f804000 (1.0019531)") != std::string::npos);
    CHECK(b.reproducers.back().find("=0x73a8e373 (2.6761447e+31)") != std::string::npos);
    CHECK(b.reproducers.back().find("exact=0x7f800000 (inf) allowed=[0x7f800000 (inf), 0x7f800000 (inf)]") !=
          std::string::npos);
  }
}

TEST_CASE("precision_run_test: a device without shaderFloat16 skips the fp16 GPU backends and counts them") {
  verify::VerifyOptions o;
  o.terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  o.samples = 256;
  o.precision = spec::Precision::Fp16;
  o.fp16_support = verify::Fp16Support{};  // a device with no half-precision feature at all
  const verify::RunResult r = verify::run_conformance(o);
  const std::string table = verify::format_table(r);
  CAPTURE(table);
  CHECK(r.gpu_skipped);
  CHECK(r.skipped_backends == 8);
  REQUIRE(r.terms.size() == 1);
  for (const verify::BackendResult& b : r.terms[0].backends) {
    CAPTURE(b.backend);
    // The C++ needs no device, but is skipped while the float C++ stands in for the fp16 one; exact-op is
    // skipped in fp16 anyway.
    CHECK(b.skipped == (b.backend != "cpp" || verify::cpp_stands_in(spec::Precision::Fp16)));
  }
  CHECK(table.find("\nfp16: the device has no shaderFloat16, so the fp16 GPU backends are skipped (16-bit storage "
                   "buffers no, uniform buffers no, push constants no, input/output no; fp16 float controls not "
                   "reported)\n") != std::string::npos);
  CHECK(table.find("1 terms: 1 passed, 0 failed; 8 GPU backends skipped (no shaderFloat16), not passed\n") !=
        std::string::npos);
  const nlohmann::json j = verify::to_json(r);
  CHECK(j["precision"] == "fp16");
  CHECK(j["fp16"]["shader_float16"] == false);
  CHECK(j["gpu_skipped"] == true);
  CHECK(j["skipped_backends"] == 8);
  const bool cpp_skipped = verify::cpp_stands_in(spec::Precision::Fp16);
  CHECK(verify::to_junit(r).find(cpp_skipped ? "skipped=\"12\"" : "skipped=\"11\"") !=
        std::string::npos);  // 8 GPU + 3 exact-op (+ the C++)

  // The same device in relaxed precision runs everything but exact-op: relaxed code needs no fp16.
  o.precision = spec::Precision::Relaxed;
  const verify::RunResult relaxed = verify::run_conformance(o);
  CHECK_FALSE(relaxed.gpu_skipped);
  CHECK(relaxed.skipped_backends == 0);
  CHECK(relaxed.pass);
}
