// cli/verify_command.h — `brdfgen verify`: the cross-backend conformance run on a Vulkan device.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace brdf::cli {

struct VerifyArgs {
  std::vector<std::string> terms;
  std::vector<std::string> variants{"shipped"};  // --variant: a comma list of spec::Variant names
  std::vector<std::string> api{"ue4"};
  std::vector<std::string> precision{"fp32"};  // one run per profile and precision
  size_t samples = size_t{1} << 16;
  uint64_t seed = 1;
  std::string device;  // empty: lavapipe
  bool list_devices = false;
  std::string shard;  // "I/N"
  std::string json, junit;
  bool validation = false;
  bool details = false;                 // a row per backend
  std::vector<std::string> deviations;  // deviations files, added to the built-in entries
  bool no_builtin_deviations = false;
  std::string scene;               // a glTF scene: verify only the terms it needs, over its ranges
  std::string profile = "unreal";  // the scene profile
  bool specialize = false;         // verify the scene's terms specialized to its ranges, and against the originals
};

CLI::App* add_verify_command(CLI::App& app, VerifyArgs& args);
int run_verify(const VerifyArgs& args);

}  // namespace brdf::cli
