// tests/verify/run/chunked_run_test.cpp — a run streamed in chunks reports what one run over every sample
// does: the same JSON, byte for byte, with failures, reproducers and worst samples from several chunks.
#include <doctest/doctest.h>

#include "spec/registry.h"
#include "verify/report/report.h"
#include "verify/run/chunked_run.h"

using namespace brdf;

namespace {
verify::VerifyOptions options_for(std::vector<const spec::Term*> terms) {
  verify::VerifyOptions o;
  o.terms = std::move(terms);
  o.samples = 3 * 4096 + 640;  // four chunks of 4096, the last one short
  o.seed = 5;
  return o;
}
}  // namespace

TEST_CASE("chunked_run_test: chunks of 4096 give the JSON of one run over 12928 samples") {
  std::vector<const spec::Term*> terms = spec::find_terms(spec::Profile::Ue4, "D_GGX");
  for (const char* name : {"F_Schlick", "Vis_SmithJointApprox", "Diffuse_Burley"})
    for (const spec::Term* t : spec::find_terms(spec::Profile::Ue4, name)) terms.push_back(t);
  verify::VerifyOptions one = options_for(terms), chunked = options_for(terms);
  chunked.chunk_samples = 4096;
  const verify::RunResult a = verify::run_conformance(one), b = verify::run_conformance(chunked);
  CHECK(verify::to_json(a).dump(1) == verify::to_json(b).dump(1));
  CHECK(b.samples == one.samples);
  CHECK(b.terms[0].samples == a.terms[0].samples);
  CHECK(b.intervals_computed == a.intervals_computed);
}

TEST_CASE("chunked_run_test: the failing samples of later chunks are counted and the first ones reproduced") {
  // Every GLSL result is wrong (a changed constant), so every chunk fails: the counts add up, and the
  // reproducers are the first three failing samples of the whole set, as in one run.
  std::vector<const spec::Term*> terms = spec::find_terms(spec::Profile::Ue4, "Vis_Kelemen");
  verify::VerifyOptions one = options_for(terms), chunked = options_for(terms);
  auto mutate = [](const spec::TermInfo&, verify::ShaderLanguage lang, verify::Form, std::string text) {
    const size_t at = text.find("4.0 * VoH");
    if (lang == verify::ShaderLanguage::Glsl && at != std::string::npos) text.replace(at, 3, "4.1");
    return text;
  };
  one.mutate_source = chunked.mutate_source = mutate;
  one.shrink = chunked.shrink = false;
  chunked.chunk_samples = 4096;
  const verify::RunResult a = verify::run_conformance(one), b = verify::run_conformance(chunked);
  REQUIRE_FALSE(b.pass);
  const verify::BackendResult& glsl = b.terms[0].backends[0];
  CHECK(glsl.failures > 4096);  // (more than one chunk holds)
  CHECK(glsl.reproducers.size() == 3);
  CHECK(verify::to_json(a).dump(1) == verify::to_json(b).dump(1));
}
