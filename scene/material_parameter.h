// scene/material_parameter.h — the material parameters brdfgen reads from glTF 2.0: where each is written
// (core pbrMetallicRoughness or a KHR_materials_* extension), its key, its default when absent, its valid
// range, and the texture that scales it. The one table of these facts; the reader and the needs use it.
#pragma once
#include <array>
#include <limits>
#include <string_view>

#include "scene/range.h"

namespace brdf::scene {

enum class Parameter {
  BaseColor,
  Metallic,
  Roughness,
  SheenColor,
  SheenRoughness,
  AnisotropyStrength,
  Clearcoat,
  ClearcoatRoughness,
  Ior,
  Specular,
  SpecularColor,
};
inline constexpr size_t kParameterCount = 11;

struct ParameterInfo {
  Parameter parameter;
  std::string_view name;       // in the manifest and in profile ranges: "roughness"
  std::string_view extension;  // "" for the core pbrMetallicRoughness object, else the extension's name
  std::string_view key;        // "roughnessFactor"
  int channels;                // 1, or 3 / 4 for a colour (only RGB enters the range)
  double default_value;        // glTF's default for every channel
  Range valid;                 // glTF's valid range for every channel
  bool zero_valid;             // 0 is valid besides |valid| (KHR_materials_ior)
  std::string_view texture;    // the texture whose values in [0, 1] scale it, or ""
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

const std::array<ParameterInfo, kParameterCount>& parameter_table();
const ParameterInfo& info(Parameter p);

// The covered extensions, in the order of the table.
inline constexpr std::array<std::string_view, 5> kCoveredExtensions = {
    "KHR_materials_sheen", "KHR_materials_anisotropy", "KHR_materials_clearcoat", "KHR_materials_ior",
    "KHR_materials_specular"};

}  // namespace brdf::scene
