// scene/scene_needs.cpp — the lobe and role decisions of each material, driven by the lobe and role tables.
#include "scene/scene_needs.h"

#include <fmt/format.h>
#include <algorithm>

namespace brdf::scene {

namespace {

Range clamp_into(Range r, const std::optional<Range>& into) {
  if (!into) return r;
  return {std::clamp(r.lo, into->lo, into->hi), std::clamp(r.hi, into->lo, into->hi)};
}

template <class T>
void add_once(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

bool uses(const MaterialNeeds& m, Lobe l) { return std::find(m.lobes.begin(), m.lobes.end(), l) != m.lobes.end(); }

// Every parameter's range for |m|, clamped into the profile's.
Ranges material_ranges(const Material& m, const SceneProfile& profile) {
  Ranges r;
  for (const ParameterInfo& p : parameter_table())
    r[static_cast<size_t>(p.parameter)] =
        clamp_into(m[p.parameter].range(), profile.ranges[static_cast<size_t>(p.parameter)]);
  return r;
}

void choose_lobes(const Material& m, const Ranges& all, MaterialNeeds& out) {
  for (const LobeInfo& l : lobe_table()) {
    if (!l.extension.empty() && !m.has(l.extension)) continue;
    if (l.strength && all[static_cast<size_t>(*l.strength)]->hi == 0) {
      out.left_out.push_back(fmt::format("{}: off ({} is 0)", l.name, info(*l.strength).key));
      continue;
    }
    out.lobes.push_back(l.lobe);
    for (Parameter p : l.parameters) out.ranges[static_cast<size_t>(p)] = all[static_cast<size_t>(p)];
  }
}

void choose_roles(const Ranges& all, const SceneProfile& profile, MaterialNeeds& out) {
  for (const RoleInfo& r : role_table()) {
    if (!uses(out, r.lobe) || (r.replaced_by && uses(out, *r.replaced_by))) continue;
    if (r.off_at_one && all[static_cast<size_t>(*r.off_at_one)]->lo == 1) {
      out.left_out.push_back(fmt::format("{}: off ({} is 1 throughout)", r.name, info(*r.off_at_one).key));
      continue;
    }
    if (profile.term(r.role).empty()) {
      out.left_out.push_back(fmt::format("{}: profile {} has no term for it", r.name, profile.name));
      continue;
    }
    out.roles.push_back(r.role);
    add_once(out.terms, profile.term(r.role));
  }
}

void add_term_needs(const MaterialNeeds& m, const SceneProfile& profile, std::vector<TermNeeds>& terms) {
  for (Role role : m.roles) {
    const std::string& name = profile.term(role);
    auto t = std::find_if(terms.begin(), terms.end(), [&](const TermNeeds& x) { return x.name == name; });
    if (t == terms.end()) {
      terms.push_back({name, {}, {}, role_ranges(role, m.ranges), resolve_term(profile.api, name)});
      t = terms.end() - 1;
    } else {
      t->ranges = merge(t->ranges, role_ranges(role, m.ranges));
    }
    add_once(t->roles, role);
    add_once(t->materials, m.index);
  }
}

std::vector<LeftOutTerm> left_out_terms(const SceneProfile& profile, const std::vector<TermNeeds>& needed) {
  auto is_needed = [&](const std::string& name) {
    return std::any_of(needed.begin(), needed.end(), [&](const TermNeeds& t) { return t.name == name; });
  };
  std::vector<LeftOutTerm> out;
  std::vector<std::string> named;
  for (const RoleInfo& r : role_table()) {
    const std::string& name = profile.term(r.role);
    if (name.empty()) continue;
    add_once(named, name);
    if (is_needed(name)) continue;
    std::vector<std::string_view> roles;
    for (const RoleInfo& q : role_table())
      if (profile.term(q.role) == name) roles.push_back(q.name);
    const LeftOutTerm t{name, fmt::format("no material uses its role {}", fmt::join(roles, ", "))};
    if (std::none_of(out.begin(), out.end(), [&](const LeftOutTerm& x) { return x.name == name; })) out.push_back(t);
  }
  for (const std::string& name : term_names_in(profile.api))
    if (std::find(named.begin(), named.end(), name) == named.end())
      out.push_back({name, fmt::format("profile {} gives it no role", profile.name)});
  return out;
}

}  // namespace

SceneNeeds compute_needs(const Scene& scene, const SceneProfile& profile) {
  SceneNeeds needs;
  for (const Material& m : scene.materials) {
    MaterialNeeds mn;
    mn.index = m.index;
    mn.name = m.name;
    mn.not_covered = m.not_covered;
    const Ranges all = material_ranges(m, profile);
    choose_lobes(m, all, mn);
    choose_roles(all, profile, mn);
    add_term_needs(mn, profile, needs.terms);
    for (size_t p = 0; p < kParameterCount; ++p)
      if (mn.ranges[p]) needs.ranges[p] = needs.ranges[p] ? hull(*needs.ranges[p], *mn.ranges[p]) : *mn.ranges[p];
    needs.materials.push_back(std::move(mn));
  }
  needs.left_out = left_out_terms(profile, needs.terms);
  return needs;
}

}  // namespace brdf::scene
