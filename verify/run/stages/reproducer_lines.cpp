// verify/run/stages/reproducer_lines.cpp — the reproducer lines of one term (see reproducer_lines.h).
#include "verify/run/stages/reproducer_lines.h"

#include <fmt/format.h>
#include <bit>

#include "verify/numbers/exact_reference.h"
#include "verify/run/interval_selection.h"
#include "verify/run/precision_rules.h"
#include "verify/run/reproducer.h"

namespace brdf::verify {
namespace {

std::string component(int width, int c) { return width > 1 ? fmt::format(" | [{}]", "xyzw"[c]) : std::string(" |"); }

std::vector<float> first_of_each(const Streams& s) {
  std::vector<float> r;
  for (const auto& stream : s) r.push_back(stream[0]);
  return r;
}

}  // namespace

std::string ReproducerLines::head(const std::string& backend, const std::string& label,
                                  const std::vector<float>& inputs) const {
  const VerifyOptions& o = s_.options;
  const std::string source =
      o.reproduce_with.empty() ? fmt::format("--api {}", spec::to_string(o.profile)) : o.reproduce_with;
  const std::string precision = o.precision == spec::Precision::Fp32
                                    ? std::string()
                                    : fmt::format(" --precision {}", spec::to_string(o.precision));
  std::string line = fmt::format("brdfgen verify {} --terms {}{} --seed {}: {} {} {}:", source, s_.term().info.name,
                                 precision, o.seed, s_.term().info.key(), backend, label);
  for (size_t q = 0; q < inputs.size(); ++q)
    line += fmt::format(" {}={}", s_.inputs.stream_names[q], hex_and_decimal(inputs[q]));
  return line;
}

Line ReproducerLines::format(const std::string& backend, const std::string& label, const std::vector<float>& inputs,
                             const std::vector<float>& gpu_out, const std::vector<float>& cpp_out,
                             const std::vector<float>& exact_out, const std::vector<FloatInterval>& allowed) const {
  static const std::vector<size_t> none;
  const std::vector<size_t>& shown = s_.plan.gpu ? checked_variants() : none;  // (no GPU backend ran)
  const int width = s_.width();
  Line line;
  line.full = line.brief = head(backend, label, inputs);
  auto both = [&](const std::string& part) { line.full += part, line.brief += part; };
  for (int c = 0; c < width; ++c) {
    both(component(width, c));
    for (size_t q = 0; q < shown.size(); ++q) {
      const float x = gpu_out[q * width + c];
      const std::string part = fmt::format(" {}={}", gpu_variants()[shown[q]].name(), hex_and_decimal(x));
      line.full += part;
      if (std::bit_cast<uint32_t>(x) != std::bit_cast<uint32_t>(cpp_out[c])) line.brief += part;
    }
    both(fmt::format(" cpp={} exact={}", hex_and_decimal(cpp_out[c]), hex_and_decimal(exact_out[c])));
    both(allowed[c].any
             ? std::string(" allowed=any")
             : fmt::format(" allowed=[{}, {}]", hex_and_decimal(allowed[c].lo), hex_and_decimal(allowed[c].hi)));
  }
  return line;
}

Line ReproducerLines::sample(const std::string& backend, size_t i, const Streams& cpp_column) const {
  const int width = s_.width();
  std::vector<float> gpu_out, cpp_out, exact_out;
  std::vector<FloatInterval> allowed;
  if (s_.plan.gpu)
    for (size_t v : checked_variants())
      for (int c = 0; c < width; ++c) gpu_out.push_back(s_.gpu.of(v)[c][i]);
  for (int c = 0; c < width; ++c) cpp_out.push_back(cpp_column[c][i]), exact_out.push_back(s_.exact[c][i]);
  const std::vector<float> inputs = row(s_.inputs.streams, i);
  if (s_.intervals.computed[i]) {
    for (int c = 0; c < width; ++c) allowed.push_back(s_.intervals.allowed[c][i]);
  } else {  // (the worst sample, say, where every backend agreed with the C++)
    for (auto& stream : intervals(s_.module(), s_.fn(), streams_of({inputs}), 1, interval_ops(s_.options.precision)))
      allowed.push_back(stream[0]);
  }
  return format(backend, fmt::format("sample {}", s_.options.first_sample + i), inputs, gpu_out, cpp_out, exact_out,
                allowed);
}

Line ReproducerLines::shrunk(const std::string& backend, const std::vector<float>& inputs) {
  const Streams one = streams_of({inputs});
  std::vector<float> gpu_out;
  for (size_t v : checked_variants())
    for (auto& stream : s_.kernels.kernel(v).run(one, 1)) gpu_out.push_back(stream[0]);
  const std::vector<float> cpp_out = first_of_each(cpp_.run(s_.planned.slot, one, 1));
  std::vector<float> exact_out = first_of_each(ExactReference(s_.module()).evaluate_streams(s_.fn(), one, 1));
  for (float& x : exact_out) x = to_grid(s_.options.precision, x);
  std::vector<FloatInterval> allowed;
  for (auto& stream : intervals(s_.module(), s_.fn(), one, 1, interval_ops(s_.options.precision)))
    allowed.push_back(stream[0]);
  return format(backend, "shrunk", inputs, gpu_out, cpp_out, exact_out, allowed);
}

std::string ReproducerLines::exact_op(const std::string& backend, const std::string& label,
                                      const std::vector<float>& inputs) {
  std::string line = head(backend, label, inputs);
  const Streams one = streams_of({inputs});
  std::vector<Streams> gpu_out;
  const std::vector<size_t>& exact_variants = exact_op_variants();
  for (size_t v : exact_variants) gpu_out.push_back(s_.kernels.kernel(v).run(one, 1));
  const Streams cpp_out = cpp_.run_exact_op(s_.planned.slot, one, 1);
  const Streams ir_out = ieee_streams(s_.plan.exact.module, s_.planned.exact_fn, one, 1, s_.options.precision);
  const Streams exact_out = ExactReference(s_.module()).evaluate_streams(s_.fn(), one, 1);
  for (int c = 0; c < s_.width(); ++c) {
    line += component(s_.width(), c);
    for (size_t q = 0; q < exact_variants.size(); ++q)
      line += fmt::format(" {}={}", gpu_variants()[exact_variants[q]].name(), hex_and_decimal(gpu_out[q][c][0]));
    line += fmt::format(" cpp/exact-op={} ir/exact-op={} exact={}", hex_and_decimal(cpp_out[c][0]),
                        hex_and_decimal(ir_out[c][0]), hex_and_decimal(exact_out[c][0]));
  }
  return line;
}

}  // namespace brdf::verify
