// tests/verify/stability/stable_variant_test.cpp — verify/stability/stable_variant.h: a region of a sweep
// names the stable variant that its own sweep over the region's samples finds stable, and no other: on a
// planted cancellation with its fix (and with a planted "fix" that changes nothing), and on D_GGX.
#include "verify/stability/stable_variant.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <limits>

#include "spec/define.h"
#include "spec/registry.h"

using namespace brdf;
using namespace brdf::dsl;
using verify::Classification;
using verify::FindingKind;

namespace {

// w / (1 − c²·(1 − w)) written as D_GGX writes it: at c = 1 and w < 2^-24, c·w − c rounds to −c and the
// denominator to 0, so the float result is +inf where the exact one is w / w = 1.
Float planted(Float w, Float c) { return w / ((c * w - c) * c + 1); }
// The same mathematics with 1 − c² as (1 − c)(1 + c): the denominator keeps c²·w.
Float planted_fixed(Float w, Float c) { return w / ((1 - c) * (1 + c) + c * c * w); }

spec::TermInfo planted_info() {
  const spec::TermFamily ndf{spec::Family::Ndf};
  return ndf("Planted", {spec::Profile::Ue4}, {spec::weight("w", 0, 1), spec::cosine("c", spec::Semantic::NoH)});
}

const verify::Finding* find(const std::vector<verify::Finding>& fs, FindingKind k, Classification c) {
  auto it = std::find_if(fs.begin(), fs.end(),
                         [&](const verify::Finding& f) { return f.kind == k && f.classification == c; });
  return it == fs.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE(
    "stable_variant_test: a planted cancellation's region names the variant that fixes it, not one that does not") {
  const spec::Term term = spec::define_term(planted_info(), &planted);
  const spec::Term fixed =
      spec::define_term(spec::stable_variant(planted_info(), "1 - c^2 as (1 - c)(1 + c)"), &planted_fixed);
  // A planted mutation of the fix: the "variant" evaluates as the original does.
  const spec::Term same = spec::define_term(spec::stable_variant(planted_info(), "no change"), &planted);
  std::vector<verify::Finding> fs = verify::sweep_term(term);
  const verify::Finding* inf = find(fs, FindingKind::Inf, Classification::Unstable);
  REQUIRE(inf);
  CHECK(inf->where == std::vector<std::string>{"low end", "high end"});
  CHECK(inf->exact == 1.0f);
  CHECK_FALSE(inf->members.empty());
  CHECK(inf->stable_variant.empty());  // (the sweep alone names none)

  std::vector<verify::Finding> with_same = fs;
  verify::name_stable_variant(with_same, same);
  for (const verify::Finding& f : with_same) CHECK(f.stable_variant.empty());

  verify::name_stable_variant(fs, fixed);
  inf = find(fs, FindingKind::Inf, Classification::Unstable);
  CHECK(inf->stable_variant == "Planted_Stable");
  CHECK(verify::describe(*inf).ends_with("; stable there: Planted_Stable"));
  // w = 0, c = 1 is 0/0 in the mathematics itself: ill-conditioned, no variant named.
  const verify::Finding* zero = find(fs, FindingKind::Nan, Classification::IllConditioned);
  REQUIRE(zero);
  CHECK(zero->stable_variant.empty());
}

TEST_CASE("stable_variant_test: D_GGX's overflow at NoH = 1 names D_GGX_Stable, its underflowed a2 does not") {
  const spec::Term& ggx = *spec::find_terms(spec::Profile::Ue4, "D_GGX").at(0);
  const spec::Term* stable = spec::variant_of(ggx, spec::Variant::Stable);
  REQUIRE(stable);
  std::vector<verify::Finding> fs = verify::sweep_term(ggx);
  verify::name_stable_variant(fs, *stable);
  // Roughness 2^-14: d cancels to 0 in Unreal's form; (1 − NoH)(1 + NoH) + NoH²·a2 keeps a2 = 2^-56.
  const verify::Finding* inf = find(fs, FindingKind::Inf, Classification::Unstable);
  REQUIRE(inf);
  CHECK(inf->inputs == std::vector<float>{0x1p-14f, 1});
  CHECK(inf->stable_variant == "D_GGX_Stable");
  // Roughness 2^-149: a2 itself underflows to 0 in both forms (0/0): no variant is stable there.
  const verify::Finding* nan = find(fs, FindingKind::Nan, Classification::Unstable);
  REQUIRE(nan);
  CHECK(nan->inputs == std::vector<float>{std::numeric_limits<float>::denorm_min(), 1});
  CHECK(nan->stable_variant.empty());
}
