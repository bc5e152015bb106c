// verify/report/report.cpp — table, JSON and JUnit renderings of a RunResult.
#include "verify/report/report.h"

#include <fmt/format.h>
#include <algorithm>

#include "verify/report/xml_escape.h"
#include "verify/run/precision_rules.h"
#include "verify/run/reproducer.h"

namespace brdf::verify {

namespace {
std::string ulps(uint64_t u) {
  return u == UINT64_MAX ? std::string("NaN") : u >= (uint64_t{1} << 32) ? std::string(">2^32") : std::to_string(u);
}
// Exact-op rows measure the distance to the exact value only where it is another backend's (see
// verify/run/stages/scan.h): "-" (JSON null) where it was not measured.
bool exact_op_row(const BackendResult& b) { return b.check == "exact" || b.backend == "cpp/exact-op"; }
bool measured(const BackendResult& b, size_t c) { return b.to_exact[c].count > 0 || !exact_op_row(b); }
nlohmann::json summary_json(const UlpSummary& s) {
  return {{"max_ulp", s.max}, {"p999_ulp", s.p999}, {"mean_ulp", s.mean}, {"max_bits", s.max_bits}};
}
nlohmann::json deviation_json(const DeviceDeviation& d) {
  return {{"driver", d.driver},
          {"version", {{"min", d.version_min}, {"max", d.version_max}}},
          {"op", std::string(ir::op_info(d.op).token)},
          {"range", {d.lo, d.hi}},
          {"excess_ulp", d.excess_ulp},
          {"note", d.note},
          {"source", d.source}};
}
// " allowed with the deviation=[lo, hi]" per result component ("| [x] ..." for vectors).
std::string raised_intervals(const Waiver& w) {
  std::string s;
  for (size_t c = 0; c < w.allowed.size(); ++c) {
    if (w.allowed.size() > 1) s += fmt::format(" [{}]", "xyzw"[c]);
    s += w.allowed[c].any ? std::string(" allowed with the deviation=any")
                          : fmt::format(" allowed with the deviation=[{}, {}]", hex_and_decimal(w.allowed[c].lo),
                                        hex_and_decimal(w.allowed[c].hi));
  }
  return s;
}
// One line per waiver: the sample, its raised interval, and each entry with its evidence.
std::string waiver_line(const Waiver& w) {
  std::string s = "  waived: " + w.reproducer + raised_intervals(w);
  for (const DeviceDeviation& d : w.entries) s += fmt::format(" | {} ({}): {}", describe(d), d.source, d.note);
  return s;
}
size_t outside_domain_samples(const RunResult& r) {
  size_t n = 0;
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) n += b.outside_domain;
  return n;
}

size_t waived_samples(const RunResult& r) {
  size_t n = 0;
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) n += b.waived;
  return n;
}
}  // namespace

namespace {
constexpr size_t kInDomain = static_cast<size_t>(InputClass::InDomain);
constexpr size_t kExtreme = static_cast<size_t>(InputClass::Extreme);

// The backend a term's one line shows: the one with the most failures, else the most waived samples, else
// the one farthest from the exact value over in-domain samples (the first in report order on a tie).
const BackendResult* worst_backend(const TermResult& t) {
  const BackendResult* worst = nullptr;
  for (const BackendResult& b : t.backends) {
    if (b.skipped) continue;
    if (!worst || b.failures > worst->failures || (b.failures == worst->failures && b.waived > worst->waived) ||
        (b.failures == worst->failures && b.waived == worst->waived &&
         b.to_exact[kInDomain].max > worst->to_exact[kInDomain].max))
      worst = &b;
  }
  return worst;
}

// What the C++ is in an fp16 or relaxed run, where it is not that precision's ("" where it is).
std::string cpp_line(const RunResult& r) {
  if (r.precision == spec::Precision::Relaxed) return "cpp: C++ has no relaxed type: the float C++ is relaxed's\n";
  if (cpp_stands_in(r.precision))
    return "cpp: the C++ target has no fp16 yet (brdf::half): the float C++ stands in as the reference, not judged\n";
  return "";
}

// fp32 runs print what they printed before precisions existed; fp16 and relaxed runs name theirs and add
// the device's fp16 line.
std::string header(const RunResult& r) {
  const bool fp32 = r.precision == spec::Precision::Fp32;
  return fmt::format(
      "brdfgen verify: profile {}{}, device {}, seed {}, {} random samples per term, workgroup size {}\n{}exact ops: "
      "{}{}\n",
      spec::to_string(r.profile), fp32 ? "" : fmt::format(", precision {}", spec::to_string(r.precision)), r.device,
      r.seed, r.samples, r.workgroup_size, fp32 ? "" : describe(r.fp16) + "\n" + cpp_line(r), r.op_probe.summary,
      r.op_probe.correctly_rounded ? "" : "; the exact-op backends are skipped");
}

// The message of a skipped backend: why it did not run.
std::string skip_reason(const RunResult& r, const BackendResult& b) {
  if (b.check == "exact") return r.op_probe.summary;
  if (b.backend == "cpp")
    return "the C++ target has no fp16 yet (brdf::half): the float C++ stands in as the reference, not judged";
  return fmt::format("the device has no shaderFloat16: {} kernels cannot run", spec::to_string(r.precision));
}

// Every backend's row (--details): today's columns over in-domain samples, then the extreme set's.
std::string backend_rows(const RunResult& r) {
  std::string s =
      fmt::format("{:<44} {:<24} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>11} {:>9} {:>9}\n", "term", "backend", "result",
                  "fails", "max→C++", "p99.9", "max→exact", "bits", "bound", "ext fails", "ext bits");
  for (const TermResult& t : r.terms) {
    for (const BackendResult& b : t.backends) {
      if (b.skipped) {
        s += fmt::format("{:<44} {:<24} {:>6}\n", t.key, b.backend, "skip");
        continue;
      }
      std::string bound = b.check == "ieee" || b.check == "exact" ? b.check
                          : b.check == "budget"                   ? fmt::format("{}+{}", ulps(b.bound_ulp), b.budget)
                                                                  : ulps(b.bound_ulp);
      const UlpSummary &to_cpp = b.to_cpp[kInDomain], &to_exact = b.to_exact[kInDomain];
      auto bits = [&](size_t c) { return measured(b, c) ? fmt::format("{:.1f}", b.to_exact[c].max_bits) : "-"; };
      s += fmt::format("{:<44} {:<24} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8} {:>11} {:>9} {:>9}\n", t.key, b.backend,
                       b.pass ? std::string(b.verdict()) : "FAIL", b.failures_by_class[kInDomain], ulps(to_cpp.max),
                       ulps(to_cpp.p999), measured(b, kInDomain) ? ulps(to_exact.max) : "-", bits(kInDomain), bound,
                       b.failures_by_class[kExtreme], bits(kExtreme));
    }
    std::string shared;  // variants that ran an earlier variant's program
    for (const BackendResult& b : t.backends)
      if (!b.same_program_as.empty())
        shared += fmt::format("{}{} = {}", shared.empty() ? "; the same SPIR-V program, run once: " : ", ", b.backend,
                              b.same_program_as);
    s += fmt::format(
        "{:<44} rewriting moved as-shipped from pinned by ≤ {} ULP (GLSL), ≤ {} ULP (HLSL); {} samples ({} "
        "in the domain, {} extreme){}{}\n",
        t.key, ulps(t.rewrite_glsl), ulps(t.rewrite_hlsl), t.samples, t.classes[kInDomain], t.classes[kExtreme], shared,
        t.reused_from.empty() ? std::string()
                              : fmt::format("; the {} run's result (the same code, not run again)", t.reused_from));
  }
  return s;
}

// One line per term: the verdict, the worst backend and its error over in-domain samples, and the
// extreme set's failing results (over every backend).
std::string term_lines(const RunResult& r) {
  size_t w_key = 4;
  for (const TermResult& t : r.terms) w_key = std::max(w_key, t.key.size());
  std::string s =
      fmt::format("{:<{}} {:>6}  {:<24} {:>9} {:>10} {:>6}   {}\n", "term", w_key, "result", "worst backend", "max→C++",
                  "max→exact", "bits", "extreme set (failing results / samples)");
  for (const TermResult& t : r.terms) {
    const BackendResult* w = worst_backend(t);
    size_t extreme_failures = 0;
    bool waived = false;
    for (const BackendResult& b : t.backends) extreme_failures += b.failures_by_class[kExtreme], waived |= b.waived > 0;
    s += fmt::format(
        "{:<{}} {:>6}  {:<24} {:>9} {:>10} {:>6.1f}   {} / {}{}\n", t.key, w_key,
        !t.pass  ? "FAIL"
        : waived ? "waived"
                 : "pass",
        w ? w->backend : "-", w ? ulps(w->to_cpp[kInDomain].max) : "-", w ? ulps(w->to_exact[kInDomain].max) : "-",
        w ? w->to_exact[kInDomain].max_bits : 0.0, extreme_failures, t.classes[kExtreme],
        t.reused_from.empty() ? std::string()
                              : fmt::format("; the {} run's result (the same code, not run again)", t.reused_from));
  }
  return s;
}
}  // namespace

std::string format_table(const RunResult& r, bool details) {
  std::string s = header(r) + (details ? backend_rows(r) : term_lines(r));
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends)
      for (const std::string& line : b.brief_reproducers) s += line + "\n";
  if (waived_samples(r) > 0)
    s += "waived: failing samples that known device deviations cover (the driver's defect, as recorded):\n";
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) {
      if (b.waived == 0) continue;
      s += fmt::format("{} {}: {} samples waived{}\n", t.key, b.backend, b.waived,
                       b.waived > b.waivers.size() ? fmt::format(" (the first {} shown)", b.waivers.size()) : "");
      for (const Waiver& w : b.waivers) s += waiver_line(w) + "\n";
    }
  if (outside_domain_samples(r) > 0)
    s += "outside the domain: as-shipped results the budget would fail at inputs outside the parameters' declared "
         "domains (legal rewriting is bounded by nothing there; reported, not failed):\n";
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) {
      if (b.outside_domain == 0) continue;
      s += fmt::format("{} {}: {} samples{}\n", t.key, b.backend, b.outside_domain,
                       b.outside_domain > b.outside_domain_reproducers.size()
                           ? fmt::format(" (the first {} shown)", b.outside_domain_reproducers.size())
                           : "");
      for (const std::string& line : b.outside_domain_reproducers) s += "  outside: " + line + "\n";
    }
  bool header_done = false;
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends)
      if (b.backend == "cpp" && !b.brief_worst_to_exact.empty()) {
        if (!header_done)
          s += "largest error of the float evaluation against the exact value over in-domain samples:\n";
        header_done = true;
        s += "  " + b.brief_worst_to_exact + "\n";
      }
  for (const std::string& m : r.validation_messages) s += "validation: " + m + "\n";
  size_t failed = 0;
  for (const TermResult& t : r.terms) failed += t.pass ? 0 : 1;
  s += fmt::format("{} terms: {} passed, {} failed", r.terms.size(), r.terms.size() - failed, failed);
  if (const size_t w = waived_samples(r); w > 0) s += fmt::format("; {} samples waived (known device deviations)", w);
  if (r.gpu_skipped) s += fmt::format("; {} GPU backends skipped (no shaderFloat16), not passed", r.skipped_backends);
  if (const size_t o = outside_domain_samples(r); o > 0)
    s += fmt::format("; {} as-shipped results outside the domain not held to the budget", o);
  s += "\n";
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
  if (r.precision != spec::Precision::Fp32) {  // (fp32 runs keep the JSON they had before precisions existed)
    j["precision"] = std::string(spec::to_string(r.precision));
    j["fp16"] = to_json(r.fp16);
    j["gpu_skipped"] = r.gpu_skipped;
    j["skipped_backends"] = r.skipped_backends;
  }
  j["seed"] = r.seed;
  j["op_probe"] = {{"correctly_rounded", r.op_probe.correctly_rounded},
                   {"inputs", r.op_probe.inputs},
                   {"mismatches", r.op_probe.mismatches},
                   {"summary", r.op_probe.summary}};
  j["samples"] = r.samples;
  j["pass"] = r.pass;
  j["validation_messages"] = r.validation_messages;
  j["deviations"] = nlohmann::json::array();  // the known deviations that apply to the device
  for (const DeviceDeviation& d : r.deviations) j["deviations"].push_back(deviation_json(d));
  j["terms"] = nlohmann::json::array();
  for (const TermResult& t : r.terms) {
    nlohmann::json jt{{"term", t.key},
                      {"samples", t.samples},
                      {"extremes", t.extremes},
                      {"classes", {{kInputClassNames[0], t.classes[0]}, {kInputClassNames[1], t.classes[1]}}},
                      {"pass", t.pass},
                      {"rewrite_ulp", {{"glsl", t.rewrite_glsl}, {"hlsl", t.rewrite_hlsl}}}};
    if (!t.reused_from.empty()) jt["reused_from"] = t.reused_from;
    jt["backends"] = nlohmann::json::array();
    for (const BackendResult& b : t.backends) {
      nlohmann::json waivers = nlohmann::json::array();
      for (const Waiver& w : b.waivers) {
        nlohmann::json allowed = nlohmann::json::array(), entries = nlohmann::json::array();
        for (const FloatInterval& iv : w.allowed)
          allowed.push_back(iv.any ? nlohmann::json("any") : nlohmann::json{iv.lo, iv.hi});
        for (const DeviceDeviation& d : w.entries) entries.push_back(deviation_json(d));
        waivers.push_back({{"sample", w.sample},
                           {"reproducer", w.reproducer},
                           {"allowed_with_deviations", allowed},
                           {"entries", entries}});
      }
      nlohmann::json jb{{"backend", b.backend},
                        {"check", b.check},
                        {"pass", b.pass},
                        {"verdict", std::string(b.verdict())},
                        {"waived", b.waived},
                        {"waivers", waivers},
                        {"samples", b.samples},
                        {"failures", b.failures},
                        {"bound_ulp", b.bound_ulp},
                        {"budget_ulp", b.budget},
                        {"beyond_bound_ulp", b.beyond_bound},
                        {"reproducers", b.reproducers}};
      for (size_t c = 0; c < kInputClasses; ++c)
        jb[kInputClassNames[c]] = {{"defined", b.defined[c]},
                                   {"failures", b.failures_by_class[c]},
                                   {"to_cpp", summary_json(b.to_cpp[c])},
                                   {"to_exact", measured(b, c) ? summary_json(b.to_exact[c]) : nlohmann::json(nullptr)},
                                   {"worst_to_exact", b.worst_to_exact[c]}};
      if (b.outside_domain > 0) {
        jb["outside_domain"] = b.outside_domain;
        jb["outside_domain_reproducers"] = b.outside_domain_reproducers;
      }
      jt["backends"].push_back(std::move(jb));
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
    for (const BackendResult& b : t.backends)
      ++tests, failures += b.pass ? 0 : 1, skipped += b.skipped || b.verdict() == "waived";
  const std::string name = r.precision == spec::Precision::Fp32
                               ? std::string(spec::to_string(r.profile))
                               : fmt::format("{} {}", spec::to_string(r.profile), spec::to_string(r.precision));
  std::string s = fmt::format("{}<testsuite name=\"brdfgen verify {}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n",
                              indent, name, tests, failures, skipped);
  for (const TermResult& t : r.terms)
    for (const BackendResult& b : t.backends) {
      s += fmt::format("{}  <testcase classname=\"{}\" name=\"{}\"", indent, xml_escape(t.key), xml_escape(b.backend));
      if (b.skipped) {
        s += fmt::format(">\n{}    <skipped message=\"{}\"/>\n{}  </testcase>\n", indent, xml_escape(skip_reason(r, b)),
                         indent);
        continue;
      }
      if (b.verdict() == "pass") {
        s += "/>\n";
        continue;
      }
      std::string waived_body;
      for (const Waiver& w : b.waivers) waived_body += waiver_line(w) + "\n";
      if (b.pass) {           // passes only because of waivers: skipped, with the evidence
        std::string entries;  // each entry once
        std::vector<std::string> seen;
        for (const Waiver& w : b.waivers)
          for (const DeviceDeviation& d : w.entries)
            if (std::string e = fmt::format("{} ({}): {}", describe(d), d.source, d.note);
                std::find(seen.begin(), seen.end(), e) == seen.end())
              seen.push_back(e), entries += "; " + e;
        s += fmt::format(
            ">\n{}    <skipped message=\"{} of {} samples waived by known device deviations{}\">{}</skipped>\n{}  "
            "</testcase>\n",
            indent, b.waived, b.samples, xml_escape(entries), xml_escape(waived_body), indent);
        continue;
      }
      std::string body;
      for (const std::string& line : b.reproducers) body += line + "\n";
      s += fmt::format(">\n{}    <failure message=\"{} of {} samples failed ({}){}\">{}</failure>\n{}  </testcase>\n",
                       indent, b.failures, b.samples, b.check,
                       b.waived > 0 ? fmt::format("; {} more waived by known device deviations", b.waived) : "",
                       xml_escape(body + waived_body), indent);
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
