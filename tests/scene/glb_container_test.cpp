// tests/scene/glb_container_test.cpp — .glb files built here from a sample .gltf: the good one reads as
// the .gltf does; a bad magic, a truncated chunk and a wrong length are each one clear line.
#include "scene/glb_container.h"

#include <cstdint>
#include <fstream>

#include "tests/scene/scene_test_support.h"

using namespace brdf;
using test::scene_error;

namespace {

std::string clear_coat_json() { return test::read_file(test::scene_path("ClearCoatTest.gltf")); }

void put_u32(std::string& bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

}  // namespace

TEST_CASE("glb_container_test: a .gltf packed as a .glb (with a BIN chunk) reads as the .gltf does") {
  const std::string json = clear_coat_json();
  const std::string glb = scene::pack_glb(json, std::string(10, '\x7f'));
  // Header 12 + JSON chunk header 8 + JSON padded to 4 + BIN chunk header 8 + 12 (10 padded).
  CHECK(glb.size() == 12 + 8 + (json.size() + 3) / 4 * 4 + 8 + 12);
  CHECK(glb.substr(0, 4) == "glTF");
  test::TempDir dir;
  const std::string path = (dir.path / "ClearCoatTest.glb").string();
  std::ofstream(path, std::ios::binary) << glb;
  const scene::Scene from_glb = scene::read_scene_file(path);
  const scene::Scene from_gltf = test::sample_scene("ClearCoatTest.gltf");
  REQUIRE(from_glb.materials.size() == 19);
  for (size_t i = 0; i < 19; ++i) {
    CHECK(from_glb.materials[i].name == from_gltf.materials[i].name);
    CHECK(from_glb.materials[i].values[static_cast<size_t>(scene::Parameter::ClearcoatRoughness)].range() ==
          from_gltf.materials[i].values[static_cast<size_t>(scene::Parameter::ClearcoatRoughness)].range());
  }
  CHECK(scene::glb_json_chunk(glb, "x.glb").substr(0, json.size()) == json);
}

TEST_CASE("glb_container_test: a bad magic is rejected") {
  std::string glb = scene::pack_glb(clear_coat_json());
  glb[0] = 'G';
  CHECK(scene_error([&] { scene::read_scene_bytes(glb, "bad.glb"); }) ==
        "bad.glb: bad .glb magic 0x46546c47 (expected 0x46546c67, \"glTF\")");
}

TEST_CASE("glb_container_test: a chunk longer than what follows it is a truncated chunk") {
  std::string glb = scene::pack_glb(R"({"asset": {"version": "2.0"}})");  // 29 bytes of JSON, padded to 32
  REQUIRE(glb.size() == 52);
  put_u32(glb, 12, 36);  // the JSON chunk says 36 bytes; 32 follow its header
  CHECK(scene_error([&] { scene::glb_json_chunk(glb, "t.glb"); }) ==
        "t.glb: truncated chunk 0 at byte 12: its length is 36 bytes, 32 follow its header");
  // A second chunk's header cut short.
  std::string two = scene::pack_glb(R"({"asset": {"version": "2.0"}})") + std::string(4, '\0');
  put_u32(two, 8, static_cast<uint32_t>(two.size()));
  CHECK(scene_error([&] { scene::glb_json_chunk(two, "t2.glb"); }) ==
        "t2.glb: truncated chunk 1 at byte 52: 4 bytes left, a chunk header is 8");
}

TEST_CASE("glb_container_test: a header length that is not the file's is a wrong length") {
  std::string glb = scene::pack_glb(R"({"asset": {"version": "2.0"}})");
  const std::string cut = glb.substr(0, 40);  // a file cut short
  CHECK(scene_error([&] { scene::glb_json_chunk(cut, "cut.glb"); }) ==
        "cut.glb: wrong .glb length: the header says 52 bytes, the file has 40");
  put_u32(glb, 8, 1000);
  CHECK(scene_error([&] { scene::glb_json_chunk(glb, "len.glb"); }) ==
        "len.glb: wrong .glb length: the header says 1000 bytes, the file has 52");
  CHECK(scene_error([&] { scene::glb_json_chunk("glTF", "short.glb"); }) ==
        "short.glb: truncated .glb header: 4 bytes (the header is 12 bytes)");
}

TEST_CASE("glb_container_test: the first chunk must be JSON, and the version 2") {
  std::string glb = scene::pack_glb(R"({"asset": {"version": "2.0"}})");
  put_u32(glb, 16, 0x004E4942);  // BIN first
  CHECK(scene_error([&] { scene::glb_json_chunk(glb, "b.glb"); }) ==
        "b.glb: the first chunk has type 0x004e4942, not JSON (0x4e4f534a)");
  put_u32(glb, 4, 1);
  CHECK(scene_error([&] { scene::glb_json_chunk(glb, "v.glb"); }) ==
        "v.glb: .glb container version 1 (brdfgen reads version 2)");
}

TEST_CASE("glb_container_test: errors in the JSON chunk name the chunk, with the line and column inside it") {
  const std::string glb = scene::pack_glb("{\"asset\": {\"version\": \"2.0\"},\n \"materials\": 5}");
  CHECK(scene_error([&] { scene::read_scene_bytes(glb, "m.glb"); }) ==
        "m.glb (JSON chunk):2:2: materials: expected an array");
}
