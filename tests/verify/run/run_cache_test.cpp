// tests/verify/run/run_cache_test.cpp — runs of several profiles in one process share what is the same: a term
// defined alike in ue4 and ue5 takes the ue4 run's result, which is exactly what running it again under
// ue5 gives (JSON equal, reproducer commands naming ue5); a term that differs between the profiles, and any
// run with fault injection, is run.
#include <doctest/doctest.h>
#include <algorithm>

#include "spec/registry.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"
#include "verify/run/run_cache.h"

using namespace brdf;

namespace {
verify::VerifyOptions options(spec::Profile p, std::vector<std::string> names) {
  verify::VerifyOptions o;
  o.profile = p;
  for (const std::string& name : names)
    for (const spec::Term* t : spec::find_terms(p, name)) o.terms.push_back(t);
  o.samples = 2048;
  o.seed = 5;
  return o;
}
}  // namespace

TEST_CASE("run_cache_test: a term the same in both profiles is verified once, with the result a rerun gives") {
  const std::vector<std::string> names{"Diffuse_Burley", "D_GGX", "F_Schlick"};
  verify::RunCache cache;
  verify::VerifyOptions o4 = options(spec::Profile::Ue4, names), o5 = options(spec::Profile::Ue5, names);
  o4.cache = o5.cache = &cache;
  verify::RunResult r4 = verify::run_conformance(o4);
  CHECK(cache.size() == r4.terms.size());
  verify::RunResult r5 = verify::run_conformance(o5);
  verify::RunResult alone = verify::run_conformance(options(spec::Profile::Ue5, names));

  std::vector<std::string> reused, run;
  for (const verify::TermResult& t : r5.terms) (t.reused_from.empty() ? run : reused).push_back(t.key);
  // Burley and F_Schlick(SpecularColor, VoH) are ue4,ue5 terms; D_GGX takes (a2, NoH) in ue5 and
  // (Roughness, NoH) in ue4, and F_Schlick(F0, F90, VoH) is ue5 only.
  CHECK(reused ==
        std::vector<std::string>{"Diffuse_Burley(float3,float,float,float,float)", "F_Schlick(float3,float)"});
  CHECK(run == std::vector<std::string>{"D_GGX(float,float)", "F_Schlick(float3,float3,float)"});

  nlohmann::json shared = verify::to_json(r5);
  for (auto& t : shared["terms"]) {
    if (t.contains("reused_from")) CHECK(t["reused_from"] == "ue4");
    t.erase("reused_from");
  }
  CHECK(shared == verify::to_json(alone));
  // The reproducer commands of a reused result name this run's profile.
  const verify::TermResult& burley = r5.terms[0];
  const auto cpp = std::find_if(burley.backends.begin(), burley.backends.end(),
                                [](const verify::BackendResult& b) { return b.backend == "cpp"; });
  REQUIRE(cpp != burley.backends.end());
  const std::string& worst = of(cpp->worst_to_exact, verify::InputClass::InDomain);
  REQUIRE_FALSE(worst.empty());
  CHECK(worst.find("brdfgen verify --api ue5 --terms Diffuse_Burley") != std::string::npos);
  CHECK(worst.find("--api ue4") == std::string::npos);
}

TEST_CASE("run_cache_test: a run with fault injection neither stores nor takes cached results") {
  verify::RunCache cache;
  verify::VerifyOptions o = options(spec::Profile::Ue4, {"Vis_Kelemen"});
  o.cache = &cache;
  verify::run_conformance(o);
  REQUIRE(cache.size() == 1);
  o.mutate_source = [](const spec::TermInfo&, verify::ShaderLanguage, verify::Form, std::string s) {
    const size_t at = s.find("4.0");  // 1 / (4 VoH² + 1e-5) becomes 1 / (5 VoH² + 1e-5)
    if (at != std::string::npos) s.replace(at, 3, "5.0");
    return s;
  };
  verify::RunResult mutated = verify::run_conformance(o);
  REQUIRE(mutated.terms.size() == 1);
  CHECK(mutated.terms[0].reused_from.empty());
  CHECK_FALSE(mutated.pass);  // the changed constant is caught, not hidden behind the cached pass
  CHECK(cache.size() == 1);
}
