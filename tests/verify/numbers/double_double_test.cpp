// tests/verify/numbers/double_double_test.cpp — the exact reference's double-double tier: every op's enclosure
// holds the exact values at its operands' ends (checked in MPFR), the cancellations double cannot follow
// are exact here, what the tier cannot bound marks it bad, and on the cancellation-heavy terms' own
// inputs every sample it decides is MPFR's value.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/numbers/double_double.h"
#include "verify/numbers/exact_reference.h"
#include "verify/run/input_generator.h"

using namespace brdf;
using verify::DoubleDouble;
using verify::DoubleDoubleOps;

namespace {
constexpr mpfr_prec_t kBits = 600;

// The ends hi + lo ± r, exact at kBits bits.
std::array<verify::Mpfr, 2> ends(const DoubleDouble& v) {
  std::array<verify::Mpfr, 2> e{verify::Mpfr(kBits), verify::Mpfr(kBits)};
  for (int k = 0; k < 2; ++k) {
    mpfr_set_d(e[k].get(), v.hi, MPFR_RNDN);
    mpfr_add_d(e[k].get(), e[k].get(), v.lo, MPFR_RNDN);
    (k == 0 ? mpfr_sub_d : mpfr_add_d)(e[k].get(), e[k].get(), v.r, MPFR_RNDN);
  }
  return e;
}
bool encloses(const DoubleDouble& v, const verify::Mpfr& x) {
  const auto e = ends(v);
  return mpfr_lessequal_p(e[0].get(), x.get()) && mpfr_lessequal_p(x.get(), e[1].get());
}

// A normalized double-double of magnitude 2^[lo_exp, hi_exp], lo up to half an ulp of hi, and a radius of
// 0 or |hi|·2^-[60, 110].
struct Draw {
  std::mt19937_64 rng{777};
  DoubleDouble operand(int lo_exp, int hi_exp, bool positive) {
    std::uniform_int_distribution<int> ex(lo_exp, hi_exp), shift(60, 110), coin(0, 3);
    std::uniform_real_distribution<double> unit(0.5, 1.0), frac(-1.0, 1.0);
    double hi = std::ldexp(unit(rng), ex(rng));
    if (!positive && coin(rng) < 2) hi = -hi;
    double lo = coin(rng) == 0 ? 0.0 : frac(rng) * std::ldexp(std::fabs(hi), -54);
    DoubleDoubleOps::fast_two_sum(hi, lo, hi, lo);
    return {hi, lo, coin(rng) == 0 ? 0.0 : std::ldexp(std::fabs(hi), -shift(rng))};
  }
};

using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
using MpfrBinary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

template <class Op>
size_t check_unary(const char* name, Op op, MpfrUnary exact, int lo_exp, int hi_exp, bool positive) {
  Draw d;
  size_t good = 0;
  for (int i = 0; i < 2000; ++i) {
    const DoubleDouble a = d.operand(lo_exp, hi_exp, positive);
    DoubleDoubleOps o;
    const DoubleDouble r = op(o, a);
    if (o.bad) continue;
    ++good;
    for (const verify::Mpfr& x : ends(a)) {
      verify::Mpfr y(kBits);
      exact(y.get(), x.get(), MPFR_RNDN);
      CHECK_MESSAGE(encloses(r, y), std::string(name) << "(" << a.hi << " + " << a.lo << " ± " << a.r << ") = " << r.hi
                                                      << " + " << r.lo << " ± " << r.r);
    }
  }
  return good;
}
template <class Op>
size_t check_binary(const char* name, Op op, MpfrBinary exact, int lo_exp, int hi_exp, bool positive_a, int b_lo,
                    int b_hi) {
  Draw d;
  size_t good = 0;
  for (int i = 0; i < 2000; ++i) {
    const DoubleDouble a = d.operand(lo_exp, hi_exp, positive_a), b = d.operand(b_lo, b_hi, false);
    DoubleDoubleOps o;
    const DoubleDouble r = op(o, a, b);
    if (o.bad) continue;
    ++good;
    for (const verify::Mpfr& x : ends(a))
      for (const verify::Mpfr& y : ends(b)) {
        verify::Mpfr z(kBits);
        exact(z.get(), x.get(), y.get(), MPFR_RNDN);
        CHECK_MESSAGE(encloses(r, z), std::string(name)
                                          << "(" << a.hi << " + " << a.lo << " ± " << a.r << ", " << b.hi << " + "
                                          << b.lo << " ± " << b.r << ") = " << r.hi << " + " << r.lo << " ± " << r.r);
      }
  }
  return good;
}
int mpfr_rcp(mpfr_ptr r, mpfr_srcptr a, mpfr_rnd_t rnd) { return mpfr_ui_div(r, 1, a, rnd); }
}  // namespace

TEST_CASE("double_double_test: every op encloses the exact values at its operands' ends") {
  auto most = [](size_t good) { return good > 1000; };  // of 2000
  using O = DoubleDoubleOps;
  using DD = const DoubleDouble&;
  CHECK(most(check_binary(
      "add", [](O& o, DD a, DD b) { return o.add(a, b); }, mpfr_add, -30, 30, false, -30, 30)));
  CHECK(most(check_binary(
      "sub", [](O& o, DD a, DD b) { return o.sub(a, b); }, mpfr_sub, -3, 3, false, -3, 3)));
  CHECK(most(check_binary(
      "mul", [](O& o, DD a, DD b) { return o.mul(a, b); }, mpfr_mul, -300, 300, false, -300, 300)));
  CHECK(most(check_binary(
      "div", [](O& o, DD a, DD b) { return o.div(a, b); }, mpfr_div, -300, 300, false, -300, 300)));
  CHECK(most(check_unary(
      "sqrt", [](O& o, DD a) { return o.sqrt(a); }, mpfr_sqrt, -600, 600, true)));
  CHECK(most(check_unary(
      "rcp", [](O& o, DD a) { return o.rcp(a); }, mpfr_rcp, -600, 600, false)));
  CHECK(most(check_unary(
      "exp", [](O& o, DD a) { return o.exp(a); }, mpfr_exp, -70, 8, false)));
  CHECK(most(check_unary(
      "exp2", [](O& o, DD a) { return o.exp2(a); }, mpfr_exp2, -70, 8, false)));
  CHECK(most(check_unary(
      "log", [](O& o, DD a) { return o.log(a); }, mpfr_log, -600, 600, true)));
  CHECK(most(check_unary(
      "log2", [](O& o, DD a) { return o.log2(a); }, mpfr_log2, -600, 600, true)));
  CHECK(most(check_binary(
      "pow", [](O& o, DD a, DD b) { return o.pow(a, b); }, mpfr_pow, -4, 4, true, -4, 3)));
  // Near 1, where the tier earns its keep: 1 ± tiny to a power, and the difference of two such.
  CHECK(most(check_binary(
      "pow near 1", [](O& o, DD a, DD b) { return o.pow(o.sub(o.constant(1.0f), a), b); },
      [](mpfr_ptr r, mpfr_srcptr a, mpfr_srcptr b, mpfr_rnd_t rnd) {
        verify::Mpfr t(kBits);
        mpfr_ui_sub(t.get(), 1, a, MPFR_RNDN);  // exact at kBits
        return mpfr_pow(r, t.get(), b, rnd);
      },
      -120, -20, true, -4, 3)));
}

TEST_CASE("double_double_test: the cancellations double cannot follow") {
  DoubleDoubleOps o;
  const DoubleDouble one = o.constant(1.0f);
  // 1 − 2^-110 is exact: (1, -2^-110), no radius.
  const DoubleDouble x = o.sub(one, {0x1p-110, 0, 0});
  CHECK(x.hi == 1.0);
  CHECK(x.lo == -0x1p-110);
  CHECK(x.r <= 0x1p-97);
  // 1 − (1 − 2^-60)^5 = 5·2^-60 − 10·2^-120 + ...: in double, 1 − 2^-60 is 1 and the result 0.
  const DoubleDouble y = o.sub(one, {0x1p-60, 0, 0});
  const DoubleDouble y2 = o.mul(y, y), y4 = o.mul(y2, y2), y5 = o.mul(y4, y);
  const DoubleDouble d = o.sub(one, y5);
  float f;
  REQUIRE(verify::round_double_double(d, f));
  CHECK(f == static_cast<float>(5 * 0x1p-60));
  // 2^(-7·10^-20) keeps its distance from 1, and ln(1 − 2^-110) is −2^-110 to double accuracy.
  const DoubleDouble e = o.sub(one, o.exp2({-7e-20, 0, 0}));
  REQUIRE(verify::round_double_double(e, f));
  CHECK(f == static_cast<float>(7e-20 * 0.6931471805599453));
  // An inexact 1 is not log's exact point: log(1 ± 2^-40) needs the radius.
  const DoubleDouble l1 = o.log({1, 0, 0x1p-40});
  CHECK(l1.hi == 0);
  CHECK(l1.r >= 0x1p-40);
  const DoubleDouble l = o.log(x);
  CHECK(std::fabs(l.hi + 0x1p-110) <= 0x1p-160);
  CHECK_FALSE(o.bad);
  // Exact zeros keep IEEE's signs: 1.5 − 1.5 = +0, −0 · 3 = −0, sqrt(−0) = −0.
  CHECK_FALSE(std::signbit(o.sub({1.5, 0, 0}, {1.5, 0, 0}).hi));
  CHECK(std::signbit(o.mul({-0.0, 0, 0}, {3, 0, 0}).hi));
  CHECK(std::signbit(o.sqrt({-0.0, 0, 0}).hi));
  REQUIRE(verify::round_double_double(o.mul({-0.0, 0, 0}, {3, 0, 0}), f));
  CHECK(std::bit_cast<uint32_t>(f) == 0x80000000u);
}

TEST_CASE("double_double_test: a sum's or a product's radius comes from its own rounding errors, not its size") {
  DoubleDoubleOps o;
  // Two doubles sum exactly: 1 − 2^-193 is (1, −2^-193) with no radius, and so is a product of two doubles.
  const DoubleDouble x = o.sub({1, 0, 0}, {0x1p-193, 0, 0});
  CHECK(x.hi == 1.0);
  CHECK(x.lo == -0x1p-193);
  CHECK(x.r == 0.0);
  const DoubleDouble p = o.mul({1 + 0x1p-52, 0, 0}, {1 + 0x1p-52, 0, 0});  // 1 + 2^-51 + 2^-104
  CHECK(p.hi + p.lo == 1 + 0x1p-51);
  CHECK(p.lo == 0x1p-104);
  CHECK(p.r == 0.0);
  // 1 + (−2^-138 + 2^-254) needs 255 bits: it rounds, by at most ulp(2^-138)/2 = 2^-191 (the plain
  // addition −2^-138 + 2^-254 is its only inexact step), far below 2^-98.
  const DoubleDouble y = o.add({1, 0, 0}, {-0x1p-138, 0x1p-254, 0});
  CHECK(y.r > 0.0);
  CHECK(y.r <= 0x1p-190);
  // Then 1 − y keeps the 2^-138 that a radius of 2^-98 would have buried.
  const DoubleDouble d = o.sub({1, 0, 0}, y);
  float f;
  REQUIRE(verify::round_double_double(d, f));
  CHECK(f == 0x1p-138f);
  // A product's error, bounded from its own terms: (1 − 2^-124)² = 1 − 2^-123 + 2^-248 is (1, −2^-123)
  // off by the dropped 2^-248 and little more, and 1 − it is 2^-123 to a float.
  const DoubleDouble q = o.mul({1, -0x1p-124, 0}, {1, -0x1p-124, 0});
  CHECK(q.hi == 1.0);
  CHECK(q.lo == -0x1p-123);
  CHECK(q.r >= 0x1p-248);
  CHECK(q.r <= 0x1p-170);
  REQUIRE(verify::round_double_double(o.sub({1, 0, 0}, q), f));
  CHECK(f == 0x1p-123f);
  CHECK_FALSE(o.bad);
}

TEST_CASE("double_double_test: what the tier cannot bound marks it bad") {
  auto bad = [](auto f) {
    DoubleDoubleOps o;
    f(o);
    return o.bad;
  };
  CHECK(bad([](DoubleDoubleOps& o) { o.sqrt({0.5, 0, 1.0}); }));               // the interval reaches below 0
  CHECK(bad([](DoubleDoubleOps& o) { o.div({1, 0, 0}, {1, 0, 2}); }));         // a divisor that may be 0
  CHECK(bad([](DoubleDoubleOps& o) { o.div({1, 0, 0}, {0, 0, 0}); }));         // a pole
  CHECK(bad([](DoubleDoubleOps& o) { o.log({1, 0, 1.5}); }));                  // log of a value that may be <= 0
  CHECK(bad([](DoubleDoubleOps& o) { o.pow({-2, 0, 0}, {3, 0, 0}); }));        // a negative base
  CHECK(bad([](DoubleDoubleOps& o) { o.exp({800, 0, 0}); }));                  // beyond the range
  CHECK(bad([](DoubleDoubleOps& o) { o.min({1, 0, 0.1}, {1.05, 0, 0.1}); }));  // an undecided comparison
  CHECK(bad([](DoubleDoubleOps& o) { o.mul({0, 0, 0}, {0, 0, 1e-30}); }));     // 0 · (±tiny): the sign
  CHECK_FALSE(bad([](DoubleDoubleOps& o) { o.mul({-0.0, 0, 0}, {2, 0, 0.1}); }));
  CHECK_FALSE(bad([](DoubleDoubleOps& o) { o.min({1, 0, 0.01}, {1.05, 0, 0.01}); }));
  CHECK_FALSE(bad([](DoubleDoubleOps& o) { o.sqrt({2, 0, 1}); }));
  // A value on a float rounding boundary, with any radius, is left undecided.
  float f;
  CHECK_FALSE(verify::round_double_double({1 + 0x1p-24, 0, 0x1p-90}, f));
  CHECK(verify::round_double_double({1 + 0x1p-24 + 0x1p-48, 0x1p-80, 0x1p-90}, f));
  CHECK(f == 1.0f + 0x1p-23f);
}

TEST_CASE(
    "double_double_test: a value below the range becomes an enclosure of zero, which decides only where it is "
    "negligible") {
  DoubleDoubleOps o;
  float f;
  // 2^-500 · 2^-500 = 2^-1000 (the product path) and 2^-700 / 2^200 = 2^-900 (the rounding of any other
  // op): both are held as 0 with a radius of at least 2^-800, which encloses them but not their sign.
  for (const DoubleDouble tiny :
       {o.mul({0x1p-500, 0, 0}, {0x1p-500, 0, 0}), o.div({0x1p-700, 0, 0}, {0x1p200, 0, 0})}) {
    CHECK_FALSE(o.bad);
    CHECK(tiny.hi == 0);
    CHECK(tiny.lo == 0);
    CHECK(tiny.r >= 0x1p-800);
    CHECK(tiny.r <= 0x1p-798);
    CHECK_FALSE(verify::round_double_double(tiny, f));  // ±0: the sign is not known
    // 1 + tiny, 1 - tiny: 1 (the enclosure is far inside one float); e^tiny: 1.
    REQUIRE(verify::round_double_double(o.add({1, 0, 0}, tiny), f));
    CHECK(f == 1.0f);
    REQUIRE(verify::round_double_double(o.sub({1, 0, 0}, tiny), f));
    CHECK(f == 1.0f);
    REQUIRE(verify::round_double_double(o.exp(tiny), f));
    CHECK(f == 1.0f);
    CHECK_FALSE(o.bad);
    // What needs its sign or a positive value cannot use it.
    for (auto op : {+[](DoubleDoubleOps&d, const DoubleDouble&t) { d.sqrt(t); },
                    +[](DoubleDoubleOps&d, const DoubleDouble&t) { d.log(t); },
                    +[](DoubleDoubleOps&d, const DoubleDouble&t) {
                      d.div({1, 0, 0}, t);
                    },
                    +[](DoubleDoubleOps&d, const DoubleDouble&t) { d.mul(t, t); }}) {
      DoubleDoubleOps d;
      op(d, tiny);
      CHECK(d.bad);
    }
  }
}

TEST_CASE("double_double_test: on the cancellation-heavy terms' inputs every sample it decides is MPFR's value") {
  size_t decided = 0;
  for (spec::Profile p : spec::kProfiles)
    for (const char* name : {"Diffuse_Gotanda", "F_Fresnel", "F_SchlickSG", "F_Schlick", "D_Charlie"}) {
      const auto found = spec::find_terms(p, name);
      if (found.empty()) continue;
      const spec::TracedModule tm = spec::trace_terms({found[0]});
      const uint32_t fn = tm.term_functions[0];
      const int w = tm.module.at(fn).result_type.width;
      verify::InputOptions io;
      io.random = 6000, io.seed = 23, io.max_extremes = 300;
      const verify::InputSet in = verify::generate_inputs(found[0]->info, io);
      verify::ExactReference ref(tm.module), mpfr(tm.module);
      std::vector<std::vector<float>> out(w, std::vector<float>(in.n));
      ref.evaluate_range(fn, in.streams, 0, in.n, out, nullptr);
      decided += ref.double_double_path();
      size_t differ = 0;
      std::vector<float> args(in.streams.size());
      for (size_t i = 0; i < in.n; ++i) {
        for (size_t s = 0; s < args.size(); ++s) args[s] = in.streams[s][i];
        const verify::ExactResult e = mpfr.evaluate_mpfr(fn, args);
        for (int c = 0; c < w; ++c)
          if (!test::same_value_bits(e.value[c], out[c][i])) {
            if (++differ <= 3) {
              std::string row;
              for (float a : args) row += std::to_string(std::bit_cast<uint32_t>(a)) + " ";
              MESSAGE(std::string(name) << " sample " << i << " [" << row << "] component " << c << ": mpfr "
                                        << e.value[c] << " (" << std::bit_cast<uint32_t>(e.value[c]) << ") tiers "
                                        << out[c][i] << " (" << std::bit_cast<uint32_t>(out[c][i]) << ")");
            }
          }
      }
      CHECK_MESSAGE(differ == 0, spec::to_string(p) << " " << std::string(name) << ": " << differ);
    }
  MESSAGE("double-double tier decided " << decided << " samples");
  CHECK(decided > 1000);
}
