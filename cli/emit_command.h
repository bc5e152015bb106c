// cli/emit_command.h — `brdfgen emit`: print terms as HLSL, GLSL and/or C++.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace brdf::cli {

struct EmitArgs {
  std::vector<std::string> targets{"hlsl"};
  std::string api = "ue4";
  std::string frame;  // empty: the profile's default (emit::default_frame)
  std::vector<std::string> terms;
  std::vector<std::string> variants{"shipped"};  // --variant: a comma list of spec::Variant names
  std::string output;                            // empty: stdout (one target only)
  bool precise = false;
  bool exact_ops = false;
  std::vector<std::string> precisions{"fp32"};  // --precision: a comma list
  std::string scene;                            // --scene FILE: only the terms the scene needs, plus manifest.json
  std::string profile = "unreal";               // --profile NAME|FILE: the scene profile
  bool specialize = false;                      // --specialize: the scene's terms specialized to its ranges
};

// Registers the subcommand; |args| receives its options.
CLI::App* add_emit_command(CLI::App& app, EmitArgs& args);
// Runs it: returns the exit status or throws CliError.
int run_emit(const EmitArgs& args);

}  // namespace brdf::cli
