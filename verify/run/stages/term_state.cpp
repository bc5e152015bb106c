// verify/run/stages/term_state.cpp — the small pieces every stage shares (see term_state.h).
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

Streams streams_of(const std::vector<std::vector<float>>& samples) {
  Streams s(samples.empty() ? 0 : samples[0].size());
  for (const auto& sample : samples)
    for (size_t k = 0; k < sample.size(); ++k) s[k].push_back(sample[k]);
  return s;
}

std::vector<float> row(const Streams& s, size_t i) {
  std::vector<float> r;
  for (const auto& stream : s) r.push_back(stream[i]);
  return r;
}

void stream_domains(const spec::TermInfo& info, std::vector<float>& lo, std::vector<float>& hi) {
  for (const spec::ParamInfo& p : info.params)
    for (int c = 0; c < p.type.width; ++c) lo.push_back(p.domain.lo), hi.push_back(p.domain.hi);
}

namespace {
std::vector<size_t> variants_where(bool exact_op) {
  std::vector<size_t> picked;
  for (size_t v = 0; v < gpu_variants().size(); ++v)
    if (is_exact_op(gpu_variants()[v]) == exact_op) picked.push_back(v);
  return picked;
}
}  // namespace

const std::vector<size_t>& checked_variants() {
  static const std::vector<size_t> v = variants_where(false);
  return v;
}
const std::vector<size_t>& exact_op_variants() {
  static const std::vector<size_t> v = variants_where(true);
  return v;
}

Check check_for(const GpuVariant& v) {
  return v.form == Form::Pinned ? Check::Interval : v.form == Form::Shipped ? Check::Budget : Check::Exact;
}

}  // namespace brdf::verify
