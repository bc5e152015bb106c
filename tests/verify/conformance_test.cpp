// tests/verify/conformance_test.cpp — `brdfgen verify`'s run on lavapipe: every term of both profiles
// passes with the Khronos validation layer on (>= 2^16 random inputs per term plus the extreme set), and
// two runs with the same seed give identical JSON. BRDFGEN_TEST_SAMPLES lowers the sample count (the
// sanitizer preset sets it; the release run uses the full 2^16).
#include <doctest/doctest.h>
#include <cstdlib>

#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/conformance_run.h"
#include "verify/report.h"

using namespace brdf;

namespace {
size_t test_samples() {
  const char* s = std::getenv("BRDFGEN_TEST_SAMPLES");
  return s ? std::strtoull(s, nullptr, 10) : size_t{1} << 16;
}
}  // namespace

TEST_CASE("conformance_test: every term of both profiles passes on lavapipe with validation on") {
  for (auto profile : {spec::Profile::Ue4, spec::Profile::Ue5}) {
    verify::VerifyOptions o;
    o.profile = profile;
    o.terms = spec::terms_in_profile(profile);
    o.samples = test_samples();
    o.validation = true;
    verify::RunResult r = verify::run_conformance(o);
    CAPTURE(verify::format_table(r));
    MESSAGE(verify::format_times(r));
    CHECK(r.validation_messages.empty());
    REQUIRE(r.terms.size() == o.terms.size());
    CHECK(r.op_probe.correctly_rounded);  // lavapipe: so the exact-op backends run
    bool known_defects = false;
    for (const verify::TermResult& t : r.terms) {
      CAPTURE(t.key);
      CHECK(t.samples > o.samples);      // the extreme set comes on top
      REQUIRE(t.backends.size() == 12);  // 8 GPU variants, cpp, glsl/exact-op, hlsl/exact-op, cpp/exact-op
      for (const verify::BackendResult& b : t.backends) {
        CAPTURE(b.backend);
        CHECK_FALSE(b.skipped);
        const bool known = test::known_exact_op_defect(t.key, b.backend);
        CHECK((b.pass || known));
        known_defects = known_defects || (known && !b.pass);
        CHECK(b.samples == t.samples);
      }
    }
    CHECK(r.pass == !known_defects);
  }
}

TEST_CASE("conformance_test: two runs with the same seed give identical JSON; another seed differs") {
  verify::VerifyOptions o;
  o.terms = {spec::find_terms(spec::Profile::Ue4, "D_GGX")[0], spec::find_terms(spec::Profile::Ue4, "F_Fresnel")[0]};
  o.samples = 4096;
  o.seed = 42;
  std::string a = verify::to_json(verify::run_conformance(o)).dump();
  std::string b = verify::to_json(verify::run_conformance(o)).dump();
  CHECK(a == b);
  o.seed = 43;
  CHECK(verify::to_json(verify::run_conformance(o)).dump() != a);
}

TEST_CASE("conformance_test: a variant whose SPIR-V is an earlier variant's program runs once and says so") {
  // HLSL legalization is spirv-opt already: D_GGX's optimized HLSL is its emitted HLSL, while F_Fresnel's
  // performance passes change every module (measured with glslang 12 and SPIRV-Tools 2023.1 here).
  verify::VerifyOptions o;
  o.terms = {spec::find_terms(spec::Profile::Ue4, "D_GGX")[0], spec::find_terms(spec::Profile::Ue4, "F_Fresnel")[0]};
  o.samples = 2048;
  verify::RunResult r = verify::run_conformance(o);
  REQUIRE(r.terms.size() == 2);
  auto backend = [&](size_t term, const std::string& name) -> const verify::BackendResult& {
    for (const verify::BackendResult& b : r.terms[term].backends)
      if (b.backend == name) return b;
    FAIL("no backend " << name);
    return r.terms[term].backends[0];
  };
  const verify::BackendResult& shared = backend(0, "hlsl/pinned/optimized");
  const verify::BackendResult& own = backend(0, "hlsl/pinned/emitted");
  CHECK(shared.same_program_as == "hlsl/pinned/emitted");
  CHECK(own.same_program_as.empty());
  CHECK(backend(0, "glsl/pinned/optimized").same_program_as.empty());
  CHECK(shared.to_exact.max == own.to_exact.max);
  CHECK(shared.to_cpp.mean == own.to_cpp.mean);
  for (const verify::BackendResult& b : r.terms[1].backends) CHECK(b.same_program_as.empty());
  const nlohmann::json j = verify::to_json(r);
  CHECK(j["terms"][0]["backends"][5]["backend"] == "hlsl/pinned/optimized");
  CHECK(j["terms"][0]["backends"][5]["same_program_as"] == "hlsl/pinned/emitted");
  CHECK_FALSE(j["terms"][0]["backends"][4].contains("same_program_as"));
  CHECK(verify::format_table(r).find(
            "the same SPIR-V program, run once: hlsl/pinned/optimized = hlsl/pinned/emitted") != std::string::npos);
}

TEST_CASE("conformance_test: --shard splits the terms between machines") {
  verify::VerifyOptions o;
  o.terms = spec::terms_in_profile(spec::Profile::Ue4);
  o.terms.resize(5);
  o.samples = 256;
  o.shard_index = 1;
  o.shard_count = 2;
  verify::RunResult r = verify::run_conformance(o);
  REQUIRE(r.terms.size() == 2);
  CHECK(r.terms[0].key == o.terms[1]->info.key());
  CHECK(r.terms[1].key == o.terms[3]->info.key());
}
