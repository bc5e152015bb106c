// cli/emit_command.cpp — option checking, output naming and atomic writing for `brdfgen emit`.
#include "cli/emit_command.h"

#include <fmt/format.h>
#include <filesystem>
#include <optional>

#include "cli/choices.h"
#include "cli/exit_status.h"
#include "cli/output_files.h"
#include "cli/scene_selection.h"
#include "cli/scene_specialization.h"
#include "cli/term_selection.h"
#include "emit/emit.h"

namespace brdf::cli {

CLI::App* add_emit_command(CLI::App& app, EmitArgs& a) {
  CLI::App* cmd = app.add_subcommand("emit", "Emit BRDF terms as HLSL (.ush), GLSL and/or C++");
  cmd->add_option("--target", a.targets, "hlsl, glsl, cpp, or a comma list of them")
      ->delimiter(',')
      ->check(one_of(emit::parse_target, "hlsl, glsl or cpp"))
      ->capture_default_str();
  cmd->add_option("--api", a.api,
                  "API profile: ue4 (Unreal 4.19 signatures), ue5 (4.27 / 5.x) or gltf (the glTF 2.0 terms)")
      ->check(one_of(emit::parse_profile, profile_choices()))
      ->capture_default_str();
  cmd->add_option("--frame", a.frame,
                  "HLSL frame: unreal (use Common.ush's helpers and PI) or standalone (own prelude); default: "
                  "unreal for ue4 and ue5, standalone for gltf")
      ->check(one_of(emit::parse_frame, "unreal or standalone"));
  CLI::Option* api = cmd->get_option("--api");
  CLI::Option* terms =
      cmd->add_option("--terms", a.terms, "comma list of term names (default: every term of the profile)")
          ->delimiter(',');
  CLI::Option* variant =
      cmd->add_option("--variant", a.variants,
                      "shipped (the profile's own evaluation), stable (each term's stable variant, where the spec "
                      "has one: D_GGX_Stable, ...), or a comma list of them")
          ->delimiter(',')
          ->check(one_of(spec::parse_variant, variant_choices()))
          ->capture_default_str();
  CLI::Option* scene = cmd->add_option("--scene", a.scene,
                                       "glTF 2.0 scene (.gltf, .glb): emit only the terms its materials need, and "
                                       "manifest.json beside the output (needs -o)");
  scene->excludes(terms)->excludes(api)->excludes(variant);
  cmd->add_option("--profile", a.profile, "scene profile: unreal, gltf, filament, or a profile file")
      ->needs(scene)
      ->capture_default_str();
  cmd->add_flag("--specialize", a.specialize,
                "specialize the scene's terms to its ranges: remove the guards range analysis proves idle and fold "
                "what is constant over the scene (manifest.json lists each change and why)")
      ->needs(scene);
  cmd->add_option("-o,--output", a.output,
                  "output file; a directory (brdf.ush, brdf.glsl, brdf.h inside) when it is one, ends in '/', "
                  "or several targets are given; default: stdout");
  cmd->add_flag("--precise", a.precise, "mark every arithmetic result precise (HLSL, GLSL)");
  cmd->add_flag("--exact-ops", a.exact_ops,
                "replace pow, exp, exp2, log, log2 and rsqrt with software built from correctly rounded "
                "operations, alike in every target (implies --precise); fp32 and fp16, each with its own, not "
                "relaxed");
  cmd->add_option("--precision", a.precisions,
                  "fp32 (float), fp16 (HLSL half, GLSL float16_t, C++ brdf::half) or relaxed (HLSL min16float, GLSL "
                  "mediump; not C++), or a comma list of them")
      ->delimiter(',')
      ->check(one_of(spec::parse_precision, "fp32, fp16 or relaxed"))
      ->capture_default_str();
  return cmd;
}

int run_emit(const EmitArgs& a) {
  emit::EmitOptions base;
  // (every name was checked by its option's validator)
  const spec::Profile profile = *emit::parse_profile(a.api);
  std::vector<emit::Target> targets;
  for (const std::string& t : a.targets) targets.push_back(*emit::parse_target(t));
  base.profile = profile;
  base.frame = a.frame.empty() ? emit::default_frame(profile) : *emit::parse_frame(a.frame);
  base.precise = a.precise;
  base.exact_ops = a.exact_ops;
  std::vector<spec::Precision> precisions;
  for (const std::string& p : a.precisions) precisions.push_back(*spec::parse_precision(p));
  for (spec::Precision p : precisions) {
    if (p == spec::Precision::Fp32) continue;
    if (a.exact_ops && p == spec::Precision::Relaxed)
      throw CliError{kBadInput,
                     "--exact-ops --precision relaxed: exact-op mode has no relaxed form (a device may compute "
                     "each relaxed operation in fp16 or fp32: there are no bits to agree on)"};
    for (emit::Target t : targets)
      if (p == spec::Precision::Relaxed && t == emit::Target::Cpp)
        throw CliError{kBadInput,
                       "--precision relaxed --target cpp: C++ has no relaxed type (emit C++ in fp32 or fp16)"};
  }
  std::vector<const spec::Term*> terms;
  std::optional<SceneSelection> scene;
  std::optional<SceneSpecialization> specialized;
  if (!a.scene.empty()) {
    if (a.output.empty()) throw CliError{kBadInput, "--scene writes manifest.json beside the output: give -o"};
    scene = select_scene(a.scene, a.profile);
    base.profile = scene->api;
    terms = scene->terms;
    if (a.specialize) {
      specialized = specialize_scene(*scene);
      terms = specialized->pointers();
    }
  } else {
    terms = select_terms(profile, a.terms, parse_variants(a.variants));
  }

  namespace fs = std::filesystem;
  const bool several = targets.size() * precisions.size() > 1;
  bool to_dir = several || (!a.output.empty() && (a.output.back() == '/' || fs::is_directory(a.output)));
  if (a.output.empty() && several)
    throw CliError{kBadInput, targets.size() > 1 ? "several --target values need -o DIRECTORY"
                                                 : "several --precision values need -o DIRECTORY"};
  if (to_dir) {
    std::error_code ec;
    fs::create_directories(a.output, ec);
    if (ec) throw CliError{kOutputError, fmt::format("cannot create directory {}: {}", a.output, ec.message())};
  }
  std::vector<OutputFile> files;
  for (spec::Precision p : precisions)
    for (emit::Target t : targets) {
      emit::EmitOptions o = base;
      o.target = t;
      o.precision = p;
      std::string text = emit::emit_terms(terms, o);
      std::string path = to_dir ? (fs::path(a.output) / emit::file_name(t, p)).string() : a.output;
      files.push_back({path, std::move(text)});
    }
  if (a.output.empty()) {
    fmt::print("{}", files[0].contents);
    return kOk;
  }
  if (scene) {
    const fs::path dir = to_dir ? fs::path(a.output) : fs::path(a.output).parent_path();
    files.push_back({(dir / "manifest.json").string(), scene->manifest});
    fmt::print("{}\n{}", scene->summary, specialized ? specialized->summary : "");
  }
  write_files_atomically(files);
  for (const OutputFile& f : files)
    fmt::print("wrote {} ({} terms, {} bytes)\n", f.path, terms.size(), f.contents.size());
  return kOk;
}

}  // namespace brdf::cli
