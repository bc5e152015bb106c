// tests/scene/scene_profile_test.cpp — the built-in profiles' terms by role, and the schema check: each bad
// key named with its line and column.
#include "scene/scene_profile.h"

#include "scene/term_resolution.h"
#include "tests/scene/scene_test_support.h"

using namespace brdf;
using scene::Role;
using test::scene_error;

namespace {

const std::string kCore =
    R"("diffuse": "Diffuse_Lambert", "D": "D_GGX", "visibility": "Vis_SmithJointApprox", "fresnel": "F_Schlick")";

std::string profile_with(const std::string& roles_line, const std::string& extra = "") {
  return "{\n  \"api\": \"ue5\",\n" + extra + "  \"roles\": {\n    " + roles_line + "\n  }\n}\n";
}

}  // namespace

TEST_CASE("scene_profile_test: unreal: Unreal's names, each in the registry's ue5 profile") {
  const scene::SceneProfile p = scene::load_scene_profile("unreal");
  CHECK(p.name == "unreal");
  CHECK(p.api == "ue5");
  CHECK(p.precisions == std::vector<std::string>{"fp32"});
  CHECK(p.term(Role::Diffuse) == "Diffuse_Lambert");
  CHECK(p.term(Role::D) == "D_GGX");
  CHECK(p.term(Role::Visibility) == "Vis_SmithJointApprox");
  CHECK(p.term(Role::Fresnel) == "F_Schlick");
  CHECK(p.term(Role::AnisotropyD) == "D_GGXaniso");
  CHECK(p.term(Role::AnisotropyVisibility) == "Vis_SmithJointAniso");
  CHECK(p.term(Role::SheenD) == "D_Charlie");
  CHECK(p.term(Role::SheenVisibility) == "Vis_Charlie");
  CHECK(p.term(Role::ClearcoatD) == "D_GGX");
  CHECK(p.term(Role::ClearcoatVisibility) == "Vis_SmithJointApprox");
  CHECK(p.term(Role::ClearcoatFresnel) == "F_Schlick");
  for (const std::string& name : p.terms) {
    const scene::TermResolution r = scene::resolve_term(p.api, name);
    CHECK_MESSAGE(r.profile == "ue5", name);
  }
  // ue5's D_GGXaniso is the five-parameter form (ax, ay, NoH, XoH, YoH).
  CHECK(scene::resolve_term("ue5", "D_GGXaniso").terms.at(0)->info.signature() ==
        "float D_GGXaniso(float ax, float ay, float NoH, float XoH, float YoH)");
}

TEST_CASE("scene_profile_test: gltf and filament name the glTF terms (resolved once the spec has them)") {
  const scene::SceneProfile g = scene::load_scene_profile("gltf");
  CHECK(g.api == "gltf");
  CHECK(g.term(Role::Diffuse) == "Diffuse_Lambert");
  CHECK(g.term(Role::D) == "D_GGXalpha");
  CHECK(g.term(Role::Visibility) == "V_GGXCorrelated");
  CHECK(g.term(Role::Fresnel) == "F_SchlickF90");
  CHECK(g.term(Role::AnisotropyD) == "D_GGXAnisotropic");
  CHECK(g.term(Role::AnisotropyVisibility) == "V_GGXAnisotropic");
  CHECK(g.term(Role::SheenD) == "D_CharlieSheen");
  CHECK(g.term(Role::SheenVisibility) == "V_Sheen");
  CHECK(g.term(Role::ClearcoatD) == "D_GGXalpha");
  CHECK(g.term(Role::ClearcoatVisibility) == "V_GGXCorrelated");
  const scene::SceneProfile f = scene::load_scene_profile("filament");
  CHECK(f.term(Role::D) == "D_GGXFilament");
  CHECK(f.term(Role::Visibility) == "V_SmithGGXCorrelatedFast");
  CHECK(f.term(Role::Fresnel) == "F_SchlickF90");
  CHECK(f.term(Role::SheenD) == "D_CharlieSheen");
  CHECK(f.term(Role::SheenVisibility) == "V_Neubelt");
  CHECK(f.term(Role::ClearcoatD) == "D_GGXFilament");
  CHECK(f.term(Role::ClearcoatVisibility) == "V_Kelemen");
  // Diffuse_Lambert exists today (ue4 and ue5): a profile whose API lacks it takes the first that has it.
  CHECK(scene::resolve_term("no-such-api", "Diffuse_Lambert").profile == "ue4");
  CHECK_FALSE(scene::resolve_term("ue5", "No_Such_Term").found());
}

TEST_CASE("scene_profile_test: an unknown role is one line naming it, with its line and column") {
  const std::string text = profile_with(kCore + ",\n    \"sheen.Q\": \"D_Charlie\"");
  CHECK(scene_error([&] { scene::parse_scene_profile(text, "p.json"); }) ==
        "p.json:5:5: roles.sheen.Q: unknown role 'sheen.Q' (roles: diffuse, D, visibility, fresnel, sheen.D, "
        "sheen.visibility, anisotropy.D, anisotropy.visibility, clearcoat.D, clearcoat.visibility, clearcoat.fresnel)");
}

TEST_CASE("scene_profile_test: unknown keys, missing core roles, bad precisions and ranges") {
  CHECK(scene_error(
            [&] { scene::parse_scene_profile(profile_with(kCore, "  \"precision\": [\"fp32\"],\n"), "k.json"); }) ==
        "k.json:3:3: precision: unknown key 'precision' (keys: name, description, api, precisions, roles, ranges)");
  CHECK(scene_error([] {
          scene::parse_scene_profile(profile_with(R"("diffuse": "Diffuse_Lambert", "D": "D_GGX", "visibility": "V")"),
                                     "c.json");
        }) ==
        "c.json:3:3: roles: no term for the role 'fresnel' (every core role is required: diffuse, D, visibility, "
        "fresnel)");
  CHECK(scene_error([&] {
          scene::parse_scene_profile(profile_with(kCore, "  \"precisions\": [\"fp64\"],\n"), "f.json");
        }) == "f.json:3:18: precisions[0]: unknown precision \"fp64\" (expected \"fp32\" or \"fp16\")");
  CHECK(scene_error([&] {
          scene::parse_scene_profile(profile_with(kCore, "  \"ranges\": {\"roughness\": [0.5, 0.25]},\n"), "r.json");
        }) == "r.json:3:14: ranges.roughness: lo 0.5 is above hi 0.25");
  CHECK(scene_error([&] {
          scene::parse_scene_profile(profile_with(kCore, "  \"ranges\": {\"roughnes\": [0, 1]},\n"), "r.json");
        }) ==
        "r.json:3:14: ranges.roughnes: unknown parameter 'roughnes' (parameters: baseColor, metallic, roughness, "
        "sheenColor, sheenRoughness, anisotropyStrength, clearcoat, clearcoatRoughness, ior, specular, "
        "specularColor)");
  CHECK(scene_error([] { scene::parse_scene_profile("{\"roles\": {}}", "a.json"); }) ==
        "a.json:1:1: (top level): no \"api\" (a string)");
  CHECK(scene_error([] { scene::load_scene_profile("no-such-profile"); }) ==
        "unknown scene profile 'no-such-profile' (built-in: unreal, gltf, filament; or a profile file)");
}
