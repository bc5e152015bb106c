// cli/scene_specialization.h — `--specialize`: the scene's narrowed terms specialized to their ranges
// (scene/specialized_term.h), the manifest's "specialized" list per term, and a line per change for people.
#pragma once
#include <string>
#include <vector>

#include "cli/scene_selection.h"
#include "scene/specialized_term.h"

namespace brdf::cli {

struct SceneSpecialization {
  std::vector<scene::SpecializedTerm> terms;  // one per SceneSelection::narrowed term, in its order
  std::vector<const spec::Term*> pointers() const;
  std::string summary;  // "specialized D_GGX(float,float): max(...) -> ...: why", one line per change
};

// Specializes |sel|'s narrowed terms and adds to each term of its manifest "specialized": a list of
// {"signature", "removed", "why"} (empty where nothing changed). Throws CliError(kBadInput) when a pass fails.
SceneSpecialization specialize_scene(SceneSelection& sel,
                                     passes::SpecializeFault fault = passes::SpecializeFault::None);

}  // namespace brdf::cli
