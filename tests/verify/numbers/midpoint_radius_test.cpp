// tests/verify/numbers/midpoint_radius_test.cpp — the exact reference's midpoint-radius tier: every op's
// enclosure holds the exact values at its operands' ends (checked in MPFR), exact operations stay exact
// points, what the tier cannot bound marks the lane bad, the rounding verdict on hand-computed cases, and
// over the verifier's own inputs of every term the tier decides most samples, each one to MPFR's value.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/midpoint_radius.h"
#include "verify/run/input_generator.h"

using namespace brdf;

namespace {
constexpr size_t kN = 32;
using Lanes = verify::MidradLanes<kN>;
using T = Lanes::T;
constexpr mpfr_prec_t kBits = 400;

T point(double v) {
  T t;
  t.m.fill(v);
  t.r.fill(0);
  return t;
}
T value(double m, double r) {
  T t = point(m);
  t.r.fill(r);
  return t;
}

// [m - r, m + r] of lane |l| holds the MPFR value |x| (exactly: the ends are formed at kBits bits).
bool encloses(const T& t, size_t l, const verify::Mpfr& x) {
  verify::Mpfr lo(kBits), hi(kBits);
  mpfr_set_d(lo.get(), t.m[l], MPFR_RNDN);
  mpfr_sub_d(lo.get(), lo.get(), t.r[l], MPFR_RNDN);
  mpfr_set_d(hi.get(), t.m[l], MPFR_RNDN);
  mpfr_add_d(hi.get(), hi.get(), t.r[l], MPFR_RNDN);
  return mpfr_lessequal_p(lo.get(), x.get()) && mpfr_lessequal_p(x.get(), hi.get());
}
// The ends m ± r of lane |l|, exact at kBits bits.
std::array<verify::Mpfr, 2> ends(const T& t, size_t l) {
  std::array<verify::Mpfr, 2> e{verify::Mpfr(kBits), verify::Mpfr(kBits)};
  mpfr_set_d(e[0].get(), t.m[l], MPFR_RNDN);
  mpfr_sub_d(e[0].get(), e[0].get(), t.r[l], MPFR_RNDN);
  mpfr_set_d(e[1].get(), t.m[l], MPFR_RNDN);
  mpfr_add_d(e[1].get(), e[1].get(), t.r[l], MPFR_RNDN);
  return e;
}

// Random operands: a magnitude 2^[-e, e] with the given sign rule and a radius of 0 or m·2^-[8, 60].
struct Draw {
  std::mt19937_64 rng{12345};
  T operand(double lo_exp, double hi_exp, bool positive) {
    T t;
    std::uniform_real_distribution<double> ex(lo_exp, hi_exp), unit(0.5, 1.0);
    std::uniform_int_distribution<int> shift(8, 60), coin(0, 3);
    for (size_t l = 0; l < kN; ++l) {
      double m = std::ldexp(unit(rng), static_cast<int>(ex(rng)));
      if (!positive && coin(rng) < 2) m = -m;
      t.m[l] = m;
      t.r[l] = coin(rng) == 0 ? 0.0 : std::ldexp(std::fabs(m), -shift(rng));
    }
    return t;
  }
};

using Unary = std::function<T(Lanes&, const T&)>;
using Binary = std::function<T(Lanes&, const T&, const T&)>;
using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
using MpfrBinary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

// For a monotone op, the exact values at the operands' ends bound it over the whole enclosure.
size_t check_unary(const char* name, Unary op, MpfrUnary exact, double lo_exp, double hi_exp, bool positive) {
  Draw d;
  size_t good = 0;
  for (int group = 0; group < 100; ++group) {
    const T a = d.operand(lo_exp, hi_exp, positive);
    Lanes ops;
    const T r = op(ops, a);
    for (size_t l = 0; l < kN; ++l) {
      if (ops.bad[l] != 0) continue;
      ++good;
      for (const verify::Mpfr& x : ends(a, l)) {
        verify::Mpfr y(kBits);
        exact(y.get(), x.get(), MPFR_RNDN);
        CHECK_MESSAGE(encloses(r, l, y),
                      std::string(name) << "(" << a.m[l] << " ± " << a.r[l] << ") = " << r.m[l] << " ± " << r.r[l]);
      }
    }
  }
  return good;
}
size_t check_binary(const char* name, Binary op, MpfrBinary exact, double lo_exp, double hi_exp, bool positive_a,
                    double b_lo_exp, double b_hi_exp) {
  Draw d;
  size_t good = 0;
  for (int group = 0; group < 100; ++group) {
    const T a = d.operand(lo_exp, hi_exp, positive_a), b = d.operand(b_lo_exp, b_hi_exp, false);
    Lanes ops;
    const T r = op(ops, a, b);
    for (size_t l = 0; l < kN; ++l) {
      if (ops.bad[l] != 0) continue;
      ++good;
      for (const verify::Mpfr& x : ends(a, l))
        for (const verify::Mpfr& y : ends(b, l)) {
          verify::Mpfr z(kBits);
          exact(z.get(), x.get(), y.get(), MPFR_RNDN);
          CHECK_MESSAGE(encloses(r, l, z), std::string(name) << "(" << a.m[l] << " ± " << a.r[l] << ", " << b.m[l]
                                                             << " ± " << b.r[l] << ") = " << r.m[l] << " ± " << r.r[l]);
        }
    }
  }
  return good;
}
int mpfr_rcp(mpfr_ptr r, mpfr_srcptr a, mpfr_rnd_t rnd) { return mpfr_ui_div(r, 1, a, rnd); }
}  // namespace

TEST_CASE("midpoint_radius_test: every op encloses the exact values at its operands' ends") {
  // Each op must also have decided most lanes, or the check above would have had little to look at.
  const size_t all = 100 * kN;
  auto most = [&](size_t good) { return good > all / 2; };
  CHECK(most(check_binary("add", &Lanes::add, mpfr_add, -20, 20, false, -20, 20)));
  CHECK(most(check_binary("sub", &Lanes::sub, mpfr_sub, -20, 20, false, -20, 20)));
  CHECK(most(check_binary("mul", &Lanes::mul, mpfr_mul, -200, 200, false, -200, 200)));
  CHECK(most(check_binary("div", &Lanes::div, mpfr_div, -200, 200, false, -200, 200)));
  CHECK(most(check_unary("sqrt", &Lanes::sqrt, mpfr_sqrt, -300, 300, true)));
  CHECK(most(check_unary("rcp", &Lanes::rcp, mpfr_rcp, -300, 300, false)));
  CHECK(most(check_unary("rsqrt", &Lanes::rsqrt, mpfr_rec_sqrt, -300, 300, true)));
  CHECK(most(check_unary("exp", &Lanes::exp, mpfr_exp, -20, 9, false)));
  CHECK(most(check_unary("exp2", &Lanes::exp2, mpfr_exp2, -20, 9, false)));
  CHECK(most(check_unary("log", &Lanes::log, mpfr_log, -300, 300, true)));
  CHECK(most(check_unary("log2", &Lanes::log2, mpfr_log2, -300, 300, true)));
  CHECK(most(check_binary("pow", &Lanes::pow, mpfr_pow, -4, 4, true, -4, 3)));
}

TEST_CASE("midpoint_radius_test: exact operations stay exact points") {
  Lanes o;
  auto exactly = [](const T& t, double v) { return t.m[0] == v && t.r[0] == 0; };
  CHECK(exactly(o.add(point(0.1f), point(0.2f)), static_cast<double>(0.1f) + static_cast<double>(0.2f)));
  CHECK(exactly(o.mul(point(1.1f), point(3.3f)), static_cast<double>(1.1f) * static_cast<double>(3.3f)));
  CHECK(exactly(o.div(point(3.0), point(0.25)), 12.0));
  CHECK(exactly(o.sqrt(point(2.25)), 1.5));
  CHECK(exactly(o.rsqrt(point(4.0)), 0.5));
  CHECK(exactly(o.exp(point(0.0)), 1.0));
  CHECK(exactly(o.exp2(point(-3.0)), 0.125));
  CHECK(exactly(o.log(point(1.0)), 0.0));
  CHECK(exactly(o.log2(point(0.25)), -2.0));
  CHECK(exactly(o.pow(point(1.0), value(7.5, 0.1)), 1.0));
  CHECK(exactly(o.pow(value(7.5, 0.1), point(0.0)), 1.0));
  CHECK(exactly(o.pow(point(1.5), point(2.0)), 2.25));
  CHECK(exactly(o.pow(point(0.0), value(3.0, 0.5)), 0.0));
  // IEEE signs of exact zeros: 1.5 - 1.5 = +0, -0 · 3 = -0.
  CHECK(std::bit_cast<uint64_t>(o.sub(point(1.5), point(1.5)).m[0]) == 0);
  CHECK(std::signbit(o.mul(point(-0.0), point(3.0)).m[0]));
  // An inexact op does get a radius: 1/3.
  CHECK(o.div(point(1.0), point(3.0)).r[0] > 0);
  for (size_t l = 0; l < kN; ++l) CHECK(o.bad[l] == 0);
}

TEST_CASE("midpoint_radius_test: what the tier cannot bound marks the lane bad") {
  auto bad = [](auto f) {
    Lanes o;
    f(o);
    return o.bad[0] != 0;
  };
  CHECK(bad([](Lanes& o) { o.sqrt(value(0.5, 1.0)); }));                   // the interval reaches below 0
  CHECK(bad([](Lanes& o) { o.div(point(1.0), value(1.0, 2.0)); }));        // a divisor that may be 0
  CHECK(bad([](Lanes& o) { o.div(point(1.0), point(0.0)); }));             // a pole
  CHECK(bad([](Lanes& o) { o.log(value(1.0, 1.5)); }));                    // log of a value that may be <= 0
  CHECK(bad([](Lanes& o) { o.exp(value(1.0, 0.01)); }));                   // an exponent too uncertain
  CHECK(bad([](Lanes& o) { o.exp(point(-800.0)); }));                      // below the tier's range
  CHECK(bad([](Lanes& o) { o.mul(point(0x1p-600), point(0x1p-600)); }));   // underflow
  CHECK(bad([](Lanes& o) { o.add(point(0x1p1000), point(0x1p1000)); }));   // beyond 2^1000
  CHECK(bad([](Lanes& o) { o.pow(point(-2.0), point(3.0)); }));            // a negative base
  CHECK(bad([](Lanes& o) { o.abs(value(0.5, 1.0)); }));                    // |x| of an interval around 0
  CHECK(bad([](Lanes& o) { o.min(value(1.0, 0.1), value(1.05, 0.1)); }));  // an undecided comparison
  // 0 · x for x in [-r, r]: an exact zero whose sign is unknown (F_Schlick at VoH = -2^-149 and a -0
  // colour: 1 - Pow5(1 - VoH) is -5·2^-149, its midpoint 0).
  CHECK(bad([](Lanes& o) { o.mul(value(0.0, 0x1p-147), point(-0.0)); }));
  // The same ops on ground the tier can bound leave the lane good.
  CHECK_FALSE(bad([](Lanes& o) { o.sqrt(value(2.0, 1.0)); }));
  CHECK_FALSE(bad([](Lanes& o) { o.div(point(1.0), value(3.0, 2.0)); }));
  CHECK_FALSE(bad([](Lanes& o) { o.min(value(1.0, 0.01), value(1.05, 0.01)); }));
  CHECK_FALSE(bad([](Lanes& o) { o.mul(value(2.0, 0.1), point(-0.0)); }));
  // Comparisons: decided, equal points, undecided.
  Lanes o;
  CHECK(o.lt(value(1.0, 0.01), value(1.05, 0.01))[0] == Lanes::kTrue);
  CHECK(o.lt(value(1.05, 0.01), value(1.0, 0.01))[0] == Lanes::kFalse);
  CHECK(o.lt(point(1.0), point(1.0))[0] == Lanes::kFalse);
  CHECK(o.le(point(1.0), point(1.0))[0] == Lanes::kTrue);
  CHECK(o.eq(point(1.0), point(1.0))[0] == Lanes::kTrue);
  CHECK(o.eq(value(1.0, 0.1), point(1.0))[0] == Lanes::kUnknown);
  CHECK(o.ne(point(1.0), point(2.0))[0] == Lanes::kTrue);
}

TEST_CASE("midpoint_radius_test: the rounding verdict") {
  float f;
  double d;
  auto rounds = [&](double m, double r, bool need_double = false) {
    return verify::round_midrad(m, r, f, d, need_double);
  };
  // A point is the exact value: 1 + 2^-24 is the midpoint between 1 and 1 + 2^-23 and ties to even.
  CHECK(rounds(1 + 0x1p-24, 0));
  CHECK(f == 1.0f);
  // Any width around that midpoint leaves the rounding open; off the midpoint it decides.
  CHECK_FALSE(rounds(1 + 0x1p-24, 0x1p-60));
  CHECK(rounds(1 + 0x1p-25, 0x1p-60));
  CHECK(f == 1.0f);
  CHECK(rounds(1 + 0x1p-24 + 0x1p-40, 0x1p-60));
  CHECK(f == 1.0f + 0x1p-23f);
  // Below half the smallest subnormal: a zero with the value's sign, unless the sign is open.
  CHECK(rounds(-0x1p-200, 0x1p-210));
  CHECK(std::bit_cast<uint32_t>(f) == 0x80000000u);
  CHECK(rounds(0x1p-200, 0x1p-210));
  CHECK(std::bit_cast<uint32_t>(f) == 0u);
  CHECK_FALSE(rounds(0x1p-200, 0x1p-199));
  // Beyond float: +inf.
  CHECK(rounds(0x1p200, 0x1p150));
  CHECK(f == INFINITY);
  // A double for fractional-ULP reports needs a radius under 2^-17 ulp (2^-40 at 1).
  CHECK_FALSE(rounds(1.25, 0x1p-30, true));
  CHECK(rounds(1.25, 0x1p-30, false));
  CHECK(rounds(1.25, 0x1p-42, true));
  CHECK(d == 1.25);
}

TEST_CASE("midpoint_radius_test: on every term's own inputs the tier decides most samples, each to MPFR's value") {
  size_t decided = 0, total = 0;
  for (spec::Profile p : spec::kProfiles) {
    const auto terms = spec::terms_in_profile(p);
    const spec::TracedModule tm = spec::trace_terms(terms);
    for (size_t k = 0; k < terms.size(); ++k) {
      const uint32_t fn = tm.term_functions[k];
      const int w = tm.module.at(fn).result_type.width;
      verify::InputOptions io;
      io.random = 700, io.seed = 11, io.max_extremes = 200;
      const verify::InputSet in = verify::generate_inputs(terms[k]->info, io);
      verify::ExactReference ref(tm.module), mpfr(tm.module);
      std::vector<std::vector<float>> out(w, std::vector<float>(in.n));
      ref.evaluate_range(fn, in.streams, 0, in.n, out, nullptr);
      decided += ref.midrad_path(), total += in.n;
      size_t differ = 0;
      std::vector<float> args(in.streams.size());
      for (size_t i = 0; i < in.n; ++i) {
        for (size_t s = 0; s < args.size(); ++s) args[s] = in.streams[s][i];
        const verify::ExactResult e = mpfr.evaluate_mpfr(fn, args);
        for (int c = 0; c < w; ++c) differ += !test::same_value_bits(e.value[c], out[c][i]);
      }
      CHECK_MESSAGE(differ == 0, terms[k]->info.key());
    }
  }
  MESSAGE("midpoint-radius tier decided " << decided << " of " << total << " samples");
  CHECK(decided > total * 3 / 4);
}
