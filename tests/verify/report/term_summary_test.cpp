// tests/verify/report/term_summary_test.cpp — verify/report/term_summary.h on hand-made findings: the
// paragraph word for word (where, how badly, why, what instead), regions past the detailed ones counted,
// out-of-domain regions left out, a colour with components in two places.
#include "verify/report/term_summary.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace brdf;
using verify::Classification;
using verify::Finding;
using verify::FindingKind;

namespace {
Finding finding(FindingKind kind, Classification c, std::vector<float> inputs, std::vector<std::string> where) {
  Finding f{};
  f.term = "D_GGX(float,float)";
  f.kind = kind;
  f.classification = c;
  f.names = {"Roughness", "NoH"};
  f.params = {"Roughness", "NoH"};
  f.inputs = std::move(inputs);
  f.where = std::move(where);
  return f;
}
constexpr float kInf = std::numeric_limits<float>::infinity(), kNan = std::numeric_limits<float>::quiet_NaN();
}  // namespace

TEST_CASE("term_summary_test: an unstable inf and an ill-conditioned NaN, the out-of-domain region left out") {
  Finding inf = finding(FindingKind::Inf, Classification::Unstable, {0.0009765625f, 1}, {"low end", "high end"});
  inf.value = kInf, inf.exact = 2.3e16f, inf.ulp = 1000, inf.condition = 2, inf.samples = 12;
  Finding nan = finding(FindingKind::Nan, Classification::IllConditioned, {0, 0.5f}, {"low end", "inside"});
  nan.value = kNan, nan.exact = kNan, nan.ulp = std::numeric_limits<uint64_t>::max(), nan.condition = kNan;
  nan.samples = 3;
  Finding outside = finding(FindingKind::Nan, Classification::OutOfDomain, {-1, 2}, {});
  outside.samples = 40;
  CHECK(verify::term_summary({inf, nan, outside}, 3) ==
        "D_GGX(float,float) breaks in 2 regions of its domain (15 samples). "
        "Worst, with Roughness at its low end with NoH at its high end: +inf at Roughness=0.0009765625 NoH=1, exact "
        "value 2.3e+16, 1000 ULP (10.0 bits) off; unstable: far above what its condition number κ = 2 explains, so "
        "the formula loses accuracy its mathematics does not (cancellation, or an intermediate that overflows or "
        "underflows). "
        "With Roughness at its low end: NaN at Roughness=0 NoH=0.5, the exact value is NaN too; ill-conditioned: the "
        "exact function itself has no finite value or slope there. "
        "No stable variant in the spec.");
  // Past the first two regions (the default), the rest are counted; a value equal to the exact one says so.
  Finding same = finding(FindingKind::Inf, Classification::IllConditioned, {0, 1}, {"low end", "high end"});
  same.value = kInf, same.exact = kInf, same.ulp = 0, same.condition = 7e44, same.samples = 1;
  CHECK(verify::term_summary({same, inf, nan}) ==
        "D_GGX(float,float) breaks in 3 regions of its domain (16 samples). "
        "Worst, with Roughness at its low end with NoH at its high end: +inf at Roughness=0 NoH=1, as is the exact "
        "value; ill-conditioned: the exact function is that sensitive (κ = 7e+44), so any float evaluation loses as "
        "much. "
        "With Roughness at its low end with NoH at its high end: +inf at Roughness=0.0009765625 NoH=1, exact value "
        "2.3e+16, 1000 ULP (10.0 bits) off; unstable: far above what its condition number κ = 2 explains, so the "
        "formula loses accuracy its mathematics does not (cancellation, or an intermediate that overflows or "
        "underflows). "
        "1 more region in report.json. No stable variant in the spec.");
  CHECK(verify::term_summary({outside}).empty());
  CHECK(verify::term_summary({}).empty());
}

TEST_CASE("term_summary_test: a stable variant, a colour in two places, a finite kappa, regions past the first") {
  Finding err = finding(FindingKind::Error, Classification::IllConditioned, {0.5f, 0.25f}, {"inside", "inside"});
  err.term = "F_Fresnel(float3,float)";
  err.params = {"SpecularColor", "VoH"};
  err.names = {"SpecularColor.x", "SpecularColor.y", "SpecularColor.z", "VoH"};
  err.inputs = {1, 0.5f, 0.25f, 0};
  err.where = {"inside|high end", "low end"};
  err.value = 0.5f, err.exact = 0.25f, err.ulp = 3, err.condition = 3200, err.samples = 1;
  err.stable_variant = "F_FresnelStable";
  Finding range = err;
  range.kind = FindingKind::Range, range.classification = Classification::Model, range.value = 1.5f;
  range.where = {"inside", "inside"};
  range.stable_variant.clear();
  CHECK(verify::region_phrase(err) == "SpecularColor with a component at its high end with VoH at its low end");
  CHECK(verify::region_phrase(range) == "no parameter at an end of its domain");
  CHECK(verify::term_summary({err, range}, 1) ==
        "F_Fresnel(float3,float) breaks in 2 regions of its domain (2 samples). "
        "Worst, with SpecularColor with a component at its high end with VoH at its low end: 0.5 against the exact "
        "0.25 at SpecularColor=(1, 0.5, 0.25) VoH=0, 3 ULP (2.0 bits) off; ill-conditioned: the exact function is that "
        "sensitive (κ = 3.2e+03), so any float evaluation loses as much. "
        "1 more region in report.json. Use F_FresnelStable instead there.");
  CHECK(
      verify::term_summary({range}) ==
      "F_Fresnel(float3,float) breaks in 1 region of its domain (1 sample). With no parameter at an end of its domain: "
      "a "
      "result outside its declared range (1.5) at SpecularColor=(1, 0.5, 0.25) VoH=0, exact value 0.25, 3 ULP (2.0 "
      "bits) off; the "
      "approximation's own: its exact mathematics leaves the range too, no rounding fault. No stable variant in "
      "the spec.");
}
