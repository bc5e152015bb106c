// tests/verify/run/reference_pipeline_test.cpp — the background pipeline of a conformance run: each term's
// inputs are generate_inputs' for its options, terms of one input key (input_key and the options) share
// one set, also across a term of another key and after the first of them is released, and the exact and
// IEEE values are those of ExactReference and the float evaluator over those inputs.
#include <doctest/doctest.h>

#include <bit>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/numbers/exact_reference.h"
#include "verify/run/reference_pipeline.h"

using namespace brdf;

namespace {
const spec::Term* find(const char* name) {
  std::vector<const spec::Term*> t = spec::find_terms(spec::Profile::Ue4, name);
  REQUIRE(t.size() == 1);
  return t[0];
}
bool same_streams(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b) {
  if (a.size() != b.size()) return false;
  for (size_t s = 0; s < a.size(); ++s) {
    if (a[s].size() != b[s].size()) return false;
    for (size_t i = 0; i < a[s].size(); ++i)
      if (!test::same_value_bits(a[s][i], b[s][i])) return false;  // (NaNs: any NaN)
  }
  return true;
}
}  // namespace

TEST_CASE("reference_pipeline_test: terms of one input key share their inputs, the values are the reference's") {
  // D_GGX and D_Blinn take the same (Roughness, NoH); Vis_Smith does not, and sits between them.
  const std::vector<const spec::Term*> terms = {find("D_GGX"), find("Vis_Smith"), find("D_Blinn")};
  CHECK(verify::input_key(terms[0]->info) == verify::input_key(terms[2]->info));
  CHECK(verify::input_key(terms[0]->info) != verify::input_key(terms[1]->info));
  const spec::TracedModule tm = spec::trace_terms(terms);
  const verify::InputOptions io{.random = 3000, .seed = 5, .max_extremes = 200};
  std::vector<verify::PipelineTerm> prepared;
  for (size_t k = 0; k < terms.size(); ++k) prepared.push_back({&terms[k]->info, tm.term_functions[k], io, nullptr});
  verify::ReferencePipeline pipeline(tm.module, prepared);

  const verify::InputSet& first = pipeline.inputs(0);
  CHECK(same_streams(first.streams, verify::generate_inputs(terms[0]->info, io).streams));
  const verify::InputSet& between = pipeline.inputs(1);
  CHECK(same_streams(between.streams, verify::generate_inputs(terms[1]->info, io).streams));
  CHECK(&pipeline.inputs(2) == &first);  // the same set, not a copy

  for (size_t k = 0; k < terms.size(); ++k) {
    const verify::InputSet& in = pipeline.inputs(k);
    const verify::InputSet expected = verify::generate_inputs(terms[k]->info, io);
    CHECK(same_streams(in.streams, expected.streams));
    const uint32_t fn = tm.term_functions[k];
    const int w = tm.module.at(fn).result_type.width;
    std::vector<std::vector<float>> exact(w, std::vector<float>(in.n)), ieee = exact;
    verify::ExactReference ref(tm.module);
    ref.evaluate_range(fn, in.streams, 0, in.n, exact, nullptr);
    ir::evaluate_float_range(tm.module, fn, in.streams, 0, in.n, ieee);
    const verify::ReferencePipeline::Values v = pipeline.values(k);
    CHECK_MESSAGE(same_streams(v.exact, exact), terms[k]->info.key());
    CHECK_MESSAGE(same_streams(v.ieee, ieee), terms[k]->info.key());
    pipeline.release(k);  // D_Blinn's inputs outlive D_GGX's release: they are D_GGX's
  }
}
