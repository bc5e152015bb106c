// verify/device/device_deviation.cpp — the deviations file format: parsing with one-line errors, the built-in
// entries (as a document in that format, so that they are read exactly as a user's file is), matching.
#include "verify/device/device_deviation.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace brdf::verify {
namespace {

// The built-in entries: lavapipe's exp2 and exp, measured over every float x with 2^-8 <= |x| < 8 by
// bench_exp2_probe (bench/README.md, section 6). The range is the smallest and largest x whose result
// lies beyond the bound; the excess is the worst measured excess plus a margin of 0.005 ULP, rounded up
// to 0.01 ULP.
constexpr const char* kBuiltin = R"({
  "deviations": [
    {
      "driver": "llvmpipe",
      "version": {"min": "22.3.6", "max": "22.3.6"},
      "op": "exp2",
      "range": [-0.099200636, -0.040409237],
      "excess_ulp": 0.34,
      "note": "Mesa 22.3.6 (LLVM 15.0.6): 4304 floats in the range beyond 3 + 2|x| ULP, the worst 0.3317 ULP beyond (3.4622 against 3.1304) at x = -0.06521919; bench_exp2_probe over every float with 2^-8 <= |x| < 8"
    },
    {
      "driver": "llvmpipe",
      "version": {"min": "22.3.6", "max": "22.3.6"},
      "op": "exp",
      "range": [-0.07358712, -0.028009547],
      "excess_ulp": 0.41,
      "note": "Mesa 22.3.6 (LLVM 15.0.6): 9775 floats in the range beyond 3 + 2|x| ULP, the worst 0.4014 ULP beyond (3.4918 against 3.0904) at x = -0.045206502; bench_exp2_probe over every float with 2^-8 <= |x| < 8"
    }
  ]
})";

constexpr ir::Op kAllOps[] = {
#define BRDF_OP(name, token, prec, arity, flags, eval, member) ir::Op::name,
#include "gen/ir/ops.def"
#undef BRDF_OP
};
// The ops an entry may name (their Vulkan bound is in ULPs, and verify/run/deviation_waiver.cpp widens it).
constexpr ir::Op kSupported[] = {ir::Op::Exp, ir::Op::Exp2};

// A dotted version "22.3.6" as numbers; empty when |s| is not one (digits separated by single dots).
std::vector<unsigned long> version_numbers(std::string_view s) {
  std::vector<unsigned long> parts;
  size_t at = 0;
  while (at <= s.size()) {
    size_t end = s.find('.', at);
    if (end == std::string_view::npos) end = s.size();
    const std::string_view part = s.substr(at, end - at);
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string_view::npos) return {};
    parts.push_back(std::stoul(std::string(part)));
    at = end + 1;
  }
  return parts;
}

// <0, 0, >0 as a compares to b (missing components are 0).
int compare_versions(const std::vector<unsigned long>& a, const std::vector<unsigned long>& b) {
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const unsigned long x = i < a.size() ? a[i] : 0, y = i < b.size() ? b[i] : 0;
    if (x != y) return x < y ? -1 : 1;
  }
  return 0;
}

// "[json.exception.parse_error.101] parse error at line 3, column 14: syntax error ..." as
// "FILE:3:14: invalid JSON: syntax error ...".
std::string parse_error_line(const std::string& source, const std::string& what) {
  const std::string at = "parse error at line ";
  const size_t p = what.find(at);
  if (p != std::string::npos) {
    unsigned line = 0, column = 0;
    int used = 0;
    if (std::sscanf(what.c_str() + p + at.size(), "%u, column %u: %n", &line, &column, &used) == 2 && used > 0)
      return fmt::format("{}:{}:{}: invalid JSON: {}", source, line, column, what.substr(p + at.size() + used));
  }
  const size_t colon = what.find(": ");
  return fmt::format("{}: invalid JSON: {}", source, colon == std::string::npos ? what : what.substr(colon + 2));
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DeviationError(fmt::format("{}: {}: {}", source_, path, what));
  }

  // The keys of |o| must be among |known|.
  void only_keys(const nlohmann::json& o, const std::string& path, std::initializer_list<std::string_view> known) {
    for (auto it = o.begin(); it != o.end(); ++it)
      if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
        std::string list;
        for (std::string_view k : known) list += fmt::format("{}{}", list.empty() ? "" : ", ", k);
        fail(path, fmt::format("unknown key '{}' (expected {})", it.key(), list));
      }
  }
  const nlohmann::json& member(const nlohmann::json& o, const std::string& path, const char* key) {
    if (!o.contains(key)) fail(path, fmt::format("missing key '{}'", key));
    return o.at(key);
  }
  std::string string_at(const nlohmann::json& v, const std::string& path) {
    if (!v.is_string()) fail(path, fmt::format("expected a string, got {}", v.dump()));
    return v.get<std::string>();
  }
  double number_at(const nlohmann::json& v, const std::string& path) {
    if (!v.is_number()) fail(path, fmt::format("expected a number, got {}", v.dump()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, fmt::format("expected a finite number, got {}", v.dump()));
    return x;
  }
  std::string version_at(const nlohmann::json& v, const std::string& path) {
    std::string s = string_at(v, path);
    if (version_numbers(s).empty())
      fail(path, fmt::format("bad version '{}' (expected numbers separated by dots: \"22.3.6\")", s));
    return s;
  }

  DeviceDeviation entry(const nlohmann::json& e, const std::string& path) {
    if (!e.is_object()) fail(path, fmt::format("expected an object, got {}", e.dump()));
    only_keys(e, path, {"driver", "version", "op", "range", "excess_ulp", "note"});
    DeviceDeviation d;
    d.source = source_;
    d.driver = string_at(member(e, path, "driver"), path + ".driver");
    if (d.driver.empty()) fail(path + ".driver", "empty driver name");
    if (e.contains("version")) {
      const nlohmann::json& v = e.at("version");
      const std::string vp = path + ".version";
      if (!v.is_object()) fail(vp, fmt::format("expected an object {{\"min\": ..., \"max\": ...}}, got {}", v.dump()));
      only_keys(v, vp, {"min", "max"});
      if (v.contains("min")) d.version_min = version_at(v.at("min"), vp + ".min");
      if (v.contains("max")) d.version_max = version_at(v.at("max"), vp + ".max");
      if (!d.version_min.empty() && !d.version_max.empty() &&
          compare_versions(version_numbers(d.version_min), version_numbers(d.version_max)) > 0)
        fail(vp, fmt::format("min {} is above max {}", d.version_min, d.version_max));
    }
    const std::string op = string_at(member(e, path, "op"), path + ".op");
    bool known = false, supported = false;
    for (ir::Op o : kAllOps)
      if (ir::has_flag(o, ir::kIntrinsic) && ir::op_info(o).token == op) {
        known = true;
        d.op = o;
        supported = std::find(std::begin(kSupported), std::end(kSupported), o) != std::end(kSupported);
      }
    std::string ops;
    for (ir::Op s : kSupported) ops += fmt::format("{}{}", ops.empty() ? "" : ", ", ir::op_info(s).token);
    if (!known) fail(path + ".op", fmt::format("unknown op '{}' (ops with a deviation: {})", op, ops));
    if (!supported)
      fail(path + ".op",
           fmt::format("op '{}' has no ULP bound a deviation can widen (ops with a deviation: {})", op, ops));
    const nlohmann::json& range = member(e, path, "range");
    if (!range.is_array() || range.size() != 2)
      fail(path + ".range", fmt::format("expected [lo, hi], got {}", range.dump()));
    d.lo = number_at(range[0], path + ".range[0]");
    d.hi = number_at(range[1], path + ".range[1]");
    for (double end : {d.lo, d.hi})
      if (!std::isfinite(static_cast<float>(end)))
        fail(path + ".range", fmt::format("{} is outside the float range", end));
    if (d.lo > d.hi) fail(path + ".range", fmt::format("lo {} is above hi {}", d.lo, d.hi));
    d.excess_ulp = number_at(member(e, path, "excess_ulp"), path + ".excess_ulp");
    if (!(d.excess_ulp > 0)) fail(path + ".excess_ulp", fmt::format("expected more than 0 ULP, got {}", d.excess_ulp));
    d.note = string_at(member(e, path, "note"), path + ".note");
    return d;
  }

 private:
  std::string source_;
};

}  // namespace

std::string driver_version(const DeviceInfo& device) {
  const std::string& s = device.driver_info;
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i])) ||
        (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))))
      continue;
    size_t end = i;
    while (end < s.size() &&
           (std::isdigit(static_cast<unsigned char>(s[end])) ||
            (s[end] == '.' && end + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[end + 1])))))
      ++end;
    const std::string v = s.substr(i, end - i);
    if (v.find('.') != std::string::npos) return v;
    i = end;
  }
  return "";
}

bool applies_to(const DeviceDeviation& d, const DeviceInfo& device) {
  if (d.driver != device.driver_name) return false;
  if (d.version_min.empty() && d.version_max.empty()) return true;
  const std::vector<unsigned long> v = version_numbers(driver_version(device));
  if (v.empty()) return false;
  if (!d.version_min.empty() && compare_versions(v, version_numbers(d.version_min)) < 0) return false;
  if (!d.version_max.empty() && compare_versions(v, version_numbers(d.version_max)) > 0) return false;
  return true;
}

std::vector<DeviceDeviation> parse_deviations(std::string_view json_text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw DeviationError(parse_error_line(source, e.what()));
  }
  Reader r(source);
  if (!doc.is_object())
    r.fail("top level", fmt::format("expected an object {{\"deviations\": [...]}}, got {}", doc.dump()));
  r.only_keys(doc, "top level", {"deviations"});
  const nlohmann::json& list = r.member(doc, "top level", "deviations");
  if (!list.is_array()) r.fail("deviations", fmt::format("expected an array, got {}", list.dump()));
  std::vector<DeviceDeviation> out;
  for (size_t i = 0; i < list.size(); ++i) out.push_back(r.entry(list[i], fmt::format("deviations[{}]", i)));
  return out;
}

std::vector<DeviceDeviation> load_deviations(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DeviationError(fmt::format("cannot read deviations file '{}': {}", path, std::strerror(errno)));
  std::stringstream s;
  s << f.rdbuf();
  if (f.bad()) throw DeviationError(fmt::format("cannot read deviations file '{}': {}", path, std::strerror(errno)));
  return parse_deviations(s.str(), path);
}

const std::vector<DeviceDeviation>& builtin_deviations() {
  static const std::vector<DeviceDeviation> entries = parse_deviations(kBuiltin, "built-in");
  return entries;
}

std::string describe(const DeviceDeviation& d) {
  std::string versions = d.version_min == d.version_max ? d.version_min
                         : d.version_max.empty()        ? d.version_min + "+"
                         : d.version_min.empty()        ? "up to " + d.version_max
                                                        : d.version_min + "-" + d.version_max;
  return fmt::format("{}{}{} {} x in [{}, {}]: up to {} ULP beyond the bound", d.driver, versions.empty() ? "" : " ",
                     versions, ir::op_info(d.op).token, d.lo, d.hi, d.excess_ulp);
}

}  // namespace brdf::verify
