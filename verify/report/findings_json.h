// verify/report/findings_json.h — a stability finding (verify/stability/sweep.h) as the record issue 13 names
// for report.json's "findings":
//   {"term", "api", "precision", "backend", "kind", "classification", "inputs": {name: value}, "value", "exact",
//    "ulp", "condition", "stable_variant"}
// plus "component" (the result component of the worst sample), "samples" (in the region) and "region"
// ({parameter: where in its domain}; {} for inputs outside the declared domain). A float that is not finite
// is the string "nan", "inf" or "-inf"; "ulp" is null where a NaN meets a number (no distance), "condition"
// null where the value has none; "stable_variant" is null until the spec has one for the term.
#pragma once
#include <nlohmann/json.hpp>
#include <string_view>

#include "verify/stability/sweep.h"

namespace brdf::verify {

nlohmann::ordered_json finding_json(const Finding& f, std::string_view api, std::string_view precision,
                                    std::string_view backend);

}  // namespace brdf::verify
