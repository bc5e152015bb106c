// scene/scene_profile.cpp — the profile schema check: every key known, every required key there, every
// value of its type; each error names the key, the file, line and column.
#include "scene/scene_profile.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/json_source.h"
#include "scene/scene_error.h"

namespace brdf::scene {

namespace {

using nlohmann::json;

template <class Table>
std::string names_of(const Table& table) {
  std::vector<std::string_view> names;
  for (const auto& row : table) names.push_back(row.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

class ProfileReader {
 public:
  ProfileReader(std::string_view text, const std::string& source) : src_(source, text) {}

  SceneProfile read() {
    const json doc = src_.parse();
    if (!doc.is_object()) src_.fail({}, "expected a profile object");
    static constexpr std::string_view keys[] = {"name", "description", "api", "precisions", "roles", "ranges"};
    for (const auto& [key, value] : doc.items())
      if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys))
        src_.fail(JsonPath() / key, fmt::format("unknown key '{}' (keys: {})", key, fmt::join(keys, ", ")));
    SceneProfile p;
    p.name = string(doc, "name", false);
    p.description = string(doc, "description", false);
    p.api = string(doc, "api", true);
    if (doc.contains("precisions")) p.precisions = precisions(doc["precisions"]);
    if (!doc.contains("roles")) src_.fail({}, "no \"roles\" object (which term fills each lobe role)");
    roles(doc["roles"], p);
    if (doc.contains("ranges")) ranges(doc["ranges"], p);
    return p;
  }

 private:
  std::string string(const json& doc, const char* key, bool required) {
    if (!doc.contains(key)) {
      if (required) src_.fail({}, fmt::format("no \"{}\" (a string)", key));
      return "";
    }
    if (!doc[key].is_string() || doc[key].get_ref<const std::string&>().empty())
      src_.fail(JsonPath() / key, "expected a non-empty string");
    return doc[key];
  }

  std::vector<std::string> precisions(const json& v) {
    const JsonPath path = JsonPath() / "precisions";
    if (!v.is_array() || v.empty()) src_.fail(path, "expected a non-empty array of \"fp32\" / \"fp16\"");
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string() || (v[i] != "fp32" && v[i] != "fp16"))
        src_.fail(path[i], fmt::format("unknown precision {} (expected \"fp32\" or \"fp16\")", v[i].dump()));
      out.push_back(v[i]);
    }
    return out;
  }

  void roles(const json& v, SceneProfile& p) {
    const JsonPath path = JsonPath() / "roles";
    if (!v.is_object()) src_.fail(path, "expected an object: role -> term name");
    for (const auto& [key, term] : v.items()) {
      const std::optional<Role> role = find_role(key);
      if (!role) src_.fail(path / key, fmt::format("unknown role '{}' (roles: {})", key, names_of(role_table())));
      if (!term.is_string() || term.get_ref<const std::string&>().empty())
        src_.fail(path / key, "expected a term name (a string)");
      p.terms[static_cast<size_t>(*role)] = term;
    }
    for (const RoleInfo& r : role_table())
      if (r.lobe == Lobe::Core && p.term(r.role).empty())
        src_.fail(path, fmt::format("no term for the role '{}' (every core role is required: diffuse, D, "
                                    "visibility, fresnel)",
                                    r.name));
  }

  void ranges(const json& v, SceneProfile& p) {
    const JsonPath path = JsonPath() / "ranges";
    if (!v.is_object()) src_.fail(path, "expected an object: parameter -> [lo, hi]");
    for (const auto& [key, range] : v.items()) {
      const std::optional<Parameter> param = find_parameter(key);
      if (!param)
        src_.fail(path / key, fmt::format("unknown parameter '{}' (parameters: {})", key, names_of(parameter_table())));
      const bool pair = range.is_array() && range.size() == 2 && range[0].is_number() && range[1].is_number();
      if (!pair) src_.fail(path / key, "expected [lo, hi], two numbers");
      const Range r{range[0].get<double>(), range[1].get<double>()};
      if (!(r.lo <= r.hi)) src_.fail(path / key, fmt::format("lo {} is above hi {}", r.lo, r.hi));
      p.ranges[static_cast<size_t>(*param)] = r;
    }
  }

  JsonSource src_;
};

}  // namespace

SceneProfile parse_scene_profile(std::string_view text, const std::string& source) {
  return ProfileReader(text, source).read();
}

SceneProfile load_scene_profile(const std::string& name_or_path) {
  if (const std::optional<std::string_view> text = builtin_profile_text(name_or_path))
    return parse_scene_profile(*text, fmt::format("built-in profile {}", name_or_path));
  std::ifstream f(name_or_path, std::ios::binary);
  if (!f)
    throw SceneError(fmt::format("unknown scene profile '{}' (built-in: {}; or a profile file)", name_or_path,
                                 fmt::join(builtin_profile_names(), ", ")));
  std::stringstream s;
  s << f.rdbuf();
  SceneProfile p = parse_scene_profile(s.str(), name_or_path);
  if (p.name.empty()) p.name = std::filesystem::path(name_or_path).stem().string();
  return p;
}

}  // namespace brdf::scene
