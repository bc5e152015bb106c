// cli/scene_selection.cpp — scene and profile errors as CliErrors; the needed terms checked against the API.
#include "cli/scene_selection.h"

#include <fmt/format.h>
#include <algorithm>

#include "cli/exit_status.h"
#include "emit/emit.h"
#include "scene/manifest.h"
#include "scene/scene_error.h"
#include "scene/scene_file.h"
#include "scene/scene_needs.h"
#include "scene/term_domains.h"
#include "spec/registry.h"

namespace brdf::cli {

namespace {

// The needed terms' overloads in |api|, in spec order; a term the API lacks is an error.
std::vector<const spec::Term*> needed_terms(const scene::SceneNeeds& needs, const scene::SceneProfile& profile,
                                            spec::Profile api) {
  std::vector<const spec::Term*> wanted;
  for (const scene::TermNeeds& t : needs.terms) {
    if (!t.resolution.found() || t.resolution.profile != profile.api)
      throw CliError{kBadInput,
                     fmt::format("profile {}: term '{}' ({}) is not in this build's {} profile{}", profile.name, t.name,
                                 scene::info(t.roles.front()).name, profile.api,
                                 t.resolution.found() ? fmt::format(" (it is in {})", t.resolution.profile) : "")};
    wanted.insert(wanted.end(), t.resolution.terms.begin(), t.resolution.terms.end());
  }
  std::vector<const spec::Term*> out;
  for (const spec::Term* t : spec::terms_in_profile(api))
    if (std::find(wanted.begin(), wanted.end(), t) != wanted.end()) out.push_back(t);
  return out;
}

// |terms| narrowed to the scene: each takes the parameter ranges of the needed term it resolves to.
std::vector<std::shared_ptr<const spec::Term>> narrowed_terms(const std::vector<const spec::Term*>& terms,
                                                              const scene::SceneNeeds& needs) {
  std::vector<std::shared_ptr<const spec::Term>> out;
  for (const spec::Term* t : terms) {
    scene::TermRanges ranges;
    for (const scene::TermNeeds& n : needs.terms)
      if (std::find(n.resolution.terms.begin(), n.resolution.terms.end(), t) != n.resolution.terms.end())
        ranges = n.ranges;
    out.push_back(std::make_shared<const spec::Term>(scene::with_scene_domains(*t, ranges)));
  }
  return out;
}

}  // namespace

SceneSelection select_scene(const std::string& scene_file, const std::string& profile_name) {
  try {
    const scene::SceneProfile profile = scene::load_scene_profile(profile_name);
    const scene::Scene s = scene::read_scene_file(scene_file);
    const std::optional<spec::Profile> api = emit::parse_profile(profile.api);
    if (!api)
      throw CliError{kBadInput,
                     fmt::format("profile {}: '{}' is not an API profile of this build", profile.name, profile.api)};
    const scene::SceneNeeds needs = scene::compute_needs(s, profile);
    SceneSelection sel{
        *api, needed_terms(needs, profile, *api), {}, scene::manifest_json(s, profile, needs).dump(2) + "\n", ""};
    sel.narrowed = narrowed_terms(sel.terms, needs);
    sel.summary = fmt::format("scene {}: {} materials, profile {} ({}): {} terms needed, {} left out", scene_file,
                              s.materials.size(), profile.name, profile.api, needs.terms.size(), needs.left_out.size());
    return sel;
  } catch (const scene::SceneError& e) {
    throw CliError{kBadInput, e.what()};
  }
}

std::vector<const spec::Term*> scene_terms(const SceneSelection& scene, const std::vector<std::string>& names) {
  std::vector<const spec::Term*> out;
  for (const std::string& name : names)
    if (std::none_of(scene.narrowed.begin(), scene.narrowed.end(), [&](const auto& t) { return t->info.name == name; }))
      throw CliError{kBadInput, fmt::format("--terms: the scene does not need '{}'", name)};
  for (const auto& t : scene.narrowed)
    if (names.empty() || std::find(names.begin(), names.end(), t->info.name) != names.end()) out.push_back(t.get());
  return out;
}

}  // namespace brdf::cli
