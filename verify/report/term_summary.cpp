// verify/report/term_summary.cpp — the per-term paragraph of term_summary.h, built from the regions' fields.
#include "verify/report/term_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace brdf::verify {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  return fmt::format("{:.3g}", v);
}

// What the result is: "+inf", "NaN", "a negative result (-0.00123)", ...
std::string what(const Finding& f) {
  switch (f.kind) {
    case FindingKind::Nan: return "NaN";
    case FindingKind::Inf: return number(f.value);
    case FindingKind::Negative: return fmt::format("a negative result ({})", number(f.value));
    case FindingKind::Range: return fmt::format("a result outside its declared range ({})", number(f.value));
    case FindingKind::Error:
    case FindingKind::Device: return fmt::format("{} against the exact {}", number(f.value), number(f.exact));
  }
  return "";
}

// How far off: "exact value 2.3e+16, 1000 ULP (10.0 bits) off".
std::string how_badly(const Finding& f) {
  const std::string exact = std::isnan(f.exact) ? "the exact value is NaN too" : "exact value " + number(f.exact);
  if (f.ulp == std::numeric_limits<uint64_t>::max() || std::isnan(f.exact)) return exact;
  if (f.ulp == 0) return "as is the exact value";
  const double bits = std::log2(1 + static_cast<double>(f.ulp));
  if (f.kind == FindingKind::Error || f.kind == FindingKind::Device)
    return fmt::format("{} ULP ({:.1f} bits) off", f.ulp, bits);
  return fmt::format("{}, {} ULP ({:.1f} bits) off", exact, f.ulp, bits);
}

std::string kappa(double c) { return std::isnan(c) ? "none" : number(c); }

std::string why(const Finding& f) {
  switch (f.classification) {
    case Classification::Unstable:
      return fmt::format(
          "unstable: far above what its condition number κ = {} explains, so the formula loses accuracy its "
          "mathematics does not (cancellation, or an intermediate that overflows or underflows)",
          kappa(f.condition));
    case Classification::IllConditioned:
      return std::isnan(f.condition) || std::isinf(f.condition)
                 ? "ill-conditioned: the exact function itself has no finite value or slope there"
                 : fmt::format(
                       "ill-conditioned: the exact function is that sensitive (κ = {}), so any float "
                       "evaluation loses as much",
                       kappa(f.condition));
    case Classification::Model:
      return "the approximation's own: its exact mathematics leaves the range too, no rounding fault";
    case Classification::Device:
      return "the device's: a known deviation of its " + f.note + ", waived (the term's formula is not at fault)";
    case Classification::None:
    case Classification::OutOfDomain: break;
  }
  return std::string(to_string(f.classification));
}

// "Roughness=0.5 DiffuseColor=(0, 0.5, 1)": a vector's components ("DiffuseColor.x", ...) as one tuple.
std::string worst_inputs(const Finding& f) {
  std::vector<std::string> in;
  for (size_t i = 0; i < f.names.size() && i < f.inputs.size();) {
    const size_t dot = f.names[i].find('.');
    if (dot == std::string::npos) {
      in.push_back(fmt::format("{}={}", f.names[i], f.inputs[i]));
      ++i;
      continue;
    }
    const std::string vector = f.names[i].substr(0, dot + 1);
    std::vector<float> components;
    for (; i < f.names.size() && i < f.inputs.size() && f.names[i].starts_with(vector); ++i)
      components.push_back(f.inputs[i]);
    in.push_back(fmt::format("{}=({})", vector.substr(0, dot), fmt::join(components, ", ")));
  }
  return fmt::format("{}", fmt::join(in, " "));
}

}  // namespace

std::string region_phrase(const Finding& f) {
  std::vector<std::string> parts;
  for (size_t i = 0; i < f.params.size() && i < f.where.size(); ++i) {
    const std::string& w = f.where[i];
    if (w == "inside") continue;
    const size_t bar = w.find('|');
    if (bar == std::string::npos) {
      parts.push_back(fmt::format("{} at its {}", f.params[i], w));
      continue;
    }
    // A colour whose components lie in several places: name the ends among them.
    std::vector<std::string> ends;
    for (size_t at = 0; at <= w.size();) {
      const size_t next = std::min(w.find('|', at), w.size());
      if (const std::string p = w.substr(at, next - at); p != "inside") ends.push_back(p);
      at = next + 1;
    }
    parts.push_back(fmt::format("{} with a component at its {}", f.params[i], fmt::join(ends, " and ")));
  }
  if (parts.empty()) return "no parameter at an end of its domain";
  return fmt::format("{}", fmt::join(parts, " with "));
}

std::string term_summary(const std::vector<Finding>& findings, size_t detailed) {
  std::vector<const Finding*> in;
  size_t samples = 0;
  for (const Finding& f : findings)
    if (f.classification != Classification::OutOfDomain) in.push_back(&f), samples += f.samples;
  if (in.empty()) return "";
  std::string s = fmt::format("{} breaks in {} region{} of its domain ({} sample{}).", in.front()->term, in.size(),
                              in.size() == 1 ? "" : "s", samples, samples == 1 ? "" : "s");
  std::vector<std::string> variants;
  for (size_t k = 0; k < in.size(); ++k) {
    const Finding& f = *in[k];
    if (!f.stable_variant.empty() && std::find(variants.begin(), variants.end(), f.stable_variant) == variants.end())
      variants.push_back(f.stable_variant);
    if (k >= detailed) continue;
    s += fmt::format(" {} {}: {} at {}, {}; {}.",
                     in.size() == 1 ? "With"
                     : k == 0       ? "Worst, with"
                                    : "With",
                     region_phrase(f), what(f), worst_inputs(f), how_badly(f), why(f));
  }
  if (in.size() > detailed)
    s += fmt::format(" {} more region{} in report.json.", in.size() - detailed, in.size() - detailed == 1 ? "" : "s");
  s += variants.empty() ? " No stable variant in the spec."
                        : fmt::format(" Use {} instead there.", fmt::join(variants, " or "));
  return s;
}

}  // namespace brdf::verify
