// verify/run/stages/scan.cpp — the scan stage (see scan.h).
#include "verify/run/stages/scan.h"

#include <functional>

#include "verify/run/parallel.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {
namespace {

void make_references(TermState& s, TermScans& t) {
  TermIntervals& iv = s.intervals;
  const bool half = on_half_grid(s.options.precision);
  derive_bounds(iv.allowed, s.cpp, s.n(), iv.bound, iv.defined, &iv.computed, &s.exact, half);
  t.ref = {s.n(), &s.cpp, &s.exact, &iv.allowed, &iv.bound, &iv.defined, &iv.computed, &s.inputs.classes};
  t.ref.keep_histograms = s.options.keep_statistics;
  t.ref.half_ulps = half;
  s.outside_domain = outside_domain_samples(s.term().info, s.inputs);
  t.ref.outside_domain = &s.outside_domain;
  t.own_ref = t.ref;
  t.own_ref.cpp = &s.own;
  t.exact_ref = t.ref;
  t.exact_ref.cpp = &s.cpp_exact_op;
}

// Which scans run: the checks once per distinct (results, check), the statistics once per distinct batch
// that is not the C++'s (or, exact-op, the exact-op C++'s) bit for bit.
struct ScanJobs {
  std::vector<size_t> scan_of;               // per variant: the variant whose checks it takes
  std::vector<char> like_cpp;                // per distinct batch: bit for bit the C++
  std::vector<ScanResult> statistics;        // per distinct batch that is not
  std::vector<ScanResult> exact_statistics;  // per exact-op variant not bit for bit the exact-op C++
  std::vector<std::function<void()>> jobs;
};

void add_statistics_jobs(const TermState& s, TermScans& t, ScanJobs& j) {
  const auto& variants = gpu_variants();
  for (size_t v = 0; v < variants.size(); ++v) {
    if (!s.gpu.ran(v)) continue;
    if (is_exact_op(variants[v])) {
      t.like_exact_cpp[v] = same_bits(s.gpu.of(v), s.cpp_exact_op, s.n());
      // (A differing exact-op batch has failed: its distances to the C++ and to the exact value are measured.)
      if (!t.like_exact_cpp[v])
        j.jobs.push_back([&, v] { scan_statistics(s.gpu.of(v), t.exact_ref, j.exact_statistics[v]); });
      continue;
    }
    if (s.gpu.same_as[v] != v) continue;
    j.like_cpp[v] = same_bits(s.gpu.of(v), s.cpp, s.n());
    if (!j.like_cpp[v]) j.jobs.push_back([&, v] { scan_statistics(s.gpu.of(v), t.ref, j.statistics[v]); });
  }
}

void add_check_jobs(const TermState& s, TermScans& t, ScanJobs& j) {
  const auto& variants = gpu_variants();
  for (size_t v = 0; v < variants.size(); ++v) {
    j.scan_of[v] = v;
    if (!s.gpu.ran(v)) continue;
    for (size_t u = 0; u < v && j.scan_of[v] == v; ++u)
      if (j.scan_of[u] == u && check_for(variants[u]) == check_for(variants[v]) && s.gpu.same_as[u] == s.gpu.same_as[v])
        j.scan_of[v] = u;
    if (j.scan_of[v] != v) continue;
    if (is_exact_op(variants[v])) {
      if (!t.like_exact_cpp[v])  // (bit for bit the exact-op C++: no sample fails, the scan stays empty)
        j.jobs.push_back([&, v] {
          scan_exact(s.gpu.of(v), s.cpp_exact_op, s.n(), s.options.max_failures, t.variants[v], &s.inputs.classes);
        });
      continue;
    }
    j.jobs.push_back([&, v] {
      scan_checks(check_for(variants[v]), s.term().info.ulp_budget, s.gpu.of(v), t.ref, s.options.max_failures,
                  t.variants[v]);
    });
  }
}

// Each variant's statistics: its batch's, the C++'s where it is the C++'s bit for bit (to the C++ every
// distance 0), and the exact-op C++'s for an exact-op batch equal to it.
void share_statistics(const TermState& s, TermScans& t, const ScanJobs& j) {
  const auto& variants = gpu_variants();
  for (size_t v = 0; v < variants.size(); ++v) {
    if (!s.gpu.ran(v)) continue;
    if (j.scan_of[v] != v) t.variants[v] = t.variants[j.scan_of[v]];
    ScanResult& r = t.variants[v];
    const size_t batch = s.gpu.same_as[v];
    const bool exact = is_exact_op(variants[v]), cpp_bits = exact ? t.like_exact_cpp[v] : j.like_cpp[batch];
    const ScanResult& from =
        exact ? (cpp_bits ? t.exact_op_cpp() : j.exact_statistics[v]) : (cpp_bits ? t.cpp : j.statistics[batch]);
    r.defined = exact && cpp_bits ? t.cpp.defined : from.defined;
    r.to_exact = from.to_exact;
    r.worst_to_exact = from.worst_to_exact, r.worst_index = from.worst_index;
    r.exact_stats = from.exact_stats;
    for (size_t c = 0; c < kInputClasses; ++c) {
      r.to_cpp[c] = cpp_bits ? UlpSummary{.count = from.to_exact[c].count} : from.to_cpp[c];
      if (cpp_bits && s.options.keep_statistics) {
        auto zeros = std::make_shared<UlpStats>();
        zeros->add_zeros(from.to_exact[c].count);
        r.cpp_stats[c] = std::move(zeros);
      } else {
        r.cpp_stats[c] = cpp_bits ? nullptr : from.cpp_stats[c];
      }
    }
  }
}

}  // namespace

TermScans scan_term(TermState& s) {
  const size_t variants = gpu_variants().size();
  TermScans t;
  make_references(s, t);
  t.variants.resize(variants);
  t.like_exact_cpp.assign(variants, 0);
  t.exact_helpers = s.planned.calls_exact_helpers;
  ScanJobs j;
  j.scan_of.resize(variants);
  j.like_cpp.assign(variants, 0);
  j.statistics.resize(variants);
  j.exact_statistics.resize(variants);
  j.jobs.push_back([&] { t.cpp = scan_backend(Check::Ieee, 0, s.cpp, t.own_ref, s.options.max_failures); });
  add_statistics_jobs(s, t, j);
  add_check_jobs(s, t, j);
  parallel_jobs(j.jobs.size(), [&](size_t k) { j.jobs[k](); });
  share_statistics(s, t, j);
  return t;
}

}  // namespace brdf::verify
