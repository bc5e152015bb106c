// verify/stability/sweep.cpp — the sweep of sweep.h: stiff inputs, hazards, regions.
#include "verify/stability/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/ulp.h"
#include "verify/run/input_generator.h"
#include "verify/stability/singular_points.h"

namespace brdf::verify {
namespace {

// The flattened domain [lo, hi] of each input.
struct Axis {
  const spec::ParamInfo* param;
  float lo, hi;
};

std::vector<Axis> axes(const spec::TermInfo& info) {
  std::vector<Axis> out;
  for (const spec::ParamInfo& p : info.params)
    for (int c = 0; c < p.type.width; ++c) out.push_back({&p, p.domain.lo, p.domain.hi});
  return out;
}

std::string where(float x, const Axis& a) {
  if (std::isnan(x)) return "nan";
  if (x < a.lo) return "below";
  if (x > a.hi) return "above";
  const double near = std::ldexp(static_cast<double>(a.hi) - a.lo, -10);
  if (x - static_cast<double>(a.lo) <= near) return "low end";
  if (static_cast<double>(a.hi) - x <= near) return "high end";
  return "inside";
}

// Per parameter, where its components lie ("low end", or "inside|low end" for a colour with components in both).
std::vector<std::string> places(const spec::TermInfo& info, const std::vector<std::string>& at) {
  std::vector<std::string> out;
  size_t i = 0;
  for (const spec::ParamInfo& p : info.params) {
    std::vector<std::string> seen(at.begin() + i, at.begin() + i + p.type.width);
    i += p.type.width;
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    out.push_back(fmt::format("{}", fmt::join(seen, "|")));
  }
  return out;
}

// The three base points singular points are searched from: the middle of every domain, every low end,
// every high end (a unit vector stays (0, 0, 1)); each on the half grid when |half|.
std::vector<std::vector<float>> bases(const spec::TermInfo& info, bool half) {
  std::vector<std::vector<float>> out(3);
  auto put = [&](size_t k, float x) { out[k].push_back(half ? round_to_half(x) : x); };
  for (const spec::ParamInfo& p : info.params)
    for (int c = 0; c < p.type.width; ++c) {
      const bool unit = p.domain.kind == spec::Domain::UnitVector;
      put(0, unit ? (c == 2 ? 1.0f : 0.0f) : (p.domain.lo + p.domain.hi) / 2);
      put(1, unit ? (c == 2 ? 1.0f : 0.0f) : p.domain.lo);
      put(2, unit ? (c == 2 ? 1.0f : 0.0f) : p.domain.hi);
    }
  return out;
}

std::optional<FindingKind> hazard(float v, const spec::OutputRange& range, uint64_t ulp, uint32_t budget) {
  if (std::isnan(v)) return FindingKind::Nan;
  if (std::isinf(v)) return FindingKind::Inf;
  if (v < range.lo) return range.lo == 0 ? FindingKind::Negative : FindingKind::Range;
  if (v > range.hi) return FindingKind::Range;
  if (ulp > budget) return FindingKind::Error;
  return std::nullopt;
}

// Whether the exact value has the hazard |k| too: then the mathematics has it, not the evaluation.
bool exact_has(FindingKind k, float exact, const spec::OutputRange& range) {
  switch (k) {
    case FindingKind::Nan: return std::isnan(exact);
    case FindingKind::Inf: return std::isinf(exact);
    case FindingKind::Negative:
    case FindingKind::Range: return exact < range.lo || exact > range.hi;
    case FindingKind::Error:
    case FindingKind::Device: return false;
  }
  return false;
}

Classification classify_hazard(FindingKind k, float v, float exact, const StabilityVerdict& verdict, bool in_domain,
                               const spec::OutputRange& range) {
  if (!in_domain) return Classification::OutOfDomain;
  // Past the budget: the formula's fault where its error exceeds what a backward-stable evaluation reaches,
  // else the mathematics' (its conditioning explains the error).
  if (k == FindingKind::Error) return verdict.unstable ? Classification::Unstable : Classification::IllConditioned;
  if (!exact_has(k, exact, range)) return Classification::Unstable;  // the evaluation made it
  (void)v;
  return k == FindingKind::Nan || k == FindingKind::Inf ? Classification::IllConditioned : Classification::Model;
}

int severity(Classification c) {
  switch (c) {
    case Classification::Unstable: return 0;
    case Classification::IllConditioned: return 1;
    case Classification::Model: return 2;
    case Classification::Device: return 3;
    case Classification::OutOfDomain: return 4;
    case Classification::None: return 5;
  }
  return 5;
}

// fp32's unit roundoff 2^-24, or half's 2^-11 (fp16; relaxed swept as fp16).
StabilityLimits limits_for(spec::Precision p, StabilityLimits limits) {
  limits.unit_roundoff = p == spec::Precision::Fp32 ? std::ldexp(1.0, -24) : std::ldexp(1.0, -11);
  return limits;
}

}  // namespace

std::string_view to_string(FindingKind k) {
  switch (k) {
    case FindingKind::Nan: return "nan";
    case FindingKind::Inf: return "inf";
    case FindingKind::Negative: return "negative";
    case FindingKind::Range: return "range";
    case FindingKind::Error: return "error";
    case FindingKind::Device: return "device";
  }
  return "?";
}

std::vector<Finding> sweep_term(const spec::Term& term, const SweepOptions& options) {
  const spec::TermInfo& info = term.info;
  const bool half = options.precision != spec::Precision::Fp32;
  InputOptions io;
  io.random = 0;
  io.max_extremes = options.max_extremes;
  io.half = half;
  const InputSet set = generate_inputs(info, io);
  std::vector<std::vector<float>> rows;
  for (size_t i = 0; i < set.n; ++i) {
    std::vector<float> r;
    for (const std::vector<float>& s : set.streams) r.push_back(s[i]);
    rows.push_back(std::move(r));
  }
  for (const std::vector<float>& b : bases(info, half))
    for (SingularPoint& p : singular_points(term, b)) {
      if (half)
        for (float& x : p.args) x = round_to_half(x);
      rows.push_back(std::move(p.args));
    }
  return sweep_samples(term, rows, options);
}

std::vector<Finding> sweep_samples(const spec::Term& term, const std::vector<std::vector<float>>& rows,
                                   const SweepOptions& options) {
  const spec::TermInfo& info = term.info;
  ir::Module m;
  const uint32_t fn = term.trace(m);
  const std::vector<Axis> ax = axes(info);
  const std::vector<std::string> names = stream_names(info);
  const bool half = options.precision != spec::Precision::Fp32;
  const StabilityLimits limits = limits_for(options.precision, options.limits);

  // The computed values: the C++ target's float semantics, or its brdf::half ones (every row at once).
  std::vector<std::vector<float>> half_values;
  if (half) {
    std::vector<std::vector<float>> streams(ax.size(), std::vector<float>(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i)
      for (size_t k = 0; k < ax.size(); ++k) streams[k][i] = rows[i][k];
    half_values = ir::evaluate_half_streams(m, fn, streams, rows.size());
  }
  ir::FloatEvaluator fe(m);
  ir::DualEvaluator de(m);
  ExactReference exact(m);
  const uint64_t ops = rounding_operations(m, fn);
  std::map<std::tuple<int, int, std::vector<std::string>>, Finding> regions;
  for (size_t row = 0; row < rows.size(); ++row) {
    const std::vector<float>& args = rows[row];
    std::vector<float> got;
    if (half)
      for (const std::vector<float>& c : half_values) got.push_back(c[row]);
    else
      got = ir::evaluate_float(fe, fn, args);
    ExactResult want = exact.evaluate(fn, args);
    // On the half grid the exact value is the nearest half to its correctly rounded float (as the conformance
    // run counts half ULPs: verify/numbers/ulp.h).
    if (half)
      for (float& v : want.value) v = round_to_half(v);
    const std::vector<Condition> cond = condition_numbers(de, fn, info, args);
    bool in_domain = true;
    for (size_t k = 0, a = 0; k < info.params.size(); a += info.params[k].type.width, ++k)
      in_domain = in_domain && verify::in_domain(info.params[k], &args[a]);
    for (int c = 0; c < static_cast<int>(got.size()); ++c) {
      const uint64_t ulp = ulp_distance(got[c], want.value[c], half);
      const std::optional<FindingKind> k = hazard(got[c], info.output, ulp, info.ulp_budget);
      if (!k) continue;
      const StabilityVerdict v = classify(got[c], want.value[c], cond[c], ops, in_domain, limits, half);
      const Classification cls = classify_hazard(*k, got[c], want.value[c], v, in_domain, info.output);
      // Out of domain, one region per kind; in domain, by where each input lies.
      std::vector<std::string> at;
      for (size_t i = 0; i < args.size(); ++i) at.push_back(where(args[i], ax[i]));
      const std::vector<std::string> key =
          cls == Classification::OutOfDomain ? std::vector<std::string>{} : places(info, at);
      auto [it, fresh] = regions.try_emplace({static_cast<int>(*k), static_cast<int>(cls), key});
      Finding& f = it->second;
      if (fresh) {
        f = Finding{info.key(), *k, cls, names, args, args, args, key, {}};
        if (!key.empty())
          for (const spec::ParamInfo& p : info.params) f.params.push_back(p.name);
      } else {
        for (size_t i = 0; i < args.size(); ++i)
          f.lo[i] = std::min(f.lo[i], args[i]), f.hi[i] = std::max(f.hi[i], args[i]);
      }
      ++f.samples;  // (per hazardous component: a colour's three count three)
      if (f.members.empty() || f.members.back() != args) f.members.push_back(args);
      if (fresh || ulp > f.ulp) {
        f.inputs = args, f.component = c, f.value = got[c], f.exact = want.value[c], f.ulp = ulp;
        f.condition = cond[c].renderer;
      }
    }
  }
  std::vector<Finding> out;
  for (auto& [key, f] : regions) out.push_back(std::move(f));
  std::stable_sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) {
    return std::pair(severity(a.classification), -static_cast<int64_t>(a.samples)) <
           std::pair(severity(b.classification), -static_cast<int64_t>(b.samples));
  });
  return out;
}

std::string describe(const Finding& f) {
  std::vector<std::string> worst;
  for (size_t i = 0; i < f.names.size(); ++i) worst.push_back(fmt::format("{}={}", f.names[i], f.inputs[i]));
  std::vector<std::string> region = f.where;
  for (size_t i = 0; i < region.size() && i < f.params.size(); ++i) region[i] = f.params[i] + " " + region[i];
  if (region.empty()) region.push_back("inputs outside the declared domain");
  const std::string condition = std::isnan(f.condition) ? "none" : fmt::format("{:.3g}", f.condition);
  return fmt::format("{}: {}, {}, {} sample{}: {}; worst {}: value {} exact {} ({} ulp, condition {}){}", f.term,
                     to_string(f.kind), to_string(f.classification), f.samples, f.samples == 1 ? "" : "s",
                     fmt::join(region, ", "), fmt::join(worst, " "), f.value, f.exact,
                     f.ulp == UINT64_MAX ? std::string("max") : std::to_string(f.ulp), condition,
                     f.stable_variant.empty() ? std::string() : "; stable there: " + f.stable_variant);
}

}  // namespace brdf::verify
