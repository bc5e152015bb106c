// verify/numbers/exact_reference.cpp — the reference's tiers: midpoint-radius lanes, endpoint intervals and
// double-double first, then MPFR (doubling its precision until two precisions round alike).
#include "verify/numbers/exact_reference.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>

#include "verify/numbers/ulp.h"

namespace brdf::verify {

using interval::certain_nan;
using interval::is_nan;
using interval::is_point;
using interval::nonzero;

// ---- ExactReference ----

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The float ulp at |f| (subnormals: 2^-149), as a double.
inline double float_ulp(float f) {
  const int e = std::max<int>(static_cast<int>((std::bit_cast<uint32_t>(f) >> 23) & 0xff), 1);
  return std::bit_cast<double>(static_cast<uint64_t>(e + 1023 - 150) << 52);
}
// The correctly rounded float of the exact value in |v|, if |v| decides it; with |need_double|, also a
// double within 2^-17 float ulp of the exact value (else |d| is only inside the interval).
inline bool decide(Interval v, float& f, double& d, bool need_double) {
  if (is_nan(v)) {
    f = std::numeric_limits<float>::quiet_NaN();
    d = kNaN;
    return certain_nan(v);
  }
  f = static_cast<float>(v.lo);
  if (f != static_cast<float>(v.hi)) return false;
  if (f == 0 && !is_point(v)) {  // a zero's sign: a point's bits, else the sign of a nonzero value
    if (!nonzero(v) || (v.lo < 0 && v.hi > 0)) return false;
    f = v.lo >= 0 ? 0.0f : -0.0f;
  }
  if (std::isinf(f)) {  // beyond float: the double is only for reporting
    d = std::isfinite(v.lo) && std::isfinite(v.hi) ? 0.5 * v.lo + 0.5 * v.hi : f;
    return true;
  }
  if (need_double && !(v.hi - v.lo <= float_ulp(f) * 0x1p-16)) return false;
  d = is_point(v) ? v.lo : 0.5 * v.lo + 0.5 * v.hi;
  return true;
}

size_t arg_floats(const ir::Function& f) {
  size_t k = 0;
  for (const ir::Parameter& p : f.params) k += p.type.width;
  return k;
}
}  // namespace

bool ExactReference::decide_result(int width, const std::array<Interval, 4>& r, ExactResult& out, bool need_double) {
  out.width = width;
  for (int c = 0; c < width; ++c)
    if (!decide(r[c], out.value[c], out.value_double[c], need_double)) return false;
  out.fast = true;
  return true;
}

bool ExactReference::try_fast(uint32_t fn, std::span<const float> args, ExactResult& out) {
  const ir::Function& f = module_.at(fn);
  fast_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) fast_args_[p].c[c] = {args[k], args[k]};
  fast_.ops().undecided = false;
  const ir::Value<Interval, Tri> r = fast_.run(fn, fast_args_);
  if (fast_.ops().undecided) return false;
  return decide_result(f.result_type.width, r.c, out, true);
}

void ExactReference::evaluate_range(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin,
                                    size_t end, std::vector<std::vector<float>>& out,
                                    std::vector<std::vector<double>>* out_double) {
  check_args(fn, inputs.size());
  const int w = module_.at(fn).result_type.width;
  for (const auto& s : inputs)
    if (s.size() < end) internal_check(false) << "exact reference: an input stream is shorter than " << end;
  for (int c = 0; c < w; ++c)
    if (out.size() != static_cast<size_t>(w) || out[c].size() < end || (out_double && (*out_double)[c].size() < end))
      internal_check(false) << "exact reference: an output stream is shorter than " << end;
  pending_.clear();
  run_midrad(fn, inputs, begin, end, out, out_double);
  if (pending_.empty()) return;
  // The endpoint tier over the samples left, gathered into streams of their own.
  pending_inputs_.resize(inputs.size());
  for (size_t s = 0; s < inputs.size(); ++s) {
    pending_inputs_[s].resize(pending_.size());
    for (size_t k = 0; k < pending_.size(); ++k) pending_inputs_[s][k] = inputs[s][pending_[k]];
  }
  std::vector<float> args(inputs.size());
  auto lift = [](DoubleIntervalOps& o, float x) {
    o.undecided = false;
    return Interval{x, x};
  };
  auto store = [&](size_t k, size_t lane, const auto& r) {
    const size_t i = pending_[k];
    ExactResult e;
    std::array<Interval, 4> comps{};
    for (int c = 0; c < w; ++c) comps[c] = r.c[c][lane];
    if (!fast_lanes_.ops().lane[lane].undecided && decide_result(w, comps, e, out_double != nullptr)) {
      ++fast_count_;
    } else {
      for (size_t s = 0; s < inputs.size(); ++s) args[s] = pending_inputs_[s][k];
      if (!out_double && run_double_double(fn, args, e)) {
        ++fast_count_, ++dd_count_;
      } else {
        ++mpfr_count_;
        e = run_mpfr(fn, args);
      }
    }
    for (int c = 0; c < w; ++c) out[c][i] = e.value[c];
    if (out_double)
      for (int c = 0; c < w; ++c) (*out_double)[c][i] = e.value_double[c];
  };
  ir::run_streams(fast_lanes_, fn, pending_inputs_, 0, pending_.size(), lift, store);
}

void ExactReference::run_midrad(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                                std::vector<std::vector<float>>& out, std::vector<std::vector<double>>* out_double) {
  const ir::Function& f = module_.at(fn);
  const int w = f.result_type.width;
  midrad_args_.resize(f.params.size());
  MidradLanes<kLanes>& ops = midrad_.ops();
  for (size_t base = begin; base < end; base += kLanes) {
    const size_t count = std::min(kLanes, end - base);
    ops.bad.fill(0);
    size_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p)
      for (int c = 0; c < f.params[p].type.width; ++c, ++stream) {
        MidradLanes<kLanes>::T& v = midrad_args_[p].c[c];
        for (size_t l = 0; l < kLanes; ++l) {
          const float x = inputs[stream][l < count ? base + l : begin];
          v.m[l] = x, v.r[l] = 0;
          ops.flag(l, !std::isfinite(x));
        }
      }
    const auto& r = midrad_.run(fn, midrad_args_);
    for (size_t l = 0; l < count; ++l) {
      const size_t i = base + l;
      bool ok = ops.bad[l] == 0;
      std::array<float, 4> v{};
      std::array<double, 4> d{};
      for (int c = 0; c < w && ok; ++c) ok = round_midrad(r.c[c].m[l], r.c[c].r[l], v[c], d[c], out_double != nullptr);
      if (!ok) {
        pending_.push_back(i);
        continue;
      }
      ++fast_count_, ++midrad_count_;
      for (int c = 0; c < w; ++c) out[c][i] = v[c];
      if (out_double)
        for (int c = 0; c < w; ++c) (*out_double)[c][i] = d[c];
    }
  }
}

bool ExactReference::run_double_double(uint32_t fn, std::span<const float> args, ExactResult& out) {
  const ir::Function& f = module_.at(fn);
  dd_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) {
      if (!std::isfinite(args[k])) return false;
      dd_args_[p].c[c] = {args[k], 0, 0};
    }
  DoubleDoubleOps& o = dd_.ops();
  o.bad = false;
  const ir::Value<DoubleDouble, double> r = dd_.run(fn, dd_args_);
  if (o.bad) return false;
  out.width = f.result_type.width;
  for (int c = 0; c < out.width; ++c) {
    if (!round_double_double(r.c[c], out.value[c])) return false;
    out.value_double[c] = r.c[c].hi + r.c[c].lo;
  }
  out.fast = true;
  return true;
}

ExactResult ExactReference::run_mpfr(uint32_t fn, std::span<const float> args) {
  const ir::Function& f = module_.at(fn);
  exact_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) {
      Mpfr& x = exact_args_[p].c[c];
      if (x.empty()) x = Mpfr(precision_);
      mpfr_set_flt(x.get(), args[k], MPFR_RNDN);
    }
  ExactResult out;
  out.width = f.result_type.width;
  MpfrOps& o = exact_.ops();
  // Ziv: an exact run is final; otherwise double the precision until two runs round to the same floats.
  ir::Value<Mpfr, bool> r;
  for (mpfr_prec_t p = precision_;; p *= 2) {
    o.precision = p;
    o.inexact = false;
    r = exact_.run(fn, exact_args_);
    bool same = p != precision_;
    for (int c = 0; c < out.width; ++c) {
      const float v = mpfr_nan_p(r.c[c].get()) ? std::numeric_limits<float>::quiet_NaN() : round_to_float(r.c[c]);
      // Two zeros of either sign agree: a value that rounds to zero at both precisions is exactly zero or
      // below half the smallest subnormal, where its sign may take ever more bits to settle.
      same = same &&
             (std::bit_cast<uint32_t>(v) == std::bit_cast<uint32_t>(out.value[c]) || (v == 0 && out.value[c] == 0));
      out.value[c] = v;
    }
    if (!o.inexact || same || p >= precision_ * kMaxPrecisionFactor) break;
    if (p == precision_) ++retry_count_;
  }
  for (int c = 0; c < out.width; ++c) out.value_double[c] = mpfr_nan_p(r.c[c].get()) ? kNaN : round_to_double(r.c[c]);
  return out;
}

// (internal_check builds its message stream even when it passes: kept off the per-sample path.)
void ExactReference::check_args(uint32_t fn, size_t floats) const {
  const ir::Function& f = module_.at(fn);
  if (floats != arg_floats(f))
    internal_check(false) << f.name << ": " << floats << " argument floats, " << arg_floats(f) << " expected";
}

}  // namespace brdf::verify
