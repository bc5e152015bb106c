// tests/verify/report/findings_json_test.cpp — verify/report/findings_json.h: D_GGX's 0/0 at roughness 0 as
// issue 13's record, field by field, with the non-finite values spelled out.
#include "verify/report/findings_json.h"

#include <doctest/doctest.h>

#include <algorithm>

#include "spec/registry.h"

using namespace brdf;

TEST_CASE("findings_json_test: D_GGX's 0/0 at roughness 0, NoH 1 as a record") {
  const std::vector<verify::Finding> fs = verify::sweep_term(*spec::find_terms(spec::Profile::Ue4, "D_GGX").at(0));
  const auto it = std::find_if(fs.begin(), fs.end(), [](const verify::Finding& f) {
    return f.kind == verify::FindingKind::Nan && f.classification == verify::Classification::IllConditioned;
  });
  REQUIRE(it != fs.end());
  const nlohmann::ordered_json j = verify::finding_json(*it, "ue4", "fp32", "cpp");
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  CHECK(keys == std::vector<std::string>{"term", "api", "precision", "backend", "kind", "classification", "inputs",
                                         "value", "exact", "ulp", "condition", "stable_variant", "component", "samples",
                                         "region"});
  CHECK(j["term"] == "D_GGX(float,float)");
  CHECK(j["api"] == "ue4");
  CHECK(j["kind"] == "nan");
  CHECK(j["classification"] == "ill-conditioned");
  CHECK(j["inputs"] == nlohmann::ordered_json::parse(R"({"Roughness": 0.0, "NoH": 1.0})"));
  CHECK(j["value"] == "nan");
  CHECK(j["exact"] == "nan");
  CHECK(j["ulp"] == 0);             // NaN against NaN
  CHECK(j["condition"].is_null());  // no value, no condition
  CHECK(j["stable_variant"].is_null());
  CHECK(j["region"] == nlohmann::ordered_json::parse(R"({"Roughness": "low end", "NoH": "high end"})"));
  verify::Finding named = *it;
  named.stable_variant = "D_GGX_Stable";
  CHECK(verify::finding_json(named, "ue4", "fp32", "cpp")["stable_variant"] == "D_GGX_Stable");
}
