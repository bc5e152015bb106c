// bench/reference_bench.cpp — the CPU side of a conformance run, per term, on one thread: the exact
// reference (midpoint-radius lanes, endpoint intervals where those cannot bound, MPFR fallback), the
// Vulkan acceptance intervals and the IEEE float evaluation, in million samples per second, with the
// shares of samples the endpoint tier ("tier 2") and MPFR had to decide. The reference must not be the
// bottleneck of the run (bench/README.md).
//   bench_reference [samples] [term ...]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/interval_lanes.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/input_generator.h"

int main(int argc, char** argv) {
  using namespace brdf;
  using Clock = std::chrono::steady_clock;
  const size_t samples = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : size_t{1} << 18;
  std::vector<std::string> only(argv + std::min(argc, 2), argv + argc);
  auto seconds = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  double t_inputs = 0, t_exact = 0, t_interval = 0, t_float = 0, total = 0;
  fmt::print("{:<34} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8}\n", "term (M samples/s, one thread)", "inputs", "exact",
             "interval", "float", "tier 2 %", "dd %", "mpfr %");
  for (auto profile : spec::kProfiles)
    for (const spec::Term* term : spec::terms_in_profile(profile)) {
      if (!only.empty() && std::find(only.begin(), only.end(), term->info.name) == only.end()) continue;
      if (term->info.profiles.front() != profile) continue;  // once, in its first profile
      spec::TracedModule tm = spec::trace_terms({term});
      const uint32_t fn = tm.term_functions[0];
      const int w = tm.module.at(fn).result_type.width;
      auto t = Clock::now();
      verify::InputOptions io;
      io.random = samples;
      verify::InputSet in = verify::generate_inputs(term->info, io);
      const double di = seconds(t);
      t = Clock::now();
      verify::ExactReference ref(tm.module);
      std::vector<std::vector<float>> exact(w, std::vector<float>(in.n));
      ref.evaluate_range(fn, in.streams, 0, in.n, exact, nullptr);
      const double de = seconds(t);
      t = Clock::now();
      std::vector<std::vector<verify::FloatInterval>> iv(w, std::vector<verify::FloatInterval>(in.n));
      verify::evaluate_intervals(tm.module, fn, verify::VulkanIntervalOps{}, in.streams, 0, in.n, iv);
      const double dv = seconds(t);
      t = Clock::now();
      ir::FloatEvaluator fe(tm.module);
      auto f = ir::evaluate_float_streams(fe, fn, in.streams, in.n);
      const double df = seconds(t);
      const double m = static_cast<double>(in.n) / 1e6;
      const double share = 100.0 / static_cast<double>(in.n);
      fmt::print("{:<34} {:>9.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>8.3f} {:>8.3f} {:>8.3f}\n", term->info.name, m / di,
                 m / de, m / dv, m / df,
                 share * static_cast<double>(ref.fast_path() - ref.midrad_path() - ref.double_double_path()),
                 share * static_cast<double>(ref.double_double_path()), share * static_cast<double>(ref.mpfr_path()));
      t_inputs += di, t_exact += de, t_interval += dv, t_float += df, total += m;
    }
  fmt::print("{:<34} {:>9.2f} {:>9.2f} {:>9.2f} {:>9.2f}\n", "all (M samples/s)", total / t_inputs, total / t_exact,
             total / t_interval, total / t_float);
  fmt::print("seconds for {:.1f} M samples: inputs {:.2f}, exact {:.2f}, interval {:.2f}, float {:.2f}\n", total,
             t_inputs, t_exact, t_interval, t_float);
  return 0;
}
