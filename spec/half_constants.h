// spec/half_constants.h — the constants of a term (and of the helpers it calls) that change value when
// rounded to half precision: what `brdfgen list --precision fp16` reports, so that an engine developer sees
// before shipping fp16 which literals become subnormal (Vis_Kelemen's 1e-5), flush to zero, overflow
// (anything above 65504) or merely round.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"

namespace brdf::spec {

struct HalfConstant {
  std::string function;  // the term, or the helper holding the constant
  std::string name;      // the symbol (PI), or empty for a literal
  float value = 0;       // as the spec writes it (a float)
  float in_half = 0;     // rounded to nearest even half
  // "overflows to inf", "flushes to 0", "subnormal in half" or "rounded".
  std::string_view change;
};

// How |value| changes when rounded to half: "overflows to inf", "flushes to 0", "subnormal in half",
// "rounded"; empty when it is a half already (or NaN).
std::string_view half_change(float value);

// In function order (the term, then its helpers), each distinct constant once per function; only the
// Bool-free float constants whose half value differs from their float value.
std::vector<HalfConstant> constants_changed_in_half(const Term& term);

}  // namespace brdf::spec
