// verify/conformance_run.cpp — orchestration of one conformance run (see conformance_run.h).
#include "verify/conformance_run.h"

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <optional>
#include <span>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/backend_scan.h"
#include "verify/cpp_backend.h"
#include "verify/exact_reference.h"
#include "verify/input_generator.h"
#include "verify/interval_selection.h"
#include "verify/kernel_source.h"
#include "verify/parallel.h"
#include "verify/reference_pipeline.h"
#include "verify/reproducer.h"
#include "verify/run_cache.h"
#include "verify/ulp.h"
#include "verify/vulkan_interval.h"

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

// Pinned results are held to the Vulkan interval, as-shipped ones to the derived bound plus the budget.
Check check_for(const GpuVariant& v) { return v.form == Form::Pinned ? Check::Interval : Check::Budget; }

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

struct TermContext {
  const spec::Term* term;
  const ir::Module* module;
  uint32_t fn;
  Streams cpp, exact;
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

RunResult run_conformance(const VerifyOptions& o) {
  auto t_total = Clock::now();
  RunResult run;
  run.profile = o.profile;
  run.seed = o.seed;
  run.samples = o.samples;
  auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };

  std::vector<const spec::Term*> terms;
  for (size_t i = 0; i < o.terms.size(); ++i)
    if (i % o.shard_count == o.shard_index) terms.push_back(o.terms[i]);

  VulkanContext ctx(o.device, o.validation);
  run.device = ctx.device_info().name;

  auto t = Clock::now();
  spec::TracedModule tm = spec::trace_terms(terms);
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
    InputOptions io;
    io.random = o.samples;
    io.seed = term_seed(o.seed, input_key(terms[k]->info));
    const spec::Term* term = terms[k];
    prepared.push_back({&term->info, tm.term_functions[k], io,
                        [term, &o] { return compile_gpu_programs(*term, o.profile, o.mutate_source); }});
  }
  // Inputs, exact and IEEE values come from a background thread, a few terms ahead of the loop below; it starts
  // now, so it also overlaps the C++ compilation.
  ReferencePipeline pipeline(tm.module, std::move(prepared));
  std::optional<CppBackend> cpp;
  if (!fresh.empty()) {
    say("compiling the emitted C++");
    std::string header = emit::emit_terms(fresh, {emit::Target::Cpp, o.profile, emit::Frame::Standalone, false});
    cpp.emplace(header, tm.module, fresh_functions);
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
    say(fmt::format("[{}/{}] {}", k + 1, terms.size(), term.info.key()));
    if (slot[k] == SIZE_MAX) {  // reused
      TermResult tr = o.cache->reuse(keys[k], o.profile);
      run.pass = run.pass && tr.pass;
      run.terms.push_back(std::move(tr));
      continue;
    }
    const size_t ck = slot[k];  // in the pipeline and the compiled C++
    TermContext tc{&term, &tm.module, tm.term_functions[k], {}, {}, {}, {}};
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
          if (same_as[u] == u && same_bits(tc.gpu[u], tc.gpu[v], n)) same_as[v] = u;
        if (same_as[v] != v) tc.gpu[v] = {};
      }
    }
    auto gpu_of = [&](size_t v) -> const Streams& { return tc.gpu[same_as[v]]; };

    double ahead = prime_next(k, false);  // the next term's kernels, if its programs are ready

    t = Clock::now();
    tc.cpp = cpp->run(ck, in, n);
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
      slack.push_back(check_for(variants[v]) == Check::Interval ? 0 : term.info.ulp_budget);
      batches.push_back(&gpu_of(v));
    }
    const std::vector<char> computed = samples_needing_intervals(batches, slack, tc.cpp, own, tc.exact, n);
    tc.allowed = intervals_where(tm.module, tc.fn, in, computed);
    run.times.intervals += since(t);
    run.intervals_computed += static_cast<size_t>(std::count(computed.begin(), computed.end(), 1));

    t = Clock::now();
    TermResult tr;
    tr.key = term.info.key();
    tr.samples = n;
    tr.extremes = n - term_inputs.random_count;
    const int width = f.result_type.width;
    std::vector<std::vector<uint64_t>> bound;
    std::vector<char> defined;
    derive_bounds(tc.allowed, tc.cpp, n, bound, defined, &computed, &tc.exact);
    ScanReference ref{n, &tc.cpp, &tc.exact, &tc.allowed, &bound, &defined, &computed};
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
      for (size_t u = 0; u < v && scan_of[v] == v; ++u)
        if (scan_of[u] == u && check_for(variants[u]) == check_for(variants[v]) && same_as[u] == same_as[v])
          scan_of[v] = u;
      if (scan_of[v] == v) todo.push_back(v);
    }
    std::vector<char> like_cpp(variants.size(), 0);  // per distinct batch
    const size_t cpp_scan = variants.size();
    struct Job {
      size_t v;
      bool statistics;  // else the checks
    };
    std::vector<Job> jobs{{cpp_scan, true}};  // the C++: both
    for (size_t v = 0; v < variants.size(); ++v) {
      if (same_as[v] != v) continue;
      like_cpp[v] = same_bits(tc.gpu[v], tc.cpp, n);
      if (!like_cpp[v]) jobs.push_back({v, true});
    }
    for (size_t v : todo) jobs.push_back({v, false});
    std::vector<ScanResult> scans(variants.size() + 1), statistics(variants.size());
    parallel_jobs(jobs.size(), [&](size_t j) {
      const auto [v, stats] = jobs[j];
      if (v == cpp_scan)
        scans[v] = scan_backend(Check::Ieee, 0, tc.cpp, own_ref, o.max_failures);
      else if (stats)
        scan_statistics(gpu_of(v), ref, statistics[v]);
      else
        scan_checks(check_for(variants[v]), term.info.ulp_budget, gpu_of(v), ref, o.max_failures, scans[v]);
    });
    for (size_t v = 0; v < variants.size(); ++v) {
      if (scan_of[v] != v) scans[v] = scans[scan_of[v]];
      ScanResult& r = scans[v];
      const bool cpp_bits = like_cpp[same_as[v]];
      const ScanResult& from = cpp_bits ? scans[cpp_scan] : statistics[same_as[v]];
      r.defined = from.defined;
      r.to_exact = from.to_exact;
      r.worst_to_exact = from.worst_to_exact, r.worst_index = from.worst_index;
      r.to_cpp = cpp_bits ? UlpSummary{.count = from.to_exact.count} : from.to_cpp;  // (every distance 0)
    }
    auto judge = [&](BackendResult& b, const ScanResult& scan, const BatchPredicate* shrink_pred) {
      b.samples = n;
      b.defined = scan.defined;
      b.failures = scan.failures;
      b.to_cpp = scan.to_cpp;
      b.to_exact = scan.to_exact;
      b.bound_ulp = scan.bound_ulp;
      b.beyond_bound = scan.beyond_bound;
      b.pass = b.failures == 0;
      const std::vector<size_t>& failing = scan.failing;
      const uint64_t worst = scan.worst_to_exact;
      const size_t worst_index = scan.worst_index;
      // One line: the command, the sample's inputs, and for each result component every backend's output,
      // the exact value and the allowed interval.
      auto line_for = [&](const std::string& label, const std::vector<float>& inputs, const std::vector<float>& gpu_out,
                          const std::vector<float>& cpp_out, const std::vector<float>& exact_out,
                          const std::vector<FloatInterval>& allowed) {
        std::string line =
            fmt::format("brdfgen verify --api {} --terms {} --seed {}: {} {} {}:", spec::to_string(o.profile),
                        term.info.name, o.seed, tr.key, b.backend, label);
        for (size_t q = 0; q < inputs.size(); ++q)
          line += fmt::format(" {}={}", term_inputs.stream_names[q], hex_and_decimal(inputs[q]));
        for (int c = 0; c < width; ++c) {
          line += width > 1 ? fmt::format(" | [{}]", "xyzw"[c]) : std::string(" |");
          for (size_t v = 0; v < gpu_variants().size(); ++v)
            line += fmt::format(" {}={}", gpu_variants()[v].name(), hex_and_decimal(gpu_out[v * width + c]));
          line += fmt::format(" cpp={} exact={}", hex_and_decimal(cpp_out[c]), hex_and_decimal(exact_out[c]));
          line += allowed[c].any ? std::string(" allowed=any")
                                 : fmt::format(" allowed=[{}, {}]", hex_and_decimal(allowed[c].lo),
                                               hex_and_decimal(allowed[c].hi));
        }
        return line;
      };
      auto describe = [&](size_t i) {
        Streams gpu_out(1);
        std::vector<float> cpp_out, exact_out;
        std::vector<FloatInterval> allowed;
        for (size_t v = 0; v < gpu_variants().size(); ++v)
          for (int c = 0; c < width; ++c) gpu_out[0].push_back(gpu_of(v)[c][i]);
        for (int c = 0; c < width; ++c) cpp_out.push_back(tc.cpp[c][i]), exact_out.push_back(tc.exact[c][i]);
        if (computed[i]) {
          for (int c = 0; c < width; ++c) allowed.push_back(tc.allowed[c][i]);
        } else {  // (the worst sample, say, where every backend agreed with the C++)
          for (auto& stream : intervals(tm.module, tc.fn, one_sample_streams({row(in, i)}), 1))
            allowed.push_back(stream[0]);
        }
        return line_for(fmt::format("sample {}", i), row(in, i), gpu_out[0], cpp_out, exact_out, allowed);
      };
      if (worst_index < n && worst > 0) b.worst_to_exact = fmt::format("{} ulp: {}", worst, describe(worst_index));
      for (size_t i : failing) {
        b.reproducers.push_back(describe(i));
        if (!o.shrink || !shrink_pred) continue;
        std::vector<float> lo, hi;
        for (const spec::ParamInfo& p : term.info.params)
          for (int c = 0; c < p.type.width; ++c) lo.push_back(p.domain.lo), hi.push_back(p.domain.hi);
        std::vector<float> simplest = shrink(row(in, i), lo, hi, *shrink_pred);
        // Every backend again on the shrunk input.
        Streams one = one_sample_streams({simplest});
        std::vector<float> gpu_out, cpp_out, exact_out;
        std::vector<FloatInterval> allowed;
        for (size_t v = 0; v < kernels.kernels.size(); ++v)
          for (auto& stream : kernels.kernel(v).run(one, 1)) gpu_out.push_back(stream[0]);
        for (auto& stream : cpp->run(ck, one, 1)) cpp_out.push_back(stream[0]);
        for (auto& stream : ExactReference(tm.module).evaluate_streams(tc.fn, one, 1)) exact_out.push_back(stream[0]);
        for (auto& stream : intervals(tm.module, tc.fn, one, 1)) allowed.push_back(stream[0]);
        b.reproducers.push_back("  shrunk: " + line_for("shrunk", simplest, gpu_out, cpp_out, exact_out, allowed));
      }
    };

    for (size_t v = 0; v < variants.size(); ++v) {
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
          if (sample_fails(check, b.budget, gv, cv, allowed)) return static_cast<int>(i);
        }
        return -1;
      };
      judge(b, scans[v], &pred);
      tr.pass = tr.pass && b.pass;
      tr.backends.push_back(std::move(b));
    }
    BackendResult cb;
    cb.backend = "cpp";
    cb.check = std::string(to_string(Check::Ieee));
    std::swap(tc.cpp, own);  // its reproducers show the IEEE value it is held to in the cpp column
    judge(cb, scans.back(), nullptr);
    std::swap(tc.cpp, own);
    tr.pass = tr.pass && cb.pass;
    tr.backends.push_back(std::move(cb));
    // How far legal rewriting moved the result: as shipped against pinned, same language, emitted SPIR-V.
    for (size_t v = 0; v < variants.size(); ++v) {
      if (variants[v].form != Form::Shipped || variants[v].spirv != SpirvVariant::Emitted) continue;
      size_t pinned = v - 2;  // gpu_variants(): pinned/emitted, pinned/optimized, shipped/emitted, ...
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
