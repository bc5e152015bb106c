// tests/spec/registry_test.cpp — the registry's stable variants (spec/term.h's Variant): outside every
// profile's own terms, each found from its original, and each the same mathematics as its original: the
// exact (MPFR, correctly rounded) values of the two agree on random in-domain inputs.
#include "spec/registry.h"

#include <doctest/doctest.h>

#include <cmath>

#include "verify/numbers/exact_reference.h"
#include "verify/numbers/ulp.h"
#include "verify/run/input_generator.h"

using namespace brdf;
using spec::Profile;
using spec::Variant;

TEST_CASE("registry_test: stable variants are not a profile's terms, each is found from its original") {
  for (Profile p : spec::kProfiles)
    for (const spec::Term* t : spec::terms_in_profile(p)) CHECK(t->info.variant == Variant::Shipped);
  const std::vector<const spec::Term*> ue4 = spec::terms_in_profile(Profile::Ue4, Variant::Stable);
  std::vector<std::string> names;
  for (const spec::Term* t : ue4) names.push_back(t->info.key());
  CHECK(names == std::vector<std::string>{"D_GGX_Stable(float,float)", "F_Schlick_Stable(float3,float)",
                                          "F_Fresnel_Stable(float3,float)"});
  for (Profile p : {Profile::Ue4, Profile::Ue5}) {
    const spec::Term& ggx = *spec::find_terms(p, "D_GGX").at(0);
    const spec::Term* v = spec::variant_of(ggx, Variant::Stable);
    REQUIRE(v);
    CHECK(v->info.name == "D_GGX_Stable");
    CHECK(v->info.variant_of == "D_GGX");
    CHECK(v->info.profiles == ggx.info.profiles);
    CHECK(v->info.params.at(0).name == ggx.info.params.at(0).name);  // Roughness in ue4, a2 in ue5
    CHECK(spec::find_terms(p, "D_GGX_Stable") == std::vector<const spec::Term*>{v});
    CHECK(spec::variant_of(ggx, Variant::Shipped) == &ggx);
  }
  CHECK(spec::variant_of(*spec::find_terms(Profile::Ue4, "D_Blinn").at(0), Variant::Stable) == nullptr);
}

TEST_CASE("registry_test: every stable variant's exact value is its original's on random in-domain inputs") {
  size_t variants = 0;
  for (const spec::Term* v : spec::all_terms(Variant::Stable)) {
    const spec::Term* original = nullptr;
    for (const spec::Term& t : spec::all_terms())
      if (spec::variant_of(t, Variant::Stable) == v) original = &t;
    REQUIRE_MESSAGE(original, v->info.name);
    const spec::TracedModule tm = spec::trace_terms({original, v});
    verify::ExactReference exact(tm.module);
    verify::InputOptions io;
    io.random = 2000;
    io.extremes = false;
    const verify::InputSet in = verify::generate_inputs(original->info, io);
    size_t compared = 0;
    for (size_t i = 0; i < in.n; ++i) {
      if (in.classes[i] != verify::InputClass::InDomain) continue;
      std::vector<float> args;
      for (const std::vector<float>& s : in.streams) args.push_back(s[i]);
      const verify::ExactResult a = exact.evaluate(tm.term_functions[0], args);
      const verify::ExactResult b = exact.evaluate(tm.term_functions[1], args);
      for (int c = 0; c < a.width; ++c) {
        // The same real number, rounded once: equal floats, or neighbours where it lies at a rounding boundary.
        if (verify::ulp_distance(a.value[c], b.value[c]) > 1 ||
            !(std::fabs(a.value_double[c] - b.value_double[c]) <= 1e-12 * std::fabs(a.value_double[c])))
          FAIL_CHECK(v->info.name << " sample " << i << " component " << c << ": " << a.value_double[c] << " vs "
                                  << b.value_double[c]);
        ++compared;
      }
    }
    CHECK(compared > 1000);
    ++variants;
  }
  CHECK(variants == 6);  // D_GGX_Stable in ue4 and in ue5; F_Schlick_Stable, both overloads; F_Fresnel_Stable;
                         // D_GGXalpha_Stable (gltf)
}
