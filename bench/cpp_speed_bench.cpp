// bench/cpp_speed_bench.cpp — ns/eval of brdfgen's emitted C++ (generated/brdf_ue4.h) vs a hand-written port, per term.
//
// One Google Benchmark per term x {emitted, reference}: each iteration evaluates the term over the same
// 4096 deterministic in-domain inputs (structure-of-arrays, float3 built per element on both sides) and
// stores the results; both sides live in this translation unit (-O2 -ffp-contract=off). After the normal
// benchmark output a summary prints ns/eval per side and the ratio emitted/reference (median over
// --benchmark_repetitions when given).
//
// Usage: bench_cpp_speed [--benchmark_* flags], e.g. --benchmark_repetitions=5 --benchmark_filter=D_GGX
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "brdf_reference.h"
#include "brdf_ue4.h"

namespace {

constexpr size_t kN = 4096;

// Inputs in their domains: roughness in [0.05, 1], cosines in [0.02, 1], colours in [0, 1], unit vectors.
struct Inputs {
  alignas(64) float rough[kN], rough_y[kN], noh[kN], nov[kN], nol[kN], voh[kN];
  alignas(64) float cx[kN], cy[kN], cz[kN];  // DiffuseColor / SpecularColor
  alignas(64) float hx[kN], hy[kN], hz[kN], xx[kN], xy[kN], xz[kN], yx[kN], yy[kN], yz[kN];  // H, X, Y
};
struct Outputs {
  alignas(64) float x[kN], y[kN], z[kN];
};
Inputs g_in;
Outputs g_out;

// splitmix64: deterministic on every platform (unlike std::uniform_real_distribution).
struct Rng {
  uint64_t s;
  float uniform(float lo, float hi) {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<float>(z >> 40) * (1.0f / 16777216.0f);
  }
  void unit(float& x, float& y, float& z) {
    float l = 0;
    do {
      x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
      l = x * x + y * y + z * z;
    } while (l < 0.01f || l > 1.0f);
    l = std::sqrt(l);
    x /= l, y /= l, z /= l;
  }
};

void fill_inputs() {
  Rng rng{20240613};
  for (size_t i = 0; i < kN; ++i) {
    g_in.rough[i] = rng.uniform(0.05f, 1.0f);
    g_in.rough_y[i] = rng.uniform(0.05f, 1.0f);
    g_in.noh[i] = rng.uniform(0.02f, 1.0f);
    g_in.nov[i] = rng.uniform(0.02f, 1.0f);
    g_in.nol[i] = rng.uniform(0.02f, 1.0f);
    g_in.voh[i] = rng.uniform(0.02f, 1.0f);
    g_in.cx[i] = rng.uniform(0.0f, 1.0f);
    g_in.cy[i] = rng.uniform(0.0f, 1.0f);
    g_in.cz[i] = rng.uniform(0.0f, 1.0f);
    rng.unit(g_in.hx[i], g_in.hy[i], g_in.hz[i]);
    rng.unit(g_in.xx[i], g_in.xy[i], g_in.xz[i]);
    rng.unit(g_in.yx[i], g_in.yy[i], g_in.yz[i]);
  }
}

void finish(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kN));
  // kN * iterations / CPU seconds, inverted: CPU seconds per evaluation (printed with an SI prefix).
  state.counters["time/eval"] =
      benchmark::Counter(kN, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class F>
void scalar_loop(benchmark::State& state, F f) {
  for (auto _ : state) {
    for (size_t i = 0; i < kN; ++i) g_out.x[i] = f(i);
    float* out = g_out.x;
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  finish(state);
}

template <class F>
void vec3_loop(benchmark::State& state, F f) {
  for (auto _ : state) {
    for (size_t i = 0; i < kN; ++i) {
      auto r = f(i);
      g_out.x[i] = r.x, g_out.y[i] = r.y, g_out.z[i] = r.z;
    }
    float *ox = g_out.x, *oy = g_out.y, *oz = g_out.z;
    benchmark::DoNotOptimize(ox);
    benchmark::DoNotOptimize(oy);
    benchmark::DoNotOptimize(oz);
    benchmark::ClobberMemory();
  }
  finish(state);
}

// Results compared bit for bit (both sides are the same math in the same evaluation order).
bool same_bits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }
template <class V>
bool same_bits(const V& a, const V& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
template <class FE, class FR>
size_t mismatches(FE fe, FR fr) {
  size_t n = 0;
  for (size_t i = 0; i < kN; ++i) {
    auto e = fe(i);
    auto r = fr(i);
    brdf_ref::vec3 e3{0, 0, 0}, r3{0, 0, 0};
    if constexpr (std::is_same_v<decltype(e), float>)
      e3.x = e, r3.x = r;
    else
      e3 = {e.x, e.y, e.z}, r3 = r;
    n += same_bits(e3, r3) ? 0 : 1;
  }
  return n;
}

// ARGS is the call's argument list, written once with V3 for the side's float3 type.
#define BRDF_BENCH_EMITTED(NAME, ARGS)        \
  [](size_t i) {                              \
    using V3 [[maybe_unused]] = brdf::float3; \
    return brdf::NAME ARGS;                   \
  }
#define BRDF_BENCH_REFERENCE(NAME, ARGS)        \
  [](size_t i) {                                \
    using V3 [[maybe_unused]] = brdf_ref::vec3; \
    return brdf_ref::NAME ARGS;                 \
  }
#define COLOR \
  V3 { g_in.cx[i], g_in.cy[i], g_in.cz[i] }
#define SHADE g_in.rough[i], g_in.nov[i], g_in.nol[i], g_in.voh[i]

// The hand-written ports of bench/reference, each with the loop and the call arguments of its signature:
// X(NAME, LOOP, ARGS). They are written here, not taken from the registry, because both calls are
// compiled into this translation unit; main() checks that they are bench/CMakeLists.txt's BENCH_TERMS.
#define BRDF_BENCH_TERMS(X)                                                               \
  X(D_GGX, scalar_loop, (g_in.rough[i], g_in.noh[i]))                                     \
  X(D_Blinn, scalar_loop, (g_in.rough[i], g_in.noh[i]))                                   \
  X(D_Beckmann, scalar_loop, (g_in.rough[i], g_in.noh[i]))                                \
  X(D_GGXaniso, scalar_loop,                                                              \
    (g_in.rough[i], g_in.rough_y[i], g_in.noh[i], V3{g_in.hx[i], g_in.hy[i], g_in.hz[i]}, \
     V3{g_in.xx[i], g_in.xy[i], g_in.xz[i]}, V3{g_in.yx[i], g_in.yy[i], g_in.yz[i]}))     \
  X(Diffuse_Lambert, vec3_loop, (COLOR))                                                  \
  X(Diffuse_Burley, vec3_loop, (COLOR, SHADE))                                            \
  X(Diffuse_OrenNayar, vec3_loop, (COLOR, SHADE))                                         \
  X(Vis_Schlick, scalar_loop, (g_in.rough[i], g_in.nov[i], g_in.nol[i]))                  \
  X(Vis_SmithJointApprox, scalar_loop, (g_in.rough[i], g_in.nov[i], g_in.nol[i]))         \
  X(Vis_Kelemen, scalar_loop, (g_in.voh[i]))                                              \
  X(F_Schlick, vec3_loop, (COLOR, g_in.voh[i]))                                           \
  X(F_SchlickSG, vec3_loop, (COLOR, g_in.voh[i]))                                         \
  X(F_Fresnel, vec3_loop, (COLOR, g_in.voh[i]))                                           \
  X(EnvBRDFApprox, vec3_loop, (COLOR, g_in.rough[i], g_in.nov[i]))

#define BRDF_BENCH_TERM(NAME, LOOP, ARGS)                                                   \
  void NAME##_emitted(benchmark::State& s) { LOOP(s, BRDF_BENCH_EMITTED(NAME, ARGS)); }     \
  void NAME##_reference(benchmark::State& s) { LOOP(s, BRDF_BENCH_REFERENCE(NAME, ARGS)); } \
  size_t NAME##_mismatches() { return mismatches(BRDF_BENCH_EMITTED(NAME, ARGS), BRDF_BENCH_REFERENCE(NAME, ARGS)); }
BRDF_BENCH_TERMS(BRDF_BENCH_TERM)
#undef BRDF_BENCH_TERM

struct Term {
  const char* name;
  void (*emitted)(benchmark::State&);
  void (*reference)(benchmark::State&);
  size_t (*mismatches)();
};
#define BRDF_BENCH_ENTRY(NAME, LOOP, ARGS) {#NAME, NAME##_emitted, NAME##_reference, NAME##_mismatches},
const Term kTerms[] = {BRDF_BENCH_TERMS(BRDF_BENCH_ENTRY)};
#undef BRDF_BENCH_ENTRY

#undef BRDF_BENCH_TERMS
#undef SHADE
#undef COLOR
#undef BRDF_BENCH_REFERENCE
#undef BRDF_BENCH_EMITTED

// The ports' names, space-separated, as BENCH_TERMS lists them (BRDFGEN_BENCH_TERMS).
std::string port_names() {
  std::string names;
  for (const Term& t : kTerms) names += (names.empty() ? "" : " ") + std::string(t.name);
  return names;
}

// Console output as usual, plus each benchmark's ns/eval: the "median" aggregate when repetitions are
// reported as aggregates, else the median of its individual runs.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  explicit SummaryReporter(bool color) : ConsoleReporter(color ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      double ns = r.GetAdjustedCPUTime() / static_cast<double>(kN);  // time unit is ns (set below)
      const std::string name = r.run_name.function_name;
      if (r.run_type == Run::RT_Iteration)
        samples_[name].push_back(ns);
      else if (r.aggregate_name == "median")
        median_agg_[name] = ns;
    }
  }
  // ns/eval of `name`, or a negative value when it did not run.
  double ns_per_eval(const std::string& name) const {
    if (auto it = median_agg_.find(name); it != median_agg_.end()) return it->second;
    auto it = samples_.find(name);
    if (it == samples_.end() || it->second.empty()) return -1;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }

 private:
  std::map<std::string, std::vector<double>> samples_;
  std::map<std::string, double> median_agg_;
};

}  // namespace

int main(int argc, char** argv) {
  if (port_names() != BRDFGEN_BENCH_TERMS) {
    std::fprintf(stderr, "the ports in bench/cpp_speed_bench.cpp (%s) are not BENCH_TERMS (%s)\n", port_names().c_str(),
                 BRDFGEN_BENCH_TERMS);
    return 2;
  }
  fill_inputs();
  for (const Term& t : kTerms) {
    benchmark::RegisterBenchmark((std::string(t.name) + "/emitted").c_str(), t.emitted)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark((std::string(t.name) + "/reference").c_str(), t.reference)
        ->Unit(benchmark::kNanosecond);
  }
  // A custom reporter does not see --benchmark_color: colour only on a terminal, and never when asked not to.
  bool color = isatty(STDOUT_FILENO) != 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--benchmark_color=false" || a == "--benchmark_color=no") color = false;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  SummaryReporter reporter(color);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\nsummary: ns/eval (CPU time / %zu inputs), ratio = emitted / reference\n", kN);
  std::printf("%-22s %10s %10s %8s  %s\n", "term", "emitted", "reference", "ratio", "results differing (of 4096)");
  for (const Term& t : kTerms) {
    double e = reporter.ns_per_eval(std::string(t.name) + "/emitted");
    double r = reporter.ns_per_eval(std::string(t.name) + "/reference");
    if (e < 0 || r < 0) continue;  // filtered out
    std::printf("%-22s %10.3f %10.3f %8.3f  %zu\n", t.name, e, r, e / r, t.mismatches());
  }
  return 0;
}
