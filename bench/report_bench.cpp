// bench/report_bench.cpp — `brdfgen report --api ue4,ue5 --precision fp32,fp16` at its default samples, run
// RUNS times (default 3) as a user runs it: each run's wall time and the split the report prints (conformance,
// compile, device timing, C++ timing, model, sweep, render), then the median of each. Issue 13's target: <= 90 s
// wall (exit status 0 when the median meets it, 1 when not, 2 on usage or a failed run). The machine's load
// (uptime) is printed before and after: a shared machine's numbers need it.
//   bench_report BRDFGEN [RUNS] [-- extra report arguments]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "verify/backends/process.h"

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
std::string load() {
  const brdf::verify::ProcessResult r = brdf::verify::run_process({"uptime"});
  return r.output.substr(0, r.output.find('\n'));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: bench_report BRDFGEN [RUNS] [-- ARGS...]\n"), 2;
  const int runs = argc > 2 && std::string(argv[2]) != "--" ? std::atoi(argv[2]) : 3;
  const std::string out = "/tmp/brdfgen-report-bench";
  std::vector<std::string> args{argv[1], "report", "--api", "ue4,ue5", "--precision", "fp32,fp16", "--out", out};
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--")
      for (int k = i + 1; k < argc; ++k) args.push_back(argv[k]);
  fmt::print("{}\nload before: {}\n", fmt::join(args, " "), load());
  // "time: conformance 12.3 s, compile 1.2 s, ..., render 0.1 s; total 40.2 s"
  const std::regex part("([a-zA-Z+ ]+?) ([0-9.]+) s");
  std::map<std::string, std::vector<double>> parts;
  std::vector<std::string> order;
  std::vector<double> walls;
  for (int run = 0; run < runs; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const brdf::verify::ProcessResult r = brdf::verify::run_process(args);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.status != 0) return fmt::print(stderr, "run {} failed (status {}):\n{}", run + 1, r.status, r.output), 2;
    const size_t at = r.output.find("\ntime: ");
    if (at == std::string::npos) return fmt::print(stderr, "run {}: no time line:\n{}", run + 1, r.output), 2;
    const std::string line = r.output.substr(at + 7, r.output.find('\n', at + 1) - at - 7);
    fmt::print("run {}: wall {:.1f} s; {}\n", run + 1, wall, line);
    walls.push_back(wall);
    for (auto it = std::sregex_iterator(line.begin(), line.end(), part); it != std::sregex_iterator(); ++it) {
      std::string name = (*it)[1].str();
      name.erase(0, name.find_first_not_of(" ,;"));
      if (!parts.count(name)) order.push_back(name);
      parts[name].push_back(std::stod((*it)[2].str()));
    }
  }
  std::string split;
  for (const std::string& name : order)
    split += fmt::format("{}{} {:.1f} s", split.empty() ? "" : ", ", name, median(parts[name]));
  const double wall = median(walls);
  fmt::print("median of {} runs: wall {:.1f} s (target <= 90 s: {}); {}\nload after: {}\n", runs, wall,
             wall <= 90 ? "met" : "not met", split, load());
  return wall <= 90 ? 0 : 1;
}
