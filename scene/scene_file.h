// scene/scene_file.h — reads a scene file from disk: a .glb (by its magic, or its name) or a .gltf.
#pragma once
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace brdf::scene {

// Throws SceneError for a file that cannot be read and for every error of read_gltf / glb_json_chunk.
Scene read_scene_file(const std::string& path);

// The same for bytes already in memory (|source| names them in messages).
Scene read_scene_bytes(std::string_view bytes, const std::string& source);

}  // namespace brdf::scene
