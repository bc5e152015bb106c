// verify/report.cpp — table, JSON and JUnit renderings of a RunResult.
#include "verify/report.h"

#include <fmt/format.h>

namespace brdf::verify {

namespace {
std::string ulps(uint64_t u) {
  return u == UINT64_MAX ? std::string("NaN") : u >= (uint64_t{1} << 32) ? std::string(">2^32") : std::to_string(u);
}
std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
bool exact_op_row(const BackendResult& b) { return b.check == "exact" || b.backend == "cpp/exact-op"; }
nlohmann::json summary_json(const UlpSummary& s) {
  return {{"max_ulp", s.max}, {"p999_ulp", s.p999}, {"mean_ulp", s.mean}, {"max_bits", s.max_bits}};
}
}  // namespace

std::string format_table(const RunResult& r) {
  std::string s =
      fmt::format("brdfgen verify: profile {}, device {}, seed {}, {} random samples per term, workgroup size {}\n",
                  spec::to_string(r.profile), r.device, r.seed, r.samples, r.workgroup_size);
  s += fmt::format("exact ops: {}{}\n", r.op_probe.summary,
                   r.op_probe.correctly_rounded ? "" : "; the exact-op backends are skipped");
  s += fmt::format("{:<44} {:<24} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>9}\n", "term", "backend", "result", "fails",
                   "max→C++", "p99.9", "max→exact", "bits", "bound");
  for (const TermResult& t : r.terms) {
    for (const BackendResult& b : t.backends) {
      if (b.skipped) {
        s += fmt::format("{:<44} {:<24} {:>6}\n", t.key, b.backend, "skip");
        continue;
      }
      std::string bound = b.check == "ieee" || b.check == "exact" ? b.check
                          : b.check == "budget"                   ? fmt::format("{}+{}", ulps(b.bound_ulp), b.budget)
                                                                  : ulps(b.bound_ulp);
      // Exact-op rows measure the distance to the exact value only where it is another backend's (see
      // conformance_run.cpp): "-" where it was not measured.
      const bool measured = b.to_exact.count > 0 || !exact_op_row(b);
      s += fmt::format("{:<44} {:<24} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>9}\n", t.key, b.backend,
                       b.pass ? "pass" : "FAIL", b.failures, ulps(b.to_cpp.max), ulps(b.to_cpp.p999),
                       measured ? ulps(b.to_exact.max) : "-",
                       measured ? fmt::format("{:.1f}", b.to_exact.max_bits) : "-", bound);
    }
    std::string shared;  // variants that ran an earlier variant's program
    for (const BackendResult& b : t.backends)
      if (!b.same_program_as.empty())
        shared += fmt::format("{}{} = {}", shared.empty() ? "; the same SPIR-V program, run once: " : ", ", b.backend,
                              b.same_program_as);
    s += fmt::format(
        "{:<44} rewriting moved as-shipped from pinned by ≤ {} ULP (GLSL), ≤ {} ULP (HLSL); {} samples ({} "
        "extreme){}{}\n",
        t.key, ulps(t.rewrite_glsl), ulps(t.rewrite_hlsl), t.samples, t.extremes, shared,
        t.reused_from.empty() ? std::string()
                              : fmt::format("; the {} run's result (the same code, not run again)", t.reused_from));
  }
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends)
      for (const std::string& line : b.reproducers) s += line + "\n";
  bool header = false;
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends)
      if (b.backend == "cpp" && !b.worst_to_exact.empty()) {
        if (!header) s += "largest error of the float evaluation against the exact value, per term:\n";
        header = true;
        s += "  " + b.worst_to_exact + "\n";
      }
  for (const std::string& m : r.validation_messages) s += "validation: " + m + "\n";
  size_t failed = 0;
  for (const TermResult& t : r.terms) failed += t.pass ? 0 : 1;
  s += fmt::format("{} terms: {} passed, {} failed\n", r.terms.size(), r.terms.size() - failed, failed);
  return s;
}

std::string format_times(const RunResult& r) {
  const RunTimes& t = r.times;
  return fmt::format(
      "time: total {:.2f} s = inputs {:.2f} + compile {:.2f} + first dispatch {:.2f} + dispatch {:.2f} + C++ {:.2f} "
      "+ reference {:.2f} + intervals {:.2f} + compare {:.2f} (+ rest); inputs, exact and IEEE values, and "
      "shader programs took {:.2f}, {:.2f} and {:.2f} thread-s on a background thread, overlapping the rest; "
      "intervals for {} samples\n",
      t.total, t.inputs, t.compile, t.first_dispatch, t.dispatch, t.cpp, t.reference, t.intervals, t.compare,
      t.inputs_busy, t.reference_busy, t.compile_busy, r.intervals_computed);
}

nlohmann::json to_json(const RunResult& r) {
  nlohmann::json j;
  j["device"] = r.device;
  j["profile"] = std::string(spec::to_string(r.profile));
  j["seed"] = r.seed;
  j["op_probe"] = {{"correctly_rounded", r.op_probe.correctly_rounded},
                   {"inputs", r.op_probe.inputs},
                   {"mismatches", r.op_probe.mismatches},
                   {"summary", r.op_probe.summary}};
  j["samples"] = r.samples;
  j["pass"] = r.pass;
  j["validation_messages"] = r.validation_messages;
  j["terms"] = nlohmann::json::array();
  for (const TermResult& t : r.terms) {
    nlohmann::json jt{{"term", t.key},
                      {"samples", t.samples},
                      {"extremes", t.extremes},
                      {"pass", t.pass},
                      {"rewrite_ulp", {{"glsl", t.rewrite_glsl}, {"hlsl", t.rewrite_hlsl}}}};
    if (!t.reused_from.empty()) jt["reused_from"] = t.reused_from;
    jt["backends"] = nlohmann::json::array();
    for (const BackendResult& b : t.backends) {
      jt["backends"].push_back(
          {{"backend", b.backend},
           {"check", b.check},
           {"pass", b.pass},
           {"samples", b.samples},
           {"defined", b.defined},
           {"failures", b.failures},
           {"to_cpp", summary_json(b.to_cpp)},
           {"to_exact", b.to_exact.count == 0 && exact_op_row(b) ? nlohmann::json(nullptr) : summary_json(b.to_exact)},
           {"bound_ulp", b.bound_ulp},
           {"budget_ulp", b.budget},
           {"beyond_bound_ulp", b.beyond_bound},
           {"reproducers", b.reproducers},
           {"worst_to_exact", b.worst_to_exact}});
      if (!b.same_program_as.empty()) jt["backends"].back()["same_program_as"] = b.same_program_as;
      if (b.skipped) jt["backends"].back()["skipped"] = true;
    }
    j["terms"].push_back(std::move(jt));
  }
  return j;
}

namespace {
// One <testsuite> element, indented by |indent|.
std::string junit_suite(const RunResult& r, const std::string& indent) {
  size_t tests = 0, failures = 0, skipped = 0;
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) ++tests, failures += b.pass ? 0 : 1, skipped += b.skipped ? 1 : 0;
  std::string s = fmt::format("{}<testsuite name=\"brdfgen verify {}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n",
                              indent, spec::to_string(r.profile), tests, failures, skipped);
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) {
      s += fmt::format("{}  <testcase classname=\"{}\" name=\"{}\"", indent, xml_escape(t.key), xml_escape(b.backend));
      if (b.skipped) {
        s += fmt::format(">\n{}    <skipped message=\"{}\"/>\n{}  </testcase>\n", indent,
                         xml_escape(r.op_probe.summary), indent);
        continue;
      }
      if (b.pass) {
        s += "/>\n";
        continue;
      }
      std::string body;
      for (const std::string& line : b.reproducers) body += line + "\n";
      s += fmt::format(">\n{}    <failure message=\"{} of {} samples failed ({})\">{}</failure>\n{}  </testcase>\n",
                       indent, b.failures, b.samples, b.check, xml_escape(body), indent);
    }
  return s + indent + "</testsuite>\n";
}
constexpr const char* kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
}  // namespace

std::string to_junit(const RunResult& r) { return kXmlDeclaration + junit_suite(r, ""); }

nlohmann::json to_json(const std::vector<RunResult>& runs) {
  if (runs.size() == 1) return to_json(runs[0]);
  nlohmann::json j;
  j["runs"] = nlohmann::json::array();
  for (const RunResult& r : runs) j["runs"].push_back(to_json(r));
  return j;
}

std::string to_junit(const std::vector<RunResult>& runs) {
  if (runs.size() == 1) return to_junit(runs[0]);
  std::string s = std::string(kXmlDeclaration) + "<testsuites>\n";
  for (const RunResult& r : runs) s += junit_suite(r, "  ");
  return s + "</testsuites>\n";
}

}  // namespace brdf::verify
