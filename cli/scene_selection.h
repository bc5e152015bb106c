// cli/scene_selection.h — `emit --scene FILE [--profile NAME|FILE]`: the terms a scene needs under a scene
// profile (scene::compute_needs), as the list to emit in the profile's API, with its manifest.json.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::cli {

struct SceneSelection {
  spec::Profile api;
  std::vector<const spec::Term*> terms;  // every overload of each needed term, in spec order
  // The same terms with their roughness domains narrowed to the scene (scene/term_domains.h): what
  // `verify --scene` checks.
  std::vector<std::shared_ptr<const spec::Term>> narrowed;
  std::string manifest;  // manifest.json
  std::string summary;   // one line for people
};

// Throws CliError(kBadInput) for a scene or profile that cannot be read (the reader's one line), a profile
// whose API this build lacks, and a needed term this build's spec does not have in that API.
SceneSelection select_scene(const std::string& scene_file, const std::string& profile);

// The narrowed terms of |scene| named in |names| (all of them when empty), in spec order. A name the scene
// does not need is a CliError(kBadInput): "--terms: the scene does not need 'D_Beckmann'".
std::vector<const spec::Term*> scene_terms(const SceneSelection& scene, const std::vector<std::string>& names);

}  // namespace brdf::cli
