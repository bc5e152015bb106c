// verify/numbers/exact_reference.h — the ground truth: a term's mathematics evaluated exactly and rounded once to
// float (nearest even, overflow to ±inf, subnormals correctly rounded). A rigorous double-interval fast
// path decides almost every sample: midpoint-radius lanes first (verify/numbers/midpoint_radius.h), endpoint
// intervals where those cannot bound, double-double values (verify/numbers/double_double.h) where cancellation
// defeats double; MPFR (Ziv's strategy) takes the rest.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "gen/ir/evaluator.h"
#include "gen/ir/lanes.h"
#include "verify/numbers/double_double.h"
#include "verify/numbers/double_interval.h"
#include "verify/numbers/midpoint_radius.h"
#include "verify/numbers/mpfr_ops.h"

namespace brdf::verify {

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
