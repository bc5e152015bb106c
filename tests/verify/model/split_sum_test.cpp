// tests/verify/model/split_sum_test.cpp — verify/model/split_sum.h: the mirror limit in closed form, agreement
// with a brute-force hemisphere integral, Lazarov's fit (EnvBRDFApprox) against the model at points worked by hand, and
// the DDS file's layout byte for byte where it is fixed.
#include "verify/model/split_sum.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"

using namespace brdf;

TEST_CASE(
    "split_sum_test: at a near-mirror roughness the pair is Schlick's at NoV: A = 1 - (1 - NoV)^5, B = (1 - NoV)^5") {
  for (double nov : {0.1, 0.5, 0.9}) {
    CAPTURE(nov);
    const verify::SplitSum s = verify::integrate_split_sum(0.01, nov);
    const double fc = std::pow(1 - nov, 5);
    CHECK(s.a == doctest::Approx(1 - fc).epsilon(1e-3));
    CHECK(s.b == doctest::Approx(fc).epsilon(1e-3));
  }
}

namespace {
// The same integral by brute force: L over the hemisphere on a (cos θ, φ) grid, no importance sampling.
double brute_force(double roughness, double nov, double f0) {
  const double a2 = std::pow(roughness, 4), vx = std::sqrt(1 - nov * nov), pi = 3.14159265358979323846;
  const int n = 400;
  double e = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 4 * n; ++j) {
      const double ct = (i + 0.5) / n, st = std::sqrt(1 - ct * ct), ph = 2 * pi * (j + 0.5) / (4 * n);
      double hx = vx + st * std::cos(ph), hy = st * std::sin(ph), hz = nov + ct;
      const double len = std::sqrt(hx * hx + hy * hy + hz * hz), noh = hz / len, voh = (vx * hx + nov * hz) / len;
      const double d = noh * noh * (a2 - 1) + 1, dggx = a2 / (pi * d * d);
      const double vis = 0.5 / (ct * std::sqrt(nov * nov * (1 - a2) + a2) + nov * std::sqrt(ct * ct * (1 - a2) + a2));
      const double f = f0 + (1 - f0) * std::pow(1 - voh, 5);
      e += dggx * vis * f * ct * (1.0 / n) * (2 * pi / (4 * n));
    }
  return e;
}
}  // namespace

TEST_CASE("split_sum_test: importance sampling agrees with a brute-force hemisphere integral") {
  for (double r : {0.25, 0.5625, 0.9375})
    for (double nov : {0.0625, 0.5, 0.9375}) {
      CAPTURE(r);
      CAPTURE(nov);
      for (double f0 : {0.04, 1.0})
        CHECK(verify::split_sum_reflectance(f0, r, nov, 16384) ==
              doctest::Approx(brute_force(r, nov, f0)).epsilon(2e-3));
    }
  // Single scattering loses energy with roughness at normal incidence.
  CHECK(verify::split_sum_reflectance(1, 0.9375, 0.9375) < verify::split_sum_reflectance(1, 0.25, 0.9375));
}

TEST_CASE(
    "split_sum_test: EnvBRDFApprox, Lazarov's fit, against the model: 3% low when smooth, 19% at roughness 0.44") {
  const spec::Term& approx = *spec::find_terms(spec::Profile::Ue4, "EnvBRDFApprox").at(0);
  ir::Module m;
  const uint32_t fn = approx.trace(m);
  ir::FloatEvaluator e(m);
  auto fit = [&](float f0, float r, float nov) {
    return ir::evaluate_float(e, fn, std::vector<float>{f0, f0, f0, r, nov})[0];
  };
  // By hand, a white metal (F0 = 1) at NoV = 15/16, where exp2(-9.28 NoV) = 0.00241 is the min:
  //   Roughness 1/16:   q = (0.9375, 0.0408, 1.0043, -0.0386), a004 = 0.0431, A + B = 0.9594 + 0.0062 = 0.9656;
  //   Roughness 0.4375: q = (0.5625, 0.0305, 0.7898, -0.0304), a004 = 0.0318, A + B = 0.7566 + 0.0027 = 0.7594.
  CHECK(fit(1, 0.0625f, 0.9375f) == doctest::Approx(0.9656).epsilon(1e-3));
  CHECK(fit(1, 0.4375f, 0.9375f) == doctest::Approx(0.7594).epsilon(1e-3));
  // The GGX integral keeps nearly all the energy of a smooth lobe and most of a medium one at normal incidence.
  CHECK(verify::split_sum_reflectance(1, 0.0625, 0.9375) > 0.99);
  CHECK(verify::split_sum_reflectance(1, 0.4375, 0.9375) > 0.94);
}

TEST_CASE("split_sum_test: the DDS file: magic, DX10 header, R32G32_FLOAT, texels in order") {
  const verify::SplitSumTable t = verify::split_sum_table(4, 64);
  REQUIRE(t.texels.size() == 16);
  const std::vector<uint8_t> dds = verify::split_sum_dds(t);
  CHECK(dds.size() == 4 + 124 + 20 + 16 * 8);
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, dds.data() + at, 4);
    return v;
  };
  CHECK(u32(0) == 0x20534444);   // "DDS "
  CHECK(u32(4) == 124);          // header size
  CHECK(u32(12) == 4);           // height
  CHECK(u32(16) == 4);           // width
  CHECK(u32(84) == 0x30315844);  // "DX10"
  CHECK(u32(128) == 16);         // DXGI_FORMAT_R32G32_FLOAT
  CHECK(u32(132) == 3);          // D3D10_RESOURCE_DIMENSION_TEXTURE2D
  // Texel (i = 1, j = 2): NoV 0.375, Roughness 0.625, at byte 148 + (2 * 4 + 1) * 8.
  const verify::SplitSum s = verify::integrate_split_sum(0.625, 0.375, 64);
  CHECK(u32(148 + 9 * 8) == std::bit_cast<uint32_t>(static_cast<float>(s.a)));
  CHECK(u32(148 + 9 * 8 + 4) == std::bit_cast<uint32_t>(static_cast<float>(s.b)));
}
