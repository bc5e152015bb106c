// verify/report/findings_json.cpp — a finding as report.json's record (see findings_json.h).
#include "verify/report/findings_json.h"

#include <cmath>
#include <limits>

namespace brdf::verify {
namespace {

nlohmann::ordered_json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

}  // namespace

nlohmann::ordered_json finding_json(const Finding& f, std::string_view api, std::string_view precision,
                                    std::string_view backend) {
  nlohmann::ordered_json inputs = nlohmann::ordered_json::object(), region = nlohmann::ordered_json::object();
  for (size_t i = 0; i < f.names.size(); ++i) inputs[f.names[i]] = number(f.inputs[i]);
  for (size_t i = 0; i < f.params.size() && i < f.where.size(); ++i) region[f.params[i]] = f.where[i];
  nlohmann::ordered_json j;
  j["term"] = f.term;
  j["api"] = api;
  j["precision"] = precision;
  j["backend"] = backend;
  j["kind"] = to_string(f.kind);
  j["classification"] = to_string(f.classification);
  j["inputs"] = inputs;
  j["value"] = number(f.value);
  j["exact"] = number(f.exact);
  j["ulp"] = f.ulp == std::numeric_limits<uint64_t>::max() ? nlohmann::ordered_json() : nlohmann::ordered_json(f.ulp);
  j["condition"] = std::isnan(f.condition) ? nlohmann::ordered_json() : number(f.condition);
  j["stable_variant"] = f.stable_variant.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(f.stable_variant);
  if (!f.note.empty()) j["note"] = f.note;
  j["component"] = f.component;
  j["samples"] = f.samples;
  j["region"] = region;
  return j;
}

}  // namespace brdf::verify
