// verify/run/stages/judge.cpp — the judge stage for the checked GPU variants and the C++ (see judge.h).
#include "verify/run/stages/judge.h"

#include <fmt/format.h>

#include "verify/run/interval_selection.h"
#include "verify/run/precision_rules.h"
#include "verify/run/reproducer.h"
#include "verify/run/stages/reproducer_lines.h"

namespace brdf::verify {
namespace {

// Whether a candidate fails |b|'s check on |v|'s kernel and is not covered by a known deviation: the
// shrinker's test.
BatchPredicate still_fails(TermState& s, CompiledCpp& cpp, TermWaivers& waivers, size_t v, Check check,
                           uint32_t budget) {
  return [&s, &cpp, &waivers, v, check, budget](const std::vector<std::vector<float>>& candidates) {
    const int width = s.width();
    const Streams cs = streams_of(candidates);
    const Streams g = s.kernels.kernel(v).run(cs, candidates.size());
    const Streams c = cpp.run(s.planned.slot, cs, candidates.size());
    const auto iv = intervals(s.module(), s.fn(), cs, candidates.size(), interval_ops(s.options.precision));
    for (size_t i = 0; i < candidates.size(); ++i) {
      std::vector<FloatInterval> allowed(width);
      std::vector<float> gv(width), cv(width);
      for (int q = 0; q < width; ++q) allowed[q] = iv[q][i], gv[q] = g[q][i], cv[q] = c[q][i];
      if (sample_fails(check, budget, gv, cv, allowed, on_half_grid(s.options.precision)) &&
          !waivers.covers(check, budget, candidates[i], gv, cv))
        return static_cast<int>(i);
    }
    return -1;
  };
}

// |b|'s lines: the worst sample per input class, its waivers, and each failing sample (shrunk with
// |shrink_pred| unless it is null). |cpp_column| is what the lines show as the C++.
void add_lines(TermState& s, ReproducerLines& lines, BackendResult& b, const ScanResult& scan,
               const Streams& cpp_column, const BatchPredicate* shrink_pred) {
  for (size_t c = 0; c < kInputClasses; ++c)
    if (scan.worst_index[c] < s.n() && scan.worst_to_exact[c] > 0) {
      const Line line = lines.sample(b.backend, scan.worst_index[c], cpp_column);
      b.worst_to_exact[c] = fmt::format("{} ulp: {}", scan.worst_to_exact[c], line.full);
      if (c == static_cast<size_t>(InputClass::InDomain))
        b.brief_worst_to_exact = fmt::format("{} ulp: {}", scan.worst_to_exact[c], line.brief);
    }
  for (Waiver& w : b.waivers) w.reproducer = lines.sample(b.backend, w.sample, cpp_column).full;
  for (size_t i : scan.outside_failing)
    b.outside_domain_reproducers.push_back(lines.sample(b.backend, i, cpp_column).full);
  std::vector<float> lo, hi;
  stream_domains(s.term().info, lo, hi);
  for (size_t i : scan.failing) {
    const Line line = lines.sample(b.backend, i, cpp_column);
    b.reproducers.push_back(line.full);
    b.brief_reproducers.push_back(line.brief);
    if (!s.options.shrink || !shrink_pred) continue;
    const Line shrunk = lines.shrunk(b.backend, shrink(row(s.inputs.streams, i), lo, hi, *shrink_pred));
    b.reproducers.push_back("  shrunk: " + shrunk.full);
    b.brief_reproducers.push_back("  shrunk: " + shrunk.brief);
  }
}

BackendResult judge_variant(TermState& s, const TermScans& t, CompiledCpp& cpp, TermWaivers& waivers, size_t v) {
  const GpuVariant& variant = gpu_variants()[v];
  BackendResult b;
  b.backend = variant.name();
  const Check check = check_for(variant);
  b.check = std::string(to_string(check));
  b.budget = s.term().info.ulp_budget;
  if (s.kernels.module_of[v] != v) b.same_program_as = gpu_variants()[s.kernels.module_of[v]].name();
  ScanResult scan = t.variants[v];  // less the failing samples that known deviations cover
  TermWaivers::Outcome waived = waivers.apply(check, b.budget, s.gpu.of(v), t.ref, s.options.max_failures, scan);
  b.waived = waived.waived, b.waivers = std::move(waived.kept);
  take_scan(b, scan, s.n(), s.options.keep_statistics);
  const BatchPredicate pred = still_fails(s, cpp, waivers, v, check, b.budget);
  ReproducerLines lines(s, cpp);
  add_lines(s, lines, b, scan, s.cpp, &pred);
  for (Waiver& w : b.waivers) {
    w.inputs = row(s.inputs.streams, w.sample);
    for (int q = 0; q < s.width(); ++q)
      w.value.push_back(s.gpu.of(v)[q][w.sample]), w.exact.push_back(s.exact[q][w.sample]);
  }
  return b;
}

}  // namespace

void take_scan(BackendResult& b, const ScanResult& scan, size_t n, bool keep_statistics) {
  b.samples = n;
  b.defined = scan.defined;
  b.worst_ulp = scan.worst_to_exact;
  if (keep_statistics) b.to_cpp_stats = scan.cpp_stats, b.to_exact_stats = scan.exact_stats;
  b.failures = scan.failures;
  b.failures_by_class = scan.failures_by_class;
  b.to_cpp = scan.to_cpp;
  b.to_exact = scan.to_exact;
  b.bound_ulp = scan.bound_ulp;
  b.beyond_bound = scan.beyond_bound;
  b.outside_domain = scan.outside_domain;
  b.pass = b.failures == 0;
}

void judge_checked(TermState& s, const TermScans& t, CompiledCpp& cpp, TermWaivers& waivers, TermResult& tr) {
  for (size_t v : checked_variants()) {
    if (!s.plan.gpu) {  // fp16 on a device without shaderFloat16: skipped, not passed
      BackendResult b;
      b.backend = gpu_variants()[v].name();
      b.check = std::string(to_string(check_for(gpu_variants()[v])));
      b.skipped = true;
      tr.backends.push_back(std::move(b));
      continue;
    }
    BackendResult b = judge_variant(s, t, cpp, waivers, v);
    tr.pass = tr.pass && b.pass;
    tr.backends.push_back(std::move(b));
  }
  BackendResult cb;
  cb.backend = "cpp";
  cb.check = std::string(to_string(Check::Ieee));
  if (cpp_stands_in(s.options.precision)) {  // the float C++, standing in for the fp16 one: not judged
    cb.skipped = true;
    tr.backends.push_back(std::move(cb));
    return;
  }
  take_scan(cb, t.cpp, s.n(), s.options.keep_statistics);
  ReproducerLines lines(s, cpp);
  add_lines(s, lines, cb, t.cpp, s.own, nullptr);  // its lines show the IEEE value it is held to as cpp
  tr.pass = tr.pass && cb.pass;
  tr.backends.push_back(std::move(cb));
}

}  // namespace brdf::verify
