// tests/verify/batch_evaluation_test.cpp — the lane-batched evaluations (gen/ir/lanes.h) give exactly
// what the per-sample interpreter gives, for every term of both profiles over the verifier's own inputs
// (bit patterns, extremes, a partial last group of lanes): the IEEE float evaluation, the exact
// reference (fast path per lane, MPFR for the lanes it cannot decide) and the Vulkan intervals.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/interval_lanes.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/input_generator.h"

using namespace brdf;

namespace {
// Every term of both profiles: one traced module per profile (a term may differ between them).
struct AllTerms {
  std::vector<const spec::Term*> terms;
  spec::TracedModule tm;
  explicit AllTerms(spec::Profile p) : terms(spec::terms_in_profile(p)), tm(spec::trace_terms(terms)) {}
};
using spec::kProfiles;
verify::InputSet inputs_for(const spec::Term& term) {
  verify::InputOptions io;
  io.random = 1000;  // not a multiple of the lane count: the last group is partial
  io.seed = 7;
  io.max_extremes = 300;
  return verify::generate_inputs(term.info, io);
}
std::vector<float> row(const verify::InputSet& in, size_t i) {
  std::vector<float> r;
  for (const auto& s : in.streams) r.push_back(s[i]);
  return r;
}
}  // namespace

TEST_CASE(
    "batch_evaluation_test: lane-batched float evaluation is bit for bit the per-sample evaluation (NaNs: any NaN)") {
  for (spec::Profile p : kProfiles) {
    AllTerms all(p);
    ir::FloatEvaluator scalar(all.tm.module);
    for (size_t k = 0; k < all.terms.size(); ++k) {
      const uint32_t fn = all.tm.term_functions[k];
      verify::InputSet in = inputs_for(*all.terms[k]);
      auto batch = ir::evaluate_float_streams(scalar, fn, in.streams, in.n);
      size_t differ = 0;
      for (size_t i = 0; i < in.n; ++i) {
        std::vector<float> one = ir::evaluate_float(scalar, fn, row(in, i));
        for (size_t c = 0; c < one.size(); ++c)
          if (!test::same_value_bits(one[c], batch[c][i])) {
            ++differ;
            MESSAGE(all.terms[k]->info.key() << " sample " << i << ": " << std::bit_cast<uint32_t>(one[c]) << " vs "
                                             << std::bit_cast<uint32_t>(batch[c][i]));
          }
      }
      CHECK_MESSAGE(differ == 0, all.terms[k]->info.key());
    }
  }
}

TEST_CASE("batch_evaluation_test: the batched exact reference equals per-sample evaluation, in any split") {
  size_t fast = 0, mpfr = 0;
  for (spec::Profile p : kProfiles) {
    AllTerms all(p);
    for (size_t k = 0; k < all.terms.size(); ++k) {
      const uint32_t fn = all.tm.term_functions[k];
      const int w = all.tm.module.at(fn).result_type.width;
      verify::InputSet in = inputs_for(*all.terms[k]);
      verify::ExactReference batch_ref(all.tm.module), split_ref(all.tm.module), one_ref(all.tm.module);
      std::vector<std::vector<float>> whole(w, std::vector<float>(in.n)), split = whole;
      batch_ref.evaluate_range(fn, in.streams, 0, in.n, whole, nullptr);
      split_ref.evaluate_range(fn, in.streams, 517, in.n, split, nullptr);  // two ranges, out of order
      split_ref.evaluate_range(fn, in.streams, 0, 517, split, nullptr);
      fast += batch_ref.fast_path(), mpfr += batch_ref.mpfr_path();
      CHECK(batch_ref.fast_path() + batch_ref.mpfr_path() == in.n);
      size_t differ = 0;
      for (size_t i = 0; i < in.n; ++i) {
        verify::ExactResult r = one_ref.evaluate(fn, row(in, i));
        for (int c = 0; c < w; ++c)
          differ += !test::same_value_bits(r.value[c], whole[c][i]) + !test::same_value_bits(r.value[c], split[c][i]);
      }
      CHECK_MESSAGE(differ == 0, all.terms[k]->info.key());
    }
  }
  // Both paths were exercised, within the same groups of lanes.
  CHECK(fast > 0);
  CHECK(mpfr > 0);
}

TEST_CASE("batch_evaluation_test: batched Vulkan intervals equal the per-sample interval evaluation") {
  size_t any = 0, bounded = 0;
  for (spec::Profile p : kProfiles) {
    AllTerms all(p);
    ir::Evaluator<verify::VulkanIntervalOps> scalar(all.tm.module);
    const verify::VulkanIntervalOps ops{};
    for (size_t k = 0; k < all.terms.size(); ++k) {
      const uint32_t fn = all.tm.term_functions[k];
      const ir::Function& f = all.tm.module.at(fn);
      const int w = f.result_type.width;
      verify::InputSet in = inputs_for(*all.terms[k]);
      std::vector<std::vector<verify::FloatInterval>> batch(w, std::vector<verify::FloatInterval>(in.n));
      verify::evaluate_intervals(all.tm.module, fn, ops, in.streams, 0, in.n, batch);
      size_t differ = 0;
      std::vector<ir::Evaluator<verify::VulkanIntervalOps>::V> args(f.params.size());
      for (size_t i = 0; i < in.n; ++i) {
        size_t s = 0;
        for (size_t p = 0; p < f.params.size(); ++p)
          for (int c = 0; c < f.params[p].type.width; ++c)
            args[p].c[c] = verify::input_interval(in.streams[s++][i], ops);
        const auto r = scalar.run(fn, args);
        for (int c = 0; c < w; ++c) {
          const verify::FloatInterval& a = r.c[c];
          const verify::FloatInterval& b = batch[c][i];
          differ += a.any != b.any || (!a.any && (!test::same_bits(a.lo, b.lo) || !test::same_bits(a.hi, b.hi)));
          (a.any ? any : bounded) += 1;
        }
      }
      CHECK_MESSAGE(differ == 0, all.terms[k]->info.key());
    }
  }
  CHECK(any > 0);
  CHECK(bounded > 0);
}
