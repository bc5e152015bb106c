// bench/conformance_bench.cpp — the full conformance run: every term of both profiles; GLSL and HLSL, each
// pinned and as shipped, each as emitted and optimized; the compiled C++; N random inputs (default 2^20)
// plus the extreme set per term, in one process as `brdfgen verify --api ue4,ue5` runs it (a term the same
// in both profiles is verified once). Prints the wall time, where it went, checked samples per second,
// and the peak resident memory. Targets: <= 15 s wall, >= 50 M checked samples/s per term, <= 2 GiB.
// Exact-op mode's backends included (glsl/exact-op, hlsl/exact-op, cpp/exact-op) unless --no-exact-ops.
// --precision fp32,fp16,relaxed runs each precision in turn (issue 12's target: the three, both profiles,
// 2^20 random inputs per term and precision, <= 30 s wall and <= 2 GiB).
//   bench_conformance [samples] [--no-exact-ops] [--precision LIST]
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "spec/registry.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"
#include "verify/run/memory_reuse.h"
#include "verify/run/run_cache.h"

#include <optional>

int main(int argc, char** argv) {
  using namespace brdf;
  verify::reuse_freed_memory();  // as `brdfgen verify` does
  size_t samples = size_t{1} << 20;
  bool exact_ops = true;  // --no-exact-ops: without exact-op mode's backends (to measure what they cost)
  std::vector<spec::Precision> precisions{spec::Precision::Fp32};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--no-exact-ops") {
      exact_ops = false;
    } else if (std::string(argv[i]) == "--precision" && i + 1 < argc) {
      precisions.clear();
      std::string list = argv[++i];
      for (size_t at = 0; at <= list.size();) {
        const size_t comma = std::min(list.find(',', at), list.size());
        const std::optional<spec::Precision> p = spec::parse_precision(list.substr(at, comma - at));
        if (!p) return fmt::print(stderr, "bench_conformance: unknown precision in '{}'\n", list), 2;
        precisions.push_back(*p);
        at = comma + 1;
      }
    } else {
      samples = std::strtoull(argv[i], nullptr, 10);
    }
  }
  double total = 0, checked = 0;
  size_t intervals = 0;
  verify::RunTimes sum;
  bool pass = true;
  struct Steady {
    double samples_per_s;
    std::string term;
    size_t backends;
  };
  std::vector<Steady> steady;  // per term: samples / (term wall - its compile and first dispatches)
  verify::RunCache cache;      // as `brdfgen verify --api ue4,ue5`: a term the same in both profiles runs once
  size_t reused = 0;
  for (spec::Precision precision : precisions)
    for (auto profile : {spec::Profile::Ue4, spec::Profile::Ue5}) {
      verify::VerifyOptions o;
      o.cache = &cache;
      o.precision = precision;
      o.profile = profile;
      o.terms = spec::terms_in_profile(profile);
      o.samples = samples;
      o.shrink = false;
      o.exact_ops = exact_ops;
      verify::RunResult r = verify::run_conformance(o);
      pass = pass && r.pass;
      fmt::print("{} {}: {} terms, {}", spec::to_string(profile), spec::to_string(precision), r.terms.size(),
                 verify::format_times(r));
      total += r.times.total;
      for (const auto& t : r.terms) {
        checked += static_cast<double>(t.samples);
        if (!t.reused_from.empty()) {
          ++reused;
          continue;
        }
        steady.push_back({static_cast<double>(t.samples) / std::max(1e-9, t.seconds - t.setup_seconds),
                          fmt::format("{} {}", spec::to_string(profile), t.key), t.backends.size()});
        for (const auto& b : t.backends)
          if (!b.pass)
            fmt::print("FAIL {} {}: {} of {} samples\n  {}\n", t.key, b.backend, b.failures, b.samples,
                       b.reproducers.empty() ? std::string("(no reproducer)") : b.reproducers[0].substr(0, 1500));
      }
      sum.inputs += r.times.inputs, sum.compile += r.times.compile, sum.first_dispatch += r.times.first_dispatch;
      sum.dispatch += r.times.dispatch, sum.cpp += r.times.cpp, sum.reference += r.times.reference;
      sum.compare += r.times.compare, sum.intervals += r.times.intervals;
      intervals += r.intervals_computed;
    }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  fmt::print(
      "both profiles: {:.2f} s wall (target 15 s): inputs {:.2f}, compile {:.2f}, first dispatch {:.2f}, dispatch "
      "{:.2f}, C++ {:.2f}, reference {:.2f}, intervals {:.2f} ({} samples), compare {:.2f}\n",
      total, sum.inputs, sum.compile, sum.first_dispatch, sum.dispatch, sum.cpp, sum.reference, sum.intervals,
      intervals, sum.compare);
  fmt::print(
      "checked samples: {:.0f} ({:.2f} M/s end to end, target 50 M/s; {} term results reused from the ue4 run); peak "
      "RSS {:.0f} MiB (target 2048)\n",
      checked, checked / total / 1e6, reused, static_cast<double>(ru.ru_maxrss) / 1024.0);
  std::sort(steady.begin(), steady.end(),
            [](const Steady& a, const Steady& b) { return a.samples_per_s < b.samples_per_s; });
  if (!steady.empty()) {
    const Steady& med = steady[steady.size() / 2];
    fmt::print(
        "steady state per term (wall without its compile and first dispatches; one sample = one input checked on "
        "{} backends): median {:.2f} M samples/s ({:.1f} M backend results/s), slowest {:.2f} ({}), fastest {:.2f} "
        "({}); target 50 M/s\n",
        med.backends, med.samples_per_s / 1e6, med.samples_per_s * static_cast<double>(med.backends) / 1e6,
        steady.front().samples_per_s / 1e6, steady.front().term, steady.back().samples_per_s / 1e6, steady.back().term);
  }
  fmt::print("all terms {}\n", pass ? "pass" : "FAIL");
  return pass ? 0 : 1;
}
