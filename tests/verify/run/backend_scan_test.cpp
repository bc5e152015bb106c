// tests/verify/run/backend_scan_test.cpp — each check of a batch scan catches its own kind of fault, and the
// statistics count what they say: hand-made outputs, C++ values and intervals of four samples.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "verify/run/backend_scan.h"

using namespace brdf::verify;

namespace {
struct Batch {
  // Sample 0: inside a wide interval; 1: one float above a point interval; 2: any result allowed
  // (a NaN there is fine); 3: equal to the C++ value.
  std::vector<std::vector<float>> cpp{{1.0f, 2.0f, 3.0f, 4.0f}};
  std::vector<std::vector<float>> exact{{1.0f, 2.0f, 3.0f, 4.0f}};
  std::vector<std::vector<FloatInterval>> allowed{
      {{0.5f, 1.5f, false}, FloatInterval::point(2.0f), FloatInterval::anything(), {3.5f, 4.5f, false}}};
  std::vector<std::vector<float>> got{
      {1.25f, std::nextafter(2.0f, 3.0f), std::numeric_limits<float>::quiet_NaN(), 4.0f}};
  std::vector<std::vector<uint64_t>> bound;
  std::vector<char> defined;
  ScanReference ref() {
    derive_bounds(allowed, cpp, 4, bound, defined);
    return {4, &cpp, &exact, &allowed, &bound, &defined};
  }
};
}  // namespace

TEST_CASE("backend_scan_test: derived bounds are the farther interval end from the C++ value, in ULPs") {
  Batch b;
  b.ref();
  CHECK(b.bound[0][0] == 8388608);  // 1 - 0.5 is 2^23 ULPs of [0.5, 1); 1.5 - 1 is 2^22 ULPs of [1, 2)
  CHECK(b.bound[0][1] == 0);
  CHECK(b.bound[0][2] == 0);  // any: no bound
  CHECK(b.bound[0][3] == 2097152);
  CHECK(b.defined == std::vector<char>{1, 1, 0, 1});
}

TEST_CASE("backend_scan_test: the interval check fails exactly the result outside its interval") {
  Batch b;
  ScanResult r = scan_backend(Check::Interval, 0, b.got, b.ref(), 3);
  CHECK(r.failures == 1);
  CHECK(r.failing == std::vector<size_t>{1});
  CHECK(r.defined[0] == 3);
  CHECK(r.to_cpp[0].count == 3);
  CHECK(r.to_cpp[0].max == 2097152);  // 1.25 against 1: 0.25 / 2^-23 = 2^21 ULPs of [1, 2)
  CHECK(r.worst_index[0] == 0);
  CHECK(r.bound_ulp == 8388608);
}

TEST_CASE("backend_scan_test: the budget check allows the derived bound plus the budget, and no more") {
  Batch b;
  ScanResult r = scan_backend(Check::Budget, 0, b.got, b.ref(), 3);
  CHECK(r.failing == std::vector<size_t>{1});  // one ULP from the C++ where the bound is 0
  CHECK(r.beyond_bound == 1);
  ScanResult r1 = scan_backend(Check::Budget, 1, b.got, b.ref(), 3);
  CHECK(r1.failures == 0);  // a budget of one ULP covers it
}

TEST_CASE("backend_scan_test: the budget is not held at inputs outside the domain, the interval still is") {
  Batch b;
  const std::vector<char> outside{0, 1, 0, 0};  // sample 1's inputs lie outside their declared domain
  ScanReference ref = b.ref();
  ref.outside_domain = &outside;
  ScanResult r = scan_backend(Check::Budget, 0, b.got, ref, 3);
  CHECK(r.failures == 0);  // the one failing sample is reported instead
  CHECK(r.failing.empty());
  CHECK(r.outside_domain == 1);
  CHECK(r.outside_failing == std::vector<size_t>{1});
  ScanResult pinned = scan_backend(Check::Interval, 0, b.got, ref, 3);  // the Vulkan rules hold everywhere
  CHECK(pinned.failures == 1);
  CHECK(pinned.outside_domain == 0);
  const std::vector<char> other{1, 0, 0, 0};  // outside elsewhere: sample 1 still fails
  ref.outside_domain = &other;
  ScanResult r2 = scan_backend(Check::Budget, 0, b.got, ref, 3);
  CHECK(r2.failing == std::vector<size_t>{1});
  CHECK(r2.outside_domain == 0);
}

TEST_CASE("backend_scan_test: the ieee check fails every result that is not bit for bit the reference") {
  Batch b;
  ScanResult r = scan_backend(Check::Ieee, 0, b.got, b.ref(), 1);
  CHECK(r.failures == 2);                      // samples 0 and 1; sample 2 allows anything
  CHECK(r.failing == std::vector<size_t>{0});  // kept: max_failures = 1
  CHECK(sample_fails(Check::Ieee, 0, std::vector<float>{-0.0f}, std::vector<float>{0.0f},
                     std::vector<FloatInterval>{FloatInterval::point(0.0f)}));  // the sign of zero counts
  CHECK_FALSE(sample_fails(Check::Interval, 0, std::vector<float>{-0.0f}, std::vector<float>{0.0f},
                           std::vector<FloatInterval>{FloatInterval::point(0.0f)}));
}

TEST_CASE("backend_scan_test: a batch equal to the C++ has the C++'s statistics to the exact value, none to the C++") {
  // The premise of conformance_run's shared statistics: such a batch needs no statistics pass of its own.
  Batch b;
  b.exact = {{1.0f, std::nextafter(2.0f, 0.0f), 3.0f, 4.5f}};
  const ScanReference ref = b.ref();
  std::vector<std::vector<float>> own{{1.0f, 2.0f, 3.0f, std::nextafter(4.0f, 5.0f)}};  // the IEEE values
  ScanReference own_ref = ref;
  own_ref.cpp = &own;
  ScanResult gpu, cpp;
  scan_statistics(b.cpp, ref, gpu);      // a GPU batch bit for bit the C++
  scan_statistics(b.cpp, own_ref, cpp);  // the C++ held to its IEEE values
  CHECK(gpu.to_exact[0].max == cpp.to_exact[0].max);
  CHECK(gpu.to_exact[0].max == 1048576);  // 4 against 4.5: 2^20 ULPs of [4, 8)
  CHECK(gpu.to_exact[0].mean == cpp.to_exact[0].mean);
  CHECK(gpu.worst_index[0] == cpp.worst_index[0]);
  CHECK(gpu.defined[0] == cpp.defined[0]);
  CHECK(gpu.to_cpp[0].max == 0);
  CHECK(gpu.to_cpp[0].count == cpp.to_exact[0].count);
  CHECK(cpp.to_cpp[0].max == 1);  // (the C++'s own distances differ: it is held to |own|)
  ScanResult checks;
  scan_checks(Check::Interval, 0, b.got, ref, 3, checks);
  CHECK(checks.failing == std::vector<size_t>{1});
  CHECK(checks.defined[0] == 0);  // (not set by the checks)
  CHECK(checks.failures_by_class[0] == 1);
}

TEST_CASE("backend_scan_test: statistics and failures are split by input class") {
  // Samples 0 and 2 in the domain, 1 and 3 extreme: the failing sample 1 counts as extreme, the distance
  // of sample 0 (2^21 ULPs) only in the domain, sample 3's (0) only in the extreme set.
  Batch b;
  const std::vector<InputClass> classes{InputClass::InDomain, InputClass::Extreme, InputClass::InDomain,
                                        InputClass::Extreme};
  ScanReference ref = b.ref();
  ref.classes = &classes;
  ScanResult r = scan_backend(Check::Interval, 0, b.got, ref, 3);
  CHECK(r.failures == 1);
  CHECK(of(r.failures_by_class, InputClass::InDomain) == 0);
  CHECK(of(r.failures_by_class, InputClass::Extreme) == 1);
  CHECK(of(r.defined, InputClass::InDomain) == 1);  // sample 2 allows anything
  CHECK(of(r.defined, InputClass::Extreme) == 2);
  CHECK(of(r.to_cpp, InputClass::InDomain).max == 2097152);
  CHECK(of(r.to_cpp, InputClass::Extreme).max == 1);  // sample 1: one ULP above 2
  CHECK(of(r.worst_index, InputClass::InDomain) == 0);
  CHECK(of(r.worst_index, InputClass::Extreme) == 1);
}
