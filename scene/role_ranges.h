// scene/role_ranges.h — the ranges a material gives the parameters of the term that fills a role, by what
// they mean (spec::Semantic): roughness, and the colours glTF derives from baseColor, metallic, ior and
// specular (glTF 2.0 Appendix B; KHR_materials_ior, _specular, _clearcoat):
//   diffuse colour  = baseColor · (1 − metallic)
//   F0              = lerp(dielectric F0, baseColor, metallic), dielectric F0 = min(f0(ior) · specularColor, 1)
//                     · specular with f0(ior) = ((ior − 1) / (ior + 1))²
//   F90             = lerp(specular, 1, metallic)
//   clear coat      F0 = f0(1.5) = 0.04, F90 = 1
// Every bound is exact for the interval of its inputs (each formula is monotone in each input, or linear
// in metallic with the extremes at its ends). An ior below 1 leaves F0 without a range.
#pragma once
#include <optional>

#include "scene/lobe_role.h"
#include "scene/range.h"
#include "spec/term.h"

namespace brdf::scene {

using Ranges = std::array<std::optional<Range>, kParameterCount>;  // by Parameter; none where not read

struct TermRanges {
  std::optional<Range> roughness;        // perceptual roughness (Alpha is its square, Alpha2 its fourth power)
  std::optional<Range> diffuse_colour;   // every channel of DiffuseColor
  std::optional<Range> specular_colour;  // every channel of F0 (SpecularColor)
  std::optional<Range> f90;              // every channel of F90
  bool operator==(const TermRanges&) const = default;
};

// What |material|'s ranges (by Parameter, as MaterialNeeds holds them) give the term of |role|; none for
// what the role does not determine.
TermRanges role_ranges(Role role, const Ranges& material);

// The ranges of a term that fills both: the hull where both have one, else none (a role that leaves a
// parameter open leaves it open for the term).
TermRanges merge(const TermRanges& a, const TermRanges& b);

// The range of |r| for the parameter semantic |s|: roughness for Roughness (Alpha and Alpha2 follow from it
// in term_domains.h), a colour's for its colour; none for the others.
std::optional<Range> range_for(const TermRanges& r, spec::Semantic s);

}  // namespace brdf::scene
