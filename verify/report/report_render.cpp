// verify/report/report_render.cpp — JSON, Markdown, HTML and the family charts of one report.
#include "verify/report/report_render.h"

#include <fmt/format.h>

#include <algorithm>

#include "verify/numbers/ulp.h"
#include "verify/report/findings_json.h"
#include "verify/report/svg_chart.h"
#include "verify/report/term_summary.h"
#include "verify/report/xml_escape.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {
namespace {

const BackendError* backend(const TermData& t, std::string_view name) {
  for (const BackendError& b : t.backends)
    if (b.backend == name) return &b;
  return nullptr;
}

// A term's row label: its key, and for a variant which term it is a variant of.
std::string term_label(const TermData& t) {
  const spec::TermInfo& i = t.term->info;
  return i.variant == spec::Variant::Shipped
             ? t.key
             : fmt::format("{} ({} variant of {})", t.key, spec::to_string(i.variant), i.variant_of);
}

std::string family_of(const TermData& t) { return std::string(spec::to_string(t.term->info.family)); }

std::vector<std::string> families(const ReportData& r) {
  std::vector<std::string> out;
  for (const TermData& t : r.terms)
    if (std::find(out.begin(), out.end(), family_of(t)) == out.end()) out.push_back(family_of(t));
  return out;
}

std::string ns(const std::vector<CpuTime>& cpu, size_t k) {
  return k < cpu.size() ? fmt::format("{:.2f}", cpu[k].median_ns) : "-";
}

std::string precision_of(const TermData& t) { return std::string(spec::to_string(t.precision)); }
bool half_ulps(const TermData& t) { return on_half_grid(t.precision); }

// The C++ a row's time is of: fp16's is brdf::half (software), relaxed's the float C++ (C++ has no relaxed type).
std::string cpp_note(const TermData& t) {
  return t.precision == spec::Precision::Fp16      ? " (software half)"
         : t.precision == spec::Precision::Relaxed ? " (float C++)"
                                                   : "";
}

// The terms of |family|, each term's precisions beside each other, in the order of their first appearance.
std::vector<const TermData*> family_terms(const ReportData& r, const std::string& family) {
  std::vector<const TermData*> out;
  for (const TermData& t : r.terms)
    if (family_of(t) == family) out.push_back(&t);
  auto first = [&](const TermData* t) {
    for (size_t i = 0; i < r.terms.size(); ++i)
      if (r.terms[i].term == t->term && r.terms[i].profile == t->profile) return i;
    return r.terms.size();
  };
  std::stable_sort(out.begin(), out.end(), [&](const TermData* a, const TermData* b) { return first(a) < first(b); });
  return out;
}

double cost_of(const TermData& t, std::string_view backend) {
  return backend.starts_with("hlsl") ? t.hlsl_cost.weighted : t.glsl_cost.weighted;
}

// One row per term, precision and chart backend: the cells every table form shares.
std::vector<std::vector<std::string>> rows(const ReportData& r, const std::string& family) {
  std::vector<std::vector<std::string>> out;
  for (const TermData* tp : family_terms(r, family)) {
    const TermData& t = *tp;
    for (const char* name : kChartBackends) {
      const BackendError* b = backend(t, name);
      if (!b) continue;
      const bool cpp = std::string_view(name) == "cpp";
      const std::string model = t.model ? fmt::format("{:.3g} / {:.3g}", t.model->max_abs, t.model->mean_rel) : "-";
      const std::string time =
          cpp ? ns(t.cpu, 0) + " / " + ns(t.cpu, 1) + cpp_note(t)
              : (t.device_skipped.empty() ? fmt::format("{:.2f} ({:.2f}–{:.2f})", t.device_time.median_ns,
                                                        t.device_time.min_ns, t.device_time.max_ns)
                                          : "skipped");
      std::vector<std::string> row{term_label(t), std::string(spec::to_string(t.profile)), precision_of(t), name};
      if (!b->skipped.empty()) {
        for (int k = 0; k < 5; ++k) row.push_back(k ? "-" : "skipped: " + b->skipped);
      } else {
        row.insert(row.end(), {std::to_string(b->in_domain.max), std::to_string(b->in_domain.p999),
                               fmt::format("{:.3f}", b->in_domain.mean), fmt::format("{:.1f}", b->in_domain.max_bits),
                               fmt::format("{:.1f}", b->extreme.max_bits)});
      }
      row.insert(row.end(), {fmt::format("{:g}", cost_of(t, name)), time, model});
      out.push_back(std::move(row));
    }
  }
  return out;
}

const std::vector<std::string> kHeader = {"term",
                                          "api",
                                          "precision",
                                          "backend",
                                          "max ULP",
                                          "p99.9 ULP",
                                          "mean ULP",
                                          "bits",
                                          "extreme bits",
                                          "cost (ALU ops)",
                                          "time (ns/eval, median (min–max); C++: -O2 / -O3 native)",
                                          "model error: max abs / mean rel"};

std::string md_row(const std::vector<std::string>& cells) {
  return "| " + fmt::format("{}", fmt::join(cells, " | ")) + " |\n";
}

struct RowFinding {
  const TermData* term;
  const Finding* finding;
};

std::vector<RowFinding> in_domain_findings(const ReportData& r) {
  std::vector<RowFinding> out;
  for (const TermData& t : r.terms)
    for (const Finding& f : t.findings)
      if (f.classification != Classification::OutOfDomain) out.push_back({&t, &f});
  auto rank = [](const RowFinding& f) {
    return f.finding->classification == Classification::Unstable         ? 0
           : f.finding->classification == Classification::IllConditioned ? 1
                                                                         : 2;
  };
  std::stable_sort(out.begin(), out.end(), [&](const RowFinding& a, const RowFinding& b) { return rank(a) < rank(b); });
  return out;
}

std::vector<std::string> finding_cells(const RowFinding& rf) {
  const Finding& f = *rf.finding;
  std::vector<std::string> region;
  for (size_t i = 0; i < f.params.size(); ++i) region.push_back(f.params[i] + " " + f.where[i]);
  std::vector<std::string> worst;
  for (size_t i = 0; i < f.names.size(); ++i) worst.push_back(fmt::format("{}={}", f.names[i], f.inputs[i]));
  return {f.term,
          precision_of(*rf.term),
          std::string(to_string(f.kind)),
          std::string(to_string(f.classification)),
          fmt::format("{}", fmt::join(region, ", ")),
          fmt::format("{}", fmt::join(worst, " ")),
          fmt::format("{}", f.value),
          fmt::format("{}", f.exact),
          f.ulp == UINT64_MAX ? "-" : std::to_string(f.ulp),
          std::to_string(f.samples),
          f.stable_variant.empty() ? "-" : f.stable_variant};
}
const std::vector<std::string> kFindingHeader = {"term",   "precision",    "kind",          "class",
                                                 "region", "worst inputs", "value",         "exact",
                                                 "ULP",    "samples",      "stable variant"};

std::string device_note(const ReportData& r) {
  return r.device_is_cpu ? fmt::format(
                               "Device: {}. lavapipe runs on this machine's CPU: its device times are a CPU's, "
                               "not a GPU's; `--device` runs the same report on a real GPU.",
                               r.device)
                         : fmt::format("Device: {}.", r.device);
}

// What the ULP columns count, and what each precision's C++ time is.
std::string units_note(const ReportData& r) {
  std::string s =
      " Errors are in ULPs against the exact value of each term's own mathematics, over in-domain random "
      "inputs (the extreme set apart); bits = log2(1 + ULPs).";
  bool half = false, fp16 = false, relaxed = false;
  for (spec::Precision p : r.precisions)
    half = half || on_half_grid(p), fp16 = fp16 || p == spec::Precision::Fp16,
    relaxed = relaxed || p == spec::Precision::Relaxed;
  if (half)
    s += " fp16 and relaxed rows count half ULPs (inputs and results on the half grid; one half ULP is 2^13 float "
         "ULPs), fp32 rows float ULPs; the charts draw every error in float ULPs.";
  if (fp16)
    s += " The fp16 C++ is brdf::half, a software type (each operation rounds through float): its time is not a "
         "CPU's fp16 arithmetic. fp16 model errors and findings evaluate the term with half semantics.";
  if (relaxed)
    s += " Relaxed rows: the GPU kernels are mediump / min16float (the device may run each operation in fp16 or "
         "fp32); C++ has no relaxed type, so the relaxed C++ is the float C++ (fp32's times); the model error and "
         "the findings are fp16's, the narrowest evaluation relaxed allows.";
  return s;
}

// A chart's error: float ULPs, a half ULP counted as 2^13 of them (the two grids on one axis).
double chart_ulps(const TermData& t, uint64_t ulps) {
  return static_cast<double>(ulps) * (half_ulps(t) ? 8192.0 : 1.0);
}

constexpr size_t kTopFindings = 40;

// The family's terms without a model error, each with why ("EnvBRDF(float3,float2): no model error: ...").
std::vector<std::string> model_notes(const ReportData& r, const std::string& family) {
  std::vector<std::string> out;
  for (const TermData& t : r.terms)
    if (family_of(t) == family && !t.model)
      if (const std::string why = no_model_reason(*t.term); !why.empty())
        if (std::string note = t.key + ": " + why; std::find(out.begin(), out.end(), note) == out.end())
          out.push_back(std::move(note));  // (once, not once per precision)
  return out;
}

// The family's per-term stability paragraphs (term_summary.h), in the report's term order.
std::vector<std::string> summaries(const ReportData& r, const std::string& family) {
  std::vector<std::string> out;
  for (const TermData& t : r.terms)
    if (family_of(t) == family)
      if (std::string s = term_summary(t.findings); !s.empty())
        out.push_back(r.precisions.size() > 1 ? precision_of(t) + ": " + s : std::move(s));
  return out;
}

}  // namespace

bool has_unstable_finding(const ReportData& r) {
  for (const RowFinding& f : in_domain_findings(r))
    if (f.finding->classification == Classification::Unstable) return true;
  return false;
}

nlohmann::ordered_json report_json(const ReportData& r) {
  auto ulps = [](const UlpSummary& s) {
    return nlohmann::ordered_json{
        {"max_ulp", s.max}, {"p999_ulp", s.p999}, {"mean_ulp", s.mean}, {"max_bits", s.max_bits}};
  };
  nlohmann::ordered_json terms = nlohmann::ordered_json::array(), findings = nlohmann::ordered_json::array();
  for (const TermData& t : r.terms) {
    nlohmann::ordered_json backends = nlohmann::ordered_json::array();
    for (const BackendError& b : t.backends)
      backends.push_back(b.skipped.empty() ? nlohmann::ordered_json{{"backend", b.backend},
                                                                    {"in_domain", ulps(b.in_domain)},
                                                                    {"extreme", ulps(b.extreme)}}
                                           : nlohmann::ordered_json{{"backend", b.backend}, {"skipped", b.skipped}});
    nlohmann::ordered_json cpu = nlohmann::ordered_json::object();
    for (const CpuTime& c : t.cpu)
      cpu[c.flags] = {{"median_ns", c.median_ns}, {"min_ns", c.min_ns}, {"max_ns", c.max_ns}};
    nlohmann::ordered_json j;
    j["term"] = t.key;
    j["api"] = spec::to_string(t.profile);
    j["family"] = spec::to_string(t.term->info.family);
    j["precision"] = spec::to_string(t.precision);
    j["ulp"] = half_ulps(t) ? "half" : "float";
    j["backends"] = backends;
    j["cost"] = {{"glsl", t.glsl_cost.weighted},
                 {"hlsl", t.hlsl_cost.weighted},
                 {"glsl_operations", t.glsl_cost.operations},
                 {"glsl_transcendental", t.glsl_cost.transcendental}};
    j["device_time_ns"] = t.device_skipped.empty() ? nlohmann::ordered_json{{"median", t.device_time.median_ns},
                                                                            {"min", t.device_time.min_ns},
                                                                            {"max", t.device_time.max_ns},
                                                                            {"runs", t.device_time.runs},
                                                                            {"timestamps", t.device_time.device_timing}}
                                                   : nlohmann::ordered_json{{"skipped", t.device_skipped}};
    j["cpu_time_ns"] = cpu;
    j["cpu_code"] = t.precision == spec::Precision::Fp16      ? "brdf::half (software)"
                    : t.precision == spec::Precision::Relaxed ? "float (C++ has no relaxed type)"
                                                              : "float";
    j["model"] = t.model ? nlohmann::ordered_json{{"model", t.model->model},     {"samples", t.model->samples},
                                                  {"max_abs", t.model->max_abs}, {"mean_abs", t.model->mean_abs},
                                                  {"max_rel", t.model->max_rel}, {"mean_rel", t.model->mean_rel}}
                         : nlohmann::ordered_json();
    terms.push_back(j);
    for (const Finding& f : t.findings)
      findings.push_back(finding_json(f, spec::to_string(t.profile), spec::to_string(t.precision),
                                      f.backend.empty() ? "cpp" : f.backend));
  }
  nlohmann::ordered_json precisions = nlohmann::ordered_json::array();
  for (spec::Precision p : r.precisions) precisions.push_back(spec::to_string(p));
  const ReportTimes& tm = r.times;
  return {{"device", r.device},
          {"device_is_cpu", r.device_is_cpu},
          {"precisions", precisions},
          {"seconds",
           {{"conformance", tm.conformance},
            {"compile", tm.compile},
            {"device_timing", tm.device},
            {"cpu_compile", tm.cpu_compile},
            {"cpu_timing", tm.cpu},
            {"model", tm.model},
            {"sweep", tm.sweep},
            {"total", tm.total}}},
          {"terms", terms},
          {"findings", findings}};
}

std::string report_markdown(const ReportData& r) {
  std::string s = "# brdfgen report: error against run time\n\n" + device_note(r) + units_note(r) + "\n";
  for (const std::string& fam : families(r)) {
    s += fmt::format("\n## {}\n\n![{} chart]({}.svg)\n\n", fam, fam, fam) + md_row(kHeader) +
         md_row(std::vector<std::string>(kHeader.size(), "---"));
    for (const std::vector<std::string>& row : rows(r, fam)) s += md_row(row);
    const std::vector<std::string> notes = model_notes(r, fam), said = summaries(r, fam);
    if (!notes.empty()) s += "\nNo model error (\"-\"): " + fmt::format("{}", fmt::join(notes, "; ")) + ".\n";
    if (!said.empty()) s += "\n### Where it breaks\n\n" + fmt::format("{}", fmt::join(said, "\n\n")) + "\n";
  }
  const std::vector<RowFinding> fs = in_domain_findings(r);
  s += fmt::format("\n## Stability findings (in domain: {}; the first {} shown)\n\n", fs.size(),
                   std::min(fs.size(), kTopFindings)) +
       md_row(kFindingHeader) + md_row(std::vector<std::string>(kFindingHeader.size(), "---"));
  for (size_t i = 0; i < fs.size() && i < kTopFindings; ++i) s += md_row(finding_cells(fs[i]));
  return s;
}

std::map<std::string, std::string> family_charts(const ReportData& r) {
  std::map<std::string, std::string> out;
  for (const std::string& fam : families(r)) {
    std::vector<ChartPoint> points;
    for (const TermData* tp : family_terms(r, fam)) {
      const TermData& t = *tp;
      for (const char* name : kChartBackends)
        if (const BackendError* b = backend(t, name); b && b->skipped.empty()) {
          const std::string unit = half_ulps(t) ? "half ULP" : "ULP";
          points.push_back({t.term->info.name + " " + precision_of(t), precision_of(t) + " " + name,
                            std::max(cost_of(t, name), 1.0), chart_ulps(t, b->in_domain.max),
                            fmt::format("{} ({}, {}), max {} {}, p99.9 {} {}, mean {:.3f} {}", term_label(t),
                                        spec::to_string(t.profile), precision_of(t), b->in_domain.max, unit,
                                        b->in_domain.p999, unit, b->in_domain.mean, unit)});
        }
    }
    ChartOptions co{.title = fam + ": in-domain error against static cost"};
    if (std::any_of(r.precisions.begin(), r.precisions.end(), on_half_grid))
      co.y_label = "max error (float ULP, log; a half ULP is 2^13)";
    out[fam] = svg_chart(points, co);
  }
  return out;
}

std::string report_html(const ReportData& r) {
  const std::map<std::string, std::string> charts = family_charts(r);
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>brdfgen report</title>\n<style>"
      "body{font-family:sans-serif;margin:2em;max-width:1200px}table{border-collapse:collapse;font-size:12px;margin:"
      "1em 0}"
      "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}td:first-child,th:first-child{text-align:left}"
      "tr:nth-child(even){background:#f6f6f6}svg .point:hover "
      "circle{r:6}p.summary,p.model-note{font-size:14px;line-height:1.4}"
      "</style></head><body>\n"
      "<h1>brdfgen report: error against run time</h1>\n<p>" +
      xml_escape(device_note(r) + units_note(r)) + " Point at a chart's point for its numbers.</p>\n";
  auto table = [](const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& body) {
    std::string t = "<table><tr>";
    for (const std::string& h : header) t += "<th>" + xml_escape(h) + "</th>";
    t += "</tr>\n";
    for (const std::vector<std::string>& row : body) {
      t += "<tr>";
      for (const std::string& c : row) t += "<td>" + xml_escape(c) + "</td>";
      t += "</tr>\n";
    }
    return t + "</table>\n";
  };
  for (const std::string& fam : families(r)) {
    s += "<section class=\"family\" id=\"family-" + xml_escape(fam) + "\">\n<h2>" + xml_escape(fam) + "</h2>\n" +
         charts.at(fam) + table(kHeader, rows(r, fam));
    if (const std::vector<std::string> notes = model_notes(r, fam); !notes.empty())
      s += "<p class=\"model-note\">No model error (\"-\"): " + xml_escape(fmt::format("{}", fmt::join(notes, "; "))) +
           ".</p>\n";
    if (const std::vector<std::string> said = summaries(r, fam); !said.empty()) {
      s += "<h3>Where it breaks</h3>\n";
      for (const std::string& p : said) s += "<p class=\"summary\">" + xml_escape(p) + "</p>\n";
    }
    s += "</section>\n";
  }
  const std::vector<RowFinding> fs = in_domain_findings(r);
  std::vector<std::vector<std::string>> body;
  for (size_t i = 0; i < fs.size() && i < kTopFindings; ++i) body.push_back(finding_cells(fs[i]));
  s += fmt::format(
           "<section id=\"findings\">\n<h2>Stability findings</h2>\n<p>{} in-domain regions; the first {} by "
           "severity.</p>\n",
           fs.size(), body.size()) +
       table(kFindingHeader, body) + "</section>\n</body></html>\n";
  return s;
}

}  // namespace brdf::verify
