// tests/verify/conformance_test.cpp — `brdfgen verify`'s run on lavapipe: every term of the three profiles
// passes with the Khronos validation layer on (>= 2^16 random inputs per term plus the extreme set; gltf's
// twelve 2^14), and
// two runs with the same seed give identical JSON. BRDFGEN_TEST_SAMPLES lowers the sample count (the
// sanitizer preset sets it; the release run uses the full 2^16).
#include <doctest/doctest.h>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "spec/registry.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"

using namespace brdf;

namespace {
size_t test_samples() {
  const char* s = std::getenv("BRDFGEN_TEST_SAMPLES");
  return s ? std::strtoull(s, nullptr, 10) : size_t{1} << 16;
}
}  // namespace

namespace {
// Every term of |profile| passes in all twelve backends, with the Khronos validation layer on. The
// as-shipped variants of a term named in |shipped_outside_domain| would fail the budget at inputs outside
// the declared domain, which are reported (BackendResult::outside_domain) and do not fail; no other
// backend has such samples.
void check_profile_passes(spec::Profile profile, size_t samples,
                          const std::vector<std::string>& shipped_outside_domain = {}) {
  verify::VerifyOptions o;
  o.profile = profile;
  o.terms = spec::terms_in_profile(profile);
  o.samples = samples;
  o.validation = true;
  verify::RunResult r = verify::run_conformance(o);
  CAPTURE(verify::format_table(r));
  MESSAGE(verify::format_times(r));
  CHECK(r.validation_messages.empty());
  REQUIRE(r.terms.size() == o.terms.size());
  CHECK(r.op_probe.correctly_rounded);  // lavapipe: so the exact-op backends run
  for (size_t k = 0; k < r.terms.size(); ++k) {
    const verify::TermResult& t = r.terms[k];
    CAPTURE(t.key);
    const std::string& name = o.terms[k]->info.name;
    const bool known =
        std::find(shipped_outside_domain.begin(), shipped_outside_domain.end(), name) != shipped_outside_domain.end();
    CHECK(t.samples > o.samples);      // the extreme set comes on top
    REQUIRE(t.backends.size() == 12);  // 8 GPU variants, cpp, glsl/exact-op, hlsl/exact-op, cpp/exact-op
    for (const verify::BackendResult& b : t.backends) {
      CAPTURE(b.backend);
      CHECK_FALSE(b.skipped);
      CHECK(b.samples == t.samples);
      const bool shipped = b.backend.find("/shipped/") != std::string::npos;
      CHECK(b.pass);
      CHECK(b.failures == 0);
      CHECK((b.outside_domain > 0) == (known && shipped));
      CHECK(b.outside_domain_reproducers.size() == std::min<size_t>(b.outside_domain, o.max_failures));
    }
    CHECK(t.pass);
  }
  CHECK(r.pass);
}
}  // namespace

TEST_CASE("conformance_test: every term of both profiles passes on lavapipe with validation on") {
  for (auto profile : {spec::Profile::Ue4, spec::Profile::Ue5}) check_profile_passes(profile, test_samples());
}

// Its own case (ctest runs it beside the other), at a quarter of the samples: the glTF terms. glTF's
// D_GGXalpha, f = NoH·NoH·(a2 − 1) + 1, is rewritten without `precise` (legally) so that f cancels to 0
// and the result is inf at NoH = 65504, a2 = 1, where the C++ and the pinned form give 1/π (the values fit
// a lerp, (1 − NoH²) + a2·NoH²: 1 − 65504² rounds to −65504²). NoH = 65504 (fp16's largest value) lies
// far outside the cosine domain, where the budget is not held: its four as-shipped variants report
// those samples as outside the domain and pass. Asserted so that a change is seen.
TEST_CASE(
    "conformance_test: the gltf profile on lavapipe: every term passes, D_GGXalpha as shipped, outside the domain") {
  check_profile_passes(spec::Profile::Gltf, std::max<size_t>(test_samples() / 4, 1), {"D_GGXalpha"});
}

TEST_CASE("conformance_test: two runs with the same seed give identical JSON, another seed differs") {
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
  for (size_t c = 0; c < verify::kInputClasses; ++c) {
    CHECK(shared.to_exact[c].max == own.to_exact[c].max);
    CHECK(shared.to_cpp[c].mean == own.to_cpp[c].mean);
  }
  for (const verify::BackendResult& b : r.terms[1].backends) CHECK(b.same_program_as.empty());
  const nlohmann::json j = verify::to_json(r);
  CHECK(j["terms"][0]["backends"][5]["backend"] == "hlsl/pinned/optimized");
  CHECK(j["terms"][0]["backends"][5]["same_program_as"] == "hlsl/pinned/emitted");
  CHECK_FALSE(j["terms"][0]["backends"][4].contains("same_program_as"));
  CHECK(verify::format_table(r, true).find(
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

TEST_CASE("conformance_test: the default table is one line per term, statistics split by input class") {
  verify::VerifyOptions o;
  o.terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  const std::vector<const spec::Term*> more = spec::find_terms(spec::Profile::Ue4, "Vis_Kelemen");
  o.terms.insert(o.terms.end(), more.begin(), more.end());
  o.samples = 4096;
  verify::RunResult r = verify::run_conformance(o);
  REQUIRE(r.terms.size() == 2);
  const std::string table = verify::format_table(r);
  // A header line, a column line, one line per term, the in-domain worst-error lines, the closing line.
  CHECK(table.find("D_GGX(float,float)") != std::string::npos);
  CHECK(table.find("glsl/pinned/optimized") == std::string::npos);  // no row per backend
  CHECK(verify::format_table(r, true).find("glsl/pinned/optimized") != std::string::npos);
  for (const verify::TermResult& t : r.terms) {
    CAPTURE(t.key);
    // Every random sample of these terms lies in its domain; the extreme set is the other class.
    CHECK(t.classes[0] == 4096);
    CHECK(t.classes[1] == t.extremes);
    for (const verify::BackendResult& b : t.backends) {
      CHECK(b.defined[0] + b.defined[1] <= t.samples);
      CHECK(b.to_exact[0].count == b.defined[0] * 1);  // (scalar results: one distance per sample)
      CHECK(b.failures == b.failures_by_class[0] + b.failures_by_class[1]);
    }
  }
  const nlohmann::json j = verify::to_json(r);
  const nlohmann::json& b0 = j["terms"][0]["backends"][0];
  CHECK(j["terms"][0]["classes"]["in_domain"] == 4096);
  CHECK(b0["in_domain"]["defined"] == r.terms[0].backends[0].defined[0]);
  CHECK(b0["extreme"]["to_exact"]["max_ulp"] == r.terms[0].backends[0].to_exact[1].max);
  CHECK_FALSE(b0.contains("to_exact"));  // (only per class)
}
