// scene/manifest.cpp — the manifest.json layout (README "Scene profiles and manifest.json").
#include "scene/manifest.h"

namespace brdf::scene {

namespace {

using nlohmann::ordered_json;

ordered_json range_json(const Range& r) { return ordered_json::array({r.lo, r.hi}); }

ordered_json ranges_json(const Ranges& ranges) {
  ordered_json out = ordered_json::object();
  for (const ParameterInfo& p : parameter_table())
    if (const auto& r = ranges[static_cast<size_t>(p.parameter)]) out[std::string(p.name)] = range_json(*r);
  return out;
}

ordered_json material_json(const MaterialNeeds& m, const SceneProfile& profile) {
  ordered_json lobes = ordered_json::array(), roles = ordered_json::object();
  for (Lobe l : m.lobes) lobes.push_back(info(l).name);
  for (Role r : m.roles) roles[std::string(info(r).name)] = profile.term(r);
  ordered_json j;
  j["index"] = m.index;
  j["name"] = m.name;
  j["lobes"] = lobes;
  j["roles"] = roles;
  j["terms"] = m.terms;
  j["ranges"] = ranges_json(m.ranges);
  j["left_out"] = m.left_out;
  j["not_covered"] = m.not_covered;
  if (!m.not_covered.empty())
    j["emitted_for_not_covered"] = "only the covered lobes above; the not-covered extensions' shading is not emitted";
  return j;
}

ordered_json term_json(const TermNeeds& t) {
  ordered_json roles = ordered_json::array(), signatures = ordered_json::array();
  for (Role r : t.roles) roles.push_back(info(r).name);
  for (const spec::Term* term : t.resolution.terms) signatures.push_back(term->info.signature());
  ordered_json j;
  j["name"] = t.name;
  j["roles"] = roles;
  j["materials"] = t.materials;
  auto range = [](const std::optional<Range>& r) { return r ? range_json(*r) : ordered_json(); };
  j["roughness"] = range(t.ranges.roughness);
  j["diffuse_colour"] = range(t.ranges.diffuse_colour);
  j["specular_colour"] = range(t.ranges.specular_colour);
  j["f90"] = range(t.ranges.f90);
  j["api"] = t.resolution.profile.empty() ? ordered_json() : ordered_json(t.resolution.profile);
  j["signatures"] = signatures;
  if (!t.resolution.found()) j["missing"] = "not in this build's spec";
  return j;
}

}  // namespace

ordered_json manifest_json(const Scene& scene, const SceneProfile& profile, const SceneNeeds& needs) {
  ordered_json j;
  j["scene"] = scene.source;
  j["profile"] = {{"name", profile.name}, {"api", profile.api}, {"precisions", profile.precisions}};
  j["not_covered"] = scene.not_covered;
  ordered_json materials = ordered_json::array(), terms = ordered_json::array(), left = ordered_json::array();
  for (const MaterialNeeds& m : needs.materials) materials.push_back(material_json(m, profile));
  for (const TermNeeds& t : needs.terms) terms.push_back(term_json(t));
  for (const LeftOutTerm& t : needs.left_out) left.push_back({{"term", t.name}, {"why", t.why}});
  j["materials"] = materials;
  j["terms"] = terms;
  j["ranges"] = ranges_json(needs.ranges);
  j["left_out"] = left;
  return j;
}

}  // namespace brdf::scene
