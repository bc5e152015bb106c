// scene/scene_needs.h — what a scene needs under a profile: per material the lobes it uses, the roles and
// terms they need and the parameter ranges it implies (factor x texture range, clamped into the profile's
// ranges); the union over the scene; and every term left out, with why. A pure function of its inputs.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scene/role_ranges.h"
#include "scene/scene.h"
#include "scene/scene_profile.h"
#include "scene/term_resolution.h"

namespace brdf::scene {

struct MaterialNeeds {
  int index = -1;  // -1: glTF's default material
  std::string name;
  std::vector<Lobe> lobes;
  std::vector<Role> roles;
  std::vector<std::string> terms;        // distinct, in role order
  Ranges ranges;                         // the parameters of its lobes
  std::vector<std::string> left_out;     // "sheen: off (sheenColorFactor is 0)", one line per lobe or role
  std::vector<std::string> not_covered;  // its extensions brdfgen does not cover
};

struct TermNeeds {
  std::string name;
  std::vector<Role> roles;     // the roles it fills for some material
  std::vector<int> materials;  // the materials that need it
  TermRanges ranges;           // what its parameters take, over those materials and roles (role_ranges.h)
  TermResolution resolution;
};

struct LeftOutTerm {
  std::string name;
  std::string why;
};

struct SceneNeeds {
  std::vector<MaterialNeeds> materials;
  std::vector<TermNeeds> terms;  // in order of first use: materials in file order, roles in table order
  Ranges ranges;                 // the hull over the materials
  std::vector<LeftOutTerm> left_out;
};

SceneNeeds compute_needs(const Scene& scene, const SceneProfile& profile);

}  // namespace brdf::scene
