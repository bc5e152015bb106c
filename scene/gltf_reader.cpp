// scene/gltf_reader.cpp — walks the glTF JSON (nlohmann) over the parameter table; every bad value is one
// line naming its path, file, line and column.
#include "scene/gltf_reader.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "scene/json_source.h"

namespace brdf::scene {

bool is_shading_neutral(std::string_view extension) {
  static constexpr std::string_view neutral[] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization",
                                                 "EXT_meshopt_compression",    "KHR_texture_basisu",
                                                 "EXT_texture_webp",           "KHR_texture_transform"};
  return std::find(std::begin(neutral), std::end(neutral), extension) != std::end(neutral);
}

namespace {

using nlohmann::json;

bool is_covered(std::string_view extension) {
  return std::find(kCoveredExtensions.begin(), kCoveredExtensions.end(), extension) != kCoveredExtensions.end();
}

std::string bounds(const ParameterInfo& p) {
  std::string hi = p.valid.hi == kUnbounded ? "inf" : fmt::format("{}", p.valid.hi);
  return fmt::format("[{}, {}]{}", p.valid.lo, hi, p.zero_valid ? " or 0" : "");
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : src_(source, text) {}

  Scene read() {
    const json doc = src_.parse_members({"asset", "extensionsUsed", "extensionsRequired", "materials", "meshes"});
    if (!doc.is_object()) src_.fail({}, "expected a glTF JSON object");
    check_asset(doc);
    Scene scene;
    scene.source = src_.name();
    check_extensions(doc, scene);
    bool needs_default = true;
    if (doc.contains("materials")) {
      const json& materials = array(doc, JsonPath() / "materials");
      for (size_t i = 0; i < materials.size(); ++i)
        scene.materials.push_back(material(materials[i], (JsonPath() / "materials")[i], i));
      needs_default = materials.empty() || some_primitive_without_material(doc);
    }
    if (needs_default) scene.materials.push_back(default_material());
    return scene;
  }

 private:
  const json& array(const json& parent, const JsonPath& path) {
    const json& v = parent.at(std::get<std::string>(path.parts().back()));
    if (!v.is_array()) src_.fail(path, "expected an array");
    return v;
  }

  void check_asset(const json& doc) {
    const JsonPath path = JsonPath() / "asset";
    if (!doc.contains("asset"))
      src_.fail({}, "no asset object (a glTF 2.0 file has \"asset\": {\"version\": \"2.0\"})");
    const json& asset = doc["asset"];
    if (!asset.is_object() || !asset.contains("version") || !asset["version"].is_string())
      src_.fail(path, "expected an object with a version string (\"version\": \"2.0\")");
    const std::string v = asset["version"];
    if (v.rfind("2.", 0) != 0) src_.fail(path / "version", fmt::format("glTF version {} (brdfgen reads 2.x)", v));
  }

  void check_extensions(const json& doc, Scene& scene) {
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
      if (!doc.contains(key)) continue;
      const JsonPath path = JsonPath() / key;
      const json& list = array(doc, path);
      for (size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string()) src_.fail(path[i], "expected an extension name");
        const std::string name = list[i];
        const bool known = is_covered(name) || is_shading_neutral(name);
        if (std::string_view(key) == "extensionsRequired" && !known)
          src_.fail(path[i], fmt::format("required extension {} is not supported (brdfgen reads {})", name,
                                         fmt::join(kCoveredExtensions, ", ")));
        if (std::string_view(key) == "extensionsUsed" && !known) scene.not_covered.push_back(name);
      }
    }
  }

  bool some_primitive_without_material(const json& doc) {
    if (!doc.contains("meshes") || !doc["meshes"].is_array()) return false;
    for (const json& mesh : doc["meshes"]) {
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (const json& p : mesh["primitives"])
        if (p.is_object() && !p.contains("material")) return true;
    }
    return false;
  }

  Material default_material() {
    Material m;
    m.name = "(glTF default material)";
    for (const ParameterInfo& p : parameter_table())
      m.values[static_cast<size_t>(p.parameter)] = {{p.default_value, p.default_value}};
    return m;
  }

  Material material(const json& m, const JsonPath& path, size_t index) {
    if (!m.is_object()) src_.fail(path, "expected a material object");
    Material out = default_material();
    out.index = static_cast<int>(index);
    out.name = "";
    if (m.contains("name")) {
      if (!m["name"].is_string()) src_.fail(path / "name", "expected a string");
      out.name = m["name"];
    }
    const json none = json::object();
    const json* pbr = &none;
    if (m.contains("pbrMetallicRoughness")) {
      pbr = &m["pbrMetallicRoughness"];
      if (!pbr->is_object()) src_.fail(path / "pbrMetallicRoughness", "expected an object");
    }
    const json* extensions = &none;
    if (m.contains("extensions")) {
      extensions = &m["extensions"];
      if (!extensions->is_object()) src_.fail(path / "extensions", "expected an object");
    }
    for (const auto& [name, value] : extensions->items()) {
      if (!is_covered(name)) {
        out.not_covered.push_back(name);
        continue;
      }
      if (!value.is_object()) src_.fail(path / "extensions" / name, "expected an object");
    }
    for (std::string_view e : kCoveredExtensions)
      if (extensions->contains(e)) out.extensions.emplace_back(e);
    for (const ParameterInfo& p : parameter_table()) {
      const bool core = p.extension.empty();
      if (!core && !extensions->contains(p.extension)) continue;
      const json& container = core ? *pbr : (*extensions)[std::string(p.extension)];
      const JsonPath at = core ? path / "pbrMetallicRoughness" : path / "extensions" / std::string(p.extension);
      out.values[static_cast<size_t>(p.parameter)] = value(container, at, p);
    }
    return out;
  }

  ParameterValue value(const json& container, const JsonPath& path, const ParameterInfo& p) {
    ParameterValue v{{p.default_value, p.default_value}};
    const std::string key(p.key);
    if (container.contains(key)) {
      const json& f = container[key];
      if (p.channels == 1) {
        const double x = number(f, path / key, p);
        v.factor = {x, x};
      } else {
        if (!f.is_array() || f.size() != static_cast<size_t>(p.channels))
          src_.fail(path / key, fmt::format("expected an array of {} numbers", p.channels));
        v.factor = {kUnbounded, -kUnbounded};
        for (size_t c = 0; c < f.size(); ++c) {
          const double x = number(f[c], (path / key)[c], p);
          if (c < 3) v.factor = hull(v.factor, {x, x});
        }
      }
    }
    if (!p.texture.empty() && container.contains(std::string(p.texture))) {
      const JsonPath tpath = path / std::string(p.texture);
      const json& t = container[std::string(p.texture)];
      if (!t.is_object() || !t.contains("index") || !t["index"].is_number_unsigned())
        src_.fail(tpath, "expected a textureInfo object with an index");
      v.textured = true;
    }
    return v;
  }

  double number(const json& v, const JsonPath& path, const ParameterInfo& p) {
    if (!v.is_number()) src_.fail(path, "expected a number");
    const double x = v.get<double>();
    const bool valid = std::isfinite(x) && ((x >= p.valid.lo && x <= p.valid.hi) || (p.zero_valid && x == 0));
    if (!valid) src_.fail(path, fmt::format("{} is outside glTF's valid range {}", x, bounds(p)));
    return x;
  }

  JsonSource src_;
};

}  // namespace

Scene read_gltf(std::string_view text, const std::string& source) { return Reader(text, source).read(); }

}  // namespace brdf::scene
