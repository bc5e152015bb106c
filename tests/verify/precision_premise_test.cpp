// tests/verify/precision_premise_test.cpp — the premise that lets fp16 and relaxed runs skip the interval of a
// sample whose pinned results equal the C++ or lie between it and the exact value: at half inputs, the
// evaluation the C++ is held to and the exact value rounded to half lie in the precision's interval. Relaxed:
// the IEEE float evaluation (neither the fp32 interval alone holds the half-rounded exact value, nor the
// fp16 one the float evaluation at overflow); fp16: the IR's fp16 evaluation (brdf::half's semantics).
#include <doctest/doctest.h>

#include <cmath>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "spec/registry.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/interval_lanes.h"
#include "verify/run/input_generator.h"
#include "verify/run/precision_rules.h"

using namespace brdf;

TEST_CASE(
    "precision_premise_test: the IEEE float evaluation and the half-rounded exact value lie in the relaxed interval") {
  size_t fp32_refuses_exact = 0, fp16_refuses_own = 0;
  for (spec::Profile p : {spec::Profile::Ue4, spec::Profile::Ue5}) {
    const std::vector<const spec::Term*> terms = spec::terms_in_profile(p);
    spec::TracedModule tm = spec::trace_terms(terms);
    ir::FloatEvaluator ieee(tm.module);
    for (size_t k = 0; k < terms.size(); ++k) {
      CAPTURE(terms[k]->info.key());
      const uint32_t fn = tm.term_functions[k];
      verify::InputOptions io;
      io.random = 1024;
      io.seed = 11;
      io.half = true;
      const verify::InputSet in = verify::generate_inputs(terms[k]->info, io);
      const auto own = ir::evaluate_float_streams(ieee, fn, in.streams, in.n);
      const auto exact = verify::ExactReference(tm.module).evaluate_streams(fn, in.streams, in.n);
      auto intervals = [&](spec::Precision precision) {
        std::vector<std::vector<verify::FloatInterval>> out(own.size(), std::vector<verify::FloatInterval>(in.n));
        verify::evaluate_intervals(tm.module, fn, verify::interval_ops(precision), in.streams, 0, in.n, out);
        return out;
      };
      const auto relaxed = intervals(spec::Precision::Relaxed), f32 = intervals(spec::Precision::Fp32),
                 f16 = intervals(spec::Precision::Fp16);
      size_t outside = 0;
      for (size_t c = 0; c < own.size(); ++c)
        for (size_t i = 0; i < in.n; ++i) {
          const float e = round_to_half(exact[c][i]);
          outside += !relaxed[c][i].contains(own[c][i]) + (!std::isnan(e) && !relaxed[c][i].contains(e));
          fp32_refuses_exact += !std::isnan(e) && !f32[c][i].contains(e);
          fp16_refuses_own += !f16[c][i].contains(own[c][i]);
        }
      CHECK(outside == 0);
    }
  }
  // Neither table alone would do: the union matters.
  CHECK(fp32_refuses_exact > 0);
  CHECK(fp16_refuses_own > 0);
}

TEST_CASE(
    "precision_premise_test: in fp16, the IR's fp16 evaluation and the half-rounded exact value lie in the fp16 "
    "interval") {
  // The premise of fp16's interval shortcut: the C++ is held to ir::evaluate_half_streams bit for bit.
  for (spec::Profile p : {spec::Profile::Ue4, spec::Profile::Ue5}) {
    const std::vector<const spec::Term*> terms = spec::terms_in_profile(p);
    spec::TracedModule tm = spec::trace_terms(terms);
    for (size_t k = 0; k < terms.size(); ++k) {
      CAPTURE(terms[k]->info.key());
      const uint32_t fn = tm.term_functions[k];
      verify::InputOptions io;
      io.random = 1024;
      io.seed = 11;
      io.half = true;
      const verify::InputSet in = verify::generate_inputs(terms[k]->info, io);
      const auto own = ir::evaluate_half_streams(tm.module, fn, in.streams, in.n);
      const auto exact = verify::ExactReference(tm.module).evaluate_streams(fn, in.streams, in.n);
      std::vector<std::vector<verify::FloatInterval>> f16(own.size(), std::vector<verify::FloatInterval>(in.n));
      verify::evaluate_intervals(tm.module, fn, verify::interval_ops(spec::Precision::Fp16), in.streams, 0, in.n, f16);
      size_t outside = 0;
      for (size_t c = 0; c < own.size(); ++c)
        for (size_t i = 0; i < in.n; ++i) {
          const float e = round_to_half(exact[c][i]);
          if (!f16[c][i].contains(own[c][i]) || (!std::isnan(e) && !f16[c][i].contains(e))) {
            ++outside;
            MESSAGE("sample " << i << " own " << own[c][i] << " exact " << e << " [" << f16[c][i].lo << ", "
                              << f16[c][i].hi << "]");
          }
        }
      CHECK(outside == 0);
    }
  }
}
