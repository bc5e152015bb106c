// scene/scene_error.h — the scene layer's one error: a one-line message that names the file and, for JSON,
// the line and column ("scene.gltf:12:30: materials[0].roughnessFactor: 1.5 is outside [0, 1]").
#pragma once
#include <stdexcept>

namespace brdf::scene {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace brdf::scene
