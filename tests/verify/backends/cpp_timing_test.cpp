// tests/verify/backends/cpp_timing_test.cpp — verify/backends/cpp_timing.h: the emitted C++ timed at -O2 and
// -O3 -march=native; a term with three pow per evaluation (Diffuse_Gotanda) measures slower than one
// product (Diffuse_Lambert); a program that does not build is one clear error.
#include "verify/backends/cpp_timing.h"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/backends/cpp_backend.h"
#include "verify/run/input_generator.h"

using namespace brdf;

namespace {
verify::CpuTime time_term(const char* name, const std::vector<std::string>& flags) {
  const auto terms = spec::find_terms(spec::Profile::Ue4, name);
  const std::string header =
      emit::emit_terms(terms, {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false});
  spec::TracedModule tm = spec::trace_terms(terms);
  verify::InputOptions io;
  io.random = 1 << 16;
  io.extremes = false;
  const verify::InputSet in = verify::generate_inputs(terms[0]->info, io);
  return verify::time_cpp(header, tm.module.at(tm.term_functions[0]), in.streams, in.n, flags, 5);
}
}  // namespace

TEST_CASE("cpp_timing_test: -O2 and -O3 -march=native; three pow cost more than one product") {
  for (const std::vector<std::string>& flags : {std::vector<std::string>{"-O2"}, {"-O3", "-march=native"}}) {
    const verify::CpuTime lambert = time_term("Diffuse_Lambert", flags), gotanda = time_term("Diffuse_Gotanda", flags);
    CAPTURE(lambert.median_ns);
    CAPTURE(gotanda.median_ns);
    CHECK(lambert.runs == 5);
    CHECK(lambert.flags == fmt::format("{}", fmt::join(flags, " ")));
    CHECK(lambert.min_ns <= lambert.median_ns);
    CHECK(lambert.median_ns <= lambert.max_ns);
    CHECK(lambert.median_ns > 0);
    CHECK(gotanda.median_ns > 3 * lambert.median_ns);
  }
}

TEST_CASE("cpp_timing_test: a timing program that does not build is one line naming the term") {
  CHECK_THROWS_WITH_AS(time_term("D_GGX", {"-fno-such-flag-brdfgen"}),
                       doctest::Contains("timing program for D_GGX does not compile: "), verify::CppBackendError);
}
