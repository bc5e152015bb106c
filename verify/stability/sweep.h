// verify/stability/sweep.h — a term swept over its stiff inputs, its hazards as findings grouped into regions.
// The inputs: the verifier's extreme set (domain ends, their float neighbours, zeros of both signs,
// subnormals, the fp16 limits, combined across parameters: verify/run/input_generator.h) and the singular
// points of its guarded operands (singular_points.h) from three base points (the domain's middle, low
// ends, high ends). Each is evaluated with the C++ target's float semantics (the emitted C++), exactly
// (verify/numbers/exact_reference.h) and over dual numbers (condition.h); a sample whose result is NaN or
// ±inf, leaves the term's declared output range, or is more than the term's ULP budget from the exact value
// is a hazard, classified by classify.h. Hazards of the same kind and classification whose inputs sit in the
// same places of their domains (within 2^-10 of the domain's width from its low or high end, inside) form one
// region: one finding, with its worst sample; those with an input outside its domain form one region per kind.
//
// In fp16 (SweepOptions::precision; relaxed is swept as fp16, its narrowest legal evaluation) every input is a
// half: the extreme set is drawn on the half grid (the halves at the domain's ends and one half ULP beside
// them, the half subnormals down to 2^-24, 2^-14, 65504, signed zeros, NaN, ±inf), the singular points and
// base points are rounded to the nearest half, the term is evaluated with the emitted C++'s brdf::half
// semantics (gen/ir/half_evaluator.h), errors are half ULPs from the exact value, and the classifier takes
// the unit roundoff 2^-11 (StabilityLimits::unit_roundoff). The condition numbers come from the same dual
// evaluator at the same (half) inputs: κ is the mathematics', whatever the precision.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"
#include "verify/stability/classify.h"

namespace brdf::verify {

enum class FindingKind { Nan, Inf, Negative, Range, Error, Device };
// "nan", "inf", "negative", "range", "error", "device" (a known device deviation a run met; never the sweep's)
std::string_view to_string(FindingKind k);

struct Finding {
  std::string term;  // the key: "D_GGX(float,float)"
  FindingKind kind;
  Classification classification;
  std::vector<std::string> names;  // per flattened input: "Roughness", "H.x", ...
  std::vector<float> inputs;       // the worst sample of the region
  std::vector<float> lo, hi;       // the region: every input's range over its samples
  // Per parameter, where in its domain the region lies: "low end", "inside", "high end" ("inside|low end" for a
  // colour whose components lie in both); empty for the out-of-domain region of a kind.
  std::vector<std::string> where;
  std::vector<std::string> params;  // the parameters' names, parallel to |where|
  int component = 0;                // the result component of the worst sample
  float value = 0, exact = 0;
  uint64_t ulp = 0;
  double condition = 0;                       // κ with the renderer's input errors (condition.h)
  size_t samples = 0;                         // in the region
  std::vector<std::vector<float>> members{};  // the region's samples (flattened inputs), in sweep order
  // The stable variant of the term (spec/term.h) that is stable over this region: name_stable_variant
  // (stable_variant.h) sets it on an unstable in-domain finding; empty where there is none.
  std::string stable_variant{};
  // A device finding: which known deviation (op, input range, excess), as the run's deviation table says it,
  // and the backend that met it (empty: the sweep's, the C++ semantics).
  std::string note{}, backend{};
};

struct SweepOptions {
  size_t max_extremes = 4096;
  spec::Precision precision = spec::Precision::Fp32;
  StabilityLimits limits;  // its unit_roundoff is the precision's (sweep_term sets it)
};

// Every region of hazards of |term| (a traced spec term), most severe first: unstable, ill-conditioned,
// out-of-domain; then by samples.
std::vector<Finding> sweep_term(const spec::Term& term, const SweepOptions& options = {});

// The regions of hazards of |term| over |samples| (flattened inputs, as Finding::inputs) alone, grouped and
// ordered as sweep_term's.
std::vector<Finding> sweep_samples(const spec::Term& term, const std::vector<std::vector<float>>& samples,
                                   const SweepOptions& options = {});

// One line for people: "D_GGX(float,float): nan, ill-conditioned, 12 samples: Roughness lo, NoH hi; worst
// Roughness=0 NoH=1: value nan, exact nan".
std::string describe(const Finding& f);

}  // namespace brdf::verify
