// verify/parallel.h — work spread over the machine's cores: one worker per std::thread::hardware_concurrency(),
// the calling thread among them. Each piece of work writes only its own outputs, so a result does not depend on
// how many workers there are or which of them ran it.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace brdf::verify {

// How many workers parallel work uses: std::thread::hardware_concurrency(), at least 1.
inline size_t worker_count() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace detail {
// Calls body(t) for t in [0, workers), body(workers - 1) on the calling thread. The first exception a
// worker throws is rethrown once every worker has finished.
template <class F>
void on_workers(size_t workers, F body) {
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&](size_t t) {
    try {
      body(t);
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(workers - 1);
  for (size_t t = 0; t + 1 < workers; ++t) threads.emplace_back(guarded, t);
  guarded(workers - 1);
  for (std::thread& th : threads) th.join();
  if (error) std::rethrow_exception(error);
}
}  // namespace detail

// Calls work(begin, end) over [0, n) cut into one contiguous range per worker, in order: [0, n/k),
// [n/k, 2n/k), ... for k workers, with no more workers than ranges of |min_range| elements fit in n (a
// small n runs on the calling thread alone, as work(0, n)).
template <class F>
void parallel_ranges(size_t n, F work, size_t min_range = 1) {
  const size_t k = std::max<size_t>(1, std::min(worker_count(), n / std::max<size_t>(1, min_range)));
  if (k == 1) return work(size_t{0}, n);
  detail::on_workers(k, [&](size_t t) { work(n * t / k, n * (t + 1) / k); });
}

// Calls job(j) for every j in [0, count), each on the next free worker (for jobs of uneven cost).
template <class F>
void parallel_jobs(size_t count, F job) {
  std::atomic<size_t> next{0};
  detail::on_workers(std::min(worker_count(), std::max<size_t>(1, count)), [&](size_t) {
    for (size_t j; (j = next++) < count;) job(j);
  });
}

}  // namespace brdf::verify
