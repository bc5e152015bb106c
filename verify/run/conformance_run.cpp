// verify/run/conformance_run.cpp — orchestration of one conformance run (see conformance_run.h).
#include "verify/run/conformance_run.h"

#include <fmt/format.h>
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstring>
#include <functional>
#include <optional>
#include <span>
#include <thread>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "spec/exact_ops.h"
#include "spec/registry.h"
#include "verify/backends/cpp_backend.h"
#include "verify/backends/kernel_source.h"
#include "verify/numbers/exact_reference.h"
#include "verify/numbers/ulp.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/backend_scan.h"
#include "verify/run/deviation_waiver.h"
#include "verify/run/input_generator.h"
#include "verify/run/interval_selection.h"
#include "verify/run/parallel.h"
#include "verify/run/reference_pipeline.h"
#include "verify/run/reproducer.h"
#include "verify/run/run_cache.h"

namespace brdf::verify {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using Streams = std::vector<std::vector<float>>;

// Per-term input seed: a function of the run's seed and of what the inputs are drawn from (input_key),
// not of the term's position, so shards see the same inputs as a full run, and terms of the same
// parameters (D_GGX, D_Blinn, ...) the same inputs, which the pipeline then generates once.
uint64_t term_seed(uint64_t seed, const std::string& key) {
  uint64_t h = 1469598103934665603ull ^ seed;
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// Pinned results are held to the Vulkan interval, as-shipped ones to the derived bound plus the budget,
// exact-op ones to the exact-op C++ bit for bit.
Check check_for(const GpuVariant& v) {
  return v.form == Form::Pinned ? Check::Interval : v.form == Form::Shipped ? Check::Budget : Check::Exact;
}
bool is_exact_op(const GpuVariant& v) { return v.form == Form::ExactOp; }

// Samples of the exact-op C++ held to the IR's float evaluation of the rewritten term: every 64th, and
// up to kMaxDifferent where an exact-op GPU result differs from the C++ (one of the two is wrong there).
constexpr size_t kMaxDifferent = 4096;

// Whether two batches hold the same bits in their first |n| elements (NaN payloads and zero signs count).
bool same_bits(const Streams& a, const Streams& b, size_t n) {
  if (a.size() != b.size()) return false;
  for (size_t c = 0; c < a.size(); ++c)
    if (std::memcmp(a[c].data(), b[c].data(), n * sizeof(float)) != 0) return false;
  return true;
}

Streams one_sample_streams(const std::vector<std::vector<float>>& samples) {
  Streams s(samples.empty() ? 0 : samples[0].size());
  for (const auto& row : samples)
    for (size_t k = 0; k < row.size(); ++k) s[k].push_back(row[k]);
  return s;
}

std::vector<float> row(const Streams& s, size_t i) {
  std::vector<float> r;
  for (const auto& stream : s) r.push_back(stream[i]);
  return r;
}

// A reproducer line with every backend (the JSON's) and with the disagreeing ones only (the text's).
struct Line {
  std::string full, brief;
};

struct TermContext {
  const spec::Term* term;
  const ir::Module* module;
  uint32_t fn;
  Streams cpp, exact;
  Streams cpp_exact_op;      // the C++ of the exact-op emission (empty when exact-op mode is skipped)
  std::vector<Streams> gpu;  // per variant
  std::vector<std::vector<FloatInterval>> allowed;
};

// The workgroup size for the whole run, measured once on the first term's pinned GLSL kernel.
uint32_t choose_workgroup_size(VulkanContext& ctx, const spec::Term& term, spec::Profile profile) {
  spec::TracedModule tm = spec::trace_terms({&term});
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  std::string library = emit::emit_terms({&term}, {emit::Target::Glsl, profile, emit::Frame::Standalone, true});
  std::vector<uint32_t> spirv = compile_to_spirv(glsl_kernel(library, f), ShaderLanguage::Glsl, f.name);
  KernelShape shape = kernel_shape(f);
  return ComputeKernel::choose_workgroup_size(ctx, spirv, shape.inputs, shape.outputs);
}

// Primes every kernel (ComputeKernel::prime): the driver's compiles begin without anyone waiting.
GpuKernels prime(GpuKernels kernels) {
  for (auto& kernel : kernels.kernels)
    if (kernel) kernel->prime();
  return kernels;
}

}  // namespace

RunResult run_conformance_chunk(const VerifyOptions& o) {
  auto t_total = Clock::now();
  RunResult run;
  run.profile = o.profile;
  run.seed = o.seed;
  run.samples = o.samples;

  std::vector<const spec::Term*> terms;
  for (size_t i = 0; i < o.terms.size(); ++i)
    if (i % o.shard_count == o.shard_index) terms.push_back(o.terms[i]);
  auto say = [&](size_t done, const std::string& s) {
    if (o.progress) o.progress(done, terms.size(), s);
  };

  VulkanContext ctx(o.device, o.validation);
  run.device = ctx.device_info().name;
  const DeviationWaivers waivers(o.deviations, ctx.device_info());
  run.deviations = waivers.entries();

  auto t = Clock::now();
  if (o.exact_ops)
    run.op_probe = probe_basic_ops(ctx);
  else
    run.op_probe.summary = "exact-op mode not requested";
  const bool exact_ops = run.op_probe.correctly_rounded;
  if (!exact_ops) say(0, "exact-op backends skipped: " + run.op_probe.summary);

  spec::TracedModule tm = spec::trace_terms(terms);
  // The same terms in exact-op mode (emit::prepare_terms), for the C++ driver's signatures and the IR
  // evaluation the exact-op C++ is held to.
  emit::EmitOptions exact_cpp{emit::Target::Cpp, o.profile, emit::Frame::Standalone, false};
  exact_cpp.exact_ops = true;
  const spec::TracedModule tx = exact_ops ? emit::prepare_terms(terms, exact_cpp) : spec::TracedModule{};
  std::vector<uint32_t> fresh_exact_functions;
  // Per term: its exact-op form calls a software helper. Else it differs from the emitted form only by
  // composites spelled out as the C++ prelude defines them (tests/gen/exact_op_pass_test.cpp holds the
  // two to the same bits), so its C++ results are the emitted C++'s and are not computed again; the IR's
  // evaluation of the rewritten term still checks them (cpp/exact-op).
  std::vector<char> exact_calls(terms.size(), 0);
  for (size_t k = 0; k < terms.size() && exact_ops; ++k)
    exact_calls[k] = spec::calls_exact_op_helpers(tx.module, tx.term_functions[k]);
  // Terms an earlier run of this process verified with the same code and options are not run again;
  // the others ("fresh") get a slot in the pipeline and in the compiled C++.
  const bool caching = o.cache && !o.mutate_source;
  std::vector<std::string> keys(terms.size());
  std::vector<size_t> slot(terms.size(), SIZE_MAX);
  std::vector<const spec::Term*> fresh;
  std::vector<uint32_t> fresh_functions;
  std::vector<PipelineTerm> prepared;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (caching) keys[k] = RunCache::key(*terms[k], o, run.device);
    if (caching && o.cache->contains(keys[k])) continue;
    slot[k] = fresh.size();
    fresh.push_back(terms[k]);
    fresh_functions.push_back(tm.term_functions[k]);
    if (exact_ops) fresh_exact_functions.push_back(tx.term_functions[k]);
    InputOptions io;
    io.random = o.samples;
    io.first = o.first_sample, io.extremes = o.extremes;
    io.seed = term_seed(o.seed, input_key(terms[k]->info));
    const spec::Term* term = terms[k];
    prepared.push_back({&term->info, tm.term_functions[k], io, [term, &o, exact_ops] {
                          return compile_gpu_programs(*term, o.profile, o.mutate_source, exact_ops);
                        }});
  }
  // Inputs, exact and IEEE values come from a background thread, a few terms ahead of the loop below; it starts
  // now, so it also overlaps the C++ compilation.
  ReferencePipeline pipeline(tm.module, std::move(prepared));
  std::optional<CppBackend> cpp;
  if (!fresh.empty()) {
    say(0, "compiling the emitted C++");
    // One driver for both emissions: the exact-op header inside namespace exact_op, its functions after
    // the others (index fresh.size() + slot).
    std::vector<CppUnit> units{{emit::emit_terms(fresh, {emit::Target::Cpp, o.profile, emit::Frame::Standalone, false}),
                                &tm.module, fresh_functions, ""}};
    if (exact_ops) units.push_back({emit::emit_terms(fresh, exact_cpp), &tx.module, fresh_exact_functions, "exact_op"});
    CppBackendOptions cpp_options;
    cpp_options.work_dir = o.cpp_work_dir;
    cpp.emplace(std::move(units), cpp_options);
  }
  run.times.compile += since(t);

  // The next fresh term's kernels, made and primed while this term's C++, intervals and comparisons run,
  // so that the driver compiles them meanwhile. A failure is kept and thrown at that term, as if it had
  // happened there.
  struct NextKernels {
    size_t slot = SIZE_MAX;
    std::optional<GpuKernels> kernels;
    std::exception_ptr error;
    double seconds = 0;
  } next;
  auto prime_next = [&](size_t k, bool wait_for_programs) {
    size_t j = k + 1;
    while (j < terms.size() && slot[j] == SIZE_MAX) ++j;
    if (j == terms.size() || next.slot == slot[j]) return 0.0;
    if (!(wait_for_programs ? pipeline.inputs_ready(slot[j]) : pipeline.programs_ready(slot[j]))) return 0.0;
    const auto t0 = Clock::now();
    next = {};
    next.slot = slot[j];
    try {
      next.kernels = prime(make_gpu_kernels(ctx, pipeline.programs(slot[j]), run.workgroup_size));
    } catch (...) {
      next.error = std::current_exception();
    }
    next.seconds = since(t0);
    run.times.compile += next.seconds;
    return next.seconds;
  };

  for (size_t k = 0; k < terms.size(); ++k) {
    const spec::Term& term = *terms[k];
    const ir::Function& f = tm.module.at(tm.term_functions[k]);
    say(k, term.info.key());
    if (slot[k] == SIZE_MAX) {  // reused
      TermResult tr = o.cache->reuse(keys[k], o.profile);
      run.pass = run.pass && tr.pass;
      run.terms.push_back(std::move(tr));
      continue;
    }
    const size_t ck = slot[k];  // in the pipeline and the compiled C++
    TermContext tc{&term, &tm.module, tm.term_functions[k], {}, {}, {}, {}, {}};
    const auto t_term = Clock::now();
    double setup = 0;    // this term's shader compilation and first dispatches
    double carried = 0;  //   of which done during the previous term (made and primed there, see prime_next)

    t = Clock::now();
    const InputSet& term_inputs = pipeline.inputs(ck);
    const size_t n = term_inputs.n;
    const Streams& in = term_inputs.streams;
    run.times.inputs += since(t);

    t = Clock::now();
    if (run.workgroup_size == 0) run.workgroup_size = choose_workgroup_size(ctx, term, o.profile);
    GpuKernels kernels;
    if (next.slot == ck) {  // made and primed during the previous term
      if (next.error) std::rethrow_exception(next.error);
      kernels = std::move(*next.kernels);
      setup += next.seconds, carried = next.seconds;
      next = {};
    } else {
      kernels = prime(make_gpu_kernels(ctx, pipeline.programs(ck), run.workgroup_size));
    }
    setup += since(t);
    run.times.compile += since(t);
    // The driver compiles a pipeline at its first dispatch (lavapipe: LLVM): the primed one-element
    // dispatch. Waiting for it here is the first-dispatch time, apart from the steady-state dispatches.
    // The inputs go to device memory once, for every kernel (all have the run's workgroup size, so the
    // same chunks).
    // Variants whose results are bit for bit an earlier variant's: the same program, or another program
    // that computed the same floats (pinned GLSL and HLSL, emitted and optimized, often do). Only the
    // first keeps its batch (a later one's is dropped as soon as it is compared, so its memory serves the
    // next); gpu_of(v) reads it.
    const auto& variants = gpu_variants();
    std::vector<size_t> same_as(variants.size());
    tc.gpu.reserve(variants.size());
    {
      const KernelInputs device_inputs(ctx, in, n, kernels.kernel(0).chunk_elements());
      for (size_t v = 0; v < kernels.kernels.size(); ++v) {
        if (kernels.module_of[v] == v && !kernels.kernels[v]) {  // not compiled (exact-op mode skipped)
          same_as[v] = v;
          tc.gpu.emplace_back();
          continue;
        }
        if (kernels.module_of[v] != v) {  // the same program as an earlier variant: its results
          same_as[v] = same_as[kernels.module_of[v]];
          tc.gpu.emplace_back();
          continue;
        }
        ComputeKernel& kernel = *kernels.kernels[v];
        const double waited = kernel.wait_primed() / 1000;
        run.times.first_dispatch += waited;
        setup += waited;
        tc.gpu.push_back(kernel.run(device_inputs));
        run.times.dispatch += kernel.last_timing().dispatch_ms / 1000;
        same_as[v] = v;
        for (size_t u = 0; u < v && same_as[v] == v; ++u)
          if (same_as[u] == u && !tc.gpu[u].empty() && same_bits(tc.gpu[u], tc.gpu[v], n)) same_as[v] = u;
        if (same_as[v] != v) tc.gpu[v] = {};
      }
    }
    auto gpu_of = [&](size_t v) -> const Streams& { return tc.gpu[same_as[v]]; };

    double ahead = prime_next(k, false);  // the next term's kernels, if its programs are ready

    t = Clock::now();
    if (exact_ops && exact_calls[k]) {  // both emissions on one copy of the inputs
      auto both = cpp->run_many({ck, fresh.size() + ck}, in, n);
      tc.cpp = std::move(both[0]), tc.cpp_exact_op = std::move(both[1]);
    } else {
      tc.cpp = cpp->run(ck, in, n);
      if (exact_ops) tc.cpp_exact_op = tc.cpp;
    }
    run.times.cpp += since(t);
    t = Clock::now();
    ReferencePipeline::Values values = pipeline.values(ck);
    tc.exact = std::move(values.exact);
    Streams own = std::move(values.ieee);
    run.times.reference += since(t);
    ahead += prime_next(k, true);

    t = Clock::now();
    std::vector<uint32_t> slack;  // ULPs a variant may be from the C++ and still pass without its interval
    std::vector<const Streams*> batches;
    for (size_t v = 0; v < variants.size(); ++v) {
      if (is_exact_op(variants[v])) continue;  // held to the exact-op C++, not to an interval
      slack.push_back(check_for(variants[v]) == Check::Interval ? 0 : term.info.ulp_budget);
      batches.push_back(&gpu_of(v));
    }
    const std::vector<char> computed = samples_needing_intervals(batches, slack, tc.cpp, own, tc.exact, n);
    tc.allowed = intervals_where(tm.module, tc.fn, in, computed);
    TermWaivers term_waivers(waivers, tm.module, tc.fn, in);  // (for failing samples only)
    run.times.intervals += since(t);
    run.intervals_computed += static_cast<size_t>(std::count(computed.begin(), computed.end(), 1));

    t = Clock::now();
    TermResult tr;
    tr.key = term.info.key();
    tr.samples = n;
    tr.extremes = n - term_inputs.random_count;
    for (InputClass c : term_inputs.classes) ++of(tr.classes, c);
    const int width = f.result_type.width;
    std::vector<std::vector<uint64_t>> bound;
    std::vector<char> defined;
    derive_bounds(tc.allowed, tc.cpp, n, bound, defined, &computed, &tc.exact);
    ScanReference ref{n, &tc.cpp, &tc.exact, &tc.allowed, &bound, &defined, &computed, &term_inputs.classes};
    ref.keep_histograms = o.keep_statistics;
    ScanReference own_ref = ref;  // the C++ is held to the IEEE semantics of its own operations
    own_ref.cpp = &own;
    // Every backend's batch scanned on every core; reproducers (which run kernels) come after, in order.
    // The checks of a variant with an earlier one's results (same_as) under the same check are that
    // variant's (scan_of): they are a function of the results alone. The statistics are one pass per
    // distinct batch whatever its checks, and none for a batch equal to the C++ bit for bit: its
    // distances to the exact value are the C++'s, and to the C++ all 0.
    std::vector<size_t> scan_of(variants.size());
    std::vector<size_t> todo;
    for (size_t v = 0; v < variants.size(); ++v) {
      scan_of[v] = v;
      if (tc.gpu[same_as[v]].empty()) continue;  // not run (exact-op mode skipped)
      for (size_t u = 0; u < v && scan_of[v] == v; ++u)
        if (scan_of[u] == u && check_for(variants[u]) == check_for(variants[v]) && same_as[u] == same_as[v])
          scan_of[v] = u;
      if (scan_of[v] == v) todo.push_back(v);
    }
    // Exact-op batches are held to the exact-op C++ and measured against it (exact_ref).
    ScanReference exact_ref = ref;
    exact_ref.cpp = &tc.cpp_exact_op;
    // Per distinct batch: bit for bit the C++. Per exact-op variant (its batch may be another variant's,
    // found equal at dispatch): bit for bit the exact-op C++.
    std::vector<char> like_cpp(variants.size(), 0), like_exact_cpp(variants.size(), 0);
    const size_t cpp_scan = variants.size(), cpp_exact_scan = variants.size() + 1;
    std::vector<std::function<void()>> jobs;
    std::vector<ScanResult> scans(variants.size() + 2), statistics(variants.size()), exact_statistics(variants.size());
    jobs.push_back([&] { scans[cpp_scan] = scan_backend(Check::Ieee, 0, tc.cpp, own_ref, o.max_failures); });
    // The exact-op C++'s distances to the exact value: the C++'s where it is the same computation, else
    // not measured (a pass over every sample per term; exact-op mode is about the bits, not the error).
    for (size_t v = 0; v < variants.size(); ++v) {
      if (tc.gpu[same_as[v]].empty()) continue;
      if (is_exact_op(variants[v])) {
        like_exact_cpp[v] = same_bits(gpu_of(v), tc.cpp_exact_op, n);
        // (A differing exact-op batch has failed: its distances to the C++ and to the exact value are measured.)
        if (!like_exact_cpp[v]) jobs.push_back([&, v] { scan_statistics(gpu_of(v), exact_ref, exact_statistics[v]); });
        continue;
      }
      if (same_as[v] != v) continue;
      like_cpp[v] = same_bits(tc.gpu[v], tc.cpp, n);
      if (!like_cpp[v]) jobs.push_back([&, v] { scan_statistics(gpu_of(v), ref, statistics[v]); });
    }
    for (size_t v : todo) {
      if (is_exact_op(variants[v])) {
        // Bit for bit the exact-op C++: no sample fails (scans[v] stays empty).
        if (!like_exact_cpp[v])
          jobs.push_back(
              [&, v] { scan_exact(gpu_of(v), tc.cpp_exact_op, n, o.max_failures, scans[v], &term_inputs.classes); });
        continue;
      }
      jobs.push_back([&, v] {
        scan_checks(check_for(variants[v]), term.info.ulp_budget, gpu_of(v), ref, o.max_failures, scans[v]);
      });
    }
    parallel_jobs(jobs.size(), [&](size_t j) { jobs[j](); });
    // Where the exact-op C++ is the C++'s computation (no helper call), its statistics are the C++'s.
    const size_t exact_stats = exact_calls[k] ? cpp_exact_scan : cpp_scan;
    for (size_t v = 0; v < variants.size(); ++v) {
      if (tc.gpu[same_as[v]].empty()) continue;
      if (scan_of[v] != v) scans[v] = scans[scan_of[v]];
      ScanResult& r = scans[v];
      const bool exact = is_exact_op(variants[v]), cpp_bits = exact ? like_exact_cpp[v] : like_cpp[same_as[v]];
      const ScanResult& from = exact ? (cpp_bits ? scans[exact_stats] : exact_statistics[v])
                                     : (cpp_bits ? scans[cpp_scan] : statistics[same_as[v]]);
      r.defined = exact && cpp_bits ? scans[cpp_scan].defined : from.defined;
      r.to_exact = from.to_exact;
      r.worst_to_exact = from.worst_to_exact, r.worst_index = from.worst_index;
      r.exact_stats = from.exact_stats;
      for (size_t c = 0; c < kInputClasses; ++c) {  // (every distance 0)
        r.to_cpp[c] = cpp_bits ? UlpSummary{.count = from.to_exact[c].count} : from.to_cpp[c];
        if (cpp_bits && o.keep_statistics) {
          auto zeros = std::make_shared<UlpStats>();
          zeros->add_zeros(from.to_exact[c].count);
          r.cpp_stats[c] = std::move(zeros);
        } else {
          r.cpp_stats[c] = cpp_bits ? nullptr : from.cpp_stats[c];
        }
      }
    }
    // The variants each reproducer line of the interval and budget checks shows (not exact-op: those
    // have lines of their own, below).
    std::vector<size_t> shown, exact_variants;
    for (size_t v = 0; v < variants.size(); ++v) (is_exact_op(variants[v]) ? exact_variants : shown).push_back(v);
    std::vector<float> domain_lo, domain_hi;  // per input stream, for shrinking
    for (const spec::ParamInfo& p : term.info.params)
      for (int c = 0; c < p.type.width; ++c) domain_lo.push_back(p.domain.lo), domain_hi.push_back(p.domain.hi);
    auto judge = [&](BackendResult& b, const ScanResult& scan, const BatchPredicate* shrink_pred) {
      b.samples = n;
      b.defined = scan.defined;
      b.worst_ulp = scan.worst_to_exact;
      if (o.keep_statistics) b.to_cpp_stats = scan.cpp_stats, b.to_exact_stats = scan.exact_stats;
      b.failures = scan.failures;
      b.failures_by_class = scan.failures_by_class;
      b.to_cpp = scan.to_cpp;
      b.to_exact = scan.to_exact;
      b.bound_ulp = scan.bound_ulp;
      b.beyond_bound = scan.beyond_bound;
      b.pass = b.failures == 0;
      const std::vector<size_t>& failing = scan.failing;
      // One line: the command, the sample's inputs, and for each result component every backend's output
      // (|full|; |brief|: only the GPU variants whose bits differ from the C++'s), the exact value and the
      // allowed interval.
      auto line_for = [&](const std::string& label, const std::vector<float>& inputs, const std::vector<float>& gpu_out,
                          const std::vector<float>& cpp_out, const std::vector<float>& exact_out,
                          const std::vector<FloatInterval>& allowed) {
        Line line;
        line.full = fmt::format("brdfgen verify --api {} --terms {} --seed {}: {} {} {}:", spec::to_string(o.profile),
                                term.info.name, o.seed, tr.key, b.backend, label);
        for (size_t q = 0; q < inputs.size(); ++q)
          line.full += fmt::format(" {}={}", term_inputs.stream_names[q], hex_and_decimal(inputs[q]));
        line.brief = line.full;
        auto both = [&](const std::string& part) { line.full += part, line.brief += part; };
        for (int c = 0; c < width; ++c) {
          both(width > 1 ? fmt::format(" | [{}]", "xyzw"[c]) : std::string(" |"));
          for (size_t q = 0; q < shown.size(); ++q) {
            const float x = gpu_out[q * width + c];
            const std::string part = fmt::format(" {}={}", variants[shown[q]].name(), hex_and_decimal(x));
            line.full += part;
            if (std::bit_cast<uint32_t>(x) != std::bit_cast<uint32_t>(cpp_out[c])) line.brief += part;
          }
          both(fmt::format(" cpp={} exact={}", hex_and_decimal(cpp_out[c]), hex_and_decimal(exact_out[c])));
          both(allowed[c].any
                   ? std::string(" allowed=any")
                   : fmt::format(" allowed=[{}, {}]", hex_and_decimal(allowed[c].lo), hex_and_decimal(allowed[c].hi)));
        }
        return line;
      };
      auto describe = [&](size_t i) {
        Streams gpu_out(1);
        std::vector<float> cpp_out, exact_out;
        std::vector<FloatInterval> allowed;
        for (size_t v : shown)
          for (int c = 0; c < width; ++c) gpu_out[0].push_back(gpu_of(v)[c][i]);
        for (int c = 0; c < width; ++c) cpp_out.push_back(tc.cpp[c][i]), exact_out.push_back(tc.exact[c][i]);
        if (computed[i]) {
          for (int c = 0; c < width; ++c) allowed.push_back(tc.allowed[c][i]);
        } else {  // (the worst sample, say, where every backend agreed with the C++)
          for (auto& stream : intervals(tm.module, tc.fn, one_sample_streams({row(in, i)}), 1))
            allowed.push_back(stream[0]);
        }
        return line_for(fmt::format("sample {}", o.first_sample + i), row(in, i), gpu_out[0], cpp_out, exact_out,
                        allowed);
      };
      for (size_t c = 0; c < kInputClasses; ++c)
        if (scan.worst_index[c] < n && scan.worst_to_exact[c] > 0) {
          const Line line = describe(scan.worst_index[c]);
          b.worst_to_exact[c] = fmt::format("{} ulp: {}", scan.worst_to_exact[c], line.full);
          if (c == static_cast<size_t>(InputClass::InDomain))
            b.brief_worst_to_exact = fmt::format("{} ulp: {}", scan.worst_to_exact[c], line.brief);
        }
      for (Waiver& w : b.waivers) w.reproducer = describe(w.sample).full;
      for (size_t i : failing) {
        const Line line = describe(i);
        b.reproducers.push_back(line.full);
        b.brief_reproducers.push_back(line.brief);
        if (!o.shrink || !shrink_pred) continue;
        std::vector<float> simplest = shrink(row(in, i), domain_lo, domain_hi, *shrink_pred);
        // Every backend again on the shrunk input.
        Streams one = one_sample_streams({simplest});
        std::vector<float> gpu_out, cpp_out, exact_out;
        std::vector<FloatInterval> allowed;
        for (size_t v : shown)
          for (auto& stream : kernels.kernel(v).run(one, 1)) gpu_out.push_back(stream[0]);
        for (auto& stream : cpp->run(ck, one, 1)) cpp_out.push_back(stream[0]);
        for (auto& stream : ExactReference(tm.module).evaluate_streams(tc.fn, one, 1)) exact_out.push_back(stream[0]);
        for (auto& stream : intervals(tm.module, tc.fn, one, 1)) allowed.push_back(stream[0]);
        const Line shrunk = line_for("shrunk", simplest, gpu_out, cpp_out, exact_out, allowed);
        b.reproducers.push_back("  shrunk: " + shrunk.full);
        b.brief_reproducers.push_back("  shrunk: " + shrunk.brief);
      }
    };

    for (size_t v : shown) {
      BackendResult b;
      b.backend = variants[v].name();
      const Check check = check_for(variants[v]);
      b.check = std::string(to_string(check));
      b.budget = term.info.ulp_budget;
      ComputeKernel& kernel = kernels.kernel(v);
      if (kernels.module_of[v] != v) b.same_program_as = variants[kernels.module_of[v]].name();
      BatchPredicate pred = [&](const std::vector<std::vector<float>>& candidates) {
        Streams cs = one_sample_streams(candidates);
        Streams g = kernel.run(cs, candidates.size());
        Streams c = cpp->run(ck, cs, candidates.size());
        auto iv = intervals(tm.module, tc.fn, cs, candidates.size());
        for (size_t i = 0; i < candidates.size(); ++i) {
          std::vector<FloatInterval> allowed(width);
          std::vector<float> gv(width), cv(width);
          for (int q = 0; q < width; ++q) allowed[q] = iv[q][i], gv[q] = g[q][i], cv[q] = c[q][i];
          if (sample_fails(check, b.budget, gv, cv, allowed) &&
              !term_waivers.covers(check, b.budget, candidates[i], gv, cv))
            return static_cast<int>(i);
        }
        return -1;
      };
      ScanResult scan = scans[v];  // less the failing samples that known deviations cover
      TermWaivers::Outcome waived = term_waivers.apply(check, b.budget, gpu_of(v), ref, o.max_failures, scan);
      b.waived = waived.waived, b.waivers = std::move(waived.kept);
      judge(b, scan, &pred);
      tr.pass = tr.pass && b.pass;
      tr.backends.push_back(std::move(b));
    }
    BackendResult cb;
    cb.backend = "cpp";
    cb.check = std::string(to_string(Check::Ieee));
    std::swap(tc.cpp, own);  // its reproducers show the IEEE value it is held to in the cpp column
    judge(cb, scans[cpp_scan], nullptr);
    std::swap(tc.cpp, own);
    tr.pass = tr.pass && cb.pass;
    tr.backends.push_back(std::move(cb));

    // Exact-op mode: each exact-op GPU result bit for bit the exact-op C++, and that C++ the IR's float
    // evaluation of the rewritten term. A reproducer line shows, per result component, both exact-op GPU
    // results, the exact-op C++, the IR's value and the exact value, each computed again for that input.
    const size_t cpp_exact_index = fresh.size() + ck;
    std::optional<ir::FloatEvaluator> exact_ir;
    if (exact_ops) exact_ir.emplace(tx.module);
    auto exact_line = [&](const std::string& backend, const std::string& label, const std::vector<float>& inputs) {
      std::string line =
          fmt::format("brdfgen verify --api {} --terms {} --seed {}: {} {} {}:", spec::to_string(o.profile),
                      term.info.name, o.seed, tr.key, backend, label);
      for (size_t q = 0; q < inputs.size(); ++q)
        line += fmt::format(" {}={}", term_inputs.stream_names[q], hex_and_decimal(inputs[q]));
      const Streams one = one_sample_streams({inputs});
      std::vector<Streams> gpu_out;
      for (size_t v : exact_variants) gpu_out.push_back(kernels.kernel(v).run(one, 1));
      const Streams cpp_out = cpp->run(cpp_exact_index, one, 1);
      const std::vector<float> ir_out = ir::evaluate_float(*exact_ir, tx.term_functions[k], inputs);
      const Streams exact_out = ExactReference(tm.module).evaluate_streams(tc.fn, one, 1);
      for (int c = 0; c < width; ++c) {
        line += width > 1 ? fmt::format(" | [{}]", "xyzw"[c]) : std::string(" |");
        for (size_t q = 0; q < exact_variants.size(); ++q)
          line += fmt::format(" {}={}", variants[exact_variants[q]].name(), hex_and_decimal(gpu_out[q][c][0]));
        line += fmt::format(" cpp/exact-op={} ir/exact-op={} exact={}", hex_and_decimal(cpp_out[c][0]),
                            hex_and_decimal(ir_out[c]), hex_and_decimal(exact_out[c][0]));
      }
      return line;
    };
    auto skipped = [&](std::string backend) {
      BackendResult b;
      b.backend = std::move(backend);
      b.check = std::string(to_string(Check::Exact));
      b.skipped = true;
      return b;
    };
    for (size_t v : exact_variants) {
      if (!exact_ops) {
        tr.backends.push_back(skipped(variants[v].name()));
        continue;
      }
      BackendResult b;
      b.backend = variants[v].name();
      b.check = std::string(to_string(Check::Exact));
      if (kernels.module_of[v] != v) b.same_program_as = variants[kernels.module_of[v]].name();
      const ScanResult& scan = scans[v];
      b.samples = n;
      b.defined = scan.defined;
      b.failures = scan.failures;
      b.failures_by_class = scan.failures_by_class;
      b.to_cpp = scan.to_cpp;
      b.to_exact = scan.to_exact;
      b.worst_ulp = scan.worst_to_exact;
      if (o.keep_statistics) b.to_cpp_stats = scan.cpp_stats, b.to_exact_stats = scan.exact_stats;
      b.pass = b.failures == 0;
      ComputeKernel& kernel = kernels.kernel(v);
      BatchPredicate differs = [&](const std::vector<std::vector<float>>& candidates) {
        const Streams cs = one_sample_streams(candidates);
        const Streams g = kernel.run(cs, candidates.size()), c = cpp->run(cpp_exact_index, cs, candidates.size());
        for (size_t i = 0; i < candidates.size(); ++i)
          for (int q = 0; q < width; ++q)
            if (!same_or_both_nan(g[q][i], c[q][i])) return static_cast<int>(i);
        return -1;
      };
      for (size_t i : scan.failing) {
        b.reproducers.push_back(exact_line(b.backend, fmt::format("sample {}", o.first_sample + i), row(in, i)));
        if (o.shrink)
          b.reproducers.push_back("  shrunk: " +
                                  exact_line(b.backend, "shrunk", shrink(row(in, i), domain_lo, domain_hi, differs)));
      }
      b.brief_reproducers = b.reproducers;  // (they name the exact-op backends only)
      tr.pass = tr.pass && b.pass;
      tr.backends.push_back(std::move(b));
    }
    if (!exact_ops) {
      tr.backends.push_back(skipped("cpp/exact-op"));
    } else {
      // The IR's float evaluation of the rewritten term, on every 64th sample and where an exact-op GPU
      // result differs from the C++.
      BackendResult xb;
      xb.backend = "cpp/exact-op";
      xb.check = std::string(to_string(Check::Ieee));
      std::vector<size_t> picked;
      size_t different = 0;
      for (size_t i = 0; i < n; ++i) {
        bool pick = i % 64 == 0;
        for (size_t v : exact_variants)
          if (!pick && different < kMaxDifferent && !like_exact_cpp[v])
            for (int c = 0; c < width && !pick; ++c) pick = !same_or_both_nan(gpu_of(v)[c][i], tc.cpp_exact_op[c][i]);
        if (pick) different += i % 64 != 0, picked.push_back(i);
      }
      Streams sub(in.size());
      for (size_t s = 0; s < in.size(); ++s)
        for (size_t i : picked) sub[s].push_back(in[s][i]);
      const Streams ir_out = ir::evaluate_float_streams(*exact_ir, tx.term_functions[k], sub, picked.size());
      for (size_t j = 0; j < picked.size(); ++j) {
        bool fails = false;
        for (int c = 0; c < width; ++c) fails = fails || !same_or_both_nan(tc.cpp_exact_op[c][picked[j]], ir_out[c][j]);
        if (!fails) continue;
        ++of(xb.failures_by_class, term_inputs.classes[picked[j]]);
        if (xb.failures++ < o.max_failures)
          xb.reproducers.push_back(
              exact_line(xb.backend, fmt::format("sample {}", o.first_sample + picked[j]), row(in, picked[j])));
      }
      const ScanResult& own_scan = scans[exact_calls[k] ? cpp_exact_scan : cpp_scan];
      xb.samples = n;
      xb.defined = exact_calls[k] ? scans[cpp_scan].defined : own_scan.defined;
      xb.to_exact = own_scan.to_exact;
      xb.worst_ulp = own_scan.worst_to_exact;
      if (o.keep_statistics) xb.to_exact_stats = own_scan.exact_stats;
      xb.pass = xb.failures == 0;
      xb.brief_reproducers = xb.reproducers;
      tr.pass = tr.pass && xb.pass;
      tr.backends.push_back(std::move(xb));
    }
    // How far legal rewriting moved the result: as shipped against pinned, same language, emitted SPIR-V.
    for (size_t v = 0; v < variants.size(); ++v) {
      if (variants[v].form != Form::Shipped || variants[v].spirv != SpirvVariant::Emitted) continue;
      const size_t pinned = static_cast<size_t>(std::find_if(variants.begin(), variants.end(),
                                                             [&](const GpuVariant& u) {
                                                               return u.language == variants[v].language &&
                                                                      u.form == Form::Pinned &&
                                                                      u.spirv == SpirvVariant::Emitted;
                                                             }) -
                                                variants.begin());
      uint64_t worst = 0;
      const Streams &shipped = gpu_of(v), &pinned_results = gpu_of(pinned);
      for (size_t i = 0; i < n && same_as[v] != same_as[pinned]; ++i)  // (the same results: 0)
        for (int c = 0; c < width; ++c)
          if (defined[i]) worst = std::max(worst, ulp_distance(shipped[c][i], pinned_results[c][i]));
      (variants[v].language == ShaderLanguage::Glsl ? tr.rewrite_glsl : tr.rewrite_hlsl) = worst;
    }
    run.times.compare += since(t);
    // Destroying the kernels waits for the queue (ComputeKernel's destructor), so for whatever is left of
    // the next term's primed compiles: first-dispatch time, which would otherwise show only as "rest".
    t = Clock::now();
    kernels.kernels.clear();
    const double next_compile = since(t);
    run.times.first_dispatch += next_compile;
    ahead += next_compile;         // not this term's time,
    next.seconds += next_compile;  // but the next one's setup
    run.pass = run.pass && tr.pass;
    tr.seconds = since(t_term) - ahead + carried;  // (so that seconds - setup_seconds is its steady state)
    tr.setup_seconds = setup;
    if (caching) o.cache->store(keys[k], o.profile, tr);
    run.terms.push_back(std::move(tr));
    pipeline.release(ck);
  }
  run.times.reference_busy = pipeline.exact_seconds();
  run.times.inputs_busy = pipeline.inputs_seconds();
  run.times.compile_busy = pipeline.programs_seconds();
  run.validation_messages = ctx.validation_messages();
  if (!run.validation_messages.empty()) run.pass = false;
  run.times.total = since(t_total);
  return run;
}

}  // namespace brdf::verify
