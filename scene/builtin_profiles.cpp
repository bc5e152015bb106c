// scene/builtin_profiles.cpp — the built-in scene profiles, as profile files (the same schema a user's file
// has). Term names are resolved against the spec's registry when the needs are computed, so a profile may
// name terms that a build does not have yet; the manifest says which.
#include <algorithm>

#include "scene/scene_profile.h"

namespace brdf::scene {

namespace {

// Unreal's default lit and clear-coat shading (ShadingModels.ush), with Unreal 5's anisotropic GGX and the
// Charlie sheen of its cloth model: the ue5 signatures.
constexpr std::string_view kUnreal = R"({
  "name": "unreal",
  "description": "Unreal Engine: Lambert, GGX, Smith joint approximation, Schlick; UE5 anisotropy and sheen",
  "api": "ue5",
  "precisions": ["fp32"],
  "roles": {
    "diffuse": "Diffuse_Lambert",
    "D": "D_GGX",
    "visibility": "Vis_SmithJointApprox",
    "fresnel": "F_Schlick",
    "anisotropy.D": "D_GGXaniso",
    "anisotropy.visibility": "Vis_SmithJointAniso",
    "sheen.D": "D_Charlie",
    "sheen.visibility": "Vis_Charlie",
    "clearcoat.D": "D_GGX",
    "clearcoat.visibility": "Vis_SmithJointApprox",
    "clearcoat.fresnel": "F_Schlick"
  }
}
)";

// The glTF 2.0 specification's Appendix B BRDF and the KHR_materials_* extensions' own terms.
constexpr std::string_view kGltf = R"({
  "name": "gltf",
  "description": "glTF 2.0 Appendix B and KHR_materials_*: GGX, height-correlated Smith, Schlick with F90",
  "api": "gltf",
  "precisions": ["fp32"],
  "roles": {
    "diffuse": "Diffuse_Lambert",
    "D": "D_GGXalpha",
    "visibility": "V_GGXCorrelated",
    "fresnel": "F_SchlickF90",
    "anisotropy.D": "D_GGXAnisotropic",
    "anisotropy.visibility": "V_GGXAnisotropic",
    "sheen.D": "D_CharlieSheen",
    "sheen.visibility": "V_Sheen",
    "clearcoat.D": "D_GGXalpha",
    "clearcoat.visibility": "V_GGXCorrelated",
    "clearcoat.fresnel": "F_SchlickF90"
  }
}
)";

// Google Filament's standard model: its GGX form, the fast correlated Smith, Neubelt's cloth visibility
// for sheen and Kelemen's for the clear coat; anisotropy as glTF's pair, which is Filament's too.
constexpr std::string_view kFilament = R"({
  "name": "filament",
  "description": "Filament: GGX, fast correlated Smith, Schlick with F90; Charlie/Neubelt sheen, Kelemen clear coat",
  "api": "gltf",
  "precisions": ["fp32"],
  "roles": {
    "diffuse": "Diffuse_Lambert",
    "D": "D_GGXFilament",
    "visibility": "V_SmithGGXCorrelatedFast",
    "fresnel": "F_SchlickF90",
    "anisotropy.D": "D_GGXAnisotropic",
    "anisotropy.visibility": "V_GGXAnisotropic",
    "sheen.D": "D_CharlieSheen",
    "sheen.visibility": "V_Neubelt",
    "clearcoat.D": "D_GGXFilament",
    "clearcoat.visibility": "V_Kelemen",
    "clearcoat.fresnel": "F_SchlickF90"
  }
}
)";

}  // namespace

const std::vector<std::string_view>& builtin_profile_names() {
  static const std::vector<std::string_view> names = {"unreal", "gltf", "filament"};
  return names;
}

std::optional<std::string_view> builtin_profile_text(std::string_view name) {
  if (name == "unreal") return kUnreal;
  if (name == "gltf") return kGltf;
  if (name == "filament") return kFilament;
  return std::nullopt;
}

}  // namespace brdf::scene
