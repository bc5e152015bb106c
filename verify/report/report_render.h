// verify/report/report_render.h — a report (report_data.h) as report.json, report.md (a CI summary page),
// report.html (one self-contained page: inline SVG and style, no network) and one SVG chart per family.
// The same numbers in every form: per term, precision and backend the in-domain max / 99.9th percentile / mean ULP
// against the exact value and its bits (log2(1 + ULPs), as Herbie counts them), the extreme set's bits,
// the static cost, the device and CPU times, the error against the reference model; then the stability
// findings, grouped into regions, most severe first.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "verify/report/report_data.h"

namespace brdf::verify {

nlohmann::ordered_json report_json(const ReportData& r);
std::string report_markdown(const ReportData& r);
std::string report_html(const ReportData& r);
// Family name ("diffuse", "ndf", ...) → its error-against-cost chart: one point per term, precision and chart
// backend that ran (kChartBackends), labelled "D_GGX fp16", in the series "fp16 cpp"; cost = the static SPIR-V
// cost of the precision's kernel (the C++ drawn at the GLSL kernel's), error = the in-domain max ULP against the
// exact value, in float ULPs (a half ULP of an fp16 or relaxed row counts 2^13: both grids on one axis).
std::map<std::string, std::string> family_charts(const ReportData& r);
// Whether an in-domain finding is unstable (`report --strict` fails then).
bool has_unstable_finding(const ReportData& r);

}  // namespace brdf::verify
