// scene/scene.h — what brdfgen reads from a glTF 2.0 scene: its materials' parameters (the factor, and
// whether a texture scales it) with glTF's defaults for absent fields, and the extensions it does not cover.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "scene/material_parameter.h"

namespace brdf::scene {

struct ParameterValue {
  Range factor;           // the factor's channels (RGB of a colour): their least and greatest value
  bool textured = false;  // a texture scales it: the values lie in [0, factor]
  Range range() const { return textured ? Range{0, factor.hi} : factor; }
};

struct Material {
  int index = -1;  // into the file's materials array; -1 is glTF's default material
  std::string name;
  std::array<ParameterValue, kParameterCount> values;
  std::vector<std::string> extensions;   // the covered extensions it has, in kCoveredExtensions order
  std::vector<std::string> not_covered;  // its other extensions, sorted by name

  const ParameterValue& operator[](Parameter p) const { return values[static_cast<size_t>(p)]; }
  bool has(std::string_view extension) const;
};

struct Scene {
  std::string source;  // the file name, as given
  std::vector<Material> materials;
  // extensionsUsed that brdfgen does not cover (not material extensions it reads), in file order.
  std::vector<std::string> not_covered;
};

inline bool Material::has(std::string_view extension) const {
  for (const std::string& e : extensions)
    if (e == extension) return true;
  return false;
}

}  // namespace brdf::scene
