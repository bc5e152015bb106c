// verify/run/deviation_waiver.cpp — the raised interval of one sample (an interval Ops policy whose exp and
// exp2 widen where an entry's range meets the operand), and the split of a backend's failures into waived
// and failing.
#include "verify/run/deviation_waiver.h"

#include <algorithm>
#include <cmath>

#include "gen/ir/evaluator.h"

namespace brdf::verify {
namespace {

// VulkanIntervalOps with exp and exp2 widened by the entries: the plain interval of the whole operand,
// joined with the raised interval of the floats of the operand inside each entry's range. Both are sound
// for their part of the operand (the device computed one float of it, and is held to the plain bound
// outside the range and to the raised one inside), and their hull is the allowed set. (pow, inherited
// from exp2 in VulkanIntervalOps, keeps calling the plain exp2: see the header.)
struct DeviationIntervalOps : VulkanIntervalOps {
  const std::vector<DeviceDeviation>* entries = nullptr;
  std::vector<char>* engaged = nullptr;

  T exp(const T& a) const { return widen(ir::Op::Exp, a, VulkanIntervalOps::exp(a)); }
  T exp2(const T& a) const { return widen(ir::Op::Exp2, a, VulkanIntervalOps::exp2(a)); }

  T widen(ir::Op op, const T& a, T r) const {
    if (a.any || r.any) return r;
    for (size_t k = 0; k < entries->size(); ++k) {
      const DeviceDeviation& d = (*entries)[k];
      if (d.op != op) continue;
      // The range's ends are floats (the nearest to what the entry says: device_deviation.h).
      const float lo = std::max(a.lo, static_cast<float>(d.lo)), hi = std::min(a.hi, static_cast<float>(d.hi));
      if (!(lo <= hi)) continue;  // the operand does not meet the range
      (*engaged)[k] = 1;
      const T piece{lo, hi, false};
      const T raised = op == ir::Op::Exp ? exp_beyond_bound(piece, d.excess_ulp, *this)
                                         : exp2_beyond_bound(piece, d.excess_ulp, *this);
      r = hull(r, raised);
    }
    return r;
  }
};

template <class Ops>
std::vector<FloatInterval> evaluate_one(const ir::Module& m, uint32_t fn, std::span<const float> inputs, Ops ops) {
  using Ev = ir::Evaluator<Ops>;
  const ir::Function& f = m.at(fn);
  Ev ev(m, ops);
  std::vector<typename Ev::V> args(f.params.size());
  size_t at = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c) {
      internal_check(at < inputs.size()) << f.name << ": fewer inputs than parameter components";
      args[p].c[c] = input_interval(inputs[at++], ops);
    }
  internal_check(at == inputs.size()) << f.name << ": more inputs than parameter components";
  const typename Ev::V r = ev.run(fn, args);
  return {r.c.begin(), r.c.begin() + f.result_type.width};
}

bool reaches_op(const ir::Module& m, uint32_t fn, const std::vector<DeviceDeviation>& entries,
                std::vector<char>& seen) {
  if (seen[fn]) return false;
  seen[fn] = 1;
  const ir::Graph& g = m.at(fn).graph;
  for (size_t i = 0; i < g.size(); ++i) {
    const ir::Node& n = g.node(static_cast<ir::NodeId>(i));
    if (n.op == ir::Op::Call && reaches_op(m, n.aux, entries, seen)) return true;
    for (const DeviceDeviation& d : entries)
      if (d.op == n.op) return true;
  }
  return false;
}

}  // namespace

DeviationWaivers::DeviationWaivers(const std::vector<DeviceDeviation>& entries, const DeviceInfo& device) {
  for (const DeviceDeviation& d : entries)
    if (applies_to(d, device)) entries_.push_back(d);
}

DeviationWaivers DeviationWaivers::of(std::vector<DeviceDeviation> entries) {
  DeviationWaivers w;
  w.entries_ = std::move(entries);
  return w;
}

bool DeviationWaivers::reaches(const ir::Module& m, uint32_t fn) const {
  if (entries_.empty()) return false;
  std::vector<char> seen(m.size(), 0);
  return reaches_op(m, fn, entries_, seen);
}

std::vector<FloatInterval> DeviationWaivers::widened_interval(const ir::Module& m, uint32_t fn,
                                                              std::span<const float> inputs,
                                                              std::vector<char>& engaged) const {
  engaged.assign(entries_.size(), 0);
  DeviationIntervalOps ops;
  ops.entries = &entries_;
  ops.engaged = &engaged;
  return evaluate_one(m, fn, inputs, ops);
}

std::vector<FloatInterval> sample_interval(const ir::Module& m, uint32_t fn, std::span<const float> inputs) {
  return evaluate_one(m, fn, inputs, VulkanIntervalOps{});
}

namespace {
Waiver waiver_of(const DeviationWaivers& waivers, std::vector<FloatInterval> allowed,
                 const std::vector<char>& engaged) {
  Waiver w;
  w.allowed = std::move(allowed);
  for (size_t k = 0; k < engaged.size(); ++k)
    if (engaged[k]) w.entries.push_back(waivers.entries()[k]);
  return w;
}
}  // namespace

SampleVerdict judge_sample(const DeviationWaivers& waivers, const ir::Module& m, uint32_t fn, Check check,
                           uint32_t budget, std::span<const float> inputs, std::span<const float> got,
                           std::span<const float> cpp) {
  if (!sample_fails(check, budget, got, cpp, sample_interval(m, fn, inputs))) return {};
  if (check == Check::Ieee || !waivers.reaches(m, fn)) return {Verdict::Fail, {}};
  std::vector<char> engaged;
  std::vector<FloatInterval> raised = waivers.widened_interval(m, fn, inputs, engaged);
  if (sample_fails(check, budget, got, cpp, raised)) return {Verdict::Fail, {}};
  return {Verdict::Waived, waiver_of(waivers, std::move(raised), engaged)};
}

TermWaivers::TermWaivers(const DeviationWaivers& waivers, const ir::Module& m, uint32_t fn,
                         const std::vector<std::vector<float>>& inputs)
    : waivers_(waivers), module_(m), fn_(fn), inputs_(inputs), reaches_(waivers.reaches(m, fn)) {}

const TermWaivers::Raised& TermWaivers::raised(size_t sample) {
  auto it = memo_.find(sample);
  if (it != memo_.end()) return it->second;
  std::vector<float> row;
  for (const std::vector<float>& s : inputs_) row.push_back(s[sample]);
  Raised r;
  r.allowed = waivers_.widened_interval(module_, fn_, row, r.engaged);
  return memo_.emplace(sample, std::move(r)).first->second;
}

TermWaivers::Outcome TermWaivers::apply(Check check, uint32_t budget, const std::vector<std::vector<float>>& got,
                                        const ScanReference& ref, size_t max_failures, ScanResult& scan) {
  Outcome out;
  if (!reaches_ || check == Check::Ieee || scan.failures == 0) return out;
  ScanResult all;  // every failing sample, not only the first few
  scan_checks(check, budget, got, ref, SIZE_MAX, all);
  const size_t width = got.size();
  std::vector<float> g(width), c(width);
  scan.failures = 0, scan.failing.clear(), scan.failures_by_class = {};
  for (size_t i : all.failing) {
    for (size_t q = 0; q < width; ++q) g[q] = got[q][i], c[q] = (*ref.cpp)[q][i];
    const Raised& r = raised(i);
    if (sample_fails(check, budget, g, c, r.allowed)) {
      ++scan.failures;
      ++of(scan.failures_by_class, ref.classes ? (*ref.classes)[i] : InputClass::InDomain);
      if (scan.failing.size() < max_failures) scan.failing.push_back(i);
      continue;
    }
    ++out.waived;
    if (out.kept.size() < max_failures) {
      out.kept.push_back(waiver_of(waivers_, r.allowed, r.engaged));
      out.kept.back().sample = i;
    }
  }
  return out;
}

bool TermWaivers::covers(Check check, uint32_t budget, std::span<const float> inputs, std::span<const float> got,
                         std::span<const float> cpp) const {
  if (!reaches_ || check == Check::Ieee) return false;
  std::vector<char> engaged;
  return !sample_fails(check, budget, got, cpp, waivers_.widened_interval(module_, fn_, inputs, engaged));
}

}  // namespace brdf::verify
