// tests/fuzz/scene_reader_fuzz.cpp — libFuzzer target for the scene reader: any bytes, read as a .gltf and as
// a .glb (by its magic, or by the name: the first byte's low bit picks "fuzz.glb"), must give a Scene or a
// SceneError; any other exception, crash, hang or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene/scene_error.h"
#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)brdf::scene::read_scene_bytes(bytes, size && (data[0] & 1) ? "fuzz.glb" : "fuzz.gltf");
  } catch (const brdf::scene::SceneError&) {
  }
  return 0;
}
