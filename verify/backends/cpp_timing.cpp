// verify/backends/cpp_timing.cpp — the timing program of cpp_timing.h: generated, compiled, run, parsed.
#include "verify/backends/cpp_timing.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "emit/emit.h"
#include "gen/ir/diagnostics.h"
#include "verify/backends/cpp_backend.h"
#include "verify/backends/process.h"

namespace brdf::verify {
namespace fs = std::filesystem;
namespace {

// `timer FILE N RUNS`: FILE holds every function's input streams in order (N floats each); prints one line
// "median min max" in ns per evaluation per function. The result components are summed into a volatile so
// the loops are not optimized away.
// Header k > 0 is brdf{k}.h, included inside namespace u{k} (after brdf.h, so its standard headers are in).
std::string program(const std::vector<TimedFunction>& fns, size_t headers) {
  const std::unique_ptr<emit::CLikeEmitter> cpp = emit::make_emitter(emit::Target::Cpp);
  std::string includes = "#include \"brdf.h\"\n";
  for (size_t u = 1; u < headers; ++u)
    includes += fmt::format("namespace u{0} {{\n#include \"brdf{0}.h\"\n}}  // namespace u{0}\n", u);
  std::string loops;
  size_t first = 0;
  for (const TimedFunction& t : fns) {
    const ir::Function& f = *t.function;
    const bool half = t.precision == spec::Precision::Fp16;
    const std::string ns = t.header ? fmt::format("u{}::brdf::", t.header) : "brdf::";
    auto in = [&](size_t s) { return half ? fmt::format("{}half(in[{}][i])", ns, s) : fmt::format("in[{}][i]", s); };
    std::string args;
    size_t s = first;
    for (size_t p = 0; p < f.params.size(); ++p) {
      const int w = f.params[p].type.width;
      std::string a = w == 1 ? in(s) : fmt::format("{}{}{}(", ns, half ? "half" : "float", w);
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
        "{}{}({});\n      acc += {};\n    }}\n    return acc;\n  }});\n",
        ns, cpp->emitted_name(f, t.precision), args, sum);
  }
  return includes + fmt::format(R"(#include <algorithm>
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

TimingProgram::TimingProgram(const std::vector<std::string>& headers, const std::vector<TimedFunction>& functions,
                             const std::vector<std::string>& flags)
    : flags_(fmt::format("{}", fmt::join(flags, " "))) {
  std::random_device rd;
  dir_ = fs::temp_directory_path() / fmt::format("brdfgen-timing-{:x}", rd());
  fs::create_directories(dir_);
  for (const TimedFunction& t : functions) {
    names_ += (names_.empty() ? "" : ", ") + t.function->name;
    size_t streams = 0;
    for (const ir::Parameter& p : t.function->params) streams += static_cast<size_t>(p.type.width);
    streams_.push_back(streams);
  }
  for (size_t u = 0; u < headers.size(); ++u)
    std::ofstream(dir_ / (u ? fmt::format("brdf{}.h", u) : std::string("brdf.h"))) << headers[u];
  for (const TimedFunction& t : functions)
    internal_check(t.header < headers.size()) << "timing program: a function of a header it was not given";
  std::ofstream(dir_ / "timer.cpp") << program(functions, headers.size());
  std::vector<std::string> argv{default_cxx_compiler(), "-std=c++17", "-ffp-contract=off"};
  argv.insert(argv.end(), flags.begin(), flags.end());
  argv.insert(argv.end(), {(dir_ / "timer.cpp").string(), "-o", (dir_ / "timer").string()});
  const auto t0 = std::chrono::steady_clock::now();
  const ProcessResult compiled = run_process(argv);
  compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (compiled.status != 0) {
    remove();
    throw CppBackendError(fmt::format("timing program for {} does not compile: {}", names_,
                                      compiled.output.substr(0, compiled.output.find('\n'))));
  }
}

TimingProgram::~TimingProgram() { remove(); }

void TimingProgram::remove() {
  std::error_code ec;
  if (!dir_.empty()) fs::remove_all(dir_, ec);
  dir_.clear();
}

std::vector<CpuTime> TimingProgram::run(const std::vector<std::vector<std::vector<float>>>& inputs, size_t n,
                                        int runs) const {
  internal_check(inputs.size() == streams_.size()) << "timing program: one input set per function";
  {
    std::ofstream data(dir_ / "inputs.bin", std::ios::binary);
    for (size_t k = 0; k < inputs.size(); ++k) {
      internal_check(inputs[k].size() == streams_[k]) << "timing program: one stream per parameter component";
      for (const std::vector<float>& s : inputs[k]) {
        internal_check(s.size() >= n) << "timing program: a stream shorter than the batch";
        data.write(reinterpret_cast<const char*>(s.data()), static_cast<std::streamsize>(n * sizeof(float)));
      }
    }
  }
  const ProcessResult r =
      run_process({(dir_ / "timer").string(), (dir_ / "inputs.bin").string(), std::to_string(n), std::to_string(runs)});
  if (r.status != 0) throw CppBackendError(fmt::format("timing program for {} failed (status {})", names_, r.status));
  std::vector<CpuTime> out;
  size_t at = 0;
  for (size_t k = 0; k < streams_.size(); ++k) {
    CpuTime c;
    int used = 0;
    if (std::sscanf(r.output.c_str() + at, "%lf %lf %lf%n", &c.median_ns, &c.min_ns, &c.max_ns, &used) != 3)
      throw CppBackendError(fmt::format("timing program for {}: no time for its function {}", names_, k + 1));
    at += static_cast<size_t>(used);
    c.runs = runs;
    c.flags = flags_;
    c.compile_seconds = compile_seconds_;
    out.push_back(c);
  }
  return out;
}

std::vector<CpuTime> time_cpp_all(const std::string& header_text, const std::vector<TimedFunction>& functions, size_t n,
                                  const std::vector<std::string>& flags, int runs) {
  const TimingProgram program({header_text}, functions, flags);
  std::vector<std::vector<std::vector<float>>> inputs;
  for (const TimedFunction& t : functions) inputs.push_back(t.inputs);
  return program.run(inputs, n, runs);
}

}  // namespace brdf::verify
