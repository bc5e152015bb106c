// verify/run/stages/judge_exact_op.cpp — the judge stage for exact-op mode (see judge.h): each exact-op GPU
// variant held to the exact-op C++ bit for bit, and that C++ held to the IR's evaluation of the rewritten
// term in the run's precision (IEEE float, or half in fp16: precision_rules.h, ieee_streams). A reproducer line shows,
// per result component, both exact-op GPU results, the exact-op C++, the IR's value and the exact value, each computed
// again for that input.
#include <fmt/format.h>

#include "verify/run/precision_rules.h"
#include "verify/run/reproducer.h"
#include "verify/run/stages/judge.h"
#include "verify/run/stages/reproducer_lines.h"

namespace brdf::verify {
namespace {

// Samples of the exact-op C++ held to the IR's float evaluation of the rewritten term: every 64th, and
// up to kMaxDifferent where an exact-op GPU result differs from the C++ (one of the two is wrong there).
constexpr size_t kMaxDifferent = 4096;

BackendResult skipped(std::string backend) {
  BackendResult b;
  b.backend = std::move(backend);
  b.check = std::string(to_string(Check::Exact));
  b.skipped = true;
  return b;
}

// Whether any component of |v|'s result at sample |i| is not the exact-op C++'s.
bool differs(const TermState& s, size_t v, size_t i) {
  for (int c = 0; c < s.width(); ++c)
    if (!same_or_both_nan(s.gpu.of(v)[c][i], s.cpp_exact_op[c][i])) return true;
  return false;
}

BackendResult judge_exact_variant(TermState& s, const TermScans& t, CompiledCpp& cpp, ReproducerLines& lines,
                                  size_t v) {
  BackendResult b;
  b.backend = gpu_variants()[v].name();
  b.check = std::string(to_string(Check::Exact));
  if (s.kernels.module_of[v] != v) b.same_program_as = gpu_variants()[s.kernels.module_of[v]].name();
  const ScanResult& scan = t.variants[v];
  take_scan(b, scan, s.n(), s.options.keep_statistics);
  const BatchPredicate differs_here = [&s, &cpp, v](const std::vector<std::vector<float>>& candidates) {
    const Streams cs = streams_of(candidates);
    const Streams g = s.kernels.kernel(v).run(cs, candidates.size());
    const Streams c = cpp.run_exact_op(s.planned.slot, cs, candidates.size());
    for (size_t i = 0; i < candidates.size(); ++i)
      for (int q = 0; q < s.width(); ++q)
        if (!same_or_both_nan(g[q][i], c[q][i])) return static_cast<int>(i);
    return -1;
  };
  std::vector<float> lo, hi;
  stream_domains(s.term().info, lo, hi);
  for (size_t i : scan.failing) {
    const std::vector<float> inputs = row(s.inputs.streams, i);
    b.reproducers.push_back(lines.exact_op(b.backend, fmt::format("sample {}", s.options.first_sample + i), inputs));
    if (s.options.shrink)
      b.reproducers.push_back("  shrunk: " + lines.exact_op(b.backend, "shrunk", shrink(inputs, lo, hi, differs_here)));
  }
  b.brief_reproducers = b.reproducers;  // (they name the exact-op backends only)
  return b;
}

// The samples cpp/exact-op is held to the IR on: every 64th, and where an exact-op GPU result differs.
std::vector<size_t> picked_samples(const TermState& s, const TermScans& t) {
  std::vector<size_t> picked;
  size_t different = 0;
  for (size_t i = 0; i < s.n(); ++i) {
    bool pick = i % 64 == 0;
    for (size_t v : exact_op_variants())
      if (!pick && different < kMaxDifferent && !t.like_exact_cpp[v]) pick = differs(s, v, i);
    if (pick) different += i % 64 != 0, picked.push_back(i);
  }
  return picked;
}

BackendResult judge_exact_cpp(TermState& s, const TermScans& t, ReproducerLines& lines) {
  BackendResult xb;
  xb.backend = "cpp/exact-op";
  xb.check = std::string(to_string(Check::Ieee));
  const std::vector<size_t> picked = picked_samples(s, t);
  Streams sub(s.inputs.streams.size());
  for (size_t q = 0; q < sub.size(); ++q)
    for (size_t i : picked) sub[q].push_back(s.inputs.streams[q][i]);
  const Streams ir_out = ieee_streams(s.plan.exact.module, s.planned.exact_fn, sub, picked.size(), s.options.precision);
  for (size_t j = 0; j < picked.size(); ++j) {
    bool fails = false;
    for (int c = 0; c < s.width(); ++c) fails = fails || !same_or_both_nan(s.cpp_exact_op[c][picked[j]], ir_out[c][j]);
    if (!fails) continue;
    ++of(xb.failures_by_class, s.inputs.classes[picked[j]]);
    if (xb.failures++ < s.options.max_failures)
      xb.reproducers.push_back(lines.exact_op(xb.backend, fmt::format("sample {}", s.options.first_sample + picked[j]),
                                              row(s.inputs.streams, picked[j])));
  }
  const ScanResult& own = t.exact_op_cpp();
  xb.samples = s.n();
  xb.defined = t.cpp.defined;
  xb.to_exact = own.to_exact;
  xb.worst_ulp = own.worst_to_exact;
  if (s.options.keep_statistics) xb.to_exact_stats = own.exact_stats;
  xb.pass = xb.failures == 0;
  xb.brief_reproducers = xb.reproducers;
  return xb;
}

}  // namespace

void judge_exact_ops(TermState& s, const TermScans& t, CompiledCpp& cpp, TermResult& tr) {
  if (!s.plan.exact_ops) {
    for (size_t v : exact_op_variants()) tr.backends.push_back(skipped(gpu_variants()[v].name()));
    tr.backends.push_back(skipped("cpp/exact-op"));
    return;
  }
  ReproducerLines lines(s, cpp);
  for (size_t v : exact_op_variants()) {
    BackendResult b = judge_exact_variant(s, t, cpp, lines, v);
    tr.pass = tr.pass && b.pass;
    tr.backends.push_back(std::move(b));
  }
  BackendResult xb = judge_exact_cpp(s, t, lines);
  tr.pass = tr.pass && xb.pass;
  tr.backends.push_back(std::move(xb));
}

}  // namespace brdf::verify
