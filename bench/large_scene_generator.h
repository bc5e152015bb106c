// bench/large_scene_generator.h — a large glTF 2.0 scene for the scene benchmark: |materials| materials
// cycling through core, sheen, anisotropy, clear coat, ior + specular and transmission, and as many nodes,
// meshes, accessors and buffer views as bring the JSON to at least |min_bytes| (buffers name a .bin that is
// not written: the reader never opens it).
#pragma once
#include <cstddef>
#include <string>

namespace brdf::bench {

std::string large_scene_gltf(size_t materials, size_t min_bytes);

}  // namespace brdf::bench
