// bench/large_scene_generator.cpp — deterministic: the same arguments give the same bytes.
#include "bench/large_scene_generator.h"

#include <nlohmann/json.hpp>

namespace brdf::bench {

namespace {

using nlohmann::ordered_json;

double frac(size_t i, size_t n) { return static_cast<double>(i % n) / static_cast<double>(n - 1); }

ordered_json material(size_t i) {
  ordered_json m = {{"name", "material_" + std::to_string(i)}};
  m["pbrMetallicRoughness"] = {{"baseColorFactor", {frac(i, 7), frac(i + 1, 7), frac(i + 2, 7), 1.0}},
                               {"metallicFactor", frac(i, 3)},
                               {"roughnessFactor", frac(i, 11)}};
  if (i % 2) m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", i % 16}};
  m["normalTexture"] = {{"index", i % 16}, {"scale", 1.0}};
  ordered_json& e = m["extensions"] = ordered_json::object();
  switch (i % 6) {
    case 1:
      e["KHR_materials_sheen"] = {{"sheenColorFactor", {1.0, frac(i, 5), 0.0}}, {"sheenRoughnessFactor", frac(i, 9)}};
      break;
    case 2: e["KHR_materials_anisotropy"] = {{"anisotropyStrength", frac(i, 4)}, {"anisotropyRotation", 0.5}}; break;
    case 3: e["KHR_materials_clearcoat"] = {{"clearcoatFactor", 1.0}, {"clearcoatRoughnessFactor", frac(i, 13)}}; break;
    case 4:
      e["KHR_materials_ior"] = {{"ior", 1.0 + frac(i, 10)}};
      e["KHR_materials_specular"] = {{"specularFactor", frac(i, 8)}, {"specularColorFactor", {1.0, 1.0, 1.0}}};
      break;
    case 5: e["KHR_materials_transmission"] = {{"transmissionFactor", 1.0}}; break;
    default: break;
  }
  return m;
}

ordered_json node(size_t i, size_t meshes) {
  const double t = static_cast<double>(i);
  return {{"name", "node_" + std::to_string(i)},
          {"mesh", i % meshes},
          {"translation", {t * 0.25, -t * 0.5, t * 0.125}},
          {"rotation", {0.0, 0.7071067811865476, 0.0, 0.7071067811865476}},
          {"scale", {1.0, 1.0, 1.0}}};
}

}  // namespace

std::string large_scene_gltf(size_t materials, size_t min_bytes) {
  ordered_json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "brdfgen bench/large_scene_generator"}};
  doc["extensionsUsed"] = {"KHR_materials_sheen", "KHR_materials_anisotropy", "KHR_materials_clearcoat",
                           "KHR_materials_ior",   "KHR_materials_specular",   "KHR_materials_transmission"};
  doc["buffers"] = {{{"uri", "large_scene.bin"}, {"byteLength", 1 << 30}}};
  ordered_json views = ordered_json::array(), accessors = ordered_json::array(), meshes = ordered_json::array();
  for (size_t i = 0; i < materials; ++i) {
    ordered_json attributes = ordered_json::object();
    for (const char* a : {"POSITION", "NORMAL", "TEXCOORD_0"}) {
      attributes[a] = accessors.size();
      views.push_back({{"buffer", 0}, {"byteOffset", views.size() * 4096}, {"byteLength", 4096}});
      accessors.push_back({{"bufferView", views.size() - 1},
                           {"componentType", 5126},
                           {"count", 341},
                           {"type", a[0] == 'T' ? "VEC2" : "VEC3"},
                           {"min", {-1.0, -1.0, -1.0}},
                           {"max", {1.0, 1.0, 1.0}}});
    }
    meshes.push_back(
        {{"name", "mesh_" + std::to_string(i)}, {"primitives", {{{"attributes", attributes}, {"material", i}}}}});
  }
  doc["bufferViews"] = views;
  doc["accessors"] = accessors;
  doc["meshes"] = meshes;
  ordered_json mats = ordered_json::array();
  for (size_t i = 0; i < materials; ++i) mats.push_back(material(i));
  doc["materials"] = mats;
  // Nodes until the file is big enough: measure once, then add the nodes that are missing.
  ordered_json nodes = ordered_json::array();
  doc["nodes"] = nodes;
  const size_t base = doc.dump(1).size(), per_node = node(123456, materials).dump(1).size() + 8;
  for (size_t i = 0; base + i * per_node < min_bytes + per_node * 16; ++i) doc["nodes"].push_back(node(i, materials));
  doc["scenes"] = {{{"nodes", {0}}}};
  doc["scene"] = 0;
  return doc.dump(1);
}

}  // namespace brdf::bench
