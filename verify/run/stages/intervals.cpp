// verify/run/stages/intervals.cpp — the intervals stage (see intervals.h).
#include "verify/run/stages/intervals.h"

#include "verify/run/interval_selection.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {

TermIntervals select_intervals(const TermState& s) {
  std::vector<uint32_t> slack;  // ULPs a variant may be from the C++ and still pass without its interval
  std::vector<const Streams*> batches;
  for (size_t v : checked_variants()) {
    slack.push_back(check_for(gpu_variants()[v]) == Check::Interval ? 0 : s.term().info.ulp_budget);
    batches.push_back(&s.gpu.of(v));
  }
  TermIntervals r;
  // fp16: every sample gets its interval. The premise that lets fp32 skip most of them (the C++ value lies
  // in the interval, because it is the IEEE value of the term's operations) holds for the fp16 C++ only
  // once it is held to the IR's fp16 evaluation, which the run does not do yet. Relaxed keeps the shortcut:
  // |own| is the IEEE float evaluation at the (half) inputs, each of its operations inside the fp32 bound
  // and so inside the relaxed union (tests/verify/relaxed_premise_test.cpp checks it for every term).
  if (s.options.precision == spec::Precision::Fp16)
    r.computed.assign(s.n(), 1);
  else
    r.computed = samples_needing_intervals(batches, slack, s.cpp, s.own, s.exact, s.n());
  r.allowed = intervals_where(s.module(), s.fn(), s.inputs.streams, r.computed, interval_ops(s.options.precision));
  return r;
}

}  // namespace brdf::verify
