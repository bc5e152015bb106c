// cli/verify_command.cpp — option checking, the run, and its table / JSON / JUnit outputs.
#include "cli/verify_command.h"

#include <fmt/format.h>
#include <unistd.h>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <new>
#include <optional>

#include "cli/choices.h"
#include "cli/exit_status.h"
#include "cli/output_files.h"
#include "cli/scene_selection.h"
#include "cli/scene_specialization.h"
#include "cli/term_selection.h"
#include "emit/emit_options.h"
#include "verify/backends/cpp_backend.h"
#include "verify/device/device_deviation.h"
#include "verify/device/shader_compiler.h"
#include "verify/report/report.h"
#include "verify/run/conformance_run.h"
#include "verify/run/memory_reuse.h"
#include "verify/run/run_cache.h"
#include "verify/run/specialization_check.h"
#include "verify/run/stages/plan.h"

namespace brdf::cli {
namespace {

// The specialized terms of |selected| (narrowed terms of |scene|), each with its unspecialized one.
std::vector<std::pair<const spec::Term*, const spec::Term*>> specialized_pairs(
    const SceneSelection& scene, const SceneSpecialization& s, const std::vector<const spec::Term*>& selected) {
  std::vector<std::pair<const spec::Term*, const spec::Term*>> out;
  for (size_t i = 0; i < scene.narrowed.size(); ++i)
    if (std::find(selected.begin(), selected.end(), scene.narrowed[i].get()) != selected.end())
      out.emplace_back(&s.terms[i].term, scene.narrowed[i].get());
  return out;
}

// One line per term: the comparison with the unspecialized term, and the reproducer of a difference.
bool report_specialization(const verify::SpecializationCheck& c) {
  if (c.pass()) {
    fmt::print(
        "specialization {}: pass ({} of {} samples inside the ranges agree bit for bit with the unspecialized "
        "term)\n",
        c.key, c.compared, c.samples);
    return true;
  }
  fmt::print("specialization {}: FAIL ({} of {} samples inside the ranges differ from the unspecialized term)\n{}\n",
             c.key, c.differing, c.compared, c.reproducer);
  return false;
}

}  // namespace

CLI::App* add_verify_command(CLI::App& app, VerifyArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Run the emitted GLSL and HLSL on a Vulkan device and compare with the compiled C++ and the exact value");
  cmd->add_option("--terms", a.terms, "comma list of term names (default: every term of the profile)")->delimiter(',');
  CLI::Option* api =
      cmd->add_option("--api", a.api,
                      "API profile: " + profile_choices() +
                          ", or a comma list (ue4,ue5): one run each in one process; a term the same in several is "
                          "verified once")
          ->delimiter(',')
          ->check(one_of(emit::parse_profile, profile_choices()))
          ->capture_default_str();
  cmd->add_option("--precision", a.precision,
                  "precision: " + precision_choices() +
                      ", or a comma list (fp32,fp16,relaxed): one run each (per profile); fp16 and relaxed draw "
                      "half inputs and count half ULPs")
      ->delimiter(',')
      ->check(one_of(spec::parse_precision, precision_choices()))
      ->capture_default_str();
  CLI::Option* scene = cmd->add_option(
      "--scene", a.scene,
      "glTF 2.0 scene (.gltf, .glb): verify only the terms its materials need (--terms narrows "
      "them further), with the roughness and colour inputs drawn over the ranges its materials give them");
  scene->excludes(api);
  CLI::Option* variant =
      cmd->add_option("--variant", a.variants,
                      "shipped (the profile's own evaluation), stable (each term's stable variant, where the spec "
                      "has one: D_GGX_Stable, ...), or a comma list of them")
          ->delimiter(',')
          ->check(one_of(spec::parse_variant, variant_choices()))
          ->capture_default_str();
  variant->excludes(scene);
  cmd->add_option("--profile", a.profile, "scene profile: unreal, gltf, filament, or a profile file")
      ->needs(scene)
      ->capture_default_str();
  cmd->add_flag("--specialize", a.specialize,
                "verify the scene's terms specialized to its ranges (as emit --scene --specialize writes them), and "
                "each against its unspecialized term: bit for bit on every sample inside the ranges")
      ->needs(scene);
  cmd->add_option("--samples", a.samples, "random inputs per term (the extreme set comes on top)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            // Checked as text: CLI11 would wrap a count past 2^64 silently. The sample index is 64-bit,
            // with room for the extreme set and the chunk arithmetic.
            uint64_t n = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
            if (ec != std::errc() || end != s.data() + s.size() || n == 0 || n > (uint64_t{1} << 62))
              return fmt::format("'{}' is not a sample count from 1 to 2^62", s);
            return {};
          },
          "1..2^62"))
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "seed of the input generator; a run is reproducible from it")
      ->capture_default_str();
  cmd->add_option("--device", a.device, "Vulkan device by name (or unique substring) or index; default: lavapipe");
  cmd->add_flag("--list-devices", a.list_devices, "list the Vulkan devices and exit");
  cmd->add_option("--shard", a.shard, "I/N: check only the terms with position % N == I (for N machines)");
  cmd->add_option("--json", a.json, "write the results as JSON to FILE");
  cmd->add_option("--junit", a.junit, "write the results as JUnit XML to FILE (one testcase per term x backend)");
  cmd->add_flag("--details", a.details,
                "a row per backend (glsl|hlsl x pinned|shipped x emitted|optimized, cpp) instead of one line per term");
  cmd->add_flag("--validation", a.validation, "enable the Khronos validation layer; any message fails the run");
  cmd->add_option("--deviations", a.deviations,
                  "known device deviations (JSON, see README) added to the built-in ones: a failing sample they "
                  "cover is reported as waived; may be given more than once");
  cmd->add_flag("--no-builtin-deviations", a.no_builtin_deviations,
                "do not use the built-in known device deviations (only those of --deviations)");
  return cmd;
}

namespace {
// On a terminal: "[=========>          ] 12/24 D_GGX(float,float)", rewritten in place on stderr.
void progress_bar(size_t done, size_t total, const std::string& step) {
  constexpr size_t kWidth = 30;
  const size_t filled = total ? std::min(kWidth, done * kWidth / total) : 0;
  std::string bar(filled, '=');
  if (filled < kWidth) bar += '>', bar += std::string(kWidth - filled - 1, ' ');
  fmt::print(stderr, "\r\033[K[{}] {}/{} {}", bar, done, total, step);
}

std::pair<uint32_t, uint32_t> parse_shard(const std::string& s) {
  unsigned i = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%u%c%u%c", &i, &slash, &n, &extra) != 3 || slash != '/' || n == 0 || i >= n)
    throw CliError{kBadInput, fmt::format("bad --shard '{}' (expected I/N with 0 <= I < N)", s)};
  return {i, n};
}
}  // namespace

namespace {

int list_devices() {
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

std::vector<spec::Profile> parse_profiles(const std::vector<std::string>& names) {
  std::vector<spec::Profile> profiles;
  for (const std::string& name : names) {  // (each name was checked by the option's validator)
    const spec::Profile profile = *emit::parse_profile(name);
    if (std::find(profiles.begin(), profiles.end(), profile) != profiles.end())
      throw CliError{kBadInput, fmt::format("--api names '{}' twice", name)};
    profiles.push_back(profile);
  }
  return profiles;
}

// Everything of the run but its profile and terms.
verify::VerifyOptions run_options(const VerifyArgs& a) {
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
  if (isatty(2)) o.progress = progress_bar;
  return o;
}

// What a run checks: per profile its terms (every profile's first, so that a bad name fails early); with
// --scene the scene's (specialized with --specialize, each beside its unspecialized term).
struct Selection {
  std::vector<spec::Profile> profiles;
  std::vector<std::vector<const spec::Term*>> terms;
  std::optional<SceneSelection> scene;
  std::optional<SceneSpecialization> specialized;
  std::vector<std::pair<const spec::Term*, const spec::Term*>> pairs;  // specialized, unspecialized
};

Selection select(const VerifyArgs& a, verify::VerifyOptions& o) {
  Selection sel;
  if (a.scene.empty()) {
    sel.profiles = parse_profiles(a.api);
    for (spec::Profile p : sel.profiles) sel.terms.push_back(select_terms(p, a.terms, parse_variants(a.variants)));
    return sel;
  }
  sel.scene = select_scene(a.scene, a.profile);
  sel.profiles = {sel.scene->api};
  sel.terms.push_back(scene_terms(*sel.scene, a.terms));
  o.reproduce_with = fmt::format("--scene {} --profile {}{}", a.scene, a.profile, a.specialize ? " --specialize" : "");
  fmt::print("{}\n", sel.scene->summary);
  if (a.specialize) {
    sel.specialized = specialize_scene(*sel.scene);
    sel.pairs = specialized_pairs(*sel.scene, *sel.specialized, sel.terms[0]);
    sel.terms[0].clear();
    for (const auto& [specialized, original] : sel.pairs) sel.terms[0].push_back(specialized);
    fmt::print("{}", sel.specialized->summary);
  }
  return sel;
}

verify::RunResult run_one(const verify::VerifyOptions& o, size_t samples) {
  try {
    return verify::run_conformance(o);
  } catch (const verify::VulkanUnavailable& e) {
    throw CliError{kEnvironment, e.what()};
  } catch (const verify::CompileError& e) {
    throw CliError{kEnvironment, e.what()};
  } catch (const verify::CppBackendError& e) {
    throw CliError{kEnvironment, e.what()};
  } catch (const std::bad_alloc&) {
    throw CliError{kEnvironment,
                   fmt::format("not enough memory for a chunk of {} samples of --samples {} (a run streams its "
                               "samples in chunks; about 180 bytes a sample for D_GGX)",
                               std::min<size_t>(samples, o.chunk_samples), samples)};
  }
}

// Each specialized term of this shard (the run's terms) against its unspecialized term: one line each, and
// the JSON entries; |pass| false where one differs.
nlohmann::json check_specializations(const Selection& sel, const verify::VerifyOptions& o, bool& pass) {
  nlohmann::json out = nlohmann::json::array();
  const std::vector<const spec::Term*> shard = verify::shard_terms(o);
  for (const auto& [specialized, original] : sel.pairs) {
    if (std::find(shard.begin(), shard.end(), specialized) == shard.end()) continue;
    const verify::SpecializationCheck c =
        verify::check_specialization(*specialized, *original, verify::InputOptions{o.samples, o.seed},
                                     "--seed " + std::to_string(o.seed) + " " + o.reproduce_with);
    pass = report_specialization(c) && pass;
    out.push_back({{"term", c.key},
                   {"verdict", c.pass() ? "pass" : "fail"},
                   {"samples", c.samples},
                   {"compared", c.compared},
                   {"differing", c.differing},
                   {"reproducer", c.reproducer}});
  }
  return out;
}

}  // namespace

int run_verify(const VerifyArgs& a) {
  if (a.list_devices) return list_devices();
  verify::VerifyOptions o = run_options(a);
  const Selection sel = select(a, o);
  verify::reuse_freed_memory();
  verify::RunCache cache;
  o.cache = &cache;
  const std::vector<spec::Precision> precisions = parse_precisions(a.precision);
  std::vector<verify::RunResult> runs;
  for (spec::Precision precision : precisions)
    for (size_t i = 0; i < sel.profiles.size(); ++i) {
      o.precision = precision;
      o.profile = sel.profiles[i];
      o.terms = sel.terms[i];
      runs.push_back(run_one(o, a.samples));
      if (o.progress) fmt::print(stderr, "\r\033[K");
      fmt::print("{}{}", verify::format_table(runs.back(), a.details), verify::format_times(runs.back()));
    }
  bool specialization_pass = true;
  const nlohmann::json specialization = check_specializations(sel, o, specialization_pass);
  std::vector<OutputFile> files;
  if (!a.json.empty()) {
    nlohmann::json j = verify::to_json(runs);
    if (a.specialize) j["specialization"] = specialization;
    files.push_back({a.json, j.dump(2) + "\n"});
  }
  if (!a.junit.empty()) files.push_back({a.junit, verify::to_junit(runs)});
  write_files_atomically(files);
  const bool pass = std::all_of(runs.begin(), runs.end(), [](const verify::RunResult& r) { return r.pass; });
  return pass && specialization_pass ? kOk : kCheckFailed;
}

}  // namespace brdf::cli
