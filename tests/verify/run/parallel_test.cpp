// tests/verify/run/parallel_test.cpp — verify/run/parallel.h: ranges cover [0, n) once, in order and as the
// worker count says; every job runs once; a worker's exception reaches the caller.
#include "verify/run/parallel.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace brdf::verify;

namespace {
std::vector<std::pair<size_t, size_t>> ranges_of(size_t n, size_t min_range) {
  std::mutex m;
  std::vector<std::pair<size_t, size_t>> seen;
  parallel_ranges(
      n,
      [&](size_t b, size_t e) {
        std::lock_guard lock(m);
        seen.emplace_back(b, e);
      },
      min_range);
  std::sort(seen.begin(), seen.end());
  return seen;
}
}  // namespace

TEST_CASE("parallel_test: ranges are contiguous and cover 0 to n once, one per worker") {
  const size_t k = worker_count();
  REQUIRE(k >= 1);
  const size_t n = 1000 * k + 7;
  const auto r = ranges_of(n, 1);
  REQUIRE(r.size() == k);
  CHECK(r.front().first == 0);
  CHECK(r.back().second == n);
  for (size_t t = 0; t < k; ++t) {
    CHECK(r[t].first == n * t / k);
    CHECK(r[t].second == n * (t + 1) / k);
  }
}

TEST_CASE("parallel_test: no more workers than ranges of min_range fit, and a small n runs as one range") {
  CHECK(ranges_of(8191, 4096) == std::vector<std::pair<size_t, size_t>>{{0, 8191}});
  CHECK(ranges_of(0, 1) == std::vector<std::pair<size_t, size_t>>{{0, 0}});
  if (worker_count() >= 2)
    CHECK(ranges_of(8192, 4096) == std::vector<std::pair<size_t, size_t>>{{0, 4096}, {4096, 8192}});
}

TEST_CASE("parallel_test: every job runs exactly once, and a job's exception reaches the caller") {
  std::vector<std::atomic<int>> runs(257);
  parallel_jobs(runs.size(), [&](size_t j) { ++runs[j]; });
  for (const auto& r : runs) CHECK(r == 1);
  CHECK_THROWS_WITH(parallel_jobs(64,
                                  [](size_t j) {
                                    if (j == 17) throw std::runtime_error("job 17 failed");
                                  }),
                    "job 17 failed");
  CHECK_THROWS_WITH(parallel_ranges(100,
                                    [](size_t b, size_t) {
                                      if (b == 0) throw std::runtime_error("first range");
                                    }),
                    "first range");
}
