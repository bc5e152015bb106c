// tests/verify/run/deviation_waiver_test.cpp — a failing sample is waived exactly when a known deviation covers
// it: on a result a measured excess beyond exp2's bound, waived within the entry, failing when the entry's
// excess is just below what it needs, when its range ends just before the input, when its op, driver or
// version differ; a batch's failures split into waived and failing; and lavapipe's own exp2 and exp at
// their worst inputs, waived by the built-in entries.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "spec/dsl.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"
#include "verify/run/deviation_waiver.h"

using namespace brdf;
using namespace brdf::verify;
using dsl::Float;

namespace {
Float exp2_of(Float x) { return exp2(x); }
Float exp_of(Float x) { return exp(x); }
Float exp2_of_product(Float a, Float b) { return exp2(a * b); }

constexpr float kWorstExp2 = -0.06521919f;  // bench/README.md section 6: lavapipe's worst exp2 input
constexpr float kWorstExp = -0.045206502f;  //   and exp's

DeviceInfo lavapipe_22_3_6() {
  DeviceInfo d;
  d.driver_name = "llvmpipe";
  d.driver_info = "Mesa 22.3.6 (LLVM 15.0.6)";
  return d;
}

DeviceDeviation entry(ir::Op op, double lo, double hi, double excess) {
  DeviceDeviation d;
  d.driver = "llvmpipe";
  d.version_min = d.version_max = "22.3.6";
  d.op = op;
  d.lo = lo, d.hi = hi;
  d.excess_ulp = excess;
  d.note = "test entry";
  d.source = "test";
  return d;
}

// The float below 2^x (exact, in double) that is the first beyond the bound 3 + 2|x| ULP, and how many
// ULPs beyond it lies (in (0, 1]).
struct BeyondBound {
  float result;
  double excess;
};
BeyondBound first_beyond(float x, double (*fn)(double)) {
  const double exact = fn(x), ulp = std::ldexp(1.0, std::ilogb(exact) - 23), n = 3 + 2 * std::fabs(double(x));
  float r = static_cast<float>(exact);
  while ((exact - r) / ulp <= n) r = std::nextafter(r, 0.0f);
  return {r, (exact - r) / ulp - n};
}

struct OneOp {
  ir::Module m;
  uint32_t fn;
  explicit OneOp(Float (*body)(Float), const char* name) {
    fn = dsl::trace_function(m, name, {"x"}, body, ir::Origin::Term);
  }
  Verdict judge(const DeviationWaivers& w, float x, float got, Check check = Check::Interval, float cpp = 0) const {
    return judge_sample(w, m, fn, check, 0, std::span(&x, 1), std::span(&got, 1), std::span(&cpp, 1)).verdict;
  }
};
}  // namespace

TEST_CASE("deviation_waiver_test: a result beyond exp2's bound is waived within the entry, and fails just beyond") {
  OneOp f(exp2_of, "Exp2Of");
  const float x = kWorstExp2;
  const BeyondBound b = first_beyond(x, [](double v) { return std::exp2(v); });
  CAPTURE(b.excess);
  REQUIRE(b.excess > 0);
  REQUIRE(b.excess <= 1);
  // The float just inside the bound passes as it is; the one beyond fails with no entries.
  CHECK(f.judge({}, x, std::nextafter(b.result, 1.0f)) == Verdict::Pass);
  CHECK(f.judge({}, x, b.result) == Verdict::Fail);
  const auto with = [&](DeviceDeviation d) { return f.judge(DeviationWaivers({d}, lavapipe_22_3_6()), x, b.result); };
  CHECK(with(entry(ir::Op::Exp2, -0.1, -0.04, b.excess + 1e-4)) == Verdict::Waived);
  CHECK(with(entry(ir::Op::Exp2, -0.1, -0.04, b.excess - 1e-4)) == Verdict::Fail);  // just below what it needs
  // The range's ends are inclusive floats: an entry ending at x covers it, one ending a float before does not.
  CHECK(with(entry(ir::Op::Exp2, x, -0.04, 1)) == Verdict::Waived);
  CHECK(with(entry(ir::Op::Exp2, -0.1, x, 1)) == Verdict::Waived);
  CHECK(with(entry(ir::Op::Exp2, -0.1, std::nextafter(x, -1.0f), 1)) == Verdict::Fail);
  CHECK(with(entry(ir::Op::Exp2, std::nextafter(x, 0.0f), -0.04, 1)) == Verdict::Fail);
  CHECK(with(entry(ir::Op::Exp, -0.1, -0.04, 1)) == Verdict::Fail);  // another op's entry
  // Another driver, another version: the entry does not apply.
  DeviceInfo radv = lavapipe_22_3_6(), newer = lavapipe_22_3_6();
  radv.driver_name = "radv";
  newer.driver_info = "Mesa 22.3.7 (LLVM 15.0.6)";
  const std::vector<DeviceDeviation> generous{entry(ir::Op::Exp2, -0.1, -0.04, 1)};
  CHECK(f.judge(DeviationWaivers(generous, radv), x, b.result) == Verdict::Fail);
  CHECK(f.judge(DeviationWaivers(generous, newer), x, b.result) == Verdict::Fail);
  CHECK(f.judge(DeviationWaivers(generous, lavapipe_22_3_6()), x, b.result) == Verdict::Waived);
  // The C++ (check ieee) is never waived.
  CHECK(f.judge(DeviationWaivers(generous, lavapipe_22_3_6()), x, b.result, Check::Ieee, std::exp2f(x)) ==
        Verdict::Fail);
}

TEST_CASE("deviation_waiver_test: the waiver names its entry and the raised interval and budget checks use it too") {
  OneOp f(exp2_of, "Exp2Of");
  const float x = kWorstExp2;
  const BeyondBound b = first_beyond(x, [](double v) { return std::exp2(v); });
  const DeviationWaivers w({entry(ir::Op::Exp2, -0.1, -0.04, 0.5), entry(ir::Op::Exp2, 1, 2, 1)}, lavapipe_22_3_6());
  const float got = b.result, cpp = std::exp2f(x);
  const SampleVerdict v =
      judge_sample(w, f.m, f.fn, Check::Interval, 0, std::span(&x, 1), std::span(&got, 1), std::span(&cpp, 1));
  REQUIRE(v.verdict == Verdict::Waived);
  REQUIRE(v.waiver.entries.size() == 1);  // only the entry whose range met the operand
  CHECK(v.waiver.entries[0].lo == -0.1);
  REQUIRE(v.waiver.allowed.size() == 1);
  CHECK(v.waiver.allowed[0].lo == b.result);  // raised by 0.5 ULP: the float beyond is now the lowest allowed
  CHECK(v.waiver.allowed[0].lo < sample_interval(f.m, f.fn, std::span(&x, 1))[0].lo);
  // As shipped: the derived bound (farther end of the interval from the C++) grows with the interval.
  CHECK(f.judge({}, x, got, Check::Budget, cpp) == Verdict::Fail);
  CHECK(f.judge(w, x, got, Check::Budget, cpp) == Verdict::Waived);
}

TEST_CASE("deviation_waiver_test: an operand interval that only meets the range is raised where it is inside") {
  // exp2(a * b): the product is inexact, so exp2's operand is the interval [p, q] of its two roundings.
  ir::Module m;
  const uint32_t fn = dsl::trace_function(m, "Exp2OfProduct", {"a", "b"}, &exp2_of_product, ir::Origin::Term);
  const float in[2] = {-0.065f, 1.0f + 0x1p-23f};
  const double product = double(in[0]) * double(in[1]);
  const float r = static_cast<float>(product);
  const float p = double(r) > product ? std::nextafter(r, -1.0f) : r,
              q = double(r) > product ? r : std::nextafter(r, 0.0f);
  REQUIRE(double(p) < product);  // (the product lies strictly between two floats)
  REQUIRE(product < double(q));
  const FloatInterval plain = sample_interval(m, fn, in)[0];
  auto raised = [&](float lo, float hi) {
    const DeviationWaivers w = DeviationWaivers::of({entry(ir::Op::Exp2, lo, hi, 2)});
    std::vector<char> engaged;
    const FloatInterval r = w.widened_interval(m, fn, in, engaged)[0];
    return std::pair{r, engaged[0] != 0};
  };
  // A range holding only q, the operand's upper end: raised by 2 ULP around exp2(q), which reaches below the
  // plain low end (exp2(p)'s, about 0.08 ULP below exp2(q)'s) and above the plain high end.
  const auto [upper, upper_engaged] = raised(q, q);
  CHECK(upper_engaged);
  CHECK(upper.lo < plain.lo);
  CHECK(upper.hi > plain.hi);
  // A range holding only p raises the low end from exp2(p)'s (at least as far); one just above q does not
  // meet the operand and changes nothing.
  const auto [lower, lower_engaged] = raised(p, p);
  CHECK(lower_engaged);
  CHECK(lower.lo <= upper.lo);
  CHECK(lower.lo < plain.lo);
  const auto [beside, beside_engaged] = raised(std::nextafter(q, 0.0f), -0.01f);
  CHECK_FALSE(beside_engaged);
  CHECK(beside.lo == plain.lo);
  CHECK(beside.hi == plain.hi);
}

TEST_CASE("deviation_waiver_test: a batch's failures split into waived and failing, every failure examined") {
  OneOp f(exp2_of, "Exp2Of");
  // Samples: 0 passes, 1..5 lie beyond the bound by at most 0.34 ULP inside the entry's range (the first
  // five such floats from -0.09 up), 6 beyond it outside the range.
  std::vector<float> xs{-0.05f};
  for (float x = -0.09f; xs.size() < 6; x = std::nextafter(x, 0.0f))
    if (first_beyond(x, [](double v) { return std::exp2(v); }).excess <= 0.34) xs.push_back(x);
  xs.push_back(-0.2f);
  const size_t n = xs.size();
  std::vector<std::vector<float>> in{xs}, got(1), cpp(1), exact(1);
  std::vector<std::vector<FloatInterval>> allowed(1);
  for (size_t i = 0; i < n; ++i) {
    const BeyondBound b = first_beyond(xs[i], [](double v) { return std::exp2(v); });
    got[0].push_back(i == 0 ? std::exp2f(xs[i]) : b.result);
    cpp[0].push_back(std::exp2f(xs[i]));
    exact[0].push_back(static_cast<float>(std::exp2(double(xs[i]))));
    allowed[0].push_back(sample_interval(f.m, f.fn, std::span(&xs[i], 1))[0]);
  }
  std::vector<std::vector<uint64_t>> bound;
  std::vector<char> defined;
  derive_bounds(allowed, cpp, n, bound, defined);
  const ScanReference ref{n, &cpp, &exact, &allowed, &bound, &defined, nullptr};
  ScanResult scan;
  scan_checks(Check::Interval, 0, got, ref, 2, scan);  // keeps only the first 2 failing samples
  REQUIRE(scan.failures == 6);
  const DeviationWaivers w({entry(ir::Op::Exp2, -0.1, -0.04, 0.34)}, lavapipe_22_3_6());
  TermWaivers tw(w, f.m, f.fn, in);
  const TermWaivers::Outcome out = tw.apply(Check::Interval, 0, got, ref, 2, scan);
  CHECK(out.waived == 5);  // all five, not only the two the scan had listed
  REQUIRE(out.kept.size() == 2);
  CHECK(out.kept[0].sample == 1);
  CHECK(out.kept[1].sample == 2);
  CHECK(scan.failures == 1);
  CHECK(scan.failing == std::vector<size_t>{6});
  CHECK(tw.covers(Check::Interval, 0, std::span(&xs[3], 1), std::span(&got[0][3], 1), std::span(&cpp[0][3], 1)));
  CHECK_FALSE(tw.covers(Check::Interval, 0, std::span(&xs[6], 1), std::span(&got[0][6], 1), std::span(&cpp[0][6], 1)));
  // Without an entry that applies, nothing changes.
  ScanResult again;
  scan_checks(Check::Interval, 0, got, ref, 2, again);
  const DeviationWaivers none;
  TermWaivers tn(none, f.m, f.fn, in);
  CHECK(tn.apply(Check::Interval, 0, got, ref, 2, again).waived == 0);
  CHECK(again.failures == 6);
}

TEST_CASE("deviation_waiver_test: lavapipe's exp2 and exp at their worst inputs fail the bound and are waived") {
  VulkanContext ctx;
  const DeviceInfo& info = ctx.device_info();
  if (!info.is_lavapipe) return;  // (the measured entries are lavapipe's)
  CAPTURE(info.driver_info);
  REQUIRE(driver_version(info) == "22.3.6");  // the version the built-in entries were measured on
  const DeviationWaivers builtin(builtin_deviations(), info);
  REQUIRE(builtin.entries().size() == 2);
  struct Case {
    Float (*body)(Float);
    const char* name;
    const char* glsl;
    float x;
    ir::Op op;
  };
  for (const Case& c :
       {Case{exp2_of, "Exp2Of", "float Exp2Of(float x) { return exp2(x); }\n", kWorstExp2, ir::Op::Exp2},
        Case{exp_of, "ExpOf", "float ExpOf(float x) { return exp(x); }\n", kWorstExp, ir::Op::Exp}}) {
    CAPTURE(c.name);
    OneOp f(c.body, c.name);
    ComputeKernel kernel(ctx, compile_to_spirv(glsl_kernel(c.glsl, f.m.at(f.fn)), ShaderLanguage::Glsl, c.name), 1, 1);
    const float got = kernel.run({{c.x}}, 1)[0][0];
    CAPTURE(got);
    CHECK(f.judge({}, c.x, got) == Verdict::Fail);
    const float cpp = 0;
    const SampleVerdict v = judge_sample(builtin, f.m, f.fn, Check::Interval, 0, std::span(&c.x, 1), std::span(&got, 1),
                                         std::span(&cpp, 1));
    CHECK(v.verdict == Verdict::Waived);
    REQUIRE(v.waiver.entries.size() == 1);
    CHECK(v.waiver.entries[0].op == c.op);
    CHECK(v.waiver.entries[0].source == "built-in");
  }
}
