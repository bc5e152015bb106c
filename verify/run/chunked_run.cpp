// verify/run/chunked_run.cpp — run_conformance: one chunk, or the samples streamed in chunks and merged.
#include "verify/run/chunked_run.h"

#include <fmt/format.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "verify/backends/cpp_backend.h"
#include "verify/run/interval_selection.h"

namespace brdf::verify {

namespace {

// The reproducer lines of |from| after those of |to|, until |to| names |max_failures| samples (a sample's
// line may be followed by its "  shrunk:" line).
void append_reproducers(std::vector<std::string>& to, const std::vector<std::string>& from, size_t max_failures) {
  auto samples = [](const std::vector<std::string>& lines) {
    return static_cast<size_t>(
        std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("  shrunk:", 0) != 0; }));
  };
  size_t have = samples(to);
  for (const std::string& line : from) {
    const bool shrunk = line.rfind("  shrunk:", 0) == 0;
    if (!shrunk && have == max_failures) break;
    if (!shrunk) ++have;
    to.push_back(line);
  }
}

std::shared_ptr<const UlpStats> merged(const std::shared_ptr<const UlpStats>& a,
                                       const std::shared_ptr<const UlpStats>& b) {
  if (!a || !b) return a ? a : b;  // (a row without the statistic: an exact-op row's distance to the exact value)
  auto m = std::make_shared<UlpStats>(*a);
  m->merge(*b);
  return m;
}

void merge_backend(BackendResult& t, BackendResult c, uint64_t first_sample, size_t max_failures) {
  if (t.backend != c.backend) throw std::logic_error("chunked run: backends in another order");
  t.samples += c.samples;
  t.failures += c.failures;
  for (size_t k = 0; k < kInputClasses; ++k) {
    t.defined[k] += c.defined[k];
    t.failures_by_class[k] += c.failures_by_class[k];
    t.to_cpp_stats[k] = merged(t.to_cpp_stats[k], c.to_cpp_stats[k]);
    t.to_exact_stats[k] = merged(t.to_exact_stats[k], c.to_exact_stats[k]);
    if (c.worst_ulp[k] > t.worst_ulp[k]) {  // (on a tie the earlier sample stays, as in one run)
      t.worst_ulp[k] = c.worst_ulp[k];
      t.worst_to_exact[k] = std::move(c.worst_to_exact[k]);
      if (k == static_cast<size_t>(InputClass::InDomain)) t.brief_worst_to_exact = std::move(c.brief_worst_to_exact);
    }
  }
  t.bound_ulp = std::max(t.bound_ulp, c.bound_ulp);
  t.beyond_bound = std::max(t.beyond_bound, c.beyond_bound);
  append_reproducers(t.reproducers, c.reproducers, max_failures);
  append_reproducers(t.brief_reproducers, c.brief_reproducers, max_failures);
  t.waived += c.waived;
  t.outside_domain += c.outside_domain;
  append_reproducers(t.outside_domain_reproducers, c.outside_domain_reproducers, max_failures);
  for (Waiver& w : c.waivers) {
    if (t.waivers.size() == max_failures) break;
    w.sample += first_sample;
    t.waivers.push_back(std::move(w));
  }
  t.pass = t.pass && c.pass;
}

RunTimes& operator+=(RunTimes& a, const RunTimes& b) {
  a.inputs += b.inputs, a.compile += b.compile, a.first_dispatch += b.first_dispatch, a.dispatch += b.dispatch;
  a.cpp += b.cpp, a.reference += b.reference, a.intervals += b.intervals, a.compare += b.compare;
  a.total += b.total, a.reference_busy += b.reference_busy, a.inputs_busy += b.inputs_busy;
  a.compile_busy += b.compile_busy;
  return a;
}

}  // namespace

void merge_chunk(RunResult& total, RunResult chunk, uint64_t first_sample, size_t max_failures) {
  if (total.terms.size() != chunk.terms.size()) throw std::logic_error("chunked run: chunks of other terms");
  for (size_t k = 0; k < total.terms.size(); ++k) {
    TermResult &t = total.terms[k], &c = chunk.terms[k];
    if (t.key != c.key || t.backends.size() != c.backends.size())
      throw std::logic_error("chunked run: terms in another order");
    t.samples += c.samples;
    t.extremes += c.extremes;
    for (size_t i = 0; i < kInputClasses; ++i) t.classes[i] += c.classes[i];
    for (size_t b = 0; b < t.backends.size(); ++b)
      merge_backend(t.backends[b], std::move(c.backends[b]), first_sample, max_failures);
    t.rewrite_glsl = std::max(t.rewrite_glsl, c.rewrite_glsl);
    t.rewrite_hlsl = std::max(t.rewrite_hlsl, c.rewrite_hlsl);
    t.pass = t.pass && c.pass;
    t.seconds += c.seconds;
    t.setup_seconds += c.setup_seconds;
  }
  for (std::string& m : chunk.validation_messages) total.validation_messages.push_back(std::move(m));
  total.times += chunk.times;
  total.intervals_computed += chunk.intervals_computed;
  total.pass = total.pass && chunk.pass;
}

void finish_merge(RunResult& total) {
  for (TermResult& t : total.terms)
    for (BackendResult& b : t.backends)
      for (size_t k = 0; k < kInputClasses; ++k) {
        b.to_cpp[k] = b.to_cpp_stats[k] ? b.to_cpp_stats[k]->summary() : UlpSummary{};
        b.to_exact[k] = b.to_exact_stats[k] ? b.to_exact_stats[k]->summary() : UlpSummary{};
        b.to_cpp_stats[k] = b.to_exact_stats[k] = nullptr;  // (merged: no longer needed)
      }
}

RunResult run_conformance(const VerifyOptions& o) {
  if (o.samples <= o.chunk_samples) return run_conformance_chunk(o);
  if (o.chunk_samples == 0 || o.chunk_samples % kIntervalStride != 0)
    throw std::invalid_argument("chunk_samples must be a positive multiple of 64");
  const size_t chunks = (o.samples + o.chunk_samples - 1) / o.chunk_samples;
  // One C++ build directory for every chunk: the chunks compile the same header, which then builds once.
  std::string dir = (std::filesystem::temp_directory_path() / "brdfgen-chunks-XXXXXX").string();
  if (!mkdtemp(dir.data())) throw CppBackendError("cannot create a temporary directory for the C++ backend");
  struct Remove {
    std::filesystem::path p;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  } remove{dir};
  RunResult total;
  for (size_t c = 0; c < chunks; ++c) {
    VerifyOptions oc = o;
    oc.first_sample = o.first_sample + c * o.chunk_samples;
    oc.samples = std::min(o.chunk_samples, o.samples - c * o.chunk_samples);
    oc.extremes = o.extremes && c + 1 == chunks;
    oc.keep_statistics = true;
    oc.cache = nullptr;  // (a cache entry is a whole term's result, not a chunk's)
    if (oc.cpp_work_dir.empty()) oc.cpp_work_dir = dir;
    if (o.progress)
      oc.progress = [&, c](size_t done, size_t total_terms, const std::string& step) {
        o.progress(c * total_terms + done, chunks * total_terms, fmt::format("chunk {}/{}: {}", c + 1, chunks, step));
      };
    RunResult r = run_conformance_chunk(oc);
    if (c == 0)
      total = std::move(r);
    else
      merge_chunk(total, std::move(r), oc.first_sample, o.max_failures);
  }
  finish_merge(total);
  total.samples = o.samples;
  return total;
}

}  // namespace brdf::verify
