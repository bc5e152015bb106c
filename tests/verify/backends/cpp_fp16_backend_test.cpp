// tests/verify/backends/cpp_fp16_backend_test.cpp — the emitted fp16 C++ (brdf::half), compiled as the C++
// backend compiles it, equals the IR's fp16 evaluator bit for bit: on 10^5 random inputs per term of every
// profile, and on all 65,536 half values for each term of one scalar parameter; the passes emit --precision
// fp16 runs change no fp16 result; a fault that only fp16 shows (constants folded in float) is caught; and
// the fp16 exact-op C++ (--exact-ops --precision fp16) equals the IR's fp16 evaluation of the rewritten
// ue4 terms and of the software helpers, on every half.
#include <doctest/doctest.h>

#include <fmt/format.h>
#include <algorithm>

#include "emit/emit.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "gen/passes/pass.h"
#include "spec/dsl.h"
#include "spec/exact_ops.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/backends/cpp_backend.h"

using namespace brdf;

namespace {
constexpr size_t kSamples = 100000;

emit::EmitOptions fp16_cpp(spec::Profile p) {
  emit::EmitOptions o{emit::Target::Cpp, p, emit::Frame::Standalone, false};
  o.precision = spec::Precision::Fp16;
  return o;
}

size_t mismatches(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b,
                  const std::string& what) {
  size_t bad = 0;
  for (size_t c = 0; c < a.size(); ++c)
    for (size_t i = 0; i < a[c].size(); ++i)
      if (!test::same_value_bits(a[c][i], b[c][i]) && bad++ == 0)
        MESSAGE(what << " component " << c << " element " << i << ": " << a[c][i] << " vs " << b[c][i]);
  return bad;
}

// Every half value, as floats: one input stream.
std::vector<std::vector<float>> every_half() {
  std::vector<float> s(65536);
  for (uint32_t b = 0; b < 65536; ++b) s[b] = half_to_float(static_cast<uint16_t>(b));
  return {s};
}

}  // namespace

TEST_CASE("cpp_fp16_backend_test: emitted fp16 C++ is bit-exact with the IR fp16 evaluator, passes change nothing") {
  // One driver for the three profiles (each header in its own namespace): one compile.
  std::vector<std::vector<const spec::Term*>> terms;
  std::vector<spec::TracedModule> prepared, raw;
  std::vector<verify::CppUnit> units;
  for (auto profile : spec::kProfiles) {
    terms.push_back(spec::terms_in_profile(profile));
    prepared.push_back(emit::prepare_terms(terms.back(), fp16_cpp(profile)));
    raw.push_back(spec::trace_terms(terms.back()));
  }
  for (size_t p = 0; p < terms.size(); ++p)
    units.push_back({emit::emit_terms(terms[p], fp16_cpp(spec::kProfiles[p])), &prepared[p].module,
                     prepared[p].term_functions, p ? fmt::format("p{}", p) : "", spec::Precision::Fp16});
  verify::CppBackend cpp(units);
  size_t exhaustive = 0, index = 0;
  for (size_t p = 0; p < terms.size(); ++p) {
    const ir::Module& m = prepared[p].module;
    for (size_t k = 0; k < terms[p].size(); ++k, ++index) {
      const spec::TermInfo& info = terms[p][k]->info;
      const uint32_t fn = prepared[p].term_functions[k];
      std::string what = fmt::format("{} {}", spec::to_string(spec::kProfiles[p]), info.key());
      CAPTURE(what);
      auto inputs = test::random_streams(info, kSamples, 4321 + k);
      const size_t n = info.params.empty() ? 1 : kSamples;
      auto from_ir = ir::evaluate_half_streams(m, fn, inputs, n);
      auto from_cpp = cpp.run(index, inputs, n);
      REQUIRE(from_cpp.size() == info.result.width);
      CHECK(mismatches(from_cpp, from_ir, what + " C++ vs IR") == 0);
      // The passes (cse, dce) on the first 10^4 of them: they rewrite structure, not arithmetic.
      const size_t few = std::min<size_t>(n, 10000);
      auto head = [&](std::vector<std::vector<float>> v) {
        for (auto& c : v) c.resize(few);
        return v;
      };
      CHECK(mismatches(ir::evaluate_half_streams(raw[p].module, raw[p].term_functions[k], inputs, few), head(from_ir),
                       what + " raw vs passed IR") == 0);
      if (info.params.size() == 1 && info.params[0].type.width == 1) {
        ++exhaustive;
        auto all = every_half();
        CHECK(mismatches(cpp.run(index, all, 65536), ir::evaluate_half_streams(m, fn, all, 65536),
                         what + " every half") == 0);
      }
    }
  }
  CHECK(exhaustive >= 3);  // the terms of one scalar parameter (Vis_Kelemen, ...)
}

namespace {
// A term whose literal product 0.1 * 0.9 is not a half: folded in float (what the fp32 pipeline's
// const-fold does, exactly so in fp32) and then rounded, it is 0.090026855; in half arithmetic,
// half(0.1) * half(0.9) rounds to 0.08996582. Only fp16 shows the difference.
dsl::Float scaled(dsl::Float x) { return x * (dsl::Float(0.1f) * 0.9f); }
spec::Term scaled_term() {
  spec::Term t;
  t.info.name = "Scaled";
  t.info.family = spec::Family::Diffuse;
  t.info.profiles = {spec::Profile::Ue4};
  t.info.params = {{"x", ir::Type::f32(), spec::Semantic::Weight, {spec::Domain::Interval, 0, 1}}};
  t.info.result = ir::Type::f32();
  t.trace = [](ir::Module& m) { return dsl::trace_function(m, "Scaled", {"x"}, &scaled, ir::Origin::Term); };
  return t;
}
}  // namespace

TEST_CASE("cpp_fp16_backend_test: constants folded in float, a fault only fp16 shows, are caught") {
  const spec::Term term = scaled_term();
  const spec::TracedModule raw = spec::trace_terms({&term});
  spec::TracedModule folded = spec::trace_terms({&term});
  REQUIRE(passes::default_pipeline().run(folded.module) != passes::Status::Failure);
  const auto all = every_half();
  // The fault: the fp32 pipeline's folding changes fp16 results (and the comparison sees it).
  CHECK(mismatches(ir::evaluate_half_streams(raw.module, raw.term_functions[0], all, 65536),
                   ir::evaluate_half_streams(folded.module, folded.term_functions[0], all, 65536), "folded") > 1000);
  // emit --precision fp16 does not fold in float: its C++ is the raw term's fp16 evaluation, bit for bit.
  const emit::EmitOptions o = fp16_cpp(spec::Profile::Ue4);
  const std::string header = emit::emit_terms({&term}, o);
  CHECK(header.find("return x * (half(0.099975586f) * half(0.89990234f));") != std::string::npos);
  const spec::TracedModule tm = emit::prepare_terms({&term}, o);
  verify::CppBackend cpp({{header, &tm.module, tm.term_functions, "", spec::Precision::Fp16}});
  CHECK(mismatches(cpp.run(0, all, 65536), ir::evaluate_half_streams(raw.module, raw.term_functions[0], all, 65536),
                   "emitted") == 0);
}

namespace {
// Calls of the helper named by the function being traced (CallExactExp2 calls ExactExp2, which the module
// already has: call_helper finds it by name and never traces the body given here).
dsl::Float unused(dsl::Float x) { return x; }
dsl::Float unused2(dsl::Float x, dsl::Float) { return x; }
dsl::Float call_unary(dsl::Float x) {
  const std::string name = dsl::current_tracer().function->name.substr(4);
  return dsl::call_helper(ir::Origin::LocalHelper, name.c_str(), {"x"}, &unused, x);
}
dsl::Float call_pow(dsl::Float x, dsl::Float y) {
  return dsl::call_helper(ir::Origin::LocalHelper, "ExactPow", {"x", "y"}, &unused2, x, y);
}
}  // namespace

TEST_CASE("cpp_fp16_backend_test: the fp16 exact-op C++ equals the IR's fp16 evaluation of the rewritten terms") {
  // ue4's terms (ue5's run in precision_run_test, whose cpp/exact-op holds them to the same evaluation),
  // and the software helpers themselves in a unit of their own: on every half (the unary ones) and on
  // 65,536 pairs of halves (ExactPow).
  std::vector<std::vector<const spec::Term*>> terms;
  std::vector<spec::TracedModule> prepared;
  prepared.reserve(1);  // (the units point into it)
  std::vector<verify::CppUnit> units;
  for (auto profile : {spec::Profile::Ue4}) {
    terms.push_back(spec::terms_in_profile(profile));
    emit::EmitOptions o = fp16_cpp(profile);
    o.exact_ops = true;
    prepared.push_back(emit::prepare_terms(terms.back(), o));
    units.push_back({emit::emit_terms(terms.back(), o), &prepared.back().module, prepared.back().term_functions,
                     units.empty() ? "" : "p1", spec::Precision::Fp16});
  }
  // The helpers, each called by a function of its own (the file prints them as its dependencies).
  ir::Module hm;
  spec::add_exact_op_helpers(hm, spec::Precision::Fp16);
  std::vector<uint32_t> helpers;
  for (const char* name : {"ExactExp2", "ExactExp", "ExactLog2", "ExactLog", "ExactRsqrt"})
    helpers.push_back(dsl::trace_function(hm, fmt::format("Call{}", name), {"x"}, &call_unary, ir::Origin::Term));
  const uint32_t pow = dsl::trace_function(hm, "CallExactPow", {"x", "y"}, &call_pow, ir::Origin::Term);
  helpers.push_back(pow);
  CHECK(hm.size() == 8 + 6);  // the six helpers, their two double-half kernels, the six calls: none traced anew
  const std::string helper_text =
      emit::make_emitter(emit::Target::Cpp)
          ->emit_file({&hm, helpers, std::vector<const spec::TermInfo*>(6, nullptr)}, fp16_cpp(spec::Profile::Ue4));
  units.push_back({helper_text, &hm, helpers, "helpers", spec::Precision::Fp16});
  verify::CppBackend cpp(units);
  size_t index = 0, calling = 0;
  for (size_t p = 0; p < terms.size(); ++p) {
    const ir::Module& m = prepared[p].module;
    for (size_t k = 0; k < terms[p].size(); ++k, ++index) {
      const spec::TermInfo& info = terms[p][k]->info;
      const uint32_t fn = prepared[p].term_functions[k];
      CAPTURE(info.key());
      calling += spec::calls_exact_op_helpers(m, fn);
      const size_t n = info.params.empty() ? 1 : 4096;
      auto inputs = test::random_streams(info, n, 99 + k);
      CHECK(mismatches(cpp.run(index, inputs, n), ir::evaluate_half_streams(m, fn, inputs, n), info.key()) == 0);
    }
  }
  CHECK(calling >= 5);  // the pow, exp and log terms
  const auto all = every_half();
  std::vector<std::vector<float>> pairs(2);
  for (uint32_t b = 0; b < 65536; ++b) {
    pairs[0].push_back(half_to_float(static_cast<uint16_t>((b * 40503u) & 0xffffu)));
    pairs[1].push_back(half_to_float(static_cast<uint16_t>(b)));
  }
  for (size_t h = 0; h < helpers.size(); ++h, ++index) {
    const std::string name = hm.at(helpers[h]).name;
    const auto& in = helpers[h] == pow ? pairs : all;
    CHECK(mismatches(cpp.run(index, in, 65536), ir::evaluate_half_streams(hm, helpers[h], in, 65536), name) == 0);
  }
}
