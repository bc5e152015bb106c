// tests/verify/interval_premise_test.cpp — the premises that let a conformance run skip the acceptance
// interval of a sample where every pinned GPU result equals the C++ bit for bit or lies between it and the
// exact value: the IEEE evaluation of a term's operations (which the C++ must equal, or the sample gets
// its interval) is itself a result the Vulkan rules allow, and the correctly rounded exact value lies in
// the interval too. Checked for every term of both profiles over the verifier's own inputs (random, bit
// patterns and the extreme set), and shown to matter: a value one float outside is caught.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/interval_lanes.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/backend_scan.h"
#include "verify/run/input_generator.h"
#include "verify/run/interval_selection.h"

using namespace brdf;

TEST_CASE("interval_premise_test: the IEEE evaluation and the exact value of every term lie in its Vulkan interval") {
  for (spec::Profile p : spec::kProfiles) {
    const std::vector<const spec::Term*> terms = spec::terms_in_profile(p);
    spec::TracedModule tm = spec::trace_terms(terms);
    ir::FloatEvaluator ieee(tm.module);
    for (size_t k = 0; k < terms.size(); ++k) {
      const uint32_t fn = tm.term_functions[k];
      verify::InputOptions io;
      io.random = 4096;
      io.seed = 11;
      const verify::InputSet in = verify::generate_inputs(terms[k]->info, io);
      const auto own = ir::evaluate_float_streams(ieee, fn, in.streams, in.n);
      const auto exact = verify::ExactReference(tm.module).evaluate_streams(fn, in.streams, in.n);
      std::vector<std::vector<verify::FloatInterval>> allowed(own.size(), std::vector<verify::FloatInterval>(in.n));
      verify::evaluate_intervals(tm.module, fn, verify::VulkanIntervalOps{}, in.streams, 0, in.n, allowed);
      size_t outside = 0, exact_outside = 0, bounded = 0, caught = 0;
      for (size_t c = 0; c < own.size(); ++c)
        for (size_t i = 0; i < in.n; ++i) {
          const verify::FloatInterval& iv = allowed[c][i];
          if (!iv.contains(own[c][i])) {
            ++outside;
            MESSAGE(terms[k]->info.key() << " sample " << i << " component " << c << ": "
                                         << std::bit_cast<uint32_t>(own[c][i]) << " outside [" << iv.lo << ", " << iv.hi
                                         << "]");
          }
          if (!std::isnan(exact[c][i]) && !iv.contains(exact[c][i])) {
            ++exact_outside;
            MESSAGE(terms[k]->info.key() << " sample " << i << " component " << c << ": exact "
                                         << std::bit_cast<uint32_t>(exact[c][i]) << " outside [" << iv.lo << ", "
                                         << iv.hi << "]");
          }
          if (iv.any || !std::isfinite(iv.hi)) continue;
          ++bounded;
          // The interval is a real bound: the next float above its upper end is refused.
          if (!iv.contains(std::nextafter(iv.hi, INFINITY))) ++caught;
        }
      CHECK_MESSAGE(outside == 0, spec::to_string(p) << " " << terms[k]->info.key());
      CHECK_MESSAGE(exact_outside == 0, spec::to_string(p) << " " << terms[k]->info.key());
      CHECK_MESSAGE(caught == bounded, spec::to_string(p) << " " << terms[k]->info.key());
      CHECK_MESSAGE(bounded > 0, spec::to_string(p) << " " << terms[k]->info.key());
    }
  }
}

TEST_CASE("interval_premise_test: a sample without an interval passes every check and is defined unless NaN") {
  // Sample 0 has an interval that refuses the result; sample 1 has none (all backends agreed with the
  // C++), sample 2 none and a NaN exact value.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::vector<float>> cpp{{1.0f, 2.0f, 3.0f}}, exact{{1.0f, 2.0f, nan}};
  std::vector<std::vector<verify::FloatInterval>> allowed{
      {verify::FloatInterval::point(1.5f), verify::FloatInterval{}, verify::FloatInterval{}}};
  std::vector<std::vector<float>> got{{1.0f, 2.0f, 3.0f}};
  const std::vector<char> computed{1, 0, 0};
  std::vector<std::vector<uint64_t>> bound;
  std::vector<char> defined;
  verify::derive_bounds(allowed, cpp, 3, bound, defined, &computed, &exact);
  CHECK(defined == std::vector<char>{1, 1, 0});
  CHECK(bound[0] == std::vector<uint64_t>{4194304, 0, 0});  // 1.5 is 2^22 ULPs of [1, 2) above 1
  verify::ScanReference ref{3, &cpp, &exact, &allowed, &bound, &defined, &computed};
  const verify::ScanResult r = verify::scan_backend(verify::Check::Interval, 0, got, ref, 3);
  CHECK(r.failing == std::vector<size_t>{0});
  CHECK(r.defined[0] == 2);
  CHECK(r.bound_ulp == 4194304);
  // With every interval present, the empty default intervals of samples 1 and 2 refuse their results.
  verify::ScanReference all = ref;
  all.computed = nullptr;
  CHECK(verify::scan_backend(verify::Check::Interval, 0, got, all, 3).failures == 3);
}

TEST_CASE("interval_premise_test: which samples get an interval") {
  // Two variants, pinned (slack 0) and as shipped (slack 2); 130 samples, of which 0, 64 and 128 get theirs
  // in any case. The C++ is 1 everywhere, the exact value 1 + 2 ulp.
  constexpr size_t n = 130;
  const float one = 1.0f, up1 = std::nextafter(one, 2.0f), up2 = std::nextafter(up1, 2.0f),
              up3 = std::nextafter(up2, 2.0f), down1 = std::nextafter(one, 0.0f);
  std::vector<std::vector<float>> cpp{std::vector<float>(n, one)}, own = cpp, exact{std::vector<float>(n, up2)};
  std::vector<std::vector<std::vector<float>>> gpu{cpp, cpp};
  gpu[0][0][1] = up1;    // pinned, between the C++ and the exact value: passes without its interval
  gpu[0][0][2] = up2;    // pinned, the exact value itself
  gpu[0][0][3] = up3;    // pinned, beyond the exact value
  gpu[0][0][4] = down1;  // pinned, on the other side of the C++
  gpu[0][0][5] = std::numeric_limits<float>::quiet_NaN();
  gpu[1][0][6] = up2;  // as shipped, within its slack of 2
  gpu[1][0][7] = up3;  // as shipped, beyond it
  own[0][8] = up1;     // the C++ is not its operations' IEEE value
  exact[0][9] = std::numeric_limits<float>::quiet_NaN();
  gpu[0][0][9] = up1;  // pinned, next to a NaN exact value
  const std::vector<char> need = verify::samples_needing_intervals({&gpu[0], &gpu[1]}, {0, 2}, cpp, own, exact, n);
  std::vector<size_t> marked;
  for (size_t i = 0; i < n; ++i)
    if (need[i]) marked.push_back(i);
  CHECK(marked == std::vector<size_t>{0, 3, 4, 5, 7, 8, 9, 64, 128});
}
