// tests/verify/exact_op_test.cpp — exact-op mode catches a wrong constant that the Vulkan interval of a
// pow-heavy term hides: Diffuse_Gotanda's `21.0 / 20.0 * 0.96`, which glslang folds in double (1.00800002
// where the C++ computes 1.05f * 0.96f = 1.0079999). The folded text is injected (so the test holds
// before and after the emitters' literal-folding fix), the exact-op GLSL fails with a reproducer whose
// numbers are right, and everything else passes; un-mutated, the exact-op backends of pow, exp and exp2
// terms pass.
#include <doctest/doctest.h>

#include <bit>
#include <regex>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "tests/support/reproducer_lines.h"
#include "tests/support/test_support.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"

using namespace brdf;
using test::field;
using test::inputs_of;

namespace {
const verify::BackendResult& backend(const verify::TermResult& t, const std::string& name) {
  for (const verify::BackendResult& b : t.backends)
    if (b.backend == name) return b;
  FAIL("no backend " << name);
  return t.backends[0];
}
}  // namespace

TEST_CASE("exact_op_test: the folded literals of Diffuse_Gotanda's as-shipped emission fail exact-op mode") {
  const spec::Term* term = spec::find_terms(spec::Profile::Ue4, "Diffuse_Gotanda")[0];
  verify::VerifyOptions o;
  o.terms = {term};
  o.samples = 4096;
  o.seed = 3;
  // The exact-op GLSL and HLSL keep the as-shipped expressions; their Lr gets the literals today's emitter
  // prints (so this holds with the emitters' fix too; without it the un-mutated text already has them).
  int injected = 0;
  o.mutate_source = [&](const spec::TermInfo&, verify::ShaderLanguage, verify::Form form, std::string text) {
    if (form != verify::Form::ExactOp) return text;
    std::regex lr(R"(precise float Lr = [^;]*\(Fr \* Lm \+ Vd \+ Bp\);)");
    REQUIRE(std::regex_search(text, lr));
    ++injected;
    return std::regex_replace(text, lr, "precise float Lr = 21.0 / 20.0 * 0.96 * (Fr * Lm + Vd + Bp);");
  };
  const verify::RunResult r = verify::run_conformance(o);
  CAPTURE(verify::format_table(r));
  CHECK(injected == 2);
  REQUIRE(r.terms.size() == 1);
  const verify::TermResult& t = r.terms[0];
  CHECK_FALSE(t.pass);
  for (const verify::BackendResult& b : t.backends) {
    CAPTURE(b.backend);
    // The pinned variants' intervals (pow) and the as-shipped ones' budgets hide it.
    CHECK(b.pass == (b.backend != "glsl/exact-op" && b.backend != "hlsl/exact-op"));
  }
  const verify::BackendResult& g = backend(t, "glsl/exact-op");
  CHECK(g.check == "exact");
  CHECK(backend(t, "hlsl/exact-op").failures == g.failures);
  CHECK(g.failures > t.samples / 2);  // most samples: Lr scales the whole result
  CHECK(g.to_cpp[0].max >= 1);
  CHECK(g.to_cpp[0].max <= 4);  // a 1-4 ULP defect
  REQUIRE(g.reproducers.size() >= 2);
  const std::string& line = g.reproducers[0];
  CHECK(line.find("brdfgen verify --api ue4 --terms Diffuse_Gotanda --seed 3: ") == 0);
  CHECK(g.reproducers[1].find("  shrunk: ") == 0);
  // The line's numbers: the C++ is the IR's float evaluation of the rewritten term on its inputs, and
  // the GLSL and the HLSL (the same folded constant) differ from it in some component.
  spec::TracedModule tx =
      emit::prepare_terms({term}, {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false, true});
  ir::FloatEvaluator e(tx.module);
  const std::vector<float> want = ir::evaluate_float(e, tx.term_functions[0], inputs_of(line));
  bool differs = false;
  size_t at = 0;
  for (int c = 0; c < 3; ++c) {
    at = line.find(std::string(" | [") + "xyz"[c] + "]", at);
    REQUIRE(at != std::string::npos);
    const std::string part = line.substr(at, line.find(" | [", at + 1) - at);
    CHECK(std::bit_cast<uint32_t>(field(part, "cpp/exact-op")) == std::bit_cast<uint32_t>(want[c]));
    CHECK(std::bit_cast<uint32_t>(field(part, "ir/exact-op")) == std::bit_cast<uint32_t>(want[c]));
    CHECK(field(part, "hlsl/exact-op") == field(part, "glsl/exact-op"));
    differs = differs || field(part, "glsl/exact-op") != want[c];
    ++at;
  }
  CHECK(differs);
}

TEST_CASE("exact_op_test: un-mutated, exact-op GLSL and HLSL equal the C++ bit for bit") {
  verify::VerifyOptions o;
  for (const char* name : {"Diffuse_Gotanda", "D_Blinn", "D_Beckmann", "F_Schlick", "Vis_Charlie", "D_InvGGX"})
    for (const spec::Term* t : spec::find_terms(spec::Profile::Ue4, name)) o.terms.push_back(t);
  REQUIRE(o.terms.size() >= 5);
  o.samples = 8192;
  const verify::RunResult r = verify::run_conformance(o);
  CAPTURE(verify::format_table(r));
  CHECK(r.op_probe.correctly_rounded);
  CHECK(verify::to_json(r)["op_probe"]["correctly_rounded"] == true);
  for (const verify::TermResult& t : r.terms) {
    CAPTURE(t.key);
    for (const char* name : {"glsl/exact-op", "hlsl/exact-op", "cpp/exact-op"}) {
      const verify::BackendResult& b = backend(t, name);
      CAPTURE(b.backend);
      CHECK_FALSE(b.skipped);
      CHECK(b.samples == t.samples);
      // (Diffuse_Gotanda failed here until the emitters stopped printing literal chains: the regression
      // test above injects that text.)
      CHECK(b.pass);
      CHECK(b.to_cpp[0].max == 0);
    }
  }
  // Every output carries the exact-op backends: the table, the JSON and the JUnit.
  const std::string table = verify::format_table(r, true), junit = verify::to_junit(r);
  const nlohmann::json json = verify::to_json(r);
  CHECK(table.find("exact ops: + - * / sqrt < <= == give the C++ float results bit for bit") != std::string::npos);
  CHECK(table.find("D_Blinn(float,float)                         hlsl/exact-op") != std::string::npos);
  CHECK(junit.find("classname=\"D_Blinn(float,float)\" name=\"glsl/exact-op\"") != std::string::npos);
  CHECK(json["terms"][1]["backends"][9]["backend"] == "glsl/exact-op");
  CHECK(json["terms"][1]["backends"][9]["check"] == "exact");
}

TEST_CASE("exact_op_test: the gltf profile's pow and exp terms: exact-op GLSL and HLSL equal the C++ bit for bit") {
  // V_Sheen (pow, exp) and D_CharlieSheen (pow): the terms whose Vulkan interval the software ops tighten.
  verify::VerifyOptions o;
  o.profile = spec::Profile::Gltf;
  for (const char* name : {"V_Sheen", "D_CharlieSheen"})
    for (const spec::Term* t : spec::find_terms(spec::Profile::Gltf, name)) o.terms.push_back(t);
  REQUIRE(o.terms.size() == 2);
  o.samples = 8192;
  const verify::RunResult r = verify::run_conformance(o);
  CAPTURE(verify::format_table(r));
  REQUIRE(r.op_probe.correctly_rounded);
  for (const verify::TermResult& t : r.terms) {
    CAPTURE(t.key);
    for (const char* name : {"glsl/exact-op", "hlsl/exact-op", "cpp/exact-op"}) {
      const verify::BackendResult& b = backend(t, name);
      CAPTURE(b.backend);
      CHECK_FALSE(b.skipped);
      if (b.backend != "cpp/exact-op") CHECK(b.check == "exact");
      CHECK(b.samples == t.samples);
      CHECK(b.pass);
      CHECK(b.failures == 0);
      CHECK(b.to_cpp[0].max == 0);
    }
  }
}

TEST_CASE("exact_op_test: skipped exact-op backends are reported skipped, not passed, in every output") {
  // A device whose basic operations are not correctly rounded takes this path too (its probe summary
  // in place of "not requested"); lavapipe's are, so the option stands in for such a device here.
  verify::VerifyOptions o;
  o.terms = {spec::find_terms(spec::Profile::Ue4, "D_GGX")[0]};
  o.samples = 1024;
  o.exact_ops = false;
  const verify::RunResult r = verify::run_conformance(o);
  CHECK(r.pass);
  CHECK_FALSE(r.op_probe.correctly_rounded);
  REQUIRE(r.terms.size() == 1);
  size_t skipped = 0;
  for (const verify::BackendResult& b : r.terms[0].backends) {
    const bool exact = b.backend.find("exact-op") != std::string::npos;
    CHECK(b.skipped == exact);
    skipped += b.skipped;
  }
  CHECK(skipped == 3);
  const std::string table = verify::format_table(r, true), junit = verify::to_junit(r);
  const nlohmann::json json = verify::to_json(r);
  CHECK(table.find("exact ops: exact-op mode not requested; the exact-op backends are skipped\n") != std::string::npos);
  CHECK(table.find("D_GGX(float,float)                           glsl/exact-op              skip\n") !=
        std::string::npos);
  CHECK(json["op_probe"]["correctly_rounded"] == false);
  CHECK(json["terms"][0]["backends"][9]["skipped"] == true);
  CHECK(json["terms"][0]["backends"][0].contains("skipped") == false);
  CHECK(junit.find("tests=\"12\" failures=\"0\" skipped=\"3\"") != std::string::npos);
  CHECK(junit.find("name=\"cpp/exact-op\">\n    <skipped message=\"exact-op mode not requested\"/>") !=
        std::string::npos);
}
