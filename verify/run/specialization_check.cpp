// verify/run/specialization_check.cpp — both terms traced as the emitter traces them, evaluated over the
// run's samples chunk by chunk, compared bit for bit where the inputs lie in the domains.
#include "verify/run/specialization_check.h"

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "verify/run/reproducer.h"

namespace brdf::verify {
namespace {

bool same(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

// The result streams of |term| over |in|, traced and passed as emit_terms does.
std::vector<std::vector<float>> evaluate(const spec::Term& term, const InputSet& in) {
  spec::TracedModule tm = emit::prepare_terms({&term}, emit::EmitOptions{});
  std::vector<std::vector<float>> out(term.info.result.width, std::vector<float>(in.n));
  ir::evaluate_float_range(tm.module, tm.term_functions[0], in.streams, 0, in.n, out);
  return out;
}

std::string sample_line(const InputSet& in, size_t i) {
  std::string s;
  for (size_t k = 0; k < in.streams.size(); ++k)
    s += fmt::format("{}{}={}", k ? " " : "", in.stream_names[k], hex_and_decimal(in.streams[k][i]));
  return s;
}

std::string results(const std::vector<std::vector<float>>& r, size_t i) {
  std::string s;
  for (size_t c = 0; c < r.size(); ++c) s += (c ? ", " : "") + hex_and_decimal(r[c][i]);
  return s;
}

}  // namespace

SpecializationCheck check_specialization(const spec::Term& specialized, const spec::Term& original,
                                         const InputOptions& inputs, const std::string& reproduce_with, size_t chunk) {
  SpecializationCheck c;
  c.key = specialized.info.key();
  std::vector<float> v(4);
  for (uint64_t first = 0; first < inputs.random || first == 0; first += chunk) {
    InputOptions o = inputs;
    o.first = inputs.first + first;
    o.random = std::min<uint64_t>(chunk, inputs.random - first);
    o.extremes = inputs.extremes && first == 0;
    const InputSet in = generate_inputs(specialized.info, o);
    const std::vector<std::vector<float>> a = evaluate(specialized, in), b = evaluate(original, in);
    const std::vector<char> outside = outside_domain_samples(specialized.info, in);
    c.samples += in.n;
    for (size_t i = 0; i < in.n; ++i) {
      if (outside[i]) continue;
      ++c.compared;
      bool equal = true;
      for (size_t k = 0; k < a.size(); ++k) equal = equal && same(a[k][i], b[k][i]);
      if (equal) continue;
      if (c.differing++ == 0)
        c.reproducer = fmt::format("specialized {} differs from the unspecialized term at {}: {} instead of {}{}",
                                   c.key, sample_line(in, i), results(a, i), results(b, i),
                                   reproduce_with.empty() ? "" : " (" + reproduce_with + ")");
    }
    if (inputs.random == 0) break;
  }
  return c;
}

}  // namespace brdf::verify
