// tests/verify/exact_op_fp16_test.cpp — exact-op mode in fp16 on lavapipe: the fp16 probe of + - * / sqrt
// and the comparisons, the exact-op GLSL and HLSL of pow and exp terms (D_Blinn, F_SchlickSG,
// EnvBRDFApprox) equal to the fp16 exact-op C++ bit for bit, and a planted fault only the fp16 exact-op
// mode catches: one coefficient of the half exp2 polynomial one half ULP off in the GLSL text, which the
// fp16 Vulkan interval of the pinned variants (exp2, pow: many half ULPs) hides.
#include <doctest/doctest.h>

#include <regex>

#include "spec/registry.h"
#include "verify/device/op_probe.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"

using namespace brdf;

namespace {
const verify::BackendResult& backend(const verify::TermResult& t, const std::string& name) {
  for (const verify::BackendResult& b : t.backends)
    if (b.backend == name) return b;
  FAIL("no backend " << name);
  return t.backends[0];
}

verify::VerifyOptions fp16_run(const char* term, size_t samples) {
  verify::VerifyOptions o;
  o.precision = spec::Precision::Fp16;
  o.terms = spec::find_terms(spec::Profile::Ue4, term);
  o.samples = samples;
  return o;
}
}  // namespace

TEST_CASE("exact_op_fp16_test: lavapipe's half + - * / sqrt and comparisons are correctly rounded, a fault is caught") {
  verify::VulkanContext ctx(verify::DeviceSelector::lavapipe());
  const verify::OpProbe ok = verify::probe_basic_ops(ctx, spec::Precision::Fp16);
  CHECK(ok.inputs == verify::op_probe_half_inputs().size());
  CHECK(ok.summary ==
        "+ - * / sqrt < <= == give the C++ half results bit for bit on " + std::to_string(ok.inputs) + " hard inputs");
  CHECK(ok.correctly_rounded);
  // A half division as a * (1 / b) rounds twice: caught and named.
  const verify::OpProbe bad = verify::probe_basic_ops(ctx, spec::Precision::Fp16, [](std::string glsl) {
    return std::regex_replace(glsl, std::regex(R"(a / b)"), "a * (1.0hf / b)");
  });
  CHECK_FALSE(bad.correctly_rounded);
  CHECK(bad.summary.find("not correctly rounded: / (") == 0);
  CHECK(bad.summary.find(" differ from C++ half; first: /(") != std::string::npos);
  // The hard inputs are halves and hold the least subnormal, 65504 and ties at half's 11 bits.
  bool least = false, max = false, tie = false;
  for (auto [a, b] : verify::op_probe_half_inputs()) {
    least = least || a == 0x1p-24f;
    max = max || a == 65504.0f;
    tie = tie || (a == 1.0f + 0x1p-6f && b == 1.0f + 0x1p-6f);  // 1 + 2^-5 + 2^-12: between halves, nearer
  }
  CHECK(least);
  CHECK(max);
  CHECK(tie);
}

TEST_CASE("exact_op_fp16_test: exact-op GLSL and HLSL of pow and exp terms equal the fp16 exact-op C++ bit for bit") {
  verify::VerifyOptions o = fp16_run("D_Blinn", 2048);
  for (const char* name : {"F_SchlickSG", "EnvBRDFApprox"})
    for (const spec::Term* t : spec::find_terms(spec::Profile::Ue4, name)) o.terms.push_back(t);
  REQUIRE(o.terms.size() == 3);
  const verify::RunResult r = verify::run_conformance(o);
  const std::string table = verify::format_table(r, true);
  CAPTURE(table);
  REQUIRE(r.op_probe.correctly_rounded);
  CHECK(table.find("\nexact ops: + - * / sqrt < <= == give the C++ half results bit for bit on ") != std::string::npos);
  CHECK(r.pass);
  for (const verify::TermResult& t : r.terms) {
    CAPTURE(t.key);
    for (const char* name : {"glsl/exact-op", "hlsl/exact-op", "cpp/exact-op"}) {
      const verify::BackendResult& b = backend(t, name);
      CAPTURE(b.backend);
      CHECK_FALSE(b.skipped);
      CHECK(b.samples == t.samples);
      CHECK(b.pass);
      CHECK(b.failures == 0);
      CHECK(b.to_cpp[0].max == 0);
    }
  }
}

TEST_CASE("exact_op_fp16_test: a half exp2 coefficient one half ULP off in the GLSL is caught by exact-op mode only") {
  // ExactExp2Split's degree-2 coefficient (ln 2)^2 / 2 = 0.2402265 is the half 0.24023438 (0x33b0); the
  // fault makes it 0.24035645 (0x33b1) in the fp16 exact-op GLSL only.
  verify::VerifyOptions o = fp16_run("D_Blinn", 2048);
  int injected = 0;
  o.mutate_source = [&](const spec::TermInfo&, verify::ShaderLanguage l, verify::Form form, std::string text) {
    if (form != verify::Form::ExactOp || l != verify::ShaderLanguage::Glsl) return text;
    const std::regex c2(R"(0\.24023438hf)");
    REQUIRE(std::regex_search(text, c2));
    ++injected;
    return std::regex_replace(text, c2, "0.24035645hf");
  };
  const verify::RunResult r = verify::run_conformance(o);
  CAPTURE(verify::format_table(r));
  CHECK(injected == 1);
  REQUIRE(r.terms.size() == 1);
  const verify::TermResult& t = r.terms[0];
  CHECK_FALSE(t.pass);
  for (const verify::BackendResult& b : t.backends) {
    CAPTURE(b.backend);
    CHECK(b.pass == (b.backend != "glsl/exact-op"));
  }
  const verify::BackendResult& g = backend(t, "glsl/exact-op");
  CHECK(g.failures > 0);
  CHECK(g.to_cpp[0].max >= 1);
  CHECK(g.to_cpp[0].max <= 2);  // a one- or two-half-ULP defect
  REQUIRE_FALSE(g.reproducers.empty());
  CHECK(g.reproducers[0].find("brdfgen verify --api ue4 --terms D_Blinn --precision fp16 --seed 1: ") == 0);
  CHECK(backend(t, "hlsl/exact-op").to_cpp[0].max == 0);
}
