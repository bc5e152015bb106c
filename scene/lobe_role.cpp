// scene/lobe_role.cpp — the lobe and role tables (TERMS.md: "Which terms a glTF material needs").
#include "scene/lobe_role.h"

namespace brdf::scene {

const std::array<LobeInfo, kLobeCount>& lobe_table() {
  using P = Parameter;
  static const std::array<LobeInfo, kLobeCount> table = {{
      {Lobe::Core,
       "core",
       "",
       std::nullopt,
       {P::BaseColor, P::Metallic, P::Roughness, P::Ior, P::Specular, P::SpecularColor}},
      {Lobe::Sheen, "sheen", "KHR_materials_sheen", P::SheenColor, {P::SheenColor, P::SheenRoughness}},
      {Lobe::Anisotropy, "anisotropy", "KHR_materials_anisotropy", P::AnisotropyStrength, {P::AnisotropyStrength}},
      {Lobe::Clearcoat, "clearcoat", "KHR_materials_clearcoat", P::Clearcoat, {P::Clearcoat, P::ClearcoatRoughness}},
  }};
  return table;
}

const std::array<RoleInfo, kRoleCount>& role_table() {
  using P = Parameter;
  static const std::array<RoleInfo, kRoleCount> table = {{
      {Role::Diffuse, "diffuse", Lobe::Core, P::Roughness, std::nullopt, P::Metallic},
      {Role::D, "D", Lobe::Core, P::Roughness, Lobe::Anisotropy, std::nullopt},
      {Role::Visibility, "visibility", Lobe::Core, P::Roughness, Lobe::Anisotropy, std::nullopt},
      {Role::Fresnel, "fresnel", Lobe::Core, std::nullopt, std::nullopt, std::nullopt},
      {Role::SheenD, "sheen.D", Lobe::Sheen, P::SheenRoughness, std::nullopt, std::nullopt},
      {Role::SheenVisibility, "sheen.visibility", Lobe::Sheen, P::SheenRoughness, std::nullopt, std::nullopt},
      {Role::AnisotropyD, "anisotropy.D", Lobe::Anisotropy, P::Roughness, std::nullopt, std::nullopt},
      {Role::AnisotropyVisibility, "anisotropy.visibility", Lobe::Anisotropy, P::Roughness, std::nullopt, std::nullopt},
      {Role::ClearcoatD, "clearcoat.D", Lobe::Clearcoat, P::ClearcoatRoughness, std::nullopt, std::nullopt},
      {Role::ClearcoatVisibility, "clearcoat.visibility", Lobe::Clearcoat, P::ClearcoatRoughness, std::nullopt,
       std::nullopt},
      {Role::ClearcoatFresnel, "clearcoat.fresnel", Lobe::Clearcoat, std::nullopt, std::nullopt, std::nullopt},
  }};
  return table;
}

const LobeInfo& info(Lobe l) { return lobe_table()[static_cast<size_t>(l)]; }
const RoleInfo& info(Role r) { return role_table()[static_cast<size_t>(r)]; }

std::optional<Role> find_role(std::string_view name) {
  for (const RoleInfo& r : role_table())
    if (r.name == name) return r.role;
  return std::nullopt;
}

std::optional<Parameter> find_parameter(std::string_view name) {
  for (const ParameterInfo& p : parameter_table())
    if (p.name == name) return p.parameter;
  return std::nullopt;
}

}  // namespace brdf::scene
