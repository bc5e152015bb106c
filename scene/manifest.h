// scene/manifest.h — manifest.json: what a scene needs under a profile, for machines. Per material its
// lobes, roles, terms and parameter ranges, and what was left out and why; per needed term its roles,
// materials, roughness range and where the spec has it; the scene's union of ranges; per term left out, why.
#pragma once
#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "scene/scene_needs.h"
#include "scene/scene_profile.h"

namespace brdf::scene {

// Keys in a fixed order; deterministic for its inputs.
nlohmann::ordered_json manifest_json(const Scene& scene, const SceneProfile& profile, const SceneNeeds& needs);

}  // namespace brdf::scene
