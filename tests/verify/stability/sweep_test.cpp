// tests/verify/stability/sweep_test.cpp — verify/stability/sweep.h on real terms: the hazards each one has,
// worked out by hand from TERMS.md, found, classified and grouped into regions.
#include "verify/stability/sweep.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gen/ir/half.h"
#include "spec/registry.h"

using namespace brdf;
using verify::Classification;
using verify::FindingKind;

namespace {
std::vector<verify::Finding> sweep(spec::Profile p, const char* name, size_t overload = 0) {
  return verify::sweep_term(*spec::find_terms(p, name).at(overload));
}
const verify::Finding* find(const std::vector<verify::Finding>& fs, FindingKind k, Classification c) {
  auto it = std::find_if(fs.begin(), fs.end(),
                         [&](const verify::Finding& f) { return f.kind == k && f.classification == c; });
  return it == fs.end() ? nullptr : &*it;
}
}  // namespace

TEST_CASE("sweep_test: D_GGX at NoH = 1: 0/0 in the mathematics at roughness 0, underflow just above it") {
  const std::vector<verify::Finding> fs = sweep(spec::Profile::Ue4, "D_GGX");  // D_GGX(Roughness, NoH)
  REQUIRE_FALSE(fs.empty());
  CHECK(fs.front().classification == Classification::Unstable);  // most severe first
  // Roughness 0: a2 = 0 and d = 0, so a2 / (PI d d) is 0/0 exactly: the formula has no value there.
  const verify::Finding* zero = find(fs, FindingKind::Nan, Classification::IllConditioned);
  REQUIRE(zero);
  CHECK(zero->inputs == std::vector<float>{0, 1});
  CHECK(zero->where == std::vector<std::string>{"low end", "high end"});
  // Roughness 2^-14: a2 = 2^-56 and d = (a2 - 1) + 1 rounds to 0, so the float result is inf where the exact
  // one is 1 / (PI 2^-56) = 2.29e16: the evaluation's fault.
  const verify::Finding* over = find(fs, FindingKind::Inf, Classification::Unstable);
  REQUIRE(over);
  CHECK(over->inputs == std::vector<float>{0x1p-14f, 1});
  CHECK(over->exact == doctest::Approx(std::ldexp(1.0, 56) / 3.14159265358979));
  // The subnormal roughness 2^-149: a2 underflows to 0, 0/0 is NaN; the exact value overflows to +inf.
  const verify::Finding* nan = find(fs, FindingKind::Nan, Classification::Unstable);
  REQUIRE(nan);
  CHECK(nan->inputs == std::vector<float>{std::numeric_limits<float>::denorm_min(), 1});
  CHECK(nan->exact == std::numeric_limits<float>::infinity());
}

TEST_CASE("sweep_test: Vis_Neumann's pole at grazing angles is the mathematics', and says so in one line") {
  const std::vector<verify::Finding> fs = sweep(spec::Profile::Ue4, "Vis_Neumann");  // 1 / (4 max(NoL, NoV))
  const verify::Finding* pole = find(fs, FindingKind::Inf, Classification::IllConditioned);
  REQUIRE(pole);
  CHECK(pole->inputs == std::vector<float>{0, 0});
  CHECK(std::isinf(pole->exact));
  const std::string line = verify::describe(*pole);
  CHECK(line.rfind("Vis_Neumann(float,float): inf, ill-conditioned, ", 0) == 0);
  CHECK(
      line.find(" samples: NoV low end, NoL low end; worst NoV=0 NoL=0: value inf exact inf (0 ulp, condition none)") !=
      std::string::npos);
  CHECK_FALSE(find(fs, FindingKind::Nan, Classification::IllConditioned));
}

TEST_CASE("sweep_test: EnvBRDFApprox leaves [0, 1] in domain, and its mathematics does too (a model finding)") {
  const std::vector<verify::Finding> fs = sweep(spec::Profile::Ue4, "EnvBRDFApprox");
  // Roughness 1: r = (0, 0.015, 0.468, -0.018), a004 = 0.015, AB = (0.4524, -0.0024): a zero channel of
  // SpecularColor gives -0.0024.
  const verify::Finding* negative = find(fs, FindingKind::Negative, Classification::Model);
  REQUIRE(negative);
  CHECK(negative->value == doctest::Approx(-0.0024).epsilon(1e-5));
  CHECK(negative->where[1] == "high end");
  // Roughness 0, NoV 0: a004 = 1.0425, AB = (-0.0442, 1.0442): SpecularColor 0.5 gives 1.0221.
  const verify::Finding* above = find(fs, FindingKind::Range, Classification::Model);
  REQUIRE(above);
  CHECK(above->value == doctest::Approx(1.0221).epsilon(1e-5));
  CHECK(above->where == std::vector<std::string>{"inside", "low end", "low end"});
}

TEST_CASE("sweep_test: F_Fresnel at F0 = 0 and a small VoH: 1 + VoH^2 - 1 cancels to 0, the result is 1, exact 0") {
  const std::vector<verify::Finding> fs = sweep(spec::Profile::Ue4, "F_Fresnel");
  const auto it = std::find_if(fs.begin(), fs.end(), [](const verify::Finding& f) {
    return f.kind == FindingKind::Error && f.classification == Classification::Unstable && f.value == 1 && f.exact == 0;
  });
  REQUIRE(it != fs.end());
  CHECK(it->inputs[it->component] == 0);  // that channel of SpecularColor
  CHECK(it->where[1] == "low end");       // VoH
}

TEST_CASE("sweep_test: inputs outside the declared domain make one region per kind") {
  const std::vector<verify::Finding> fs = sweep(spec::Profile::Ue4, "Diffuse_Lambert");  // DiffuseColor / PI
  REQUIRE(fs.size() == 3);  // in domain, DiffuseColor * (1 / PI) stays within its budget: no hazard
  for (const verify::Finding& f : fs) {
    CHECK(f.classification == Classification::OutOfDomain);
    CHECK(f.where.empty());
  }
  std::vector<FindingKind> kinds;
  for (const verify::Finding& f : fs) kinds.push_back(f.kind);
  std::sort(kinds.begin(), kinds.end());
  CHECK(kinds == std::vector<FindingKind>{FindingKind::Nan, FindingKind::Inf, FindingKind::Negative});
}

TEST_CASE("sweep_test: D_GGX in fp16: a2 underflows to 0 at roughness 2^-14, 0/0 where the exact value is inf") {
  const spec::Term& t = *spec::find_terms(spec::Profile::Ue4, "D_GGX").at(0);
  verify::SweepOptions half;
  half.precision = spec::Precision::Fp16;
  const std::vector<verify::Finding> fs = verify::sweep_term(t, half);
  // Roughness 2^-14 (a half limit) at NoH = 1: a = 2^-28 is 0 in half, so a2 = 0 and d = (0 - 1) + 1 = 0: the half
  // result is 0/0, where the exact 1 / (PI 2^-56) is far past 65504 (inf on the half grid).
  const verify::Finding* nan = find(fs, FindingKind::Nan, Classification::Unstable);
  REQUIRE(nan);
  CHECK(nan->hi[0] == 0x1p-14f);
  CHECK(nan->lo[0] > 0);
  CHECK(std::isinf(nan->exact));
  // Every input is a half.
  for (const verify::Finding& f : fs)
    for (float x : f.inputs) CHECK((std::isnan(x) || x == round_to_half(x)));
  // In fp32, a2 = 2^-56 at roughness 2^-14 is not 0: the result there is inf (a2 / 0), not NaN; fp32's NaN needs a
  // roughness whose fourth power underflows float (a subnormal roughness).
  const std::vector<verify::Finding> single = verify::sweep_term(t);
  const verify::Finding* fp32_nan = find(single, FindingKind::Nan, Classification::Unstable);
  REQUIRE(fp32_nan);
  CHECK(fp32_nan->hi[0] < 0x1p-30f);
  const verify::Finding* fp32_inf = find(single, FindingKind::Inf, Classification::Unstable);
  REQUIRE(fp32_inf);
  CHECK(fp32_inf->inputs[0] == 0x1p-14f);
}
