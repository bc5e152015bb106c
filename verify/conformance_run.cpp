// verify/conformance_run.cpp — orchestration of one conformance run (see conformance_run.h).
#include "verify/conformance_run.h"

#include <fmt/format.h>
#include <bit>
#include <chrono>
#include <span>
#include <thread>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "spec/registry.h"
#include "verify/cpp_backend.h"
#include "verify/exact_reference.h"
#include "verify/input_generator.h"
#include "verify/kernel_source.h"
#include "verify/reproducer.h"
#include "verify/ulp.h"
#include "verify/vulkan_interval.h"

namespace brdf::verify {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using Streams = std::vector<std::vector<float>>;
using IntervalEvaluator = ir::Evaluator<VulkanIntervalOps>;
using IntervalValue = IntervalEvaluator::V;

// Per-term input seed: independent of the term's position, so shards see the same inputs as a full run.
uint64_t term_seed(uint64_t seed, const std::string& key) {
  uint64_t h = 1469598103934665603ull ^ seed;
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// The acceptance interval of every result component of every sample, over [begin, end).
void intervals_range(const ir::Module& m, uint32_t fn, const Streams& in, size_t begin, size_t end,
                     std::vector<std::vector<FloatInterval>>& out) {
  IntervalEvaluator ev(m);
  const ir::Function& f = m.at(fn);
  std::vector<IntervalValue> args(f.params.size());
  for (size_t i = begin; i < end; ++i) {
    size_t s = 0;
    for (size_t p = 0; p < f.params.size(); ++p)
      for (int c = 0; c < f.params[p].type.width; ++c) args[p].c[c] = input_interval(in[s++][i], ev.ops());
    IntervalValue r = ev.run(fn, args);
    for (int c = 0; c < f.result_type.width; ++c) out[c][i] = r.c[c];
  }
}

std::vector<std::vector<FloatInterval>> intervals(const ir::Module& m, uint32_t fn, const Streams& in, size_t n) {
  std::vector<std::vector<FloatInterval>> out(m.at(fn).result_type.width, std::vector<FloatInterval>(n));
  size_t half = n / 2;
  std::thread t([&] { intervals_range(m, fn, in, 0, half, out); });
  intervals_range(m, fn, in, half, n, out);
  t.join();
  return out;
}

Streams exact_values(const ir::Module& m, uint32_t fn, const Streams& in, size_t n) {
  size_t half = n / 2;
  auto slice = [&](size_t b, size_t e) {
    Streams part(in.size());
    for (size_t k = 0; k < in.size(); ++k)
      part[k].assign(in[k].begin() + static_cast<long>(b), in[k].begin() + static_cast<long>(e));
    return part;
  };
  Streams lo, hi;
  std::thread t([&] { lo = ExactReference(m).evaluate_streams(fn, slice(0, half), half); });
  hi = ExactReference(m).evaluate_streams(fn, slice(half, n), n - half);
  t.join();
  for (size_t c = 0; c < lo.size(); ++c) lo[c].insert(lo[c].end(), hi[c].begin(), hi[c].end());
  return lo;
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
  size_t cpp_index;
  InputSet inputs;
  Streams cpp, exact;
  std::vector<Streams> gpu;  // per variant
  std::vector<std::vector<FloatInterval>> allowed;
};

// How far from the C++ value the Vulkan rules let a result lie: the farther end of the interval, in ULPs.
uint64_t derived_bound(const FloatInterval& iv, float cpp) {
  return iv.any ? 0 : std::max(ulp_distance(cpp, iv.lo), ulp_distance(cpp, iv.hi));
}

// Pinned: inside the interval. As shipped: no farther from the C++ than the derived bound plus the term's
// budget (legal rewriting is not covered by the interval). C++: bit for bit with its own IEEE semantics.
bool sample_fails(const BackendResult& b, std::span<const float> got, std::span<const float> cpp,
                  std::span<const FloatInterval> allowed) {
  for (size_t c = 0; c < got.size(); ++c) {
    if (allowed[c].any) continue;
    if (b.check == "interval" && !allowed[c].contains(got[c])) return true;
    if (b.check == "budget" && ulp_distance(got[c], cpp[c]) > b.budget + derived_bound(allowed[c], cpp[c])) return true;
    if (b.check == "ieee" && std::bit_cast<uint32_t>(got[c]) != std::bit_cast<uint32_t>(cpp[c])) return true;
  }
  return false;
}

// The workgroup size for the whole run, measured once on the first term's pinned GLSL kernel.
uint32_t choose_workgroup_size(VulkanContext& ctx, const spec::Term& term, spec::Profile profile) {
  spec::TracedModule tm = spec::trace_terms({&term});
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  std::string library = emit::emit_terms({&term}, {emit::Target::Glsl, profile, emit::Frame::Standalone, true});
  std::vector<uint32_t> spirv = compile_to_spirv(glsl_kernel(library, f), ShaderLanguage::Glsl, f.name);
  KernelShape shape = kernel_shape(f);
  return ComputeKernel::choose_workgroup_size(ctx, spirv, shape.inputs, shape.outputs);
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
  std::string header = emit::emit_terms(terms, {emit::Target::Cpp, o.profile, emit::Frame::Standalone, false});
  say("compiling the emitted C++");
  CppBackend cpp(header, tm.module, tm.term_functions);
  run.times.compile += since(t);
  ir::FloatEvaluator ieee(tm.module);

  for (size_t k = 0; k < terms.size(); ++k) {
    const spec::Term& term = *terms[k];
    const ir::Function& f = tm.module.at(tm.term_functions[k]);
    say(fmt::format("[{}/{}] {}", k + 1, terms.size(), term.info.key()));
    TermContext tc{&term, &tm.module, tm.term_functions[k], k, {}, {}, {}, {}, {}};

    t = Clock::now();
    InputOptions io;
    io.random = o.samples;
    io.seed = term_seed(o.seed, term.info.key());
    tc.inputs = generate_inputs(term.info, io);
    const size_t n = tc.inputs.n;
    const Streams& in = tc.inputs.streams;
    run.times.inputs += since(t);

    t = Clock::now();
    if (run.workgroup_size == 0) run.workgroup_size = choose_workgroup_size(ctx, term, o.profile);
    GpuKernels kernels = build_gpu_kernels(ctx, term, o.profile, o.mutate_source, run.workgroup_size);
    run.times.compile += since(t);
    // One element first: the driver compiles the pipeline at its first dispatch (lavapipe: LLVM), so this
    // separates that cost from the steady-state dispatches that follow.
    Streams first(in.size());
    for (size_t s = 0; s < in.size(); ++s) first[s].assign(1, in[s][0]);
    for (auto& kernel : kernels.kernels) {
      kernel->run(first, 1);
      run.times.first_dispatch += kernel->last_timing().first_dispatch_ms / 1000;
      tc.gpu.push_back(kernel->run(in, n));
      run.times.dispatch += kernel->last_timing().dispatch_ms / 1000;
    }

    t = Clock::now();
    tc.cpp = cpp.run(k, in, n);
    Streams own = ir::evaluate_float_streams(ieee, tc.fn, in, n);
    run.times.cpp += since(t);

    t = Clock::now();
    tc.exact = exact_values(tm.module, tc.fn, in, n);
    tc.allowed = intervals(tm.module, tc.fn, in, n);
    run.times.reference += since(t);

    t = Clock::now();
    TermResult tr;
    tr.key = term.info.key();
    tr.samples = n;
    tr.extremes = n - tc.inputs.random_count;
    const int width = f.result_type.width;
    auto judge = [&](BackendResult& b, const Streams& got, const BatchPredicate* shrink_pred) {
      UlpStats to_cpp, to_exact;
      b.samples = n;
      std::vector<size_t> failing;
      uint64_t worst = 0;
      size_t worst_index = n;
      for (size_t i = 0; i < n; ++i) {
        bool defined = true;
        for (int c = 0; c < width; ++c) defined = defined && !tc.allowed[c][i].any;
        if (defined) {
          ++b.defined;
          for (int c = 0; c < width; ++c) {
            to_cpp.add(ulp_distance(got[c][i], tc.cpp[c][i]));
            uint64_t e = ulp_distance(got[c][i], tc.exact[c][i]);
            to_exact.add(e);
            if (e > worst || worst_index == n) worst = e, worst_index = i;
            b.bound_ulp = std::max(b.bound_ulp, derived_bound(tc.allowed[c][i], tc.cpp[c][i]));
            if (b.check == "budget") {
              uint64_t over = ulp_distance(got[c][i], tc.cpp[c][i]);
              uint64_t bound = derived_bound(tc.allowed[c][i], tc.cpp[c][i]);
              b.beyond_bound = std::max(b.beyond_bound, over > bound ? over - bound : 0);
            }
          }
        }
        std::array<FloatInterval, 4> allowed;
        std::array<float, 4> g, c;
        for (int q = 0; q < width; ++q) allowed[q] = tc.allowed[q][i], g[q] = got[q][i], c[q] = tc.cpp[q][i];
        const size_t w = static_cast<size_t>(width);
        if (sample_fails(b, std::span(g.data(), w), std::span(c.data(), w), std::span(allowed.data(), w))) {
          ++b.failures;
          if (failing.size() < o.max_failures) failing.push_back(i);
        }
      }
      b.to_cpp = to_cpp.summary();
      b.to_exact = to_exact.summary();
      b.pass = b.failures == 0;
      // One line: the command, the sample's inputs, and for each result component every backend's output,
      // the exact value and the allowed interval.
      auto line_for = [&](const std::string& label, const std::vector<float>& inputs, const std::vector<float>& gpu_out,
                          const std::vector<float>& cpp_out, const std::vector<float>& exact_out,
                          const std::vector<FloatInterval>& allowed) {
        std::string line =
            fmt::format("brdfgen verify --api {} --terms {} --seed {}: {} {} {}:", spec::to_string(o.profile),
                        term.info.name, o.seed, tr.key, b.backend, label);
        for (size_t q = 0; q < inputs.size(); ++q)
          line += fmt::format(" {}={}", tc.inputs.stream_names[q], hex_and_decimal(inputs[q]));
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
          for (int c = 0; c < width; ++c) gpu_out[0].push_back(tc.gpu[v][c][i]);
        for (int c = 0; c < width; ++c)
          cpp_out.push_back(tc.cpp[c][i]), exact_out.push_back(tc.exact[c][i]), allowed.push_back(tc.allowed[c][i]);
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
        for (auto& kernel : kernels.kernels)
          for (auto& stream : kernel->run(one, 1)) gpu_out.push_back(stream[0]);
        for (auto& stream : cpp.run(k, one, 1)) cpp_out.push_back(stream[0]);
        for (auto& stream : ExactReference(tm.module).evaluate_streams(tc.fn, one, 1)) exact_out.push_back(stream[0]);
        for (auto& stream : intervals(tm.module, tc.fn, one, 1)) allowed.push_back(stream[0]);
        b.reproducers.push_back("  shrunk: " + line_for("shrunk", simplest, gpu_out, cpp_out, exact_out, allowed));
      }
    };

    const auto& variants = gpu_variants();
    for (size_t v = 0; v < variants.size(); ++v) {
      BackendResult b;
      b.backend = variants[v].name();
      bool pinned = variants[v].form == Form::Pinned;
      b.check = pinned ? "interval" : "budget";
      b.budget = term.info.ulp_budget;
      ComputeKernel& kernel = *kernels.kernels[v];
      BatchPredicate pred = [&](const std::vector<std::vector<float>>& candidates) {
        Streams cs = one_sample_streams(candidates);
        Streams g = kernel.run(cs, candidates.size());
        Streams c = cpp.run(k, cs, candidates.size());
        auto iv = intervals(tm.module, tc.fn, cs, candidates.size());
        for (size_t i = 0; i < candidates.size(); ++i) {
          std::vector<FloatInterval> allowed(width);
          std::vector<float> gv(width), cv(width);
          for (int q = 0; q < width; ++q) allowed[q] = iv[q][i], gv[q] = g[q][i], cv[q] = c[q][i];
          if (sample_fails(b, gv, cv, allowed)) return static_cast<int>(i);
        }
        return -1;
      };
      judge(b, tc.gpu[v], &pred);
      tr.pass = tr.pass && b.pass;
      tr.backends.push_back(std::move(b));
    }
    BackendResult cb;
    cb.backend = "cpp";
    cb.check = "ieee";
    {
      // The C++ is held to IEEE semantics of its own operations: the IR's float evaluator, bit for bit.
      Streams saved = tc.cpp;
      tc.cpp = own;
      judge(cb, saved, nullptr);
      tc.cpp = saved;
    }
    tr.pass = tr.pass && cb.pass;
    tr.backends.push_back(std::move(cb));
    // How far legal rewriting moved the result: as shipped against pinned, same language, emitted SPIR-V.
    for (size_t v = 0; v < variants.size(); ++v) {
      if (variants[v].form != Form::Shipped || variants[v].spirv != SpirvVariant::Emitted) continue;
      size_t pinned = v - 2;  // gpu_variants(): pinned/emitted, pinned/optimized, shipped/emitted, ...
      uint64_t worst = 0;
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < width; ++c)
          if (!tc.allowed[c][i].any) worst = std::max(worst, ulp_distance(tc.gpu[v][c][i], tc.gpu[pinned][c][i]));
      (variants[v].language == ShaderLanguage::Glsl ? tr.rewrite_glsl : tr.rewrite_hlsl) = worst;
    }
    run.times.compare += since(t);
    run.pass = run.pass && tr.pass;
    run.terms.push_back(std::move(tr));
  }
  run.validation_messages = ctx.validation_messages();
  if (!run.validation_messages.empty()) run.pass = false;
  run.times.total = since(t_total);
  return run;
}

}  // namespace brdf::verify
