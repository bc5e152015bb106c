// cli/report_command.h — `brdfgen report`: error against run time, and the stability findings, as a web
// page, Markdown, JSON and one SVG chart per family (issue 13).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace brdf::cli {

struct ReportArgs {
  std::vector<std::string> terms;
  std::vector<std::string> variants{"shipped", "stable"};  // --variant: each stable variant beside its original
  std::vector<std::string> api{"ue4"};
  std::vector<std::string> precision{"fp32"};
  std::string device;  // empty: lavapipe
  std::string out = "out";
  bool strict = false;
  size_t samples = size_t{1} << 16;
  uint64_t seed = 1;
  bool no_cpu_timing = false;
  std::string scene;               // a glTF scene: only the terms it needs, over its ranges
  std::string profile = "unreal";  // the scene profile
};

CLI::App* add_report_command(CLI::App& app, ReportArgs& args);
int run_report(const ReportArgs& args);

}  // namespace brdf::cli
