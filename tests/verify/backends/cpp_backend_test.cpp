// tests/verify/backends/cpp_backend_test.cpp — the emitted C++ header compiles with -std=c++17 -Wall -Wextra
// -Werror -ffp-contract=off into a driver that calls every function; the IR's float evaluator agrees
// with it bit for bit on 10^5 random inputs per term; the passes change no result; and the driver, which
// stays up for the run, answers calls of any size and function in any order.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "gen/passes/pass.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/backends/cpp_backend.h"

using namespace brdf;

namespace {
constexpr size_t kSamples = 100000;

// Counts elements whose bits differ, and prints the first.
size_t mismatches(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b,
                  const std::string& what) {
  size_t bad = 0;
  for (size_t c = 0; c < a.size(); ++c)
    for (size_t i = 0; i < a[c].size(); ++i)
      if (!test::same_bits(a[c][i], b[c][i]) && bad++ == 0)
        MESSAGE(what << " component " << c << " element " << i << ": " << a[c][i] << " vs " << b[c][i]);
  return bad;
}
}  // namespace

TEST_CASE("cpp_backend_test: emitted C++ is bit-exact with the IR float evaluator, and passes change nothing") {
  for (auto profile : spec::kProfiles) {
    auto terms = spec::terms_in_profile(profile);
    for (const spec::Term* t : spec::terms_in_profile(profile, spec::Variant::Stable)) terms.push_back(t);
    std::string header = emit::emit_terms(terms, {emit::Target::Cpp, profile, emit::Frame::Standalone, false});
    spec::TracedModule raw = spec::trace_terms(terms);
    spec::TracedModule optimized = spec::trace_terms(terms);
    REQUIRE(passes::default_pipeline().run(optimized.module) != passes::Status::Failure);
    verify::CppBackend cpp(header, raw.module, raw.term_functions);
    ir::FloatEvaluator eval_raw(raw.module), eval_opt(optimized.module);
    for (size_t k = 0; k < terms.size(); ++k) {
      std::string what = fmt::format("{} {}", spec::to_string(profile), terms[k]->info.key());
      CAPTURE(what);
      auto inputs = test::random_streams(terms[k]->info, kSamples, 1234 + k);
      auto from_cpp = cpp.run(k, inputs, kSamples);
      auto from_raw = ir::evaluate_float_streams(eval_raw, raw.term_functions[k], inputs, kSamples);
      auto from_opt = ir::evaluate_float_streams(eval_opt, optimized.term_functions[k], inputs, kSamples);
      REQUIRE(from_cpp.size() == terms[k]->info.result.width);
      CHECK(mismatches(from_cpp, from_raw, what + " C++ vs IR") == 0);
      CHECK(mismatches(from_raw, from_opt, what + " unoptimized vs optimized IR") == 0);
    }
  }
}

TEST_CASE("cpp_backend_test: a compile error names the compiler's error line") {
  spec::TracedModule tm = spec::trace_terms(spec::find_terms(spec::Profile::Ue4, "D_GGX"));
  try {
    verify::CppBackend cpp("this is not C++;\n", tm.module, tm.term_functions);
    FAIL("expected a compile error");
  } catch (const verify::CppBackendError& e) {
    std::string what = e.what();
    CHECK(what.find("emitted C++ does not compile") != std::string::npos);
    CHECK(what.find("error") != std::string::npos);
  }
}

TEST_CASE("cpp_backend_test: one driver answers calls of any size and function in any order") {
  // The driver stays up and shares memory that only grows: a small call after a large one reads only its
  // own elements, and a call that needs more memory than any before it re-maps.
  auto terms = spec::terms_in_profile(spec::Profile::Ue5);
  std::string header = emit::emit_terms(terms, {emit::Target::Cpp, spec::Profile::Ue5, emit::Frame::Standalone, false});
  spec::TracedModule tm = spec::trace_terms(terms);
  verify::CppBackend cpp(header, tm.module, tm.term_functions);
  ir::FloatEvaluator eval(tm.module);
  const size_t sizes[] = {1, 50000, 3, 200000, 7, 1};
  for (size_t j = 0; j < std::size(sizes); ++j) {
    const size_t k = (j * 7) % terms.size(), n = sizes[j];
    CAPTURE(terms[k]->info.key());
    CAPTURE(n);
    auto inputs = test::random_streams(terms[k]->info, n, 99 + j);
    auto from_cpp = cpp.run(k, inputs, n);
    REQUIRE(from_cpp.size() == terms[k]->info.result.width);
    REQUIRE(from_cpp[0].size() == n);
    CHECK(mismatches(from_cpp, ir::evaluate_float_streams(eval, tm.term_functions[k], inputs, n), "C++ vs IR") == 0);
  }
  CHECK(cpp.run(0, test::random_streams(terms[0]->info, 0, 1), 0)[0].empty());
}

TEST_CASE("cpp_backend_test: a kept build directory builds a driver once for the same sources and again for others") {
  test::TempDir dir;
  const std::vector<const spec::Term*> terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  const spec::TracedModule tm = spec::trace_terms(terms);
  const std::string header =
      emit::emit_terms(terms, {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false});
  verify::CppBackendOptions options;
  options.work_dir = dir.path;
  const auto inputs = test::random_streams(terms[0]->info, 1000, 7);
  std::vector<std::vector<float>> first;
  {
    verify::CppBackend cpp(header, tm.module, tm.term_functions, options);
    CHECK(cpp.compile_seconds() > 0);
    first = cpp.run(0, inputs, 1000);
  }
  {
    verify::CppBackend again(header, tm.module, tm.term_functions, options);
    CHECK(again.compile_seconds() == 0);  // (used as it was)
    CHECK(mismatches(again.run(0, inputs, 1000), first, "reused driver") == 0);
  }
  // Other sources (here a constant changed): built again, and the results follow the new source.
  std::string changed = header;
  const size_t at = changed.find("NoH + 1.0f;");
  REQUIRE(at != std::string::npos);
  changed.replace(at, 11, "NoH + 2.0f;");
  verify::CppBackend other(changed, tm.module, tm.term_functions, options);
  CHECK(other.compile_seconds() > 0);
  CHECK(mismatches(other.run(0, inputs, 1000), first, "rebuilt driver") > 0);
}
