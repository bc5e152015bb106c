// spec/define.cpp — the checks define_term makes of a term's table samples (TermInfo::samples).
#include "spec/define.h"

#include <algorithm>

namespace brdf::spec {
namespace {

bool has_param(const std::vector<ParamInfo>& params, const std::string& name) {
  return std::any_of(params.begin(), params.end(), [&](const ParamInfo& p) { return p.name == name; });
}

void check_sample(const TermInfo& info, TableSample& s) {
  const std::string where = info.name + ": the table sample of " + s.param;
  auto fail = [&](const std::string& why) { throw DslError(Diag::TermSignature, where + " " + why); };
  auto p = std::find_if(info.params.begin(), info.params.end(), [&](const ParamInfo& q) { return q.name == s.param; });
  if (p == info.params.end()) fail("names no parameter of the term");
  if (p->semantic != Semantic::Sampled) fail("is for a parameter whose semantic is not 'sampled'");
  if (s.channels.empty() || static_cast<int>(s.channels.size()) != p->type.width ||
      s.channels.find_first_not_of("rgba") != std::string::npos)
    fail("reads channels '" + s.channels + "', which do not fit " + ir::to_string(p->type));
  if (s.texture.empty() || s.sampler.empty()) fail("names no texture or no sampler");
  if (s.uv.size() != 2) fail("has " + std::to_string(s.uv.size()) + " coordinates, not 2");
  for (const std::string& c : s.uv)
    if (!has_param(s.inputs, c)) fail("samples at " + c + ", which is none of its inputs");
  for (ParamInfo& in : s.inputs) {
    if (has_param(info.params, in.name)) fail("has an input " + in.name + " named like a parameter of the term");
    in.type = ir::Type::f32();
  }
}

}  // namespace

void check_samples(TermInfo& info) {
  for (TableSample& s : info.samples) check_sample(info, s);
  for (const ParamInfo& p : info.params) {
    const auto n = std::count_if(info.samples.begin(), info.samples.end(),
                                 [&](const TableSample& s) { return s.param == p.name; });
    if (p.semantic == Semantic::Sampled && n != 1)
      throw DslError(Diag::TermSignature, info.name + ": parameter " + p.name + " is sampled and has " +
                                              std::to_string(n) + " table samples, not 1");
  }
}

}  // namespace brdf::spec

namespace brdf::spec {

TermInfo stable_variant(const TermInfo& original, const char* reason) {
  TermInfo v = original;
  v.name = original.name + "_Stable";
  v.variant = Variant::Stable;
  v.variant_of = original.name;
  v.variant_reason = reason;
  return v;
}

}  // namespace brdf::spec
