// scene/scene_file.cpp — file reading and the choice between .glb and .gltf.
#include "scene/scene_file.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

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
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  std::stringstream s;
  s << f.rdbuf();
  return read_scene_bytes(s.str(), path);
}

}  // namespace brdf::scene
