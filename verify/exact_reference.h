// verify/exact_reference.h — the ground truth: a term's mathematics evaluated exactly and rounded once to
// float (nearest even, overflow to ±inf, subnormals correctly rounded). A rigorous double-interval fast
// path decides almost every sample: midpoint-radius lanes first (verify/midpoint_radius.h), endpoint
// intervals where those cannot bound, double-double values (verify/double_double.h) where cancellation
// defeats double; MPFR (Ziv's strategy) takes the rest.
#pragma once
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "gen/ir/evaluator.h"
#include "gen/ir/lanes.h"
#include "verify/double_double.h"
#include "verify/midpoint_radius.h"

namespace brdf::verify {

// ---- Exact: MPFR ----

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

// ---- Fast and rigorous: double intervals ----

// A closed interval of extended reals that contains the exact value; two NaN ends mean "certainly NaN",
// one NaN end "maybe NaN".
// Zero ends carry sign knowledge: a point's sign is its bits ([-0, +0] is a zero of unknown sign); in a
// wider interval a lower end +0 (upper end -0) says the exact value is certainly not 0 — say e^-10^5,
// below every double — and a lower end -0 (upper end +0) says nothing.
struct Interval {
  double lo = 0, hi = 0;
};

enum class Tri : uint8_t { False, True, Unknown };

// Outward-rounded double interval arithmetic without touching the rounding mode: + − × ÷ sqrt find the
// sign of their rounding error exactly (TwoSum, FMA residuals), so each end is the directed rounding and
// exact operations stay exact points; far from the normal range they step one ulp outward instead.
// exp, exp2, log, log2 and pow call libm (glibc: < 1 ulp) and widen 2 ulps each way, except at their
// exact points (±inf, exp(0), exp2(k), log(1), log2(2^k), pow(x, 0), pow(1, y), pow(x, 1), pow(x, ±inf),
// pow(+0, y)). Certain NaNs (sqrt(-1), 0/0, NaN inputs) are decided here too; a value that may or may
// not be NaN is not. A comparison it cannot decide is Unknown; a select on Unknown sets |undecided|.
struct DoubleIntervalOps {
  using T = Interval;
  using B = Tri;
  bool undecided = false;

  static Interval constant(float v) { return {v, v}; }
  static Tri bool_constant(bool v) { return v ? Tri::True : Tri::False; }
  static Interval neg(Interval a) { return {-a.hi, -a.lo}; }  // keeps the zero-end encoding
  static Interval add(Interval a, Interval b);
  static Interval sub(Interval a, Interval b) { return add(a, neg(b)); }
  static Interval mul(Interval a, Interval b);
  static Interval div(Interval a, Interval b);
  // A comparison with NaN is false (Ne: true): certain for a certain NaN, Unknown for a maybe.
  static Tri nan_compare(Interval a, Interval b) {
    const bool certain = (a.lo != a.lo && a.hi != a.hi) || (b.lo != b.lo && b.hi != b.hi);
    return certain ? Tri::False : Tri::Unknown;
  }
  static Tri lt(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    return a.hi < b.lo ? Tri::True : a.lo >= b.hi ? Tri::False : Tri::Unknown;
  }
  static Tri le(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    return a.hi <= b.lo ? Tri::True : a.lo > b.hi ? Tri::False : Tri::Unknown;
  }
  static Tri eq(Interval a, Interval b) {
    if (!(a.lo <= a.hi && b.lo <= b.hi)) return nan_compare(a, b);
    if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) return Tri::True;
    return a.hi < b.lo || b.hi < a.lo ? Tri::False : Tri::Unknown;
  }
  static Tri ne(Interval a, Interval b) {
    const Tri e = eq(a, b);
    return e == Tri::Unknown ? e : e == Tri::True ? Tri::False : Tri::True;
  }
  Interval select(Tri c, Interval a, Interval b) {
    if (c == Tri::Unknown) undecided = true;
    return c == Tri::False ? b : a;
  }
  static Interval min(Interval a, Interval b);
  static Interval max(Interval a, Interval b);
  static Interval clamp(Interval x, Interval lo, Interval hi) { return min(max(x, lo), hi); }
  static Interval saturate(Interval x) { return clamp(x, {0.0, 0.0}, {1.0, 1.0}); }
  static Interval abs(Interval a);
  static Interval sqrt(Interval a);
  static Interval rsqrt(Interval a) { return div({1.0, 1.0}, sqrt(a)); }
  static Interval rcp(Interval a) { return div({1.0, 1.0}, a); }
  static Interval pow(Interval a, Interval b);
  static Interval exp(Interval a);
  static Interval exp2(Interval a);
  static Interval log(Interval a);
  static Interval log2(Interval a);
  static Interval lerp(Interval a, Interval b, Interval t) { return add(a, mul(sub(b, a), t)); }
};

// ---- The reference ----

struct ExactResult {
  std::array<float, 4> value{};          // the correctly rounded float of each component (NaN: quiet, +)
  std::array<double, 4> value_double{};  // the exact value rounded to double (see evaluate_streams_double)
  int width = 0;
  bool fast = false;  // decided by the interval path
};

// Thread safety: one instance per thread. An instance holds evaluators and counters and is not safe to
// share; separate instances over the same (unchanging) Module may run concurrently: the fast path uses no
// global state (it needs the default FP environment: round to nearest, no FTZ/DAZ), and MPFR keeps its
// state thread-local in a thread-safe build (Debian's is; thread_safe() says).
class ExactReference {
 public:
  // |precision|: where MPFR starts. Every inexact MPFR result is confirmed at twice the precision (Ziv),
  // so this sets only the cost: 128 bits decides most samples in two cheap runs (128, 256).
  explicit ExactReference(const ir::Module& m, mpfr_prec_t precision = 128)
      : module_(m),
        precision_(precision),
        fast_(m),
        fast_lanes_(m),
        midrad_(m),
        dd_(m),
        exact_(m, MpfrOps{precision, false}) {
    if (precision < 24) internal_check(false) << "exact reference: precision " << precision << " is below float's";
  }

  // Function |fn| on one sample of flattened float arguments (a float3 parameter takes three floats).
  // The fast path answers when both ends of every component's interval round to the same float (then
  // that float is the correctly rounded exact value) and the interval is narrow (under 2^-16 of that
  // float's ulp, so value_double is good for fractional-ULP reporting); MPFR answers otherwise.
  ExactResult evaluate(uint32_t fn, std::span<const float> args) {
    check_args(fn, args.size());
    return evaluate_unchecked(fn, args);
  }

  // SoA batches, one stream per parameter component, |n| elements, one result stream per component.
  std::vector<std::vector<float>> evaluate_streams(uint32_t fn, const std::vector<std::vector<float>>& inputs,
                                                   size_t n) {
    std::vector<std::vector<float>> out;
    evaluate_streams(fn, inputs, n, out, nullptr);
    return out;
  }
  // The exact value rounded to double: from MPFR when it decided, else the interval's midpoint (within
  // 2^-17 float ulp of the exact value; when the float is ±inf, only within the interval). Same
  // computation as above.
  std::vector<std::vector<double>> evaluate_streams_double(uint32_t fn, const std::vector<std::vector<float>>& inputs,
                                                           size_t n) {
    std::vector<std::vector<float>> out;
    std::vector<std::vector<double>> out_double;
    evaluate_streams(fn, inputs, n, out, &out_double);
    return out_double;
  }
  // Both at once.
  void evaluate_streams(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t n,
                        std::vector<std::vector<float>>& out, std::vector<std::vector<double>>* out_double) {
    const int w = module_.at(fn).result_type.width;
    out.assign(w, std::vector<float>(n));
    if (out_double) out_double->assign(w, std::vector<double>(n));
    evaluate_range(fn, inputs, 0, n, out, out_double);
  }
  // Elements [begin, end) only, into |out| (and |out_double|), which already hold one stream per result
  // component of at least |end| elements: separate instances may fill disjoint ranges concurrently. The
  // fast path has two tiers, each over kLanes samples per interpretation of the graph: midpoint-radius
  // lanes over every sample, then endpoint intervals (gen/ir/lanes.h) over the samples the first could not
  // decide. Without |out_double| they need no narrow interval, only both ends rounding to the same float,
  // so MPFR runs only where the rounding itself is in doubt.
  void evaluate_range(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                      std::vector<std::vector<float>>& out, std::vector<std::vector<double>>* out_double);

  // The two paths alone (fast_path()/mpfr_path() untouched): the interval result when it decides, and
  // MPFR always.
  std::optional<ExactResult> evaluate_fast(uint32_t fn, std::span<const float> args) {
    check_args(fn, args.size());
    ExactResult out;
    return try_fast(fn, args, out) ? std::optional<ExactResult>(out) : std::nullopt;
  }
  ExactResult evaluate_mpfr(uint32_t fn, std::span<const float> args) {
    check_args(fn, args.size());
    return run_mpfr(fn, args);
  }

  // Samples decided by each path in evaluate / evaluate_streams; midrad_path() is the part of fast_path()
  // that the midpoint-radius tier decided (evaluate_range only).
  size_t fast_path() const { return fast_count_; }
  size_t midrad_path() const { return midrad_count_; }
  // The part of fast_path() the double-double tier decided (evaluate_range without |out_double|).
  size_t double_double_path() const { return dd_count_; }
  size_t mpfr_path() const { return mpfr_count_; }
  // MPFR samples whose first precision was inexact, so a doubled precision had to confirm the rounding.
  size_t mpfr_retries() const { return retry_count_; }

  // Whether separate instances may run on separate threads: MPFR was built thread-safe (TLS).
  static bool thread_safe() { return mpfr_buildopt_tls_p() != 0; }

 private:
  static constexpr mpfr_prec_t kMaxPrecisionFactor = 64;  // 128 → at most 8192 bits
  static constexpr size_t kLanes = 32;
  void check_args(uint32_t fn, size_t floats) const;
  ExactResult evaluate_unchecked(uint32_t fn, std::span<const float> args) {
    ExactResult out;
    if (try_fast(fn, args, out)) {
      ++fast_count_;
      return out;
    }
    ++mpfr_count_;
    return run_mpfr(fn, args);
  }
  bool try_fast(uint32_t fn, std::span<const float> args, ExactResult& out);
  // The fast path's verdict on one result of the interval evaluator: out.value filled, and value_double
  // within 2^-17 float ulp of the exact value where |need_double| (a narrower interval is needed then).
  bool decide_result(int width, const std::array<Interval, 4>& r, ExactResult& out, bool need_double);
  ExactResult run_mpfr(uint32_t fn, std::span<const float> args);
  // The double-double tier on one sample: true, with |out|, when it decides every component.
  bool run_double_double(uint32_t fn, std::span<const float> args, ExactResult& out);
  // The midpoint-radius tier over [begin, end): decided samples into |out|, the others' indices into
  // pending_.
  void run_midrad(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                  std::vector<std::vector<float>>& out, std::vector<std::vector<double>>* out_double);

  const ir::Module& module_;
  mpfr_prec_t precision_;
  ir::Evaluator<DoubleIntervalOps> fast_;
  ir::Evaluator<ir::Lanes<DoubleIntervalOps, kLanes>> fast_lanes_;
  ir::Evaluator<MidradLanes<kLanes>> midrad_;
  ir::Evaluator<DoubleDoubleOps> dd_;
  std::vector<ir::Value<DoubleDouble, double>> dd_args_;
  std::vector<ir::Value<MidradLanes<kLanes>::T, MidradLanes<kLanes>::B>> midrad_args_;
  std::vector<size_t> pending_;  // samples left to the endpoint tier
  std::vector<std::vector<float>> pending_inputs_;
  ir::Evaluator<MpfrOps> exact_;
  std::vector<ir::Value<Interval, Tri>> fast_args_;
  std::vector<ir::Value<Mpfr, bool>> exact_args_;
  size_t fast_count_ = 0, midrad_count_ = 0, dd_count_ = 0, mpfr_count_ = 0, retry_count_ = 0;
};

}  // namespace brdf::verify
