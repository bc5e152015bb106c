// verify/run/stages/intervals.cpp — the intervals stage (see intervals.h).
#include "verify/run/stages/intervals.h"

#include "verify/run/interval_selection.h"

namespace brdf::verify {

TermIntervals select_intervals(const TermState& s) {
  std::vector<uint32_t> slack;  // ULPs a variant may be from the C++ and still pass without its interval
  std::vector<const Streams*> batches;
  for (size_t v : checked_variants()) {
    slack.push_back(check_for(gpu_variants()[v]) == Check::Interval ? 0 : s.term().info.ulp_budget);
    batches.push_back(&s.gpu.of(v));
  }
  TermIntervals r;
  r.computed = samples_needing_intervals(batches, slack, s.cpp, s.own, s.exact, s.n());
  r.allowed = intervals_where(s.module(), s.fn(), s.inputs.streams, r.computed);
  return r;
}

}  // namespace brdf::verify
