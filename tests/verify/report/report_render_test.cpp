// tests/verify/report/report_render_test.cpp — verify/report/report_render.h on a hand-made report of two ndf terms
// in fp32 and fp16: every number of report.json is in report.md's table, in report.html's table and (the in-domain
// max, in float ULPs) on its SVG point; each SVG is well-formed XML with one point per term, precision and backend
// that ran; a backend skipped for want of shaderFloat16 is marked so in every form and has no point.
#include "verify/report/report_render.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <string>
#include <vector>

#include "spec/registry.h"
#include "tests/support/xml_check.h"

using namespace brdf;
using namespace brdf::verify;

namespace {

size_t count(const std::string& s, const std::string& part) {
  size_t n = 0;
  for (size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

UlpSummary ulps(uint64_t max, uint64_t p999, double mean) {
  UlpSummary u;
  u.max = max, u.p999 = p999, u.mean = mean, u.max_bits = std::log2(1.0 + static_cast<double>(max));
  return u;
}

TermData term_data(const char* name, spec::Precision p, uint64_t max, double cost) {
  const spec::Term* t = spec::find_terms(spec::Profile::Ue4, name).at(0);
  TermData d{spec::Profile::Ue4, t, t->info.key(), p, {}, {}, {}, {}, {}, {}, {}, {}};
  d.backends = {{"glsl/shipped/optimized", ulps(max, max / 2, 0.25), ulps(max * 4, max, 1), ""},
                {"hlsl/shipped/optimized", ulps(max + 1, max / 2, 0.5), ulps(max * 4, max, 1), ""},
                {"cpp", ulps(max + 2, max / 2, 0.75), ulps(max * 4, max, 1), ""}};
  d.glsl_cost.weighted = cost, d.hlsl_cost.weighted = cost + 1;
  d.device_time.median_ns = 1.5 + static_cast<double>(max);
  d.cpu = {{2.25, 2, 3, 5, "-O2"}, {1.75, 1, 2, 5, "-O3 -march=native"}};
  return d;
}

ReportData report() {
  ReportData r;
  r.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
  r.device_is_cpu = true;
  r.precisions = {spec::Precision::Fp32, spec::Precision::Fp16};
  r.terms = {term_data("D_GGX", spec::Precision::Fp32, 3, 11), term_data("D_Beckmann", spec::Precision::Fp32, 9, 30),
             term_data("D_GGX", spec::Precision::Fp16, 2, 12), term_data("D_Beckmann", spec::Precision::Fp16, 5, 33)};
  // D_Beckmann's fp16 GPU backends on a device without shaderFloat16.
  for (BackendError& b : r.terms[3].backends)
    if (b.backend != "cpp") b.skipped = "no shaderFloat16 on the device";
  r.terms[3].device_skipped = "no shaderFloat16 on the device";
  return r;
}

}  // namespace

TEST_CASE("report_render_test: report.json, report.md, report.html and the SVG carry the same numbers, fp16 rows too") {
  const ReportData r = report();
  const nlohmann::ordered_json j = report_json(r);
  const std::string md = report_markdown(r), html = report_html(r);
  const std::map<std::string, std::string> charts = family_charts(r);
  REQUIRE(charts.size() == 1);
  const std::string& svg = charts.at("ndf");
  CHECK(test::xml_problem(svg) == "");
  CHECK(test::xml_problem("<svg><g></svg>") == "</svg> closes nothing open");  // the check can fail
  CHECK(j["precisions"] == nlohmann::json::parse(R"(["fp32", "fp16"])"));
  REQUIRE(j["terms"].size() == 4);
  size_t points = 0, rows = 0;
  for (const auto& t : j["terms"]) {
    const std::string precision = t["precision"], key = t["term"];
    CHECK(t["ulp"] == (precision == "fp16" ? "half" : "float"));
    for (const auto& b : t["backends"]) {
      const std::string backend = b["backend"];
      const std::string lead = fmt::format("{} | ue4 | {} | {} | ", key, precision, backend);
      const std::string td = fmt::format("<td>{}</td><td>ue4</td><td>{}</td><td>{}</td><td>", key, precision, backend);
      ++rows;
      if (b.contains("skipped")) {
        CHECK(b["skipped"] == "no shaderFloat16 on the device");
        CHECK_MESSAGE(count(md, "| " + lead + "skipped: no shaderFloat16 on the device | - |") == 1, lead);
        CHECK_MESSAGE(count(html, td + "skipped: no shaderFloat16 on the device</td>") == 1, td);
        continue;
      }
      const auto& in = b["in_domain"];
      const uint64_t max = in["max_ulp"];
      const double mean = in["mean_ulp"], bits = in["max_bits"], xbits = b["extreme"]["max_bits"];
      const double cost = t["cost"][backend.starts_with("hlsl") ? "hlsl" : "glsl"];
      const std::string time =
          backend == "cpp" ? fmt::format("{:.2f} / {:.2f}{}", double(t["cpu_time_ns"]["-O2"]["median_ns"]),
                                         double(t["cpu_time_ns"]["-O3 -march=native"]["median_ns"]),
                                         precision == "fp16" ? " (software half)" : "")
                           : fmt::format("{:.2f} ({:.2f}–{:.2f})", double(t["device_time_ns"]["median"]),
                                         double(t["device_time_ns"]["min"]), double(t["device_time_ns"]["max"]));
      const std::vector<std::string> cells = {std::to_string(max),
                                              std::to_string(uint64_t(in["p999_ulp"])),
                                              fmt::format("{:.3f}", mean),
                                              fmt::format("{:.1f}", bits),
                                              fmt::format("{:.1f}", xbits),
                                              fmt::format("{:g}", cost),
                                              time,
                                              "-"};
      std::string md_row = "| " + lead, html_row = td;
      for (size_t k = 0; k < cells.size(); ++k) {
        md_row += cells[k] + (k + 1 < cells.size() ? " | " : " |\n");
        html_row += cells[k] + (k + 1 < cells.size() ? "</td><td>" : "</td></tr>");
      }
      CHECK_MESSAGE(count(md, md_row) == 1, md_row);
      CHECK_MESSAGE(count(html, html_row) == 1, html_row);
      // The point: labelled with the precision, in the precision's series, its error in float ULPs.
      const std::string name = key.substr(0, key.find('('));
      const double error = static_cast<double>(max) * (precision == "fp16" ? 8192 : 1);
      const std::string title =
          fmt::format("<title>{} {} ({} {}): cost {:.4g}, error {:.4g} ULP; {} (ue4, {}), max {} {}", name, precision,
                      precision, backend, cost, error, key, precision, max, precision == "fp16" ? "half ULP" : "ULP");
      CHECK_MESSAGE(count(svg, title) == 1, title);
      CHECK_MESSAGE(count(html, title) == 1, title);  // the page inlines the same chart
      ++points;
    }
  }
  CHECK(rows == 12);
  CHECK(points == 10);  // D_Beckmann's two fp16 GPU backends did not run
  CHECK(count(svg, "<g class=\"point\">") == points);
  CHECK(count(svg, "max error (float ULP, log; a half ULP is 2^13)") == 1);
  CHECK(j["terms"][3]["device_time_ns"] == nlohmann::json::parse(R"({"skipped": "no shaderFloat16 on the device"})"));
  CHECK(j["terms"][2]["cpu_code"] == "brdf::half (software)");
  // The units, said once on the page and in the Markdown.
  for (const std::string* page : {&md, &html}) {
    CHECK(count(*page, "fp16 and relaxed rows count half ULPs") == 1);
    CHECK(count(*page, "brdf::half, a software type") == 1);
  }
  // Each term's precisions sit beside each other in the tables: D_GGX fp32, D_GGX fp16, then D_Beckmann.
  CHECK(md.find("| D_GGX(float,float) | ue4 | fp16 | cpp |") < md.find("| D_Beckmann(float,float) | ue4 | fp32 |"));
}

TEST_CASE("report_render_test: findings carry their precision in report.json and in the tables") {
  ReportData r = report();
  Finding f{"D_GGX(float,float)",
            FindingKind::Inf,
            Classification::Unstable,
            {"Roughness", "NoH"},
            {0.001f, 1},
            {0.001f, 1},
            {0.001f, 1},
            {"low end", "high end"},
            {"Roughness", "NoH"},
            0,
            INFINITY,
            1e6f,
            99,
            1e3,
            4};
  r.terms[2].findings = {f};
  const nlohmann::ordered_json j = report_json(r);
  REQUIRE(j["findings"].size() == 1);
  CHECK(j["findings"][0]["precision"] == "fp16");
  CHECK(count(report_markdown(r), "| D_GGX(float,float) | fp16 | inf | unstable | Roughness low end, NoH high end |") ==
        1);
  CHECK(count(report_html(r), "<td>D_GGX(float,float)</td><td>fp16</td><td>inf</td><td>unstable</td>") == 1);
  CHECK(has_unstable_finding(r));
}
