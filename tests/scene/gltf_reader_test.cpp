// tests/scene/gltf_reader_test.cpp — glTF materials as read: factors, textures, glTF's defaults, the
// extensions brdfgen does not cover, and each kind of bad input as one line with its line and column.
#include "scene/gltf_reader.h"

#include <filesystem>

#include "tests/scene/scene_test_support.h"

using namespace brdf;
using scene::Parameter;
using test::gltf_with;
using test::R;
using test::scene_error;

TEST_CASE("gltf_reader_test: Avocado: textures make [0, factor], the .bin it names is never opened") {
  // "uri": "Avocado.bin" is not among the fixtures: a reader that loaded buffers would fail here.
  REQUIRE_FALSE(std::filesystem::exists(test::scene_path("Avocado.bin")));
  const scene::Scene s = test::sample_scene("Avocado.gltf");
  REQUIRE(s.materials.size() == 1);
  const scene::Material& m = s.materials[0];
  CHECK(m.index == 0);
  CHECK(m.name == "2256_Avocado_d");
  // baseColorTexture and metallicRoughnessTexture, every factor its default 1.
  CHECK(m[Parameter::BaseColor].range() == R(0, 1));
  CHECK(m[Parameter::Metallic].range() == R(0, 1));
  CHECK(m[Parameter::Roughness].range() == R(0, 1));
  CHECK(m[Parameter::Metallic].textured);
  // Not in the file: glTF's defaults (KHR_materials_ior 1.5, KHR_materials_specular 1 and [1, 1, 1]).
  CHECK(m[Parameter::Ior].range() == R(1.5, 1.5));
  CHECK(m[Parameter::Specular].range() == R(1, 1));
  CHECK(m[Parameter::SheenColor].range() == R(0, 0));
  CHECK(m.extensions.empty());
  CHECK(s.not_covered.empty());
}

TEST_CASE("gltf_reader_test: CompareSpecular: a specularColorFactor above 1 is valid and textured") {
  const scene::Scene s = test::sample_scene("CompareSpecular.gltf");
  REQUIRE(s.materials.size() == 2);
  const scene::Material& m = s.materials[1];
  CHECK(m.name == "glTF Logo Specular");
  CHECK(m.extensions == std::vector<std::string>{"KHR_materials_specular"});
  CHECK(m[Parameter::SpecularColor].factor == R(10, 10));
  CHECK(m[Parameter::SpecularColor].range() == R(0, 10));
  CHECK(m[Parameter::Specular].range() == R(0, 1));
  CHECK(m[Parameter::Roughness].range() == R(0.4, 0.4));
  CHECK(s.materials[0][Parameter::Specular].range() == R(1, 1));
}

TEST_CASE("gltf_reader_test: CompareIor: ior read, transmission and volume named as not covered") {
  const scene::Scene s = test::sample_scene("CompareIor.gltf");
  REQUIRE(s.materials.size() == 3);
  CHECK(s.not_covered == std::vector<std::string>{"KHR_materials_transmission", "KHR_materials_volume"});
  CHECK(s.materials[0].not_covered == std::vector<std::string>{"KHR_materials_transmission"});
  CHECK(s.materials[1].not_covered == std::vector<std::string>{"KHR_materials_transmission", "KHR_materials_volume"});
  CHECK(s.materials[1].extensions == std::vector<std::string>{"KHR_materials_ior"});
  CHECK(s.materials[1][Parameter::Ior].range() == R(2.42, 2.42));
  CHECK(s.materials[0][Parameter::Ior].range() == R(1.5, 1.5));
  CHECK(s.materials[0][Parameter::Roughness].range() == R(0, 0.69999));
  CHECK(s.materials[2][Parameter::Roughness].range() == R(0, 0));
}

TEST_CASE("gltf_reader_test: a colour's range spans its RGB channels, not alpha") {
  const scene::Scene s = scene::read_gltf(
      gltf_with(R"([{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.75, 0.0]}}])"), "c.gltf");
  CHECK(s.materials[0][Parameter::BaseColor].range() == R(0.25, 0.75));
}

TEST_CASE("gltf_reader_test: no materials array, or a primitive without one: glTF's default material") {
  const scene::Scene none = scene::read_gltf(R"({"asset": {"version": "2.0"}})", "none.gltf");
  REQUIRE(none.materials.size() == 1);
  CHECK(none.materials[0].index == -1);
  CHECK(none.materials[0][Parameter::Metallic].range() == R(1, 1));
  CHECK(none.materials[0][Parameter::Roughness].range() == R(1, 1));
  CHECK(none.materials[0][Parameter::BaseColor].range() == R(1, 1));

  const std::string meshes = R"(  "meshes": [{"primitives": [{"material": 0}, {"attributes": {}}]}],)"
                             "\n";
  const scene::Scene mixed = scene::read_gltf(gltf_with(R"([{"name": "a"}])", meshes), "mixed.gltf");
  REQUIRE(mixed.materials.size() == 2);
  CHECK(mixed.materials[0].name == "a");
  CHECK(mixed.materials[1].index == -1);
  // Every sample scene's primitives name their material: no default material is added.
  CHECK(test::sample_scene("CompareSheen.gltf").materials.size() == 2);
}

TEST_CASE("gltf_reader_test: malformed JSON is one line with the line and column") {
  const std::string text = gltf_with("[ {\"name\": \"x\",} ]");  // line 3: `  "materials": [ {"name": "x",} ]`
  CHECK(scene_error([&] { scene::read_gltf(text, "m.gltf"); }) ==
        "m.gltf:3:31: invalid JSON: syntax error while parsing object key - unexpected '}'; expected string literal");
}

TEST_CASE("gltf_reader_test: NaN and an overflowing number cannot be factors: invalid JSON, at their place") {
  // JSON has no NaN; a number beyond double is an overflow. Both stop at the value.
  const std::string nan = gltf_with(R"([{"pbrMetallicRoughness": {"roughnessFactor": NaN}}])");
  CHECK(scene_error([&] { scene::read_gltf(nan, "nan.gltf"); }) ==
        "nan.gltf:3:62: invalid JSON: syntax error while parsing value - invalid literal; last read: "
        "'\"roughnessFactor\": N'");
  const std::string big = gltf_with(R"([{"pbrMetallicRoughness": {"roughnessFactor": 1e999}}])");
  CHECK(scene_error([&] { scene::read_gltf(big, "big.gltf"); }) ==
        "big.gltf:3:66: invalid JSON: number overflow parsing '1e999'");
}

TEST_CASE("gltf_reader_test: a factor outside glTF's valid range is rejected at its key") {
  const std::string text = gltf_with("[\n    {\"pbrMetallicRoughness\": {\"roughnessFactor\": 1.5}}\n  ]");
  CHECK(scene_error([&] { scene::read_gltf(text, "r.gltf"); }) ==
        "r.gltf:4:31: materials[0].pbrMetallicRoughness.roughnessFactor: 1.5 is outside glTF's valid range [0, 1]");
  const std::string colour = gltf_with(R"([{}, {"pbrMetallicRoughness": {"baseColorFactor": [1, -0.5, 0, 1]}}])");
  CHECK(scene_error([&] { scene::read_gltf(colour, "c.gltf"); }) ==
        "c.gltf:3:70: materials[1].pbrMetallicRoughness.baseColorFactor[1]: -0.5 is outside glTF's valid range [0, 1]");
  const std::string ior = gltf_with(R"([{"extensions": {"KHR_materials_ior": {"ior": 0.5}}}])");
  CHECK(scene_error([&] { scene::read_gltf(ior, "i.gltf"); }) ==
        "i.gltf:3:55: materials[0].extensions.KHR_materials_ior.ior: 0.5 is outside glTF's valid range [1, inf] or 0");
  // ior 0 is glTF's "no ior": valid.
  CHECK(scene::read_gltf(gltf_with(R"([{"extensions": {"KHR_materials_ior": {"ior": 0}}}])"), "z.gltf")
            .materials[0][Parameter::Ior]
            .range() == R(0, 0));
}

TEST_CASE("gltf_reader_test: wrong types are named at their path") {
  CHECK(scene_error([] { scene::read_gltf(gltf_with(R"({"a": 1})"), "t.gltf"); }) ==
        "t.gltf:3:3: materials: expected an array");
  CHECK(scene_error([] {
          scene::read_gltf(gltf_with(R"([{"pbrMetallicRoughness": {"metallicFactor": "1"}}])"), "t.gltf");
        }) == "t.gltf:3:43: materials[0].pbrMetallicRoughness.metallicFactor: expected a number");
  CHECK(scene_error(
            [] { scene::read_gltf(gltf_with(R"([{"pbrMetallicRoughness": {"baseColorTexture": 0}}])"), "t.gltf"); }) ==
        "t.gltf:3:43: materials[0].pbrMetallicRoughness.baseColorTexture: expected a textureInfo object with an index");
  CHECK(scene_error([] { scene::read_gltf(R"({"asset": {"version": "1.0"}})", "v.gltf"); }) ==
        "v.gltf:1:12: asset.version: glTF version 1.0 (brdfgen reads 2.x)");
}

TEST_CASE("gltf_reader_test: an unsupported extension in extensionsRequired is an error, covered ones are not") {
  const std::string required = R"(  "extensionsRequired": ["KHR_texture_transform", "KHR_materials_transmission"],)"
                               "\n";
  CHECK(scene_error([&] { scene::read_gltf(gltf_with("[]", required), "q.gltf"); }) ==
        "q.gltf:3:51: extensionsRequired[1]: required extension KHR_materials_transmission is not supported (brdfgen "
        "reads KHR_materials_sheen, KHR_materials_anisotropy, KHR_materials_clearcoat, KHR_materials_ior, "
        "KHR_materials_specular)");
  const std::string fine = R"(  "extensionsRequired": ["KHR_materials_sheen", "KHR_texture_transform"],)"
                           "\n";
  CHECK(scene::read_gltf(gltf_with("[{}]", fine), "ok.gltf").materials.size() == 1);
}

TEST_CASE("gltf_reader_test: members that are not built (nodes, accessors) are still checked as JSON") {
  // The reader builds only asset, extensions*, materials and meshes; a syntax error elsewhere still stops it.
  const std::string text = gltf_with("[]", "  \"nodes\": [{\"mesh\": 0}, {\"mesh\": 1,,}],\n");
  CHECK(scene_error([&] { scene::read_gltf(text, "n.gltf"); }) ==
        "n.gltf:3:37: invalid JSON: syntax error while parsing object key - unexpected ','; expected string literal");
  CHECK(scene_error([] { scene::read_gltf("[1, 2]", "a.gltf"); }) ==
        "a.gltf:1:1: (top level): expected a glTF JSON object");
  CHECK(scene_error([] { scene::read_gltf("", "e.gltf"); }) ==
        "e.gltf:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a "
        "literal");
}
