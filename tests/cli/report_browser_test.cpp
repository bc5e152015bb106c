// tests/cli/report_browser_test.cpp — `brdfgen report`'s page in a real browser (issue 13 item 7): a report
// over one term of every family, loaded from disk in headless Chromium (Debian's `chromium`, which
// scripts/setup.sh installs; the test fails, not skips, without it), checked from the rendered DOM (every
// family's section with its chart's points and its table's rows) and its console (no message at all: the page
// has no script, so any message is an error). The checker catches a page that lost a family and has a script
// error. Not in the sanitizer build: it runs the same report code as report_cli_test, and a browser start
// (about 5 s) would only add to CI's sanitizer time.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"
#include "verify/backends/process.h"

#if !BRDFGEN_SANITIZE_BUILD
using namespace brdf;

namespace {

const std::vector<std::string> kFamilies = {"diffuse", "ndf", "visibility", "fresnel", "environment"};

struct Page {
  std::string dom, log;
  int status = -1;
};

// Loads |html| files in headless Chromium at once (each with its own profile directory under |work|).
std::vector<Page> load(const std::vector<std::filesystem::path>& html, const std::filesystem::path& work) {
  std::string script;
  for (size_t k = 0; k < html.size(); ++k) {
    const std::filesystem::path base = work / fmt::format("page{}", k);
    script += fmt::format(
        "{{ chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions "
        "--user-data-dir={0}.profile --enable-logging=stderr --v=0 --dump-dom 'file://{1}' >{0}.dom 2>{0}.log; "
        "echo $? >{0}.status; }} & ",
        base.string(), std::filesystem::absolute(html[k]).string());
  }
  verify::run_process(
      {"sh", "-c", "DBUS_SESSION_BUS_ADDRESS=disabled: ; export DBUS_SESSION_BUS_ADDRESS; " + script + "wait"});
  std::vector<Page> out;
  for (size_t k = 0; k < html.size(); ++k) {
    const std::string base = (work / fmt::format("page{}", k)).string();
    const std::string status = test::read_file(base + ".status");
    out.push_back(
        {test::read_file(base + ".dom"), test::read_file(base + ".log"), status.empty() ? -1 : std::stoi(status)});
  }
  return out;
}

// What is wrong with a rendered report page, one line per fault; empty when nothing is.
std::vector<std::string> page_faults(const Page& p) {
  std::vector<std::string> faults;
  if (p.status != 0) faults.push_back(fmt::format("chromium exited with status {}", p.status));
  if (p.dom.find("</html>") == std::string::npos) faults.push_back("no DOM dumped");
  for (const std::string& fam : kFamilies) {
    const size_t at = p.dom.find("<section class=\"family\" id=\"family-" + fam + "\">");
    if (at == std::string::npos) {
      faults.push_back("family " + fam + ": no section");
      continue;
    }
    const std::string section = p.dom.substr(at, p.dom.find("</section>", at) - at);
    if (section.find("<svg") == std::string::npos || section.find("<g class=\"point\"><circle") == std::string::npos)
      faults.push_back("family " + fam + ": no chart with points");
    if (section.find("<table>") == std::string::npos || section.find("<td>") == std::string::npos)
      faults.push_back("family " + fam + ": no table rows");
  }
  // Chromium logs every console message (log, warning, error, uncaught exception) as ":CONSOLE...] "message",
  // source: URL (line)"; the page writes none of its own.
  for (size_t at = p.log.find(":CONSOLE"); at != std::string::npos; at = p.log.find(":CONSOLE", at + 1)) {
    const size_t start = p.log.find("] ", at), end = p.log.find(", source:", at), eol = p.log.find('\n', at);
    faults.push_back("console: " + (start < end && end < eol ? p.log.substr(start + 2, end - start - 2)
                                                             : p.log.substr(at, eol - at)));
  }
  return faults;
}

}  // namespace

TEST_CASE("report_browser_test: report.html in headless Chromium: every family's chart and table, no console message") {
  const verify::ProcessResult found = verify::run_process({"sh", "-c", "command -v chromium"});
  REQUIRE_MESSAGE(found.status == 0, "chromium is not installed: scripts/setup.sh installs Debian's chromium");
  test::TempDir dir;
  const std::filesystem::path out = dir.path / "r";
  const verify::ProcessResult r =
      verify::run_process({BRDFGEN_CLI_PATH, "report", "--terms", "Diffuse_Lambert,D_GGX,Vis_Neumann,F_Schlick,EnvBRDF",
                           "--samples", "256", "--no-cpu-timing", "--out", out.string()});
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  // The planted faults: the environment family's section cut out, and a script that throws.
  std::string html = test::read_file((out / "report.html").string());
  const size_t env = html.find("<section class=\"family\" id=\"family-environment\">");
  REQUIRE(env != std::string::npos);
  std::string broken = html;
  broken.erase(env, broken.find("</section>", env) + 10 - env);
  broken.insert(broken.find("</body>"), "<script>report.show();</script>");
  const std::filesystem::path bad = dir.path / "broken.html";
  std::ofstream(bad) << broken;
  const std::vector<Page> pages = load({out / "report.html", bad}, dir.path);
  CAPTURE(pages[0].log);
  CHECK(page_faults(pages[0]) == std::vector<std::string>{});
  // EnvBRDF reads its AB from a table: the page says why it has no model error.
  CHECK(pages[0].dom.find("No model error (\"-\"): EnvBRDF(float3,float2): its input AB is read from a table") !=
        std::string::npos);
  CHECK(page_faults(pages[1]) ==
        std::vector<std::string>{"family environment: no section",
                                 "console: \"Uncaught ReferenceError: report is not defined\""});
}
#endif
