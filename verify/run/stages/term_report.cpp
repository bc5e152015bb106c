// verify/run/stages/term_report.cpp — the report stage of one term (see term_report.h).
#include "verify/run/stages/term_report.h"

#include <algorithm>

#include "verify/numbers/ulp.h"

namespace brdf::verify {
namespace {

// The most ULPs between two variants' results over the defined samples (0 when they are the same batch).
uint64_t max_distance(const TermState& s, const std::string& a, const std::string& b) {
  const size_t u = variant_index(a), v = variant_index(b);
  if (s.gpu.same_as[u] == s.gpu.same_as[v]) return 0;
  uint64_t worst = 0;
  const Streams &x = s.gpu.of(u), &y = s.gpu.of(v);
  for (size_t i = 0; i < s.n(); ++i)
    for (int c = 0; c < s.width(); ++c)
      if (s.intervals.defined[i]) worst = std::max(worst, ulp_distance(x[c][i], y[c][i]));
  return worst;
}

}  // namespace

TermResult start_term_result(const TermState& s) {
  TermResult tr;
  tr.key = s.term().info.key();
  tr.samples = s.n();
  tr.extremes = s.n() - s.inputs.random_count;
  for (InputClass c : s.inputs.classes) ++of(tr.classes, c);
  return tr;
}

void add_rewrite_distances(const TermState& s, TermResult& tr) {
  tr.rewrite_glsl = max_distance(s, "glsl/shipped/emitted", "glsl/pinned/emitted");
  tr.rewrite_hlsl = max_distance(s, "hlsl/shipped/emitted", "hlsl/pinned/emitted");
}

}  // namespace brdf::verify
