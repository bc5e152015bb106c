// verify/backends/cpp_timing.cpp — the timing program of cpp_timing.h: generated, compiled, run, parsed.
#include "verify/backends/cpp_timing.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "verify/backends/cpp_backend.h"
#include "verify/backends/process.h"

namespace brdf::verify {
namespace fs = std::filesystem;
namespace {

// `timer FILE N RUNS`: FILE holds the input streams (N floats each); prints "median min max" in ns per
// evaluation. The result components are summed into a volatile so the loop is not optimized away.
std::string program(const ir::Function& f, size_t streams) {
  std::string args;
  uint32_t s = 0;
  for (size_t p = 0; p < f.params.size(); ++p) {
    const int w = f.params[p].type.width;
    std::string a = w == 1 ? fmt::format("in[{}][i]", s) : fmt::format("brdf::float{}(", w);
    for (int c = 0; w > 1 && c < w; ++c) a += fmt::format("{}in[{}][i]", c ? ", " : "", s + c);
    if (w > 1) a += ")";
    s += w;
    args += (p ? ", " : "") + a;
  }
  const int rw = f.result_type.width;
  std::string sum = rw == 1 ? "r" : "r.x";
  for (int c = 1; c < rw; ++c) sum += fmt::format(" + r.{}", "xyzw"[c]);
  return fmt::format(R"(#include "brdf.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(int argc, char** argv) {{
  if (argc != 4) return 2;
  const size_t n = std::strtoull(argv[2], nullptr, 10);
  const int runs = std::atoi(argv[3]);
  std::vector<std::vector<float>> in({}, std::vector<float>(n));
  std::FILE* file = std::fopen(argv[1], "rb");
  if (!file) return 3;
  for (auto& stream : in)
    if (std::fread(stream.data(), sizeof(float), n, file) != n) return 4;
  std::fclose(file);
  volatile float sink = 0;
  std::vector<double> ns;
  for (int run = 0; run <= runs; ++run) {{  // run 0 warms the caches, untimed
    const auto t0 = std::chrono::steady_clock::now();
    float acc = 0;
    for (size_t i = 0; i < n; ++i) {{
      const auto r = brdf::{}({});
      acc += {};
    }}
    const auto t1 = std::chrono::steady_clock::now();
    sink = sink + acc;
    if (run > 0) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n));
  }}
  std::sort(ns.begin(), ns.end());
  const double median = ns.size() % 2 ? ns[ns.size() / 2] : (ns[ns.size() / 2 - 1] + ns[ns.size() / 2]) / 2;
  std::printf("%.6f %.6f %.6f\n", median, ns.front(), ns.back());
  return 0;
}}
)",
                     streams, f.name, args, sum);
}

}  // namespace

CpuTime time_cpp(const std::string& header_text, const ir::Function& f, const std::vector<std::vector<float>>& inputs,
                 size_t n, const std::vector<std::string>& flags, int runs) {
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
  std::ofstream(dir / "brdf.h") << header_text;
  std::ofstream(dir / "timer.cpp") << program(f, inputs.size());
  {
    std::ofstream data(dir / "inputs.bin", std::ios::binary);
    for (const std::vector<float>& s : inputs) data.write(reinterpret_cast<const char*>(s.data()), n * sizeof(float));
  }
  std::vector<std::string> argv{default_cxx_compiler(), "-std=c++17", "-ffp-contract=off"};
  argv.insert(argv.end(), flags.begin(), flags.end());
  argv.insert(argv.end(), {(dir / "timer.cpp").string(), "-o", (dir / "timer").string()});
  if (const ProcessResult c = run_process(argv); c.status != 0)
    throw CppBackendError(
        fmt::format("timing program for {} does not compile: {}", f.name, c.output.substr(0, c.output.find('\n'))));
  const ProcessResult r =
      run_process({(dir / "timer").string(), (dir / "inputs.bin").string(), std::to_string(n), std::to_string(runs)});
  CpuTime t;
  if (r.status != 0 || std::sscanf(r.output.c_str(), "%lf %lf %lf", &t.median_ns, &t.min_ns, &t.max_ns) != 3)
    throw CppBackendError(fmt::format("timing program for {} failed (status {})", f.name, r.status));
  t.runs = runs;
  t.flags = fmt::format("{}", fmt::join(flags, " "));
  return t;
}

}  // namespace brdf::verify
