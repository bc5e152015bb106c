// tests/verify/fault_injection_test.cpp — the verifier catches deliberately wrong shaders: a changed
// constant, a swapped operand and a dropped clamp, each with a reproducer whose numbers are right.
#include <doctest/doctest.h>
#include <bit>
#include <regex>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "tests/support/reproducer_lines.h"
#include "verify/numbers/exact_reference.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"

using namespace brdf;
using test::field;
using test::inputs_of;

namespace {

// A fault: the first pattern that matches the emitted text (as shipped, or pinned: one op per line) is
// replaced, once.
struct Fault {
  const char* term;
  std::vector<std::pair<std::string, std::string>> rewrites;
};

std::string inject(const std::string& text, const Fault& f) {
  for (const auto& [pattern, replacement] : f.rewrites) {
    std::regex re(pattern);
    if (std::regex_search(text, re))
      return std::regex_replace(text, re, replacement, std::regex_constants::format_first_only);
  }
  FAIL("no fault site in " << f.term);
  return text;
}

}  // namespace

TEST_CASE("fault_injection_test: a changed constant, a swapped operand and a dropped clamp are caught") {
  const Fault faults[] = {
      {"Diffuse_Burley", {{R"(0\.5 \+ )", "0.55 + "}}},  // changed constant
      {"D_GGX",
       {{R"(\(NoH \* a2 - NoH\))", "(NoH - NoH * a2)"}, {R"((t\d+) - NoH;)", "NoH - $1;"}}},  // swapped operands
      {"F_Schlick", {{R"(clamp\(([^,()]+), 0\.0, 1\.0\))", "($1)"}}},                         // dropped clamp
  };
  for (const Fault& fault : faults) {
    CAPTURE(fault.term);
    const spec::Term* term = spec::find_terms(spec::Profile::Ue4, fault.term)[0];
    verify::VerifyOptions o;
    o.terms = {term};
    o.samples = 4096;
    o.seed = 7;
    // Only the GLSL is broken (saturate is spelled clamp there), pinned and as shipped; the HLSL and the
    // exact-op GLSL (tests/verify/exact_op_test.cpp injects its own fault) must still pass.
    o.mutate_source = [&](const spec::TermInfo&, verify::ShaderLanguage lang, verify::Form form, std::string text) {
      return lang == verify::ShaderLanguage::Glsl && form != verify::Form::ExactOp ? inject(text, fault) : text;
    };
    verify::RunResult r = verify::run_conformance(o);
    REQUIRE(r.terms.size() == 1);
    CHECK_FALSE(r.pass);
    for (const verify::BackendResult& b : r.terms[0].backends) {
      CAPTURE(b.backend);
      bool glsl = b.backend.rfind("glsl/", 0) == 0 && b.backend != "glsl/exact-op";
      CHECK(b.pass == !glsl);
      if (!glsl) continue;
      CHECK(b.failures > 0);
      REQUIRE(b.reproducers.size() >= 2);
      // The reproducer's inputs, re-evaluated, give the C++ and exact values it printed, and its GPU value
      // is outside what it allowed (pinned) or over the budget (as shipped).
      const std::string& line = b.reproducers[0];
      CHECK(line.find("--seed 7") != std::string::npos);
      CHECK(line.find(fault.term) != std::string::npos);
      std::vector<float> in = inputs_of(line);
      spec::TracedModule tm = spec::trace_terms({term});
      ir::FloatEvaluator fe(tm.module);
      std::vector<float> cpp = ir::evaluate_float(fe, tm.term_functions[0], in);
      CHECK(std::bit_cast<uint32_t>(cpp[0]) == std::bit_cast<uint32_t>(field(line, "cpp")));
      std::vector<std::vector<float>> streams;
      for (float x : in) streams.push_back({x});
      auto exact = verify::ExactReference(tm.module).evaluate_streams(tm.term_functions[0], streams, 1);
      CHECK(std::bit_cast<uint32_t>(exact[0][0]) == std::bit_cast<uint32_t>(field(line, "exact")));
      CHECK(std::bit_cast<uint32_t>(field(line, b.backend)) != std::bit_cast<uint32_t>(cpp[0]));
      CHECK(b.reproducers[1].rfind("  shrunk:", 0) == 0);
      // The text's line names only the backends that disagree with the C++ (the broken GLSL, never the
      // HLSL, which agrees on this sample), the JSON's every backend.
      REQUIRE(b.brief_reproducers.size() == b.reproducers.size());
      const std::string& brief = b.brief_reproducers[0];
      CHECK(brief.find(" " + b.backend + "=") != std::string::npos);
      CHECK(line.find(" hlsl/pinned/emitted=") != std::string::npos);
      if (std::bit_cast<uint32_t>(field(line, "hlsl/pinned/emitted")) == std::bit_cast<uint32_t>(cpp[0]))
        CHECK(brief.find("hlsl/pinned/emitted") == std::string::npos);
      CHECK(brief.size() < line.size());
      CHECK(verify::format_table(r).find(brief) != std::string::npos);
      CHECK(verify::format_table(r).find(line) == std::string::npos);
    }
  }
}

// EnvBRDF's arithmetic is checked with its sampled pair as an input: a GLSL that reads the bias from the
// scale's channel (AB.y -> AB.x) fails in every GLSL variant, with a reproducer that gives AB's inputs.
TEST_CASE("fault_injection_test: a wrong channel of EnvBRDF's sampled pair is caught") {
  const spec::Term* term = spec::find_terms(spec::Profile::Ue4, "EnvBRDF")[0];
  verify::VerifyOptions o;
  o.terms = {term};
  o.samples = 4096;
  o.seed = 7;
  const Fault fault{"EnvBRDF", {{R"(\) \* AB\.y)", ") * AB.x"}}};
  o.mutate_source = [&](const spec::TermInfo&, verify::ShaderLanguage lang, verify::Form form, std::string text) {
    return lang == verify::ShaderLanguage::Glsl && form != verify::Form::ExactOp ? inject(text, fault) : text;
  };
  verify::RunResult r = verify::run_conformance(o);
  REQUIRE(r.terms.size() == 1);
  CHECK_FALSE(r.pass);
  for (const verify::BackendResult& b : r.terms[0].backends) {
    CAPTURE(b.backend);
    const bool glsl = b.backend.rfind("glsl/", 0) == 0 && b.backend != "glsl/exact-op";
    CHECK(b.pass == !glsl);
    if (!glsl) continue;
    CHECK(b.failures > 0);
    REQUIRE_FALSE(b.reproducers.empty());
    CHECK(b.reproducers[0].find(" AB.x=0x") != std::string::npos);
    CHECK(b.reproducers[0].find(" AB.y=0x") != std::string::npos);
  }
}
