// verify/backends/cpp_timing.cpp — the timing program of cpp_timing.h: generated, compiled, run, parsed.
#include "verify/backends/cpp_timing.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "emit/emit.h"
#include "verify/backends/cpp_backend.h"
#include "verify/backends/process.h"

namespace brdf::verify {
namespace fs = std::filesystem;
namespace {

// `timer FILE N RUNS`: FILE holds every function's input streams in order (N floats each); prints one line
// "median min max" in ns per evaluation per function. The result components are summed into a volatile so
// the loops are not optimized away.
std::string program(const std::vector<TimedFunction>& fns) {
  const std::unique_ptr<emit::CLikeEmitter> cpp = emit::make_emitter(emit::Target::Cpp);
  std::string loops;
  size_t first = 0;
  for (const TimedFunction& t : fns) {
    const ir::Function& f = *t.function;
    const bool half = t.precision == spec::Precision::Fp16;
    auto in = [&](size_t s) { return half ? fmt::format("brdf::half(in[{}][i])", s) : fmt::format("in[{}][i]", s); };
    std::string args;
    size_t s = first;
    for (size_t p = 0; p < f.params.size(); ++p) {
      const int w = f.params[p].type.width;
      std::string a = w == 1 ? in(s) : fmt::format("brdf::{}{}(", half ? "half" : "float", w);
      for (int c = 0; w > 1 && c < w; ++c) a += (c ? ", " : "") + in(s + c);
      if (w > 1) a += ")";
      s += w;
      args += (p ? ", " : "") + a;
    }
    first = s;
    const int rw = f.result_type.width;
    auto component = [&](const std::string& r) { return half ? "float(" + r + ")" : r; };
    std::string sum = component(rw == 1 ? "r" : "r.x");
    for (int c = 1; c < rw; ++c) sum += " + " + component(fmt::format("r.{}", "xyzw"[c]));
    loops += fmt::format(
        "  time([&] {{\n    float acc = 0;\n    for (size_t i = 0; i < n; ++i) {{\n      const auto r = "
        "brdf::{}({});\n      acc += {};\n    }}\n    return acc;\n  }});\n",
        cpp->emitted_name(f, t.precision), args, sum);
  }
  return fmt::format(R"(#include "brdf.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
static size_t n;
static int runs;
static volatile float sink = 0;
template <class F>
static void time(F loop) {{
  std::vector<double> ns;
  for (int run = 0; run <= runs; ++run) {{  // run 0 warms the caches, untimed
    const auto t0 = std::chrono::steady_clock::now();
    const float acc = loop();
    const auto t1 = std::chrono::steady_clock::now();
    sink = sink + acc;
    if (run > 0) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n));
  }}
  std::sort(ns.begin(), ns.end());
  const double median = ns.size() % 2 ? ns[ns.size() / 2] : (ns[ns.size() / 2 - 1] + ns[ns.size() / 2]) / 2;
  std::printf("%.6f %.6f %.6f\n", median, ns.front(), ns.back());
}}
int main(int argc, char** argv) {{
  if (argc != 4) return 2;
  n = std::strtoull(argv[2], nullptr, 10);
  runs = std::atoi(argv[3]);
  std::vector<std::vector<float>> in({}, std::vector<float>(n));
  std::FILE* file = std::fopen(argv[1], "rb");
  if (!file) return 3;
  for (auto& stream : in)
    if (std::fread(stream.data(), sizeof(float), n, file) != n) return 4;
  std::fclose(file);
{}  return 0;
}}
)",
                     first, loops);
}

}  // namespace

CpuTime time_cpp(const std::string& header_text, const ir::Function& f, const std::vector<std::vector<float>>& inputs,
                 size_t n, const std::vector<std::string>& flags, int runs) {
  return time_cpp_all(header_text, {{&f, inputs}}, n, flags, runs).at(0);
}

std::vector<CpuTime> time_cpp_all(const std::string& header_text, const std::vector<TimedFunction>& functions, size_t n,
                                  const std::vector<std::string>& flags, int runs) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / fmt::format("brdfgen-timing-{:x}", rd());
  fs::create_directories(dir);
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  } cleanup{dir};
  std::string names;
  for (const TimedFunction& t : functions) names += (names.empty() ? "" : ", ") + t.function->name;
  std::ofstream(dir / "brdf.h") << header_text;
  std::ofstream(dir / "timer.cpp") << program(functions);
  {
    std::ofstream data(dir / "inputs.bin", std::ios::binary);
    for (const TimedFunction& t : functions)
      for (const std::vector<float>& s : t.inputs)
        data.write(reinterpret_cast<const char*>(s.data()), n * sizeof(float));
  }
  std::vector<std::string> argv{default_cxx_compiler(), "-std=c++17", "-ffp-contract=off"};
  argv.insert(argv.end(), flags.begin(), flags.end());
  argv.insert(argv.end(), {(dir / "timer.cpp").string(), "-o", (dir / "timer").string()});
  if (const ProcessResult c = run_process(argv); c.status != 0)
    throw CppBackendError(
        fmt::format("timing program for {} does not compile: {}", names, c.output.substr(0, c.output.find('\n'))));
  const ProcessResult r =
      run_process({(dir / "timer").string(), (dir / "inputs.bin").string(), std::to_string(n), std::to_string(runs)});
  if (r.status != 0) throw CppBackendError(fmt::format("timing program for {} failed (status {})", names, r.status));
  std::vector<CpuTime> out;
  size_t at = 0;
  for (const TimedFunction& t : functions) {
    CpuTime c;
    int used = 0;
    if (std::sscanf(r.output.c_str() + at, "%lf %lf %lf%n", &c.median_ns, &c.min_ns, &c.max_ns, &used) != 3)
      throw CppBackendError(fmt::format("timing program for {}: no time for {}", names, t.function->name));
    at += static_cast<size_t>(used);
    c.runs = runs;
    c.flags = fmt::format("{}", fmt::join(flags, " "));
    out.push_back(c);
  }
  return out;
}

}  // namespace brdf::verify
