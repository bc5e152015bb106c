// cli/report_command.cpp — `brdfgen report`: measure (verify/report/report_data.h), render, write atomically.
#include "cli/report_command.h"

#include <fmt/format.h>

#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>

#include "cli/choices.h"
#include "cli/exit_status.h"
#include "cli/output_files.h"
#include "cli/scene_selection.h"
#include "cli/term_selection.h"
#include "emit/emit_options.h"
#include "verify/backends/cpp_backend.h"
#include "verify/device/shader_compiler.h"
#include "verify/model/split_sum.h"
#include "verify/report/report_render.h"
#include "verify/run/parallel.h"

namespace brdf::cli {

// PreIntegratedGF.dds: 128 × 128 texels (NoV × Roughness), as Unreal's own table, 512 directions each.
constexpr int kSplitSumTableSize = 128;

CLI::App* add_report_command(CLI::App& app, ReportArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Error against run time and the stability findings, as report.html, report.md, report.json and "
      "one SVG chart per family");
  cmd->add_option("--terms", a.terms, "comma list of term names (default: every term of the profile)")->delimiter(',');
  CLI::Option* api = cmd->add_option("--api", a.api, "API profile: " + profile_choices() + ", or a comma list")
                         ->delimiter(',')
                         ->check(one_of(emit::parse_profile, profile_choices()))
                         ->capture_default_str();
  CLI::Option* scene = cmd->add_option("--scene", a.scene,
                                       "glTF 2.0 scene (.gltf, .glb): only the terms its materials need (--terms "
                                       "narrows them further), over the parameter ranges its materials give them");
  scene->excludes(api);
  CLI::Option* variant =
      cmd->add_option(
             "--variant", a.variants,
             "shipped (the profile's own evaluation), stable (each term's stable variant, where the spec "
             "has one: D_GGX_Stable, ...), or a comma list of them (default: each term and its stable variant)")
          ->delimiter(',')
          ->check(one_of(spec::parse_variant, variant_choices()))
          ->capture_default_str();
  variant->excludes(scene);  // a scene's terms are the profile's own
  cmd->add_option("--profile", a.profile, "scene profile: unreal, gltf, filament, or a profile file")
      ->needs(scene)
      ->capture_default_str();
  cmd->add_option("--precision", a.precision,
                  "precision: " + precision_choices() +
                      ", or a comma list (fp32,fp16): every term measured in each; fp16 and relaxed draw half "
                      "inputs and count half ULPs")
      ->delimiter(',')
      ->check(one_of(spec::parse_precision, precision_choices()))
      ->capture_default_str();
  cmd->add_option("--device", a.device, "Vulkan device by name (or unique substring) or index; default: lavapipe");
  cmd->add_option("--out", a.out, "directory to write into (created if missing)")->capture_default_str();
  cmd->add_flag("--strict", a.strict, "exit 1 when an in-domain finding is unstable");
  cmd->add_option("--samples", a.samples, "random inputs per term for the error (the extreme set comes on top)")
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "input seed")->capture_default_str();
  cmd->add_flag("--no-cpu-timing", a.no_cpu_timing, "skip the emitted C++'s timing (two compiles)");
  return cmd;
}

int run_report(const ReportArgs& a) {
  verify::ReportOptions o;
  o.profiles.clear();
  std::optional<SceneSelection> scene;  // keeps the scene's narrowed terms alive
  if (!a.scene.empty()) {
    scene = select_scene(a.scene, a.profile);
    o.profiles.push_back(scene->api);
    o.terms.push_back(scene_terms(*scene, a.terms));
    fmt::print("{}\n", scene->summary);
  }
  for (const std::string& name : a.scene.empty() ? a.api : std::vector<std::string>{}) {
    const spec::Profile p = *emit::parse_profile(name);
    if (std::find(o.profiles.begin(), o.profiles.end(), p) != o.profiles.end())
      throw CliError{kBadInput, fmt::format("--api names '{}' twice", name)};
    o.profiles.push_back(p);
    o.terms.push_back(select_terms(p, a.terms, parse_variants(a.variants)));
  }
  o.precisions = parse_precisions(a.precision);
  o.samples = a.samples;
  o.seed = a.seed;
  o.device = verify::DeviceSelector::parse(a.device);
  o.cpu_timing = !a.no_cpu_timing;
  // The output directory first: a report takes a while, and should not fail at its end.
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec || !std::filesystem::is_directory(a.out))
    throw CliError{kOutputError, fmt::format("{}: cannot create the directory: {}", a.out,
                                             ec ? ec.message() : "a file of that name is in the way")};
  verify::ReportData r;
  try {
    r = verify::gather_report(o);
  } catch (const verify::VulkanUnavailable& e) {
    throw CliError{kEnvironment, e.what()};
  } catch (const verify::CompileError& e) {
    throw CliError{kEnvironment, e.what()};
  } catch (const verify::CppBackendError& e) {
    throw CliError{kEnvironment, e.what()};
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path dir(a.out);
  std::vector<OutputFile> files{{(dir / "report.html").string(), verify::report_html(r)},
                                {(dir / "report.md").string(), verify::report_markdown(r)},
                                {(dir / "report.json").string(), verify::report_json(r).dump(2) + "\n"}};
  for (const auto& [family, svg] : verify::family_charts(r)) files.push_back({(dir / (family + ".svg")).string(), svg});
  // The split-sum model the environment approximations are measured against, as a table an engine can load
  // in place of Unreal's PreIntegratedGF (verify/model/split_sum.h says why DDS, R32G32_FLOAT).
  if (std::any_of(r.terms.begin(), r.terms.end(),
                  [](const verify::TermData& t) { return t.term->info.reference == verify::kSplitSumReference; })) {
    const std::vector<uint8_t> dds = verify::split_sum_dds(verify::split_sum_table(kSplitSumTableSize, 512));
    files.push_back({(dir / "PreIntegratedGF.dds").string(), std::string(dds.begin(), dds.end())});
  }
  write_files_atomically(files);
  const double render = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  size_t in_domain = 0, unstable = 0;
  for (const verify::TermData& t : r.terms)
    for (const verify::Finding& f : t.findings) {
      in_domain += f.classification != verify::Classification::OutOfDomain;
      unstable += f.classification == verify::Classification::Unstable;
    }
  std::vector<std::string> precisions;
  for (spec::Precision p : r.precisions) precisions.emplace_back(spec::to_string(p));
  fmt::print("report: {} terms on {} in {}; {} in-domain finding regions, {} of them unstable\n", r.terms.size(),
             r.device, fmt::join(precisions, ", "), in_domain, unstable);
  fmt::print("time: {}, render {:.1f} s; total {:.1f} s (model and sweep: thread-seconds over {} workers)\n",
             verify::describe(r.times), render, r.times.total + render, verify::worker_count());
  for (const OutputFile& f : files) fmt::print("wrote {}\n", f.path);
  return a.strict && verify::has_unstable_finding(r) ? kCheckFailed : kOk;
}

}  // namespace brdf::cli
