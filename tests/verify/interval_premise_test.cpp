// tests/verify/interval_premise_test.cpp — the premise that lets a conformance run skip the acceptance
// interval of a sample where every GPU result equals the C++ bit for bit: the IEEE evaluation of a term's
// operations (which the C++ must equal, or the sample gets its interval) is itself a result the Vulkan
// rules allow. Checked for every term of both profiles over the verifier's own inputs (random, bit
// patterns and the extreme set), and shown to matter: a value one float outside is caught.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "verify/backend_scan.h"
#include "verify/input_generator.h"
#include "verify/vulkan_interval.h"

using namespace brdf;

TEST_CASE("interval_premise_test: the IEEE evaluation of every term lies in its Vulkan acceptance interval") {
  for (spec::Profile p : {spec::Profile::Ue4, spec::Profile::Ue5}) {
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
      std::vector<std::vector<verify::FloatInterval>> allowed(own.size(), std::vector<verify::FloatInterval>(in.n));
      verify::evaluate_intervals(tm.module, fn, verify::VulkanIntervalOps{}, in.streams, 0, in.n, allowed);
      size_t outside = 0, bounded = 0, caught = 0;
      for (size_t c = 0; c < own.size(); ++c)
        for (size_t i = 0; i < in.n; ++i) {
          const verify::FloatInterval& iv = allowed[c][i];
          if (!iv.contains(own[c][i])) {
            ++outside;
            MESSAGE(terms[k]->info.key() << " sample " << i << " component " << c << ": "
                                         << std::bit_cast<uint32_t>(own[c][i]) << " outside [" << iv.lo << ", " << iv.hi
                                         << "]");
          }
          if (iv.any || !std::isfinite(iv.hi)) continue;
          ++bounded;
          // The interval is a real bound: the next float above its upper end is refused.
          if (!iv.contains(std::nextafter(iv.hi, INFINITY))) ++caught;
        }
      CHECK_MESSAGE(outside == 0, spec::to_string(p) << " " << terms[k]->info.key());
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
  CHECK(r.defined == 2);
  CHECK(r.bound_ulp == 4194304);
  // With every interval present, the empty default intervals of samples 1 and 2 refuse their results.
  verify::ScanReference all = ref;
  all.computed = nullptr;
  CHECK(verify::scan_backend(verify::Check::Interval, 0, got, all, 3).failures == 3);
}
