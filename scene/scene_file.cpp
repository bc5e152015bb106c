// scene/scene_file.cpp — file reading and the choice between .glb and .gltf.
#include "scene/scene_file.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "scene/glb_container.h"
#include "scene/gltf_reader.h"
#include "scene/scene_error.h"

namespace brdf::scene {

Scene read_scene_bytes(std::string_view bytes, const std::string& source) {
  const bool glb =
      bytes.substr(0, 4) == "glTF" || (source.size() >= 4 && source.compare(source.size() - 4, 4, ".glb") == 0);
  if (!glb) return read_gltf(bytes, source);
  return read_gltf(glb_json_chunk(bytes, source), source + " (JSON chunk)");
}

Scene read_scene_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw SceneError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  std::string bytes(static_cast<size_t>(f.tellg()), '\0');
  f.seekg(0);
  if (!f.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw SceneError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  return read_scene_bytes(bytes, path);
}

}  // namespace brdf::scene
