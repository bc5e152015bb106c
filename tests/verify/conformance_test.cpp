// tests/verify/conformance_test.cpp — `brdfgen verify`'s run on lavapipe: every term of both profiles
// passes with the Khronos validation layer on (>= 2^16 random inputs per term plus the extreme set), and
// two runs with the same seed give identical JSON. BRDFGEN_TEST_SAMPLES lowers the sample count (the
// sanitizer preset sets it; the release run uses the full 2^16).
#include <doctest/doctest.h>
#include <cstdlib>

#include "spec/registry.h"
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
    for (const verify::TermResult& t : r.terms) {
      CAPTURE(t.key);
      CHECK(t.samples > o.samples);  // the extreme set comes on top
      REQUIRE(t.backends.size() == 9);
      for (const verify::BackendResult& b : t.backends) {
        CAPTURE(b.backend);
        CHECK(b.pass);
        CHECK(b.samples == t.samples);
      }
    }
    CHECK(r.pass);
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
