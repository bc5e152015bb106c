// verify/numbers/mpfr_ops.h — the exact semantics of the IR's ops over MPFR: an owned mpfr_t (Mpfr),
// correct rounding to float and double, and the Ops policy that the exact reference's last tier runs.
#pragma once
#include <mpfr.h>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace brdf::verify {

// An owned mpfr_t. Default-constructed it is empty (no limbs; only assignable); copies keep the
// source's precision.
class Mpfr {
 public:
  Mpfr() = default;
  explicit Mpfr(mpfr_prec_t precision) : init_(true) { mpfr_init2(x_, precision); }
  Mpfr(const Mpfr& o) : init_(o.init_) {
    if (!init_) return;
    mpfr_init2(x_, mpfr_get_prec(o.x_));
    mpfr_set(x_, o.x_, MPFR_RNDN);
  }
  Mpfr(Mpfr&& o) noexcept : init_(o.init_) {
    x_[0] = o.x_[0];
    o.init_ = false;
  }
  Mpfr& operator=(const Mpfr& o) {
    if (this == &o) return *this;
    if (!o.init_) {
      if (init_) mpfr_clear(x_);
      init_ = false;
    } else {
      const mpfr_prec_t p = mpfr_get_prec(o.x_);
      if (!init_)
        mpfr_init2(x_, p);
      else if (mpfr_get_prec(x_) != p)
        mpfr_set_prec(x_, p);
      init_ = true;
      mpfr_set(x_, o.x_, MPFR_RNDN);
    }
    return *this;
  }
  Mpfr& operator=(Mpfr&& o) noexcept {
    std::swap(x_[0], o.x_[0]);
    std::swap(init_, o.init_);
    return *this;
  }
  ~Mpfr() {
    if (init_) mpfr_clear(x_);
  }

  mpfr_ptr get() { return x_; }
  mpfr_srcptr get() const { return x_; }
  bool empty() const { return !init_; }

 private:
  mpfr_t x_{};
  bool init_ = false;
};

// Correct rounding of an MPFR value: to float (subnormals and overflow as IEEE binary32) and to double.
inline float round_to_float(const Mpfr& x) { return mpfr_get_flt(x.get(), MPFR_RNDN); }
inline double round_to_double(const Mpfr& x) { return mpfr_get_d(x.get(), MPFR_RNDN); }

// Exact semantics: + − × (and neg, abs) exact while the result fits in kExactBits bits, every other op (and
// those beyond) correctly rounded to |precision| bits. |inexact| is sticky: false after a run means no op rounded, so
// the result is the exact value. min/max/clamp/saturate follow the C++ target (min(x, y) = y < x ? y : x); lerp = a +
// (b − a)·t; rsqrt = 1/sqrt (rsqrt(±0) = ±inf, as 1/sqrt(±0)); NaN where the math is undefined.
struct MpfrOps {
  using T = Mpfr;
  using B = bool;
  mpfr_prec_t precision = 256;
  bool inexact = false;

  // One correctly rounded operation |f(result)| into a fresh value, noting whether it rounded. A result
  // beyond MPFR's exponent range (2^±2^30: e^(−10^30)) keeps the extreme magnitude and its sign instead
  // of becoming ±0 or ±inf, so it still behaves as the nonzero, finite value it is.
  template <class F>
  Mpfr op(F f) {
    return op_at(precision, f);
  }
  template <class F>
  Mpfr op_at(mpfr_prec_t bits, F f) {
    Mpfr r(bits);
    const int t = f(r.get());
    if (t == 0) return r;
    inexact = true;
    if (mpfr_zero_p(r.get())) {
      mpfr_set_zero(r.get(), t < 0 ? 1 : -1);
      t < 0 ? mpfr_nextabove(r.get()) : mpfr_nextbelow(r.get());
    } else if (mpfr_inf_p(r.get())) {
      mpfr_signbit(r.get()) ? mpfr_nextabove(r.get()) : mpfr_nextbelow(r.get());
    }
    return r;
  }
  // + − × and neg/abs keep every bit while the exact result fits in kExactBits: rounded at |precision|,
  // 1 + 2^-298 is 1 at both of Ziv's precisions, so a later cancellation (F_Fresnel's n² + VoH² − 1 at
  // VoH = 2^-149) gives a wrong float that both runs agree on.
  static constexpr mpfr_prec_t kExactBits = 2048;
  // The bits an exact sum needs (0 when it is special: a zero, inf or NaN operand).
  static mpfr_prec_t sum_bits(const Mpfr& a, const Mpfr& b) {
    const bool ra = mpfr_regular_p(a.get()), rb = mpfr_regular_p(b.get());
    if (!ra || !rb) return ra ? mpfr_min_prec(a.get()) : rb ? mpfr_min_prec(b.get()) : 0;
    const mpfr_exp_t ea = mpfr_get_exp(a.get()), eb = mpfr_get_exp(b.get());
    const mpfr_exp_t low = std::min(ea - static_cast<mpfr_exp_t>(mpfr_min_prec(a.get())),
                                    eb - static_cast<mpfr_exp_t>(mpfr_min_prec(b.get())));
    return static_cast<mpfr_prec_t>(std::max(ea, eb) + 1 - low);  // (+1: the carry)
  }
  static mpfr_prec_t product_bits(const Mpfr& a, const Mpfr& b) {
    return mpfr_min_prec(a.get()) + mpfr_min_prec(b.get());
  }
  // The precision of an op that is exact when |bits| fit, else the working precision.
  mpfr_prec_t exact_or_working(mpfr_prec_t bits) const {
    return bits > precision && bits <= kExactBits ? bits : precision;
  }
  // The float value of the literal (exact: precision >= 24).
  Mpfr constant(float v) {
    return op([&](mpfr_ptr r) { return mpfr_set_flt(r, v, MPFR_RNDN); });
  }
  static bool bool_constant(bool v) { return v; }
#define BRDF_MPFR_OP1(name, call)                                       \
  Mpfr name(const Mpfr& a) {                                            \
    return op([&](mpfr_ptr r) { return call(r, a.get(), MPFR_RNDN); }); \
  }
#define BRDF_MPFR_OP2(name, call)                                                \
  Mpfr name(const Mpfr& a, const Mpfr& b) {                                      \
    return op([&](mpfr_ptr r) { return call(r, a.get(), b.get(), MPFR_RNDN); }); \
  }
  Mpfr neg(const Mpfr& a) {
    return op_at(std::max(precision, mpfr_get_prec(a.get())),
                 [&](mpfr_ptr r) { return mpfr_neg(r, a.get(), MPFR_RNDN); });
  }
  Mpfr abs(const Mpfr& a) {
    return op_at(std::max(precision, mpfr_get_prec(a.get())),
                 [&](mpfr_ptr r) { return mpfr_abs(r, a.get(), MPFR_RNDN); });
  }
  Mpfr add(const Mpfr& a, const Mpfr& b) {
    return op_at(exact_or_working(sum_bits(a, b)),
                 [&](mpfr_ptr r) { return mpfr_add(r, a.get(), b.get(), MPFR_RNDN); });
  }
  Mpfr sub(const Mpfr& a, const Mpfr& b) {
    return op_at(exact_or_working(sum_bits(a, b)),
                 [&](mpfr_ptr r) { return mpfr_sub(r, a.get(), b.get(), MPFR_RNDN); });
  }
  Mpfr mul(const Mpfr& a, const Mpfr& b) {
    return op_at(exact_or_working(product_bits(a, b)),
                 [&](mpfr_ptr r) { return mpfr_mul(r, a.get(), b.get(), MPFR_RNDN); });
  }
  BRDF_MPFR_OP2(div, mpfr_div)
  BRDF_MPFR_OP1(sqrt, mpfr_sqrt)
  BRDF_MPFR_OP2(pow, mpfr_pow)
  BRDF_MPFR_OP1(exp, mpfr_exp)
  BRDF_MPFR_OP1(exp2, mpfr_exp2)
  BRDF_MPFR_OP1(log, mpfr_log)
  BRDF_MPFR_OP1(log2, mpfr_log2)
#undef BRDF_MPFR_OP2
#undef BRDF_MPFR_OP1
  Mpfr rcp(const Mpfr& a) {
    return op([&](mpfr_ptr r) { return mpfr_ui_div(r, 1, a.get(), MPFR_RNDN); });
  }
  // mpfr_rec_sqrt(-0) is +inf; 1/sqrt(-0) = 1/-0 = -inf, as the targets compute it.
  Mpfr rsqrt(const Mpfr& a) {
    if (mpfr_zero_p(a.get())) return rcp(a);
    return op([&](mpfr_ptr r) { return mpfr_rec_sqrt(r, a.get(), MPFR_RNDN); });
  }
  static bool lt(const Mpfr& a, const Mpfr& b) { return mpfr_less_p(a.get(), b.get()); }
  static bool le(const Mpfr& a, const Mpfr& b) { return mpfr_lessequal_p(a.get(), b.get()); }
  static bool eq(const Mpfr& a, const Mpfr& b) { return mpfr_equal_p(a.get(), b.get()); }
  static bool ne(const Mpfr& a, const Mpfr& b) { return !mpfr_equal_p(a.get(), b.get()); }
  static Mpfr select(bool c, const Mpfr& a, const Mpfr& b) { return c ? a : b; }
  static Mpfr min(const Mpfr& a, const Mpfr& b) { return lt(b, a) ? b : a; }
  static Mpfr max(const Mpfr& a, const Mpfr& b) { return lt(a, b) ? b : a; }
  Mpfr clamp(const Mpfr& x, const Mpfr& lo, const Mpfr& hi) { return min(max(x, lo), hi); }
  Mpfr saturate(const Mpfr& x) { return clamp(x, constant(0.0f), constant(1.0f)); }
  Mpfr lerp(const Mpfr& a, const Mpfr& b, const Mpfr& t) { return add(a, mul(sub(b, a), t)); }
};

}  // namespace brdf::verify
