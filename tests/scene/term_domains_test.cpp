// tests/scene/term_domains_test.cpp — scene/term_domains.h: a scene's roughness range narrows each roughness
// parameter of a term by its semantic (Roughness as is, Alpha squared, Alpha2 to the fourth), and its colour
// ranges each colour by its role; rounded outward to float and kept inside the declared domain; nothing else
// changes.
#include "scene/term_domains.h"

#include <doctest/doctest.h>

#include <cmath>

#include "spec/registry.h"

using namespace brdf;

namespace {
const spec::Term& term(spec::Profile p, const char* name) { return *spec::find_terms(p, name).at(0); }
const spec::ParamInfo& param(const spec::Term& t, const char* name) {
  for (const spec::ParamInfo& p : t.info.params)
    if (p.name == name) return p;
  FAIL("no parameter " << name);
  return t.info.params.at(0);
}
scene::TermRanges rough(double lo, double hi) {
  scene::TermRanges r;
  r.roughness = scene::Range{lo, hi};
  return r;
}
}  // namespace

TEST_CASE("term_domains_test: a2 takes the fourth power of a constant roughness, exactly where it is a float") {
  const spec::Term& d_ggx = term(spec::Profile::Ue5, "D_GGX");  // D_GGX(a2, NoH)
  const spec::Term t = scene::with_scene_domains(d_ggx, rough(0.75, 0.75));
  CHECK(param(t, "a2").domain.lo == 0.31640625f);  // 0.75^4 = 81/256, a float
  CHECK(param(t, "a2").domain.hi == 0.31640625f);
  CHECK(param(t, "NoH").domain.lo == param(d_ggx, "NoH").domain.lo);  // cosines keep their domain
  CHECK(param(t, "NoH").domain.hi == param(d_ggx, "NoH").domain.hi);
  CHECK(t.info.key() == d_ggx.info.key());
}

TEST_CASE("term_domains_test: a roughness that is no float gets the two floats around it") {
  const spec::Term t = scene::with_scene_domains(term(spec::Profile::Ue5, "D_Charlie"), rough(0.3, 0.3));
  CHECK(param(t, "Roughness").domain.lo == std::nextafter(0.3f, 0.0f));  // float(0.3) is above 0.3
  CHECK(param(t, "Roughness").domain.hi == 0.3f);
  CHECK(static_cast<double>(param(t, "Roughness").domain.lo) < 0.3);
  CHECK(static_cast<double>(param(t, "Roughness").domain.hi) > 0.3);
}

TEST_CASE("term_domains_test: alpha is squared, and the declared domain still bounds the result") {
  const spec::Term& v = term(spec::Profile::Gltf, "V_GGXCorrelated");  // (NoL, NoV, alpha)
  const spec::Term t = scene::with_scene_domains(v, rough(0.5, 1.0));
  CHECK(param(t, "alpha").domain.lo == 0.25f);
  CHECK(param(t, "alpha").domain.hi == 1.0f);
  const spec::Term wide = scene::with_scene_domains(v, rough(0.0, 4.0));  // beyond the declared [lo, hi]
  CHECK(param(wide, "alpha").domain.lo == param(v, "alpha").domain.lo);
  CHECK(param(wide, "alpha").domain.hi == param(v, "alpha").domain.hi);
  const spec::Term none = scene::with_scene_domains(v, scene::TermRanges{});
  CHECK(param(none, "alpha").domain.lo == param(v, "alpha").domain.lo);
  CHECK(param(none, "alpha").domain.hi == param(v, "alpha").domain.hi);
}

TEST_CASE("term_domains_test: each colour takes its own role's range, the cosine keeps its domain") {
  const std::vector<const spec::Term*> overloads = spec::find_terms(spec::Profile::Ue5, "F_Schlick");
  REQUIRE(overloads.size() == 2);
  const spec::Term& f = *overloads[1];  // ue5's F_Schlick(F0, F90, VoH)
  REQUIRE(f.info.signature() == "float3 F_Schlick(float3 F0, float3 F90, float VoH)");
  const scene::TermRanges r{.roughness = scene::Range{0.5, 0.5},  // read by no parameter of F_Schlick
                            .diffuse_colour = scene::Range{0.1, 0.2},
                            .specular_colour = scene::Range{0.04, 0.5},
                            .f90 = scene::Range{1, 1}};
  const spec::Term t = scene::with_scene_domains(f, r);
  CHECK(param(t, "F0").domain.lo == 0.04f);  // float(0.04) is below 0.04
  CHECK(param(t, "F0").domain.hi == 0.5f);
  CHECK(param(t, "F90").domain.lo == 1.0f);
  CHECK(param(t, "F90").domain.hi == 1.0f);
  CHECK(param(t, "VoH").domain.lo == param(f, "VoH").domain.lo);
  CHECK(param(t, "VoH").domain.hi == param(f, "VoH").domain.hi);
  const spec::Term& lambert = term(spec::Profile::Ue5, "Diffuse_Lambert");
  const spec::Term l = scene::with_scene_domains(lambert, r);
  CHECK(param(l, "DiffuseColor").domain.lo == std::nextafter(0.1f, 0.0f));  // float(0.1) is above 0.1
  CHECK(param(l, "DiffuseColor").domain.hi == 0.2f);                        // float(0.2) is above 0.2
}
