// scene/gltf_reader.h — a glTF 2.0 document's materials: core metallic-roughness and the covered
// KHR_materials_* extensions, with glTF's defaults for absent fields. Buffers, images and meshes' data are
// never loaded (a missing .bin does not matter).
#pragma once
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace brdf::scene {

// Reads the glTF JSON |text| of the file |source| (for messages). Throws SceneError, with the line and
// column, for malformed JSON, a value of the wrong type, a factor outside glTF's valid range (rejected, not
// clamped), an asset that is not glTF 2.x, and an extension in extensionsRequired that brdfgen does not
// support. Without a materials array, or where a mesh primitive names no material, the scene has glTF's
// default material (index -1).
Scene read_gltf(std::string_view text, const std::string& source);

// Extensions that change no material's shading (geometry compression, texture formats and transforms):
// allowed in extensionsRequired and not reported as not covered.
bool is_shading_neutral(std::string_view extension);

}  // namespace brdf::scene
