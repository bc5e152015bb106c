// verify/run/stages/intervals.cpp — the intervals stage (see intervals.h).
#include "verify/run/stages/intervals.h"

#include "verify/run/interval_selection.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {

TermIntervals select_intervals(const TermState& s) {
  std::vector<uint32_t> slack;  // ULPs a variant may be from the C++ and still pass without its interval
  std::vector<const Streams*> batches;
  for (size_t v : checked_variants()) {
    if (!s.gpu.ran(v)) continue;  // (fp16 on a device without shaderFloat16)
    slack.push_back(check_for(gpu_variants()[v]) == Check::Interval ? 0 : s.term().info.ulp_budget);
    batches.push_back(&s.gpu.of(v));
  }
  TermIntervals r;
  // Relaxed and fp16 keep fp32's shortcut where the C++ is held to an evaluation that lies in their
  // interval (tests/verify/precision_premise_test.cpp checks it for every term): relaxed's float C++ to the
  // IEEE float evaluation, each of its operations inside the fp32 bound and so inside the union; fp16's
  // brdf::half C++ to the IR's fp16 evaluation. Where the float C++ stands in for fp16's (cpp_stands_in)
  // nothing holds it to half semantics: every sample gets its interval.
  if (cpp_stands_in(s.options.precision))
    r.computed.assign(s.n(), 1);
  else
    r.computed = samples_needing_intervals(batches, slack, s.cpp, s.own, s.exact, s.n());
  r.allowed = intervals_where(s.module(), s.fn(), s.inputs.streams, r.computed, interval_ops(s.options.precision));
  return r;
}

}  // namespace brdf::verify
