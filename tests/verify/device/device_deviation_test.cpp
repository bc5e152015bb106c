// tests/verify/device/device_deviation_test.cpp — the deviations file format: the built-in entries, driver
// versions and which devices an entry names, and every malformed document as its one-line error.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "verify/device/device_deviation.h"

using namespace brdf;
using namespace brdf::verify;

namespace {
DeviceInfo device(std::string driver_name, std::string driver_info) {
  DeviceInfo d;
  d.driver_name = std::move(driver_name);
  d.driver_info = std::move(driver_info);
  return d;
}
std::string error_of(std::string_view text) {
  try {
    parse_deviations(text, "dev.json");
  } catch (const DeviationError& e) {
    return e.what();
  }
  return "(no error)";
}
// One entry with |field| replaced (or added) by |value|, the rest valid.
std::string entry_with(const std::string& field, const std::string& value) {
  std::string fields[][2] = {{"driver", "\"llvmpipe\""}, {"version", "{\"min\": \"22.3\", \"max\": \"22.3.6\"}"},
                             {"op", "\"exp2\""},         {"range", "[-0.1, -0.04]"},
                             {"excess_ulp", "0.34"},     {"note", "\"measured\""}};
  std::string s = "{\"deviations\": [{";
  bool replaced = false;
  for (auto& [k, v] : fields) {
    if (k == field) {
      replaced = true;
      if (value.empty()) continue;  // dropped
    }
    s += "\"" + k + "\": " + (k == field ? value : v) + ", ";
  }
  if (!replaced) s += "\"" + field + "\": " + value + ", ";
  s.resize(s.size() - 2);
  return s + "}]}";
}
}  // namespace

TEST_CASE("device_deviation_test: the built-in entries are lavapipe's exp2 and exp, covering the measured worst") {
  const std::vector<DeviceDeviation>& b = builtin_deviations();
  REQUIRE(b.size() == 2);
  // bench/README.md section 6: exp2's worst is 3.4622 ULP at x = -0.06521919 against 3 + 2|x| = 3.1304,
  // exp's 3.4918 ULP at x = -0.045206502 against 3.0904. Each entry must hold its op's worst point and excess.
  struct Worst {
    ir::Op op;
    float x;
    double ulp;
  };
  for (const Worst& w : {Worst{ir::Op::Exp2, -0.06521919f, 3.4622}, Worst{ir::Op::Exp, -0.045206502f, 3.4918}}) {
    const DeviceDeviation* e = nullptr;
    for (const DeviceDeviation& d : b)
      if (d.op == w.op) e = &d;
    REQUIRE(e != nullptr);
    CAPTURE(describe(*e));
    CHECK(e->driver == "llvmpipe");
    CHECK(e->version_min == "22.3.6");
    CHECK(e->version_max == "22.3.6");
    CHECK(e->source == "built-in");
    CHECK(static_cast<float>(e->lo) <= w.x);
    CHECK(w.x <= static_cast<float>(e->hi));
    CHECK(e->excess_ulp >= w.ulp - (3.0 + 2.0 * std::fabs(w.x)));
    CHECK(e->excess_ulp < w.ulp - (3.0 + 2.0 * std::fabs(w.x)) + 0.02);  // a small margin, not a blanket
    CHECK(e->note.find("bench_exp2_probe") != std::string::npos);
  }
}

TEST_CASE("device_deviation_test: the driver version is the first dotted number of driverInfo") {
  CHECK(driver_version(device("llvmpipe", "Mesa 22.3.6 (LLVM 15.0.6)")) == "22.3.6");
  CHECK(driver_version(device("radv", "Mesa 23.1.0-devel (git-1234abcd)")) == "23.1.0");
  CHECK(driver_version(device("NVIDIA", "535.54.03")) == "535.54.03");
  CHECK(driver_version(device("x", "build 7, 2024.Q1")) == "");  // neither 7 nor 2024.Q1 is a dotted number
  CHECK(driver_version(device("x", "v3")) == "");
  CHECK(driver_version(device("x", "")) == "");
}

TEST_CASE("device_deviation_test: an entry names a device by driver name and an inclusive version range") {
  DeviceDeviation d;
  d.driver = "llvmpipe";
  d.version_min = "22.3";
  d.version_max = "22.3.6";
  CHECK(applies_to(d, device("llvmpipe", "Mesa 22.3.6 (LLVM 15.0.6)")));
  CHECK(applies_to(d, device("llvmpipe", "Mesa 22.3.0")));  // 22.3 is 22.3.0
  CHECK_FALSE(applies_to(d, device("llvmpipe", "Mesa 22.3.7 (LLVM 15.0.6)")));
  CHECK_FALSE(applies_to(d, device("llvmpipe", "Mesa 22.2.9")));
  CHECK_FALSE(applies_to(d, device("llvmpipe", "Mesa (git)")));  // version unknown
  CHECK_FALSE(applies_to(d, device("radv", "Mesa 22.3.6")));
  CHECK_FALSE(applies_to(d, device("LLVMPIPE", "Mesa 22.3.6")));  // the name exactly
  d.version_max.clear();                                          // open above
  CHECK(applies_to(d, device("llvmpipe", "Mesa 23.0.0")));
  d.version_min.clear();  // no range: every version, even an unknown one
  CHECK(applies_to(d, device("llvmpipe", "")));
}

TEST_CASE("device_deviation_test: a valid document, and every field read as written") {
  const auto d = parse_deviations(entry_with("note", "\"from the probe\""), "dev.json");
  REQUIRE(d.size() == 1);
  CHECK(d[0].driver == "llvmpipe");
  CHECK(d[0].version_min == "22.3");
  CHECK(d[0].version_max == "22.3.6");
  CHECK(d[0].op == ir::Op::Exp2);
  CHECK(d[0].lo == -0.1);
  CHECK(d[0].hi == -0.04);
  CHECK(d[0].excess_ulp == 0.34);
  CHECK(d[0].note == "from the probe");
  CHECK(d[0].source == "dev.json");
  CHECK(describe(d[0]) == "llvmpipe 22.3-22.3.6 exp2 x in [-0.1, -0.04]: up to 0.34 ULP beyond the bound");
  CHECK(parse_deviations(entry_with("version", ""), "dev.json")[0].version_min.empty());  // version is optional
  CHECK(parse_deviations("{\"deviations\": []}", "dev.json").empty());
}

TEST_CASE("device_deviation_test: a malformed document is one line naming the file and where") {
  CHECK(error_of("{\"deviations\": [}") ==
        "dev.json:1:17: invalid JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a "
        "literal");
  CHECK(error_of("{\"deviations\": [],\n \"x\" 1}") ==
        "dev.json:2:6: invalid JSON: syntax error while parsing object separator - unexpected number literal; "
        "expected ':'");
  CHECK(error_of("[]") == "dev.json: top level: expected an object {\"deviations\": [...]}, got []");
  CHECK(error_of("{\"entries\": []}") == "dev.json: top level: unknown key 'entries' (expected deviations)");
  CHECK(error_of("{}") == "dev.json: top level: missing key 'deviations'");
  CHECK(error_of("{\"deviations\": {}}") == "dev.json: deviations: expected an array, got {}");
  CHECK(error_of(entry_with("op", "\"exp3\"")) ==
        "dev.json: deviations[0].op: unknown op 'exp3' (ops with a deviation: exp, exp2)");
  CHECK(
      error_of(entry_with("op", "\"log2\"")) ==
      "dev.json: deviations[0].op: op 'log2' has no ULP bound a deviation can widen (ops with a deviation: exp, exp2)");
  CHECK(error_of(entry_with("op", "\"Exp2\"")) ==
        "dev.json: deviations[0].op: unknown op 'Exp2' (ops with a deviation: exp, exp2)");
  CHECK(error_of(entry_with("range", "[-0.04, -0.1]")) == "dev.json: deviations[0].range: lo -0.04 is above hi -0.1");
  CHECK(error_of(entry_with("range", "[-0.04]")) == "dev.json: deviations[0].range: expected [lo, hi], got [-0.04]");
  CHECK(error_of(entry_with("range", "[\"a\", 1]")) ==
        "dev.json: deviations[0].range[0]: expected a number, got \"a\"");
  CHECK(error_of(entry_with("range", "[-1e39, 1]")) ==
        "dev.json: deviations[0].range: -1e+39 is outside the float range");
  CHECK(error_of(entry_with("excess_ulp", "0")) ==
        "dev.json: deviations[0].excess_ulp: expected more than 0 ULP, got 0");
  CHECK(error_of(entry_with("excess_ulp", "-0.5")) ==
        "dev.json: deviations[0].excess_ulp: expected more than 0 ULP, got -0.5");
  CHECK(error_of(entry_with("excess", "0.5")) ==
        "dev.json: deviations[0]: unknown key 'excess' (expected driver, version, op, range, excess_ulp, note)");
  CHECK(error_of(entry_with("note", "")) == "dev.json: deviations[0]: missing key 'note'");
  CHECK(error_of(entry_with("driver", "\"\"")) == "dev.json: deviations[0].driver: empty driver name");
  CHECK(error_of(entry_with("version", "{\"min\": \"22.x\"}")) ==
        "dev.json: deviations[0].version.min: bad version '22.x' (expected numbers separated by dots: \"22.3.6\")");
  CHECK(error_of(entry_with("version", "{\"min\": \"23\", \"max\": \"22.3.6\"}")) ==
        "dev.json: deviations[0].version: min 23 is above max 22.3.6");
  CHECK(error_of(entry_with("version", "{\"newest\": \"23\"}")) ==
        "dev.json: deviations[0].version: unknown key 'newest' (expected min, max)");
  CHECK(error_of("{\"deviations\": [7]}") == "dev.json: deviations[0]: expected an object, got 7");
}

TEST_CASE("device_deviation_test: an unreadable file is one line naming it") {
  try {
    load_deviations("/nonexistent/dev.json");
    FAIL("no error");
  } catch (const DeviationError& e) {
    CHECK(std::string(e.what()) == "cannot read deviations file '/nonexistent/dev.json': No such file or directory");
  }
  const std::string path = (std::filesystem::temp_directory_path() / "brdfgen-device-deviation-test.json").string();
  std::ofstream(path) << entry_with("excess_ulp", "1.5");
  const auto d = load_deviations(path);
  std::filesystem::remove(path);
  REQUIRE(d.size() == 1);
  CHECK(d[0].excess_ulp == 1.5);
  CHECK(d[0].source == path);
}
