// tests/verify/report/report_test.cpp — how waived samples reach each rendering: the table (verdict, a count per
// backend and a line per waiver with its entry's note), JSON (verdict, count, waiver records with their
// entries) and JUnit (a testcase that passes only by waivers is skipped, with the message).
#include <doctest/doctest.h>

#include "verify/report/report.h"

using namespace brdf;
using namespace brdf::verify;

namespace {
RunResult run_with_waiver(bool also_failing) {
  DeviceDeviation d;
  d.driver = "llvmpipe";
  d.version_min = d.version_max = "22.3.6";
  d.op = ir::Op::Exp2;
  d.lo = -0.1, d.hi = -0.04;
  d.excess_ulp = 0.34;
  d.note = "measured by the probe";
  d.source = "built-in";
  Waiver w;
  w.sample = 17;
  w.entries = {d};
  w.allowed = {FloatInterval{0.5f, 1.0f}};
  w.reproducer = "brdfgen verify --api ue4 --terms T --seed 2: T(float) glsl/pinned/emitted sample 17: x=...";
  BackendResult b;
  b.backend = "glsl/pinned/emitted";
  b.check = "interval";
  b.samples = 100;
  b.waived = 1;
  b.waivers = {w};
  b.failures = also_failing ? 1 : 0;
  b.pass = !also_failing;
  if (also_failing) b.reproducers = {"the failing reproducer"};
  BackendResult plain;
  plain.backend = "cpp";
  plain.check = "ieee";
  plain.samples = 100;
  TermResult t;
  t.key = "T(float)";
  t.samples = 100;
  t.backends = {b, plain};
  t.pass = !also_failing;
  RunResult r;
  r.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
  r.terms = {t};
  r.deviations = {d};
  r.pass = t.pass;
  return r;
}
}  // namespace

TEST_CASE("report_test: a waived backend is shown, counted and explained in the table") {
  const std::string s = format_table(run_with_waiver(false), true);
  CAPTURE(s);
  CHECK(s.find("T(float)                                     glsl/pinned/emitted      waived         0") !=
        std::string::npos);
  CHECK(s.find("\nT(float) glsl/pinned/emitted: 1 samples waived\n") != std::string::npos);
  CHECK(s.find("\n  waived: brdfgen verify --api ue4 --terms T --seed 2: T(float) glsl/pinned/emitted sample 17: x=... "
               "allowed with the deviation=[0x3f000000 (0.5), 0x3f800000 (1)] | llvmpipe 22.3.6 exp2 x in [-0.1, "
               "-0.04]: up to 0.34 ULP beyond the bound (built-in): measured by the probe\n") != std::string::npos);
  CHECK(s.find("1 terms: 1 passed, 0 failed; 1 samples waived (known device deviations)\n") != std::string::npos);
}

TEST_CASE("report_test: JSON carries the verdict, the count and each waiver with its entry") {
  const nlohmann::json j = to_json(run_with_waiver(false));
  const nlohmann::json& b = j["terms"][0]["backends"][0];
  CHECK(b["verdict"] == "waived");
  CHECK(b["pass"] == true);
  CHECK(b["waived"] == 1);
  CHECK(b["failures"] == 0);
  REQUIRE(b["waivers"].size() == 1);
  CHECK(b["waivers"][0]["sample"] == 17);
  CHECK(b["waivers"][0]["allowed_with_deviations"] == nlohmann::json::parse("[[0.5, 1.0]]"));
  CHECK(b["waivers"][0]["entries"][0] == nlohmann::json::parse(R"({"driver": "llvmpipe",
        "version": {"min": "22.3.6", "max": "22.3.6"}, "op": "exp2", "range": [-0.1, -0.04], "excess_ulp": 0.34,
        "note": "measured by the probe", "source": "built-in"})"));
  CHECK(j["terms"][0]["backends"][1]["verdict"] == "pass");
  CHECK(j["deviations"].size() == 1);
  CHECK(to_json(run_with_waiver(true))["terms"][0]["backends"][0]["verdict"] == "fail");
}

TEST_CASE("report_test: JUnit skips a testcase whose only failures are waived, with the entry as message") {
  const std::string x = to_junit(run_with_waiver(false));
  CAPTURE(x);
  CHECK(x.find("<testsuite name=\"brdfgen verify ue4\" tests=\"2\" failures=\"0\" skipped=\"1\">") !=
        std::string::npos);
  CHECK(x.find("<testcase classname=\"T(float)\" name=\"glsl/pinned/emitted\">\n    <skipped message=\"1 of 100 "
               "samples waived by known device deviations; llvmpipe 22.3.6 exp2 x in [-0.1, -0.04]: up to 0.34 ULP "
               "beyond the bound (built-in): measured by the probe\">  waived: brdfgen verify") != std::string::npos);
  CHECK(x.find("<testcase classname=\"T(float)\" name=\"cpp\"/>") != std::string::npos);
  // Beside a real failure, the waivers are listed in the failure's body and the testcase fails.
  const std::string f = to_junit(run_with_waiver(true));
  CHECK(f.find("tests=\"2\" failures=\"1\" skipped=\"0\">") != std::string::npos);
  CHECK(f.find("<failure message=\"1 of 100 samples failed (interval); 1 more waived by known device deviations\">"
               "the failing reproducer\n  waived: ") != std::string::npos);
  CHECK(f.find("<skipped") == std::string::npos);
}
