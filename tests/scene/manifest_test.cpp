// tests/scene/manifest_test.cpp — manifest.json's layout for a sample scene, against JSON written by hand
// from CompareSheen.gltf and the unreal profile.
#include "scene/manifest.h"

#include "tests/scene/scene_test_support.h"

using namespace brdf;

TEST_CASE("manifest_test: CompareSheen under unreal: materials, terms, ranges and what was left out") {
  const scene::Scene s = test::sample_scene("CompareSheen.gltf");
  const scene::SceneProfile p = scene::load_scene_profile("unreal");
  const nlohmann::ordered_json j = scene::manifest_json(s, p, scene::compute_needs(s, p));
  CHECK(j["profile"] == nlohmann::ordered_json::parse(R"({"name": "unreal", "api": "ue5", "precisions": ["fp32"]})"));
  CHECK(j["not_covered"] == nlohmann::ordered_json::array());
  const auto sheen = nlohmann::ordered_json::parse(R"({
    "index": 1,
    "name": "glTF Logo Sheen",
    "lobes": ["core", "sheen"],
    "roles": {"diffuse": "Diffuse_Lambert", "D": "D_GGX", "visibility": "Vis_SmithJointApprox",
              "fresnel": "F_Schlick", "sheen.D": "D_Charlie", "sheen.visibility": "Vis_Charlie"},
    "terms": ["Diffuse_Lambert", "D_GGX", "Vis_SmithJointApprox", "F_Schlick", "D_Charlie", "Vis_Charlie"],
    "ranges": {"baseColor": [0, 1], "metallic": [0, 0], "roughness": [0.75, 0.75], "sheenColor": [0, 1],
               "sheenRoughness": [0.3, 0.3], "ior": [1.5, 1.5], "specular": [1, 1], "specularColor": [1, 1]},
    "left_out": [],
    "not_covered": []
  })");
  CHECK(j["materials"][1] == sheen);
  const auto charlie = nlohmann::ordered_json::parse(R"J({
    "name": "D_Charlie", "roles": ["sheen.D"], "materials": [1], "roughness": [0.3, 0.3],
    "diffuse_colour": null, "specular_colour": null, "f90": null, "api": "ue5",
    "signatures": ["float D_Charlie(float Roughness, float NoH)"]
  })J");
  CHECK(j["terms"][4] == charlie);
  CHECK(j["terms"].size() == 6);
  CHECK(j["ranges"]["roughness"] == nlohmann::ordered_json::parse("[0.75, 0.75]"));
  CHECK(j["left_out"][0] ==
        nlohmann::ordered_json::parse(R"({"term": "D_GGXaniso", "why": "no material uses its role anisotropy.D"})"));
}

TEST_CASE("manifest_test: a term the build's spec lacks is marked missing, not dropped") {
  const scene::Scene s = test::sample_scene("Avocado.gltf");
  const std::string text = R"({"name": "later", "api": "no-such-api", "roles": {"diffuse": "Diffuse_Lambert",
    "D": "D_NotYetInTheSpec", "visibility": "Vis_SmithJointApprox", "fresnel": "F_Schlick"}})";
  const scene::SceneProfile p = scene::parse_scene_profile(text, "later.json");
  const nlohmann::ordered_json j = scene::manifest_json(s, p, scene::compute_needs(s, p));
  CHECK(j["terms"][1]["name"] == "D_NotYetInTheSpec");
  CHECK(j["terms"][1]["missing"] == "not in this build's spec");
  CHECK(j["terms"][1]["api"].is_null());
  CHECK(j["terms"][0]["api"] == "ue4");  // Diffuse_Lambert: the first profile that has it
}
