// scene/lobe_role.h — the lobes of a glTF material (core metallic-roughness, sheen, anisotropy, clear coat)
// and the roles a term fills in them (diffuse, D, visibility, Fresnel, ...): when each is used, and which
// parameter is its roughness. The one table of these facts; profiles and the needs use it.
#pragma once
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "scene/material_parameter.h"

namespace brdf::scene {

enum class Lobe { Core, Sheen, Anisotropy, Clearcoat };
inline constexpr size_t kLobeCount = 4;

struct LobeInfo {
  Lobe lobe;
  std::string_view name;       // "sheen"
  std::string_view extension;  // the extension that adds it; "" for core (every material has it)
  // The lobe is off where this parameter is 0 throughout (sheenColorFactor 0: no sheen); none for core.
  std::optional<Parameter> strength;
  std::vector<Parameter> parameters;  // whose ranges it reads
};

enum class Role {
  Diffuse,
  D,
  Visibility,
  Fresnel,
  SheenD,
  SheenVisibility,
  AnisotropyD,
  AnisotropyVisibility,
  ClearcoatD,
  ClearcoatVisibility,
  ClearcoatFresnel,
};
inline constexpr size_t kRoleCount = 11;

struct RoleInfo {
  Role role;
  std::string_view name;  // as a scene profile names it: "sheen.D"
  Lobe lobe;
  std::optional<Parameter> roughness;  // the roughness its term reads, if any
  // Not used where this lobe is used instead (anisotropy replaces the core D and visibility).
  std::optional<Lobe> replaced_by;
  // Not used where this parameter is 1 throughout (a fully metallic material has no diffuse lobe).
  std::optional<Parameter> off_at_one;
};

const std::array<LobeInfo, kLobeCount>& lobe_table();
const std::array<RoleInfo, kRoleCount>& role_table();
const LobeInfo& info(Lobe l);
const RoleInfo& info(Role r);
std::optional<Role> find_role(std::string_view name);
std::optional<Parameter> find_parameter(std::string_view name);

}  // namespace brdf::scene
