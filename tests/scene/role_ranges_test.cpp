// tests/scene/role_ranges_test.cpp — scene/role_ranges.h: the colour ranges a material gives each role,
// worked by hand from glTF 2.0 Appendix B and KHR_materials_ior / _specular / _clearcoat.
#include "scene/role_ranges.h"

#include <doctest/doctest.h>

#include "tests/scene/scene_test_support.h"

using namespace brdf;
using scene::Parameter;
using scene::Role;
using test::R;

namespace {

// A core material: glTF's defaults (ior 1.5, specular 1, specularColor 1) unless given.
scene::Ranges material(scene::Range base, scene::Range metallic, scene::Range ior = {1.5, 1.5},
                       scene::Range specular = {1, 1}, scene::Range specular_colour = {1, 1}) {
  scene::Ranges m;
  m[static_cast<size_t>(Parameter::BaseColor)] = base;
  m[static_cast<size_t>(Parameter::Metallic)] = metallic;
  m[static_cast<size_t>(Parameter::Roughness)] = R(0.25, 0.5);
  m[static_cast<size_t>(Parameter::Ior)] = ior;
  m[static_cast<size_t>(Parameter::Specular)] = specular;
  m[static_cast<size_t>(Parameter::SpecularColor)] = specular_colour;
  return m;
}

void check_range(const std::optional<scene::Range>& r, double lo, double hi) {
  REQUIRE(r.has_value());
  CHECK(r->lo == doctest::Approx(lo).epsilon(1e-15));
  CHECK(r->hi == doctest::Approx(hi).epsilon(1e-15));
}

}  // namespace

TEST_CASE("role_ranges_test: diffuse colour is baseColor times 1 - metallic, bounded at both ends") {
  const scene::TermRanges d = scene::role_ranges(Role::Diffuse, material(R(0.2, 0.8), R(0.25, 0.5)));
  check_range(d.diffuse_colour, 0.2 * 0.5, 0.8 * 0.75);
  CHECK(d.roughness == R(0.25, 0.5));
  CHECK_FALSE(d.specular_colour);
  CHECK_FALSE(d.f90);
}

TEST_CASE("role_ranges_test: F0 lies between the dielectric's (0.04 at ior 1.5) and baseColor, by metallic") {
  // A dielectric: F0 = ((1.5 - 1) / (1.5 + 1))^2 = 0.04 whatever baseColor is; F90 = specular = 1.
  const scene::TermRanges dielectric = scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0, 0)));
  check_range(dielectric.specular_colour, 0.04, 0.04);
  check_range(dielectric.f90, 1, 1);
  CHECK_FALSE(dielectric.diffuse_colour);
  CHECK_FALSE(dielectric.roughness);  // the Fresnel role reads no roughness
  // A metal: F0 = baseColor.
  check_range(scene::role_ranges(Role::Fresnel, material(R(0.5, 0.9), R(1, 1))).specular_colour, 0.5, 0.9);
  // Metallic in [0, 1], baseColor in [0.5, 0.9]: from 0.04 (dielectric) to 0.9 (metal).
  check_range(scene::role_ranges(Role::Fresnel, material(R(0.5, 0.9), R(0, 1))).specular_colour, 0.04, 0.9);
  // Metallic 0.5, baseColor 0: lerp(0.04, 0, 0.5) = 0.02 (below the dielectric's).
  check_range(scene::role_ranges(Role::Fresnel, material(R(0, 0), R(0.5, 0.5))).specular_colour, 0.02, 0.02);
}

TEST_CASE("role_ranges_test: ior, specular and specularColor scale the dielectric F0, specular is its F90") {
  // ior 2: ((2 - 1) / (2 + 1))^2 = 1/9.
  check_range(scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0, 0), R(2, 2))).specular_colour, 1.0 / 9, 1.0 / 9);
  // specularColor 10 (KHR_materials_specular allows above 1): min(0.04 * 10, 1) = 0.4; times specular 0.5.
  const scene::TermRanges s =
      scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0, 0), R(1.5, 1.5), R(0.5, 0.5), R(10, 10)));
  check_range(s.specular_colour, 0.2, 0.2);
  check_range(s.f90, 0.5, 0.5);
  // specularColor 100: the min clamps 4 to 1.
  check_range(
      scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0, 0), R(1.5, 1.5), R(1, 1), R(100, 100))).specular_colour,
      1, 1);
  // F90 = lerp(specular, 1, metallic): specular in [0, 1], metallic in [0.5, 1] gives [0.5, 1].
  check_range(scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0.5, 1), R(1.5, 1.5), R(0, 1), R(1, 1))).f90, 0.5,
              1);
  // An ior below 1 (KHR_materials_ior's 0) leaves F0 open.
  CHECK_FALSE(scene::role_ranges(Role::Fresnel, material(R(0, 1), R(0, 0), R(0, 0))).specular_colour);
}

TEST_CASE("role_ranges_test: the clear coat's Fresnel is ior 1.5's, F90 1, a term filling two roles takes both") {
  const scene::TermRanges coat = scene::role_ranges(Role::ClearcoatFresnel, material(R(0.5, 0.9), R(1, 1)));
  check_range(coat.specular_colour, 0.04, 0.04);
  check_range(coat.f90, 1, 1);
  const scene::TermRanges metal = scene::role_ranges(Role::Fresnel, material(R(0.5, 0.9), R(1, 1)));
  const scene::TermRanges both = scene::merge(metal, coat);
  check_range(both.specular_colour, 0.04, 0.9);
  check_range(both.f90, 1, 1);
  // A role that leaves a parameter open leaves it open for the term.
  CHECK_FALSE(scene::merge(metal, scene::role_ranges(Role::Diffuse, material(R(0, 1), R(0, 0)))).specular_colour);
}
