// tests/scene/scene_needs_test.cpp — every sample scene under the unreal profile: each material's lobes,
// roles, terms and ranges, and the scene's terms, asserted exactly. The expected values are worked out from
// the .gltf text (tests/fixtures/scenes) and glTF's defaults, not from the code.
#include "scene/scene_needs.h"

#include <algorithm>

#include "scene/gltf_reader.h"

#include "tests/scene/scene_test_support.h"

using namespace brdf;
using scene::Parameter;
using test::R;

namespace {

using Strings = std::vector<std::string>;

scene::SceneNeeds needs_of(const std::string& file, const std::string& profile = "unreal") {
  return scene::compute_needs(test::sample_scene(file), scene::load_scene_profile(profile));
}

Strings lobes(const scene::MaterialNeeds& m) {
  Strings out;
  for (scene::Lobe l : m.lobes) out.emplace_back(scene::info(l).name);
  return out;
}

Strings roles(const scene::MaterialNeeds& m) {
  Strings out;
  for (scene::Role r : m.roles) out.emplace_back(scene::info(r).name);
  return out;
}

Strings term_names(const scene::SceneNeeds& n) {
  Strings out;
  for (const scene::TermNeeds& t : n.terms) out.push_back(t.name);
  return out;
}

const scene::TermNeeds& term(const scene::SceneNeeds& n, const std::string& name) {
  auto t = std::find_if(n.terms.begin(), n.terms.end(), [&](const scene::TermNeeds& x) { return x.name == name; });
  REQUIRE(t != n.terms.end());
  return *t;
}

std::optional<scene::Range> range(const scene::Ranges& r, Parameter p) { return r[static_cast<size_t>(p)]; }

bool left_out(const scene::SceneNeeds& n, const std::string& name, const std::string& why) {
  return std::any_of(n.left_out.begin(), n.left_out.end(),
                     [&](const scene::LeftOutTerm& t) { return t.name == name && t.why == why; });
}

// glTF's dielectric F0 at ior 1.5: ((1.5 - 1) / (1.5 + 1))^2, 0.04 up to rounding.
constexpr double kF0 = 0.04;
void check_range(const std::optional<scene::Range>& r, double lo, double hi) {
  REQUIRE(r.has_value());
  CHECK(r->lo == doctest::Approx(lo).epsilon(1e-15));
  CHECK(r->hi == doctest::Approx(hi).epsilon(1e-15));
}

const Strings kCoreRoles = {"diffuse", "D", "visibility", "fresnel"};
const Strings kCoreTerms = {"Diffuse_Lambert", "D_GGX", "Vis_SmithJointApprox", "F_Schlick"};

}  // namespace

TEST_CASE("scene_needs_test: Avocado: core only, every range [0, 1] from its textures") {
  const scene::SceneNeeds n = needs_of("Avocado.gltf");
  REQUIRE(n.materials.size() == 1);
  const scene::MaterialNeeds& m = n.materials[0];
  CHECK(lobes(m) == Strings{"core"});
  CHECK(roles(m) == kCoreRoles);
  CHECK(m.terms == kCoreTerms);
  CHECK(range(m.ranges, Parameter::BaseColor) == R(0, 1));
  CHECK(range(m.ranges, Parameter::Metallic) == R(0, 1));
  CHECK(range(m.ranges, Parameter::Roughness) == R(0, 1));
  CHECK(range(m.ranges, Parameter::Ior) == R(1.5, 1.5));
  CHECK(range(m.ranges, Parameter::Specular) == R(1, 1));
  CHECK(range(m.ranges, Parameter::SpecularColor) == R(1, 1));
  CHECK_FALSE(range(m.ranges, Parameter::SheenRoughness));
  CHECK(term_names(n) == kCoreTerms);
  // No sheen, anisotropy or clear coat: their terms are left out, saying why.
  CHECK(left_out(n, "D_Charlie", "no material uses its role sheen.D"));
  CHECK(left_out(n, "Vis_Charlie", "no material uses its role sheen.visibility"));
  CHECK(left_out(n, "D_GGXaniso", "no material uses its role anisotropy.D"));
  CHECK(left_out(n, "Vis_SmithJointAniso", "no material uses its role anisotropy.visibility"));
  CHECK(left_out(n, "D_Beckmann", "profile unreal gives it no role"));
  CHECK_FALSE(left_out(n, "D_GGX", "no material uses its role D, clearcoat.D"));
  // baseColor and metallic both from textures: DiffuseColor [0, 1]; F0 from the dielectric's 0.04 down to
  // a black metal's 0 and up to a white metal's 1; F90 1 (specular 1, metals 1).
  check_range(term(n, "Diffuse_Lambert").ranges.diffuse_colour, 0, 1);
  check_range(term(n, "F_Schlick").ranges.specular_colour, 0, 1);
  check_range(term(n, "F_Schlick").ranges.f90, 1, 1);
  CHECK_FALSE(term(n, "D_GGX").ranges.specular_colour);  // D reads no colour
}

TEST_CASE("scene_needs_test: CompareRoughness: roughness 0 and [0, 0.5], metallic 0 even with its texture") {
  const scene::SceneNeeds n = needs_of("CompareRoughness.gltf");
  REQUIRE(n.materials.size() == 2);
  for (const scene::MaterialNeeds& m : n.materials) CHECK(roles(m) == kCoreRoles);
  CHECK(range(n.materials[0].ranges, Parameter::Roughness) == R(0, 0));
  CHECK(range(n.materials[1].ranges, Parameter::Roughness) == R(0, 0.5));
  CHECK(range(n.materials[1].ranges, Parameter::Metallic) == R(0, 0));
  CHECK(range(n.ranges, Parameter::Roughness) == R(0, 0.5));
  CHECK(range(n.ranges, Parameter::BaseColor) == R(0, 1));
  CHECK(term(n, "D_GGX").ranges.roughness == R(0, 0.5));
  CHECK(term(n, "D_GGX").materials == std::vector<int>{0, 1});
  CHECK(term_names(n) == kCoreTerms);
  // Dielectrics of ior 1.5 (metallic 0): F0 is 0.04 and F90 1 throughout.
  check_range(term(n, "F_Schlick").ranges.specular_colour, kF0, kF0);
  check_range(term(n, "F_Schlick").ranges.f90, 1, 1);
  check_range(term(n, "Diffuse_Lambert").ranges.diffuse_colour, 0, 1);  // baseColorTexture, metallic 0
}

TEST_CASE("scene_needs_test: CompareSheen: only the sheen material needs the sheen pair") {
  const scene::SceneNeeds n = needs_of("CompareSheen.gltf");
  REQUIRE(n.materials.size() == 2);
  CHECK(lobes(n.materials[0]) == Strings{"core"});
  CHECK(lobes(n.materials[1]) == Strings{"core", "sheen"});
  CHECK(roles(n.materials[1]) == Strings{"diffuse", "D", "visibility", "fresnel", "sheen.D", "sheen.visibility"});
  CHECK(n.materials[1].terms ==
        Strings{"Diffuse_Lambert", "D_GGX", "Vis_SmithJointApprox", "F_Schlick", "D_Charlie", "Vis_Charlie"});
  CHECK(range(n.materials[1].ranges, Parameter::SheenColor) == R(0, 1));  // [1, 0, 0]
  CHECK(range(n.materials[1].ranges, Parameter::SheenRoughness) == R(0.3, 0.3));
  CHECK(range(n.materials[1].ranges, Parameter::Roughness) == R(0.75, 0.75));
  CHECK(term(n, "D_Charlie").materials == std::vector<int>{1});
  CHECK(term(n, "D_Charlie").ranges.roughness == R(0.3, 0.3));
  CHECK(term(n, "Vis_Charlie").ranges.roughness == R(0.3, 0.3));
  CHECK(term(n, "D_GGX").ranges.roughness == R(0.75, 0.75));
  CHECK(term(n, "D_Charlie").resolution.profile == "ue5");
}

TEST_CASE("scene_needs_test: CompareSpecular: specular changes ranges, not lobes") {
  const scene::SceneNeeds n = needs_of("CompareSpecular.gltf");
  REQUIRE(n.materials.size() == 2);
  for (const scene::MaterialNeeds& m : n.materials) CHECK(lobes(m) == Strings{"core"});
  CHECK(range(n.materials[1].ranges, Parameter::Specular) == R(0, 1));
  CHECK(range(n.materials[1].ranges, Parameter::SpecularColor) == R(0, 10));
  CHECK(range(n.ranges, Parameter::SpecularColor) == R(0, 10));
  CHECK(range(n.ranges, Parameter::Roughness) == R(0.4, 0.4));
  CHECK(term_names(n) == kCoreTerms);
  // Material 1: specular [0, 1] and specularColor [0, 10] from textures: the dielectric F0 runs from 0 to
  // min(0.04 * 10, 1) * 1 = 0.4, and F90 = specular from 0 to 1; material 0 has 0.04 and 1.
  check_range(term(n, "F_Schlick").ranges.specular_colour, 0, 0.4);
  check_range(term(n, "F_Schlick").ranges.f90, 0, 1);
}

TEST_CASE("scene_needs_test: CompareIor: ior 2.42, transmission and volume not covered, the rest emitted") {
  const scene::SceneNeeds n = needs_of("CompareIor.gltf");
  REQUIRE(n.materials.size() == 3);
  CHECK(range(n.materials[1].ranges, Parameter::Ior) == R(2.42, 2.42));
  CHECK(range(n.ranges, Parameter::Ior) == R(1.5, 2.42));
  CHECK(range(n.ranges, Parameter::Roughness) == R(0, 0.69999));
  CHECK(n.materials[1].not_covered == Strings{"KHR_materials_transmission", "KHR_materials_volume"});
  for (const scene::MaterialNeeds& m : n.materials) CHECK(roles(m) == kCoreRoles);
  CHECK(term_names(n) == kCoreTerms);
  // ior 1.5 and 2.42, metallic 0: F0 from 0.04 to ((2.42 - 1) / (2.42 + 1))^2 = (1.42 / 3.42)^2.
  check_range(term(n, "F_Schlick").ranges.specular_colour, kF0, (1.42 / 3.42) * (1.42 / 3.42));
  check_range(term(n, "F_Schlick").ranges.f90, 1, 1);
}

TEST_CASE("scene_needs_test: ClearCoatTest: six coated materials add the clear-coat lobe") {
  const scene::SceneNeeds n = needs_of("ClearCoatTest.gltf");
  REQUIRE(n.materials.size() == 19);
  std::vector<int> coated;
  for (const scene::MaterialNeeds& m : n.materials) {
    if (lobes(m) == Strings{"core", "clearcoat"})
      coated.push_back(m.index);
    else
      CHECK(lobes(m) == Strings{"core"});
  }
  CHECK(coated == std::vector<int>{1, 4, 7, 10, 13, 16});
  CHECK(roles(n.materials[1]) ==
        Strings{"diffuse", "D", "visibility", "fresnel", "clearcoat.D", "clearcoat.visibility", "clearcoat.fresnel"});
  CHECK(range(n.materials[1].ranges, Parameter::ClearcoatRoughness) == R(0.03, 0.03));
  CHECK(range(n.materials[4].ranges, Parameter::Clearcoat) == R(0, 1));           // clearcoatTexture
  CHECK(range(n.materials[7].ranges, Parameter::ClearcoatRoughness) == R(0, 1));  // clearcoatRoughnessTexture
  CHECK(range(n.materials[0].ranges, Parameter::BaseColor) == R(0.009999999776482582, 0.5));
  CHECK(range(n.materials[8].ranges, Parameter::Roughness) == R(0, 1));  // metallicRoughnessTexture, factor 1
  CHECK(range(n.ranges, Parameter::ClearcoatRoughness) == R(0, 1));
  CHECK(range(n.ranges, Parameter::Clearcoat) == R(0, 1));
  // D_GGX fills D for all 19 and clearcoat.D for the six; its roughness covers both.
  CHECK(term(n, "D_GGX").roles == std::vector<scene::Role>{scene::Role::D, scene::Role::ClearcoatD});
  CHECK(term(n, "D_GGX").materials.size() == 19);
  CHECK(term(n, "D_GGX").ranges.roughness == R(0, 1));
  CHECK(term_names(n) == kCoreTerms);
  // Every material is a dielectric (metallic 0, ior 1.5) and the coat's ior is 1.5: F_Schlick, filling
  // fresnel and clearcoat.fresnel, sees F0 0.04 and F90 1 only. DiffuseColor: black materials (0) to
  // Partial_Coating's baseColorTexture (1).
  CHECK(term(n, "F_Schlick").roles == std::vector<scene::Role>{scene::Role::Fresnel, scene::Role::ClearcoatFresnel});
  check_range(term(n, "F_Schlick").ranges.specular_colour, kF0, kF0);
  check_range(term(n, "F_Schlick").ranges.f90, 1, 1);
  check_range(term(n, "Diffuse_Lambert").ranges.diffuse_colour, 0, 1);
  // Simple_Base alone: baseColor [0.01, 0.5] (its channels' hull), metallic 0.
  check_range(scene::role_ranges(scene::Role::Diffuse, n.materials[0].ranges).diffuse_colour, 0.009999999776482582,
              0.5);
}

TEST_CASE("scene_needs_test: AnisotropyStrengthTest: the anisotropic pair replaces D and V where strength > 0") {
  const scene::SceneNeeds n = needs_of("AnisotropyStrengthTest.gltf");
  REQUIRE(n.materials.size() == 50);
  for (int i = 0; i < 49; ++i) {
    const scene::MaterialNeeds& m = n.materials[i];
    // metallicFactor absent, no texture: 1, fully metallic, so no diffuse lobe.
    CHECK(std::find(m.left_out.begin(), m.left_out.end(), "diffuse: off (metallicFactor is 1 throughout)") !=
          m.left_out.end());
    if (i % 7 == 0) {  // anisotropyStrength 0
      CHECK(lobes(m) == Strings{"core"});
      CHECK(roles(m) == Strings{"D", "visibility", "fresnel"});
      CHECK(m.left_out.front() == "anisotropy: off (anisotropyStrength is 0)");
    } else {
      CHECK(lobes(m) == Strings{"core", "anisotropy"});
      CHECK(roles(m) == Strings{"fresnel", "anisotropy.D", "anisotropy.visibility"});
      CHECK(m.terms == Strings{"F_Schlick", "D_GGXaniso", "Vis_SmithJointAniso"});
    }
  }
  CHECK(roles(n.materials[49]) == kCoreRoles);  // "Label Mat": metallic 0, roughness 0.8
  CHECK(range(n.materials[3].ranges, Parameter::AnisotropyStrength) == R(0.5, 0.5));
  CHECK(range(n.materials[10].ranges, Parameter::Roughness) == R(0.16666666666666666, 0.16666666666666666));
  CHECK(range(n.ranges, Parameter::AnisotropyStrength) == R(0.16666666666666666, 1));
  CHECK(term(n, "Diffuse_Lambert").materials == std::vector<int>{49});
  CHECK(term(n, "D_GGX").materials == std::vector<int>{0, 7, 14, 21, 28, 35, 42, 49});
  CHECK(term(n, "D_GGXaniso").materials.size() == 42);
  CHECK(term(n, "D_GGXaniso").ranges.roughness == R(0, 1));
  CHECK(term(n, "F_Schlick").materials.size() == 50);
  CHECK(term_names(n) ==
        Strings{"D_GGX", "Vis_SmithJointApprox", "F_Schlick", "D_GGXaniso", "Vis_SmithJointAniso", "Diffuse_Lambert"});
  // 49 white metals (baseColor and metallic default to 1): F0 = 1; "Label Mat", a dielectric: 0.04.
  check_range(term(n, "F_Schlick").ranges.specular_colour, kF0, 1);
  check_range(term(n, "F_Schlick").ranges.f90, 1, 1);
}

TEST_CASE("scene_needs_test: AnisotropyBarnLamp: anisotropy with clear coat, glass and emission not covered") {
  const scene::SceneNeeds n = needs_of("AnisotropyBarnLamp.gltf");
  REQUIRE(n.materials.size() == 3);
  const scene::MaterialNeeds& metal = n.materials[0];
  CHECK(lobes(metal) == Strings{"core", "anisotropy", "clearcoat"});
  CHECK(roles(metal) == Strings{"diffuse", "fresnel", "anisotropy.D", "anisotropy.visibility", "clearcoat.D",
                                "clearcoat.visibility", "clearcoat.fresnel"});
  CHECK(metal.terms ==
        Strings{"Diffuse_Lambert", "F_Schlick", "D_GGXaniso", "Vis_SmithJointAniso", "D_GGX", "Vis_SmithJointApprox"});
  CHECK(range(metal.ranges, Parameter::AnisotropyStrength) == R(0, 1));  // strength 1 x anisotropyTexture
  CHECK(range(metal.ranges, Parameter::Clearcoat) == R(0.25, 0.25));
  CHECK(range(metal.ranges, Parameter::ClearcoatRoughness) == R(0.15, 0.15));
  CHECK(range(n.materials[1].ranges, Parameter::BaseColor) == R(0.09, 0.09));
  CHECK(n.materials[1].not_covered == Strings{"KHR_materials_emissive_strength"});
  CHECK(n.materials[2].not_covered == Strings{"KHR_materials_transmission", "KHR_materials_volume"});
  CHECK(roles(n.materials[2]) == kCoreRoles);
  CHECK(term(n, "D_GGX").roles == std::vector<scene::Role>{scene::Role::ClearcoatD, scene::Role::D});
  CHECK(term(n, "D_GGX").ranges.roughness == R(0, 0.7));  // clear coat 0.15, filament 0.7, glass 0
  CHECK(term(n, "D_GGXaniso").materials == std::vector<int>{0});
  CHECK(term(n, "D_GGXaniso").ranges.roughness == R(0, 1));
  CHECK(left_out(n, "D_Charlie", "no material uses its role sheen.D"));
  // Lamp Metal: baseColor and metallic from textures, so F0 spans [0, 1] and DiffuseColor [0, 1].
  check_range(term(n, "F_Schlick").ranges.specular_colour, 0, 1);
  check_range(term(n, "Diffuse_Lambert").ranges.diffuse_colour, 0, 1);
}

TEST_CASE("scene_needs_test: the default material is fully metallic: no diffuse") {
  const scene::SceneNeeds n = scene::compute_needs(scene::read_gltf(R"({"asset": {"version": "2.0"}})", "d.gltf"),
                                                   scene::load_scene_profile("unreal"));
  REQUIRE(n.materials.size() == 1);
  CHECK(n.materials[0].index == -1);
  CHECK(roles(n.materials[0]) == Strings{"D", "visibility", "fresnel"});
  CHECK(range(n.materials[0].ranges, Parameter::Roughness) == R(1, 1));
  check_range(term(n, "F_Schlick").ranges.specular_colour, 1, 1);  // a white metal
}

TEST_CASE("scene_needs_test: a profile's ranges clamp the scene's, a profile without sheen terms says so") {
  const std::string text = R"({"name": "mine", "api": "ue5", "ranges": {"roughness": [0.02, 0.5]},
    "roles": {"diffuse": "Diffuse_Lambert", "D": "D_GGX", "visibility": "Vis_SmithJoint", "fresnel": "F_Schlick"}})";
  const scene::SceneNeeds n =
      scene::compute_needs(test::sample_scene("CompareSheen.gltf"), scene::parse_scene_profile(text, "mine.json"));
  CHECK(range(n.materials[0].ranges, Parameter::Roughness) == R(0.5, 0.5));  // 0.75 clamped
  CHECK(lobes(n.materials[1]) == Strings{"core", "sheen"});
  CHECK(roles(n.materials[1]) == kCoreRoles);
  CHECK(n.materials[1].left_out ==
        Strings{"sheen.D: profile mine has no term for it", "sheen.visibility: profile mine has no term for it"});
  CHECK(term(n, "Vis_SmithJoint").ranges.roughness == R(0.5, 0.5));
}

TEST_CASE("scene_needs_test: the gltf profile asks for the glTF terms by name, found or not in this build") {
  const scene::SceneNeeds n = needs_of("CompareSheen.gltf", "gltf");
  CHECK(term_names(n) ==
        Strings{"Diffuse_Lambert", "D_GGXalpha", "V_GGXCorrelated", "F_SchlickF90", "D_CharlieSheen", "V_Sheen"});
  CHECK(term(n, "Diffuse_Lambert").resolution.found());
  CHECK(term(n, "V_Sheen").ranges.roughness == R(0.3, 0.3));
}
