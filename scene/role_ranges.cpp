// scene/role_ranges.cpp — a role's parameter ranges from a material's (see role_ranges.h).
#include "scene/role_ranges.h"

#include <algorithm>

namespace brdf::scene {
namespace {

Range of(const Ranges& m, Parameter p) { return m[static_cast<size_t>(p)].value_or(Range{}); }

// ((ior − 1) / (ior + 1))², rising with ior from f0(1) = 0 toward 1.
double f0_of_ior(double ior) {
  const double q = (ior - 1) / (ior + 1);
  return q * q;
}

std::optional<Range> dielectric_f0(const Ranges& m) {
  const Range ior = of(m, Parameter::Ior), spec = of(m, Parameter::Specular), colour = of(m, Parameter::SpecularColor);
  if (ior.lo < 1) return std::nullopt;  // KHR_materials_ior's ior 0, or a profile's wider range
  return Range{std::min(f0_of_ior(ior.lo) * colour.lo, 1.0) * spec.lo,
               std::min(f0_of_ior(ior.hi) * colour.hi, 1.0) * spec.hi};
}

// lerp(a, b, t) = a + (b − a)·t over a, b in their ranges and t in [t.lo, t.hi] ⊂ [0, 1]: for a fixed t it
// rises with a and b, and it is linear in t, so its extremes are at the ends of t.
Range lerp(Range a, Range b, Range t) {
  auto at = [](double x, double y, double s) { return x + (y - x) * s; };
  return {std::min(at(a.lo, b.lo, t.lo), at(a.lo, b.lo, t.hi)), std::max(at(a.hi, b.hi, t.lo), at(a.hi, b.hi, t.hi))};
}

std::optional<Range> both(const std::optional<Range>& a, const std::optional<Range>& b) {
  if (!a || !b) return std::nullopt;
  return hull(*a, *b);
}

}  // namespace

TermRanges role_ranges(Role role, const Ranges& m) {
  TermRanges r;
  if (const std::optional<Parameter> p = info(role).roughness) r.roughness = m[static_cast<size_t>(*p)];
  const Range metallic = of(m, Parameter::Metallic), base = of(m, Parameter::BaseColor);
  switch (role) {
    case Role::Diffuse: r.diffuse_colour = Range{base.lo * (1 - metallic.hi), base.hi * (1 - metallic.lo)}; break;
    case Role::Fresnel:
      if (const std::optional<Range> d = dielectric_f0(m)) r.specular_colour = lerp(*d, base, metallic);
      r.f90 = lerp(of(m, Parameter::Specular), Range{1, 1}, metallic);
      break;
    case Role::ClearcoatFresnel:
      r.specular_colour = Range{f0_of_ior(1.5), f0_of_ior(1.5)};  // the clear coat's ior is 1.5
      r.f90 = Range{1, 1};
      break;
    default: break;
  }
  return r;
}

TermRanges merge(const TermRanges& a, const TermRanges& b) {
  return {both(a.roughness, b.roughness), both(a.diffuse_colour, b.diffuse_colour),
          both(a.specular_colour, b.specular_colour), both(a.f90, b.f90)};
}

std::optional<Range> range_for(const TermRanges& r, spec::Semantic s) {
  switch (s) {
    case spec::Semantic::Roughness:
    case spec::Semantic::Alpha:
    case spec::Semantic::Alpha2: return r.roughness;
    case spec::Semantic::DiffuseColor: return r.diffuse_colour;
    case spec::Semantic::SpecularColor: return r.specular_colour;
    case spec::Semantic::F90: return r.f90;
    default: return std::nullopt;
  }
}

}  // namespace brdf::scene
