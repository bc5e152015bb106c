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
struct Timed {
  std::vector<const spec::Term*> terms;
  std::string header;
  spec::TracedModule tm;
  std::vector<verify::TimedFunction> functions;
};
Timed timed(const std::vector<const char*>& names) {
  Timed t;
  for (const char* name : names) t.terms.push_back(spec::find_terms(spec::Profile::Ue4, name).at(0));
  t.header = emit::emit_terms(t.terms, {emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false});
  t.tm = spec::trace_terms(t.terms);
  verify::InputOptions io;
  io.random = 1 << 16;
  io.extremes = false;
  for (size_t k = 0; k < t.terms.size(); ++k)
    t.functions.push_back(
        {&t.tm.module.at(t.tm.term_functions[k]), verify::generate_inputs(t.terms[k]->info, io).streams});
  return t;
}
verify::CpuTime time_term(const char* name, const std::vector<std::string>& flags) {
  const Timed t = timed({name});
  return verify::time_cpp(t.header, *t.functions[0].function, t.functions[0].inputs, 1 << 16, flags, 5);
}
}  // namespace

TEST_CASE("cpp_timing_test: -O2 and -O3 -march=native: three pow cost more than one product") {
  const Timed t = timed({"Diffuse_Lambert", "Diffuse_Gotanda"});
  for (const std::vector<std::string>& flags : {std::vector<std::string>{"-O2"}, {"-O3", "-march=native"}}) {
    const std::vector<verify::CpuTime> times = verify::time_cpp_all(t.header, t.functions, 1 << 16, flags, 5);
    REQUIRE(times.size() == 2);
    const verify::CpuTime &lambert = times[0], &gotanda = times[1];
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

TEST_CASE("cpp_timing_test: an fp16 header's function is timed through brdf::half (a software type, so slower)") {
  const spec::Term* t = spec::find_terms(spec::Profile::Ue4, "D_GGX").at(0);
  emit::EmitOptions o{emit::Target::Cpp, spec::Profile::Ue4, emit::Frame::Standalone, false};
  o.precision = spec::Precision::Fp16;
  const std::string fp16 = emit::emit_terms({t}, o);
  const Timed fp32 = timed({"D_GGX"});
  std::vector<verify::TimedFunction> fns = fp32.functions;
  fns[0].precision = spec::Precision::Fp16;
  const verify::CpuTime half = verify::time_cpp_all(fp16, fns, 1 << 16, {"-O2"}, 5).at(0);
  const verify::CpuTime single = verify::time_cpp_all(fp32.header, fp32.functions, 1 << 16, {"-O2"}, 5).at(0);
  CAPTURE(half.median_ns);
  CAPTURE(single.median_ns);
  CHECK(half.median_ns > 0);
  CHECK(half.median_ns > single.median_ns);  // each half operation converts to float and rounds back
}
