// tests/verify/run/specialization_check_test.cpp — a specialized term against its unspecialized term: a sound
// specialization agrees bit for bit on every in-range sample, and a deliberately wrong pass rule (max removed
// where its operand may lie below the bound) is caught with a reproducer.
#include <doctest/doctest.h>

#include <string>

#include "scene/specialized_term.h"
#include "scene/term_domains.h"
#include "spec/registry.h"
#include "verify/run/specialization_check.h"

using namespace brdf;

namespace {
// Unreal's Diffuse_Gotanda (ue5) with its roughness narrowed to [lo, hi].
spec::Term gotanda(double lo, double hi) {
  const std::vector<const spec::Term*> t = spec::find_terms(spec::Profile::Ue5, "Diffuse_Gotanda");
  REQUIRE(t.size() == 1);
  scene::TermRanges r;
  r.roughness = scene::Range{lo, hi};
  return scene::with_scene_domains(*t[0], r);
}
const verify::InputOptions kInputs{4096, 7};
}  // namespace

TEST_CASE("specialization_check_test: Gotanda's guards removed over [0, 0.5] agree bit for bit") {
  const spec::Term term = gotanda(0, 0.5);
  const scene::SpecializedTerm s = scene::specialize_term(term);
  REQUIRE(s.changes.size() == 2);
  CHECK(s.changes[0].what == "min((2 * a), 1) -> (2 * a)");
  CHECK(s.changes[1].what == "max((1 - (2 * a)), 0) -> (1 - (2 * a))");
  const verify::SpecializationCheck c = verify::check_specialization(s.term, term, kInputs);
  CHECK(c.pass());
  CHECK(c.key == "Diffuse_Gotanda(float3,float,float,float,float)");
  CHECK(c.compared > 4096 / 2);  // the random samples are mostly in range, the extreme set mostly not
  CHECK(c.compared < c.samples);
  CHECK(c.reproducer.empty());
}

TEST_CASE("specialization_check_test: a wrong rule (max removed where x may lie below c) is caught") {
  // Over roughness [0.75, 1], a >= 0.5625: max(1 - 2a, 0) is 0 and min(2a, 1) is 1, so Lm's first factor is
  // 0 * (1 - Pow5(1 - NoL)) + 1 = 1 (the product is finite: a zero of either sign, plus 1): one literal.
  const spec::Term high = gotanda(0.75, 1);
  const scene::SpecializedTerm sound = scene::specialize_term(high);
  REQUIRE(sound.changes.size() == 1);
  CHECK(sound.changes[0].what == "((max((1 - (2 * a)), 0) * (1 - Pow5((1 - NoL)))) + min((2 * a), 1)) -> 1");
  CHECK(verify::check_specialization(sound.term, high, kInputs).pass());
  // Over [0.5, 1], 1 - 2a spans [-1, 0.5]: the guard stays, and the fault that removes it anyway is wrong
  // wherever roughness > 0.7071 (and NoL > 0).
  const spec::Term term = gotanda(0.5, 1);
  CHECK(scene::specialize_term(term).changes.empty());
  const scene::SpecializedTerm wrong = scene::specialize_term(term, passes::SpecializeFault::MaxAlwaysRemoved);
  REQUIRE(wrong.changes.size() == 1);
  CHECK(wrong.changes[0].what == "max((1 - (2 * a)), 0) -> (1 - (2 * a))");
  const verify::SpecializationCheck c = verify::check_specialization(wrong.term, term, kInputs, "--seed 7");
  CHECK_FALSE(c.pass());
  CHECK(c.differing > c.compared / 4);
  CHECK(c.reproducer.rfind("specialized Diffuse_Gotanda(float3,float,float,float,float) differs from the "
                           "unspecialized term at DiffuseColor.x=0x",
                           0) == 0);
  CHECK(c.reproducer.find(" instead of ") != std::string::npos);
  CHECK(c.reproducer.find("(--seed 7)") != std::string::npos);
}
