// gen/cli/verify_command.cpp — option checking, the run, and its table / JSON / JUnit outputs.
#include "gen/cli/verify_command.h"

#include <fmt/format.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>

#include "emit/emit_options.h"
#include "gen/cli/exit_status.h"
#include "gen/cli/output_files.h"
#include "gen/cli/term_selection.h"
#include "verify/conformance_run.h"
#include "verify/cpp_backend.h"
#include "verify/device_deviation.h"
#include "verify/memory_reuse.h"
#include "verify/report.h"
#include "verify/run_cache.h"
#include "verify/shader_compiler.h"

namespace brdf::cli {

CLI::App* add_verify_command(CLI::App& app, VerifyArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Run the emitted GLSL and HLSL on a Vulkan device and compare with the compiled C++ and the exact value");
  cmd->add_option("--terms", a.terms, "comma list of term names (default: every term of the profile)")->delimiter(',');
  cmd->add_option("--api", a.api,
                  "API profile: ue4 or ue5, or a comma list (ue4,ue5): one run each in one process; a term the "
                  "same in both is verified once")
      ->capture_default_str();
  cmd->add_option("--samples", a.samples, "random inputs per term (the extreme set comes on top)")
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "seed of the input generator; a run is reproducible from it")
      ->capture_default_str();
  cmd->add_option("--device", a.device, "Vulkan device by name (or unique substring) or index; default: lavapipe");
  cmd->add_flag("--list-devices", a.list_devices, "list the Vulkan devices and exit");
  cmd->add_option("--shard", a.shard, "I/N: check only the terms with position % N == I (for N machines)");
  cmd->add_option("--json", a.json, "write the results as JSON to FILE");
  cmd->add_option("--junit", a.junit, "write the results as JUnit XML to FILE (one testcase per term x backend)");
  cmd->add_flag("--validation", a.validation, "enable the Khronos validation layer; any message fails the run");
  cmd->add_option("--deviations", a.deviations,
                  "known device deviations (JSON, see README) added to the built-in ones: a failing sample they "
                  "cover is reported as waived; may be given more than once");
  cmd->add_flag("--no-builtin-deviations", a.no_builtin_deviations,
                "do not use the built-in known device deviations (only those of --deviations)");
  return cmd;
}

namespace {
std::pair<uint32_t, uint32_t> parse_shard(const std::string& s) {
  unsigned i = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%u%c%u%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n == 0 || i >= n)
    throw CliError{kBadInput, fmt::format("bad --shard '{}' (expected I/N with 0 <= I < N)", s)};
  return {i, n};
}
}  // namespace

int run_verify(const VerifyArgs& a) {
  if (a.list_devices) {
    try {
      for (const verify::DeviceInfo& d : verify::VulkanContext::list_devices())
        fmt::print("[{}] {} (driver {}, version {}){}\n", d.index, d.name, d.driver_name,
                   verify::driver_version(d).empty() ? "unknown" : verify::driver_version(d),
                   d.is_lavapipe ? " (default)" : "");
    } catch (const verify::VulkanUnavailable& e) {
      throw CliError{kEnvironment, e.what()};
    }
    return kOk;
  }
  std::vector<spec::Profile> profiles;
  for (size_t at = 0;;) {
    const size_t comma = a.api.find(',', at);
    const std::string name = a.api.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    auto profile = emit::parse_profile(name);
    if (!profile) throw CliError{kBadInput, fmt::format("unknown --api '{}' (expected ue4 or ue5)", name)};
    if (std::find(profiles.begin(), profiles.end(), *profile) != profiles.end())
      throw CliError{kBadInput, fmt::format("--api names '{}' twice", name)};
    profiles.push_back(*profile);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  if (a.samples == 0) throw CliError{kBadInput, "--samples must be at least 1"};
  verify::VerifyOptions o;
  o.samples = a.samples;
  o.seed = a.seed;
  o.device = verify::DeviceSelector::parse(a.device);
  o.validation = a.validation;
  if (!a.shard.empty()) std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  if (a.no_builtin_deviations) o.deviations.clear();
  for (const std::string& file : a.deviations) {
    try {
      for (verify::DeviceDeviation& d : verify::load_deviations(file)) o.deviations.push_back(std::move(d));
    } catch (const verify::DeviationError& e) {
      throw CliError{kBadInput, e.what()};
    }
  }
  if (isatty(2)) o.progress = [](const std::string& s) { fmt::print(stderr, "\r\033[K{}", s); };
  std::vector<std::vector<const spec::Term*>> selected;  // every profile's terms first: a bad name fails early
  for (spec::Profile p : profiles) selected.push_back(select_terms(p, a.terms));
  verify::reuse_freed_memory();
  verify::RunCache cache;
  o.cache = &cache;
  std::vector<verify::RunResult> runs;
  for (size_t i = 0; i < profiles.size(); ++i) {
    o.profile = profiles[i];
    o.terms = selected[i];
    try {
      runs.push_back(verify::run_conformance(o));
    } catch (const verify::VulkanUnavailable& e) {
      throw CliError{kEnvironment, e.what()};
    } catch (const verify::CompileError& e) {
      throw CliError{kEnvironment, e.what()};
    } catch (const verify::CppBackendError& e) {
      throw CliError{kEnvironment, e.what()};
    }
    if (o.progress) fmt::print(stderr, "\r\033[K");
    fmt::print("{}{}", verify::format_table(runs.back()), verify::format_times(runs.back()));
  }
  std::vector<OutputFile> files;
  if (!a.json.empty()) files.push_back({a.json, verify::to_json(runs).dump(2) + "\n"});
  if (!a.junit.empty()) files.push_back({a.junit, verify::to_junit(runs)});
  write_files_atomically(files);
  const bool pass = std::all_of(runs.begin(), runs.end(), [](const verify::RunResult& r) { return r.pass; });
  return pass ? kOk : kCheckFailed;
}

}  // namespace brdf::cli
