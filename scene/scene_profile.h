// scene/scene_profile.h — a scene profile: which term fills each lobe role, the API profile whose
// signatures they take, the precisions, and the ranges a renderer clamps parameters into. Read from a small
// JSON file (README "Scene profiles") with a schema check, or one of the built-in profiles.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/lobe_role.h"
#include "scene/range.h"

namespace brdf::scene {

struct SceneProfile {
  std::string name;
  std::string description;
  std::string api;                                           // "ue4", "ue5", "gltf", ...
  std::vector<std::string> precisions{"fp32"};               // "fp32", "fp16"
  std::array<std::string, kRoleCount> terms;                 // by Role; "" where the profile has no term
  std::array<std::optional<Range>, kParameterCount> ranges;  // by Parameter: the renderer clamps into it

  const std::string& term(Role r) const { return terms[static_cast<size_t>(r)]; }
};

// Parses the profile JSON |text| of |source|. Throws SceneError naming the file, line and column and the
// bad key: an unknown key or role, a missing required one (api; the roles diffuse, D, visibility, fresnel),
// a value of the wrong type, an unknown precision or parameter, a range that is not [lo, hi] with lo <= hi.
SceneProfile parse_scene_profile(std::string_view text, const std::string& source);

// The built-in profiles, by name: unreal, gltf, filament.
const std::vector<std::string_view>& builtin_profile_names();
std::optional<std::string_view> builtin_profile_text(std::string_view name);

// A built-in profile's name, else a profile file's path (a file without "name" is named by its stem:
// mine.json is "mine"). Throws SceneError for neither.
SceneProfile load_scene_profile(const std::string& name_or_path);

}  // namespace brdf::scene
