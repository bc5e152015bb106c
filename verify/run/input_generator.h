// verify/run/input_generator.h — the verifier's inputs for one term: seeded random samples (uniform,
// log-uniform toward 0, float bit patterns, geometrically consistent configurations) and an extreme set
// combined across parameters, as one float stream per parameter component.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"
#include "verify/numbers/ulp_stats.h"

namespace brdf::verify {

struct InputOptions {
  size_t random = 1 << 16;     // random samples
  uint64_t seed = 1;           // everything below is a function of the seed (and the term's metadata)
  size_t max_extremes = 4096;  // upper bound on the extreme set's rows
  // A chunk of a longer set: the random samples are those of index first .. first + random - 1 of the
  // whole set (sample i depends only on (seed, i)), and the extreme set comes only where |extremes|.
  uint64_t first = 0;
  bool extremes = true;
  // fp16 and relaxed runs: every input is a half value. Random samples are drawn as in float and rounded
  // to the nearest half (a value that rounds out of its domain is classed extreme); the extreme set is
  // drawn on the half grid (the halves at the domain's ends and one half ULP inside and outside them, the
  // half subnormals, 2^-14, 65504, signed zeros, NaN, ±inf).
  bool half = false;
};

// How a sample was drawn. Random samples follow a fixed 20-slot pattern (sample i gets slot i % 20):
//   term with Geometric/UnitVector parameters: Uniform 25%, LogUniform 20%, BitPattern 15%, Geometric 40%;
//   term without:                              Uniform 40%, LogUniform 35%, BitPattern 25%.
// Within a Uniform / LogUniform / BitPattern sample every parameter component is drawn that way over its
// domain (unit vectors: components over [-1,1], then normalized). Within a Geometric sample every
// geometric parameter is computed from one configuration N, V, L, H, X, Y, and each other parameter is
// drawn Uniform or LogUniform (50/50).
enum class SampleKind : uint8_t { Uniform, LogUniform, BitPattern, Geometric, Extreme };
std::string_view to_string(SampleKind k);

// Whether every component |v| of parameter |p| lies in its declared domain [lo, hi] (per component: a
// colour's is [0, 1], a unit vector's [-1, 1]).
bool in_domain(const spec::ParamInfo& p, const float* v);

struct InputSet {
  std::vector<std::vector<float>> streams;  // one per parameter component, each of length n
  size_t n = 0;
  size_t random_count = 0;                // [0, random_count) random, [random_count, n) the extreme set
  std::vector<std::string> stream_names;  // "Roughness", "H.x", ...
  std::vector<SampleKind> kinds;          // per sample (length n)
  // Per sample, its input class: InDomain for a random sample whose every parameter component lies in its
  // declared domain (what a renderer passes), Extreme for the extreme set and any random sample outside.
  std::vector<InputClass> classes;
};

// Per sample of |inputs|: 1 where some parameter of |term| lies outside its declared domain.
std::vector<char> outside_domain_samples(const spec::TermInfo& term, const InputSet& inputs);

// "Roughness", "H.x", "H.y", "H.z", ...: one name per stream, in parameter order.
std::vector<std::string> stream_names(const spec::TermInfo& term);

// Everything of |term| that generate_inputs reads: each parameter's name, width, semantic and domain.
// Terms with the same key get the same inputs for the same options (D_GGX and D_Blinn, say), which a
// conformance run generates once.
std::string input_key(const spec::TermInfo& term);

// The random samples and the extreme set of |term|. Sample i of the random part depends only on
// (seed, i), so a longer run extends a shorter one. Only IEEE-exact operations (+ - * / sqrt, no libm
// transcendental) are used, so the streams are the same on every conforming platform.
InputSet generate_inputs(const spec::TermInfo& term, const InputOptions& options);

}  // namespace brdf::verify
