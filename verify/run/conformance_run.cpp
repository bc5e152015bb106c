// verify/run/conformance_run.cpp — one conformance run (see conformance_run.h) as a pipeline of stages, one
// file each under verify/run/stages/:
//   plan       which terms run, their traced modules, the cache (plan.h)
//   compile    the C++ driver once (cpp_run.h); each term's GPU kernels, primed a term ahead (compile.h)
//   dispatch   every GPU variant on the term's inputs (dispatch.h)
//   C++        the compiled C++, as emitted and in exact-op mode (cpp_run.h)
//   reference  inputs, exact and IEEE values, from a background thread a few terms ahead
//              (verify/run/reference_pipeline.h)
//   intervals  the Vulkan acceptance intervals where they can decide something (intervals.h)
//   scan       every batch held to its check and measured, on every core (scan.h)
//   judge      verdicts, waivers, reproducers (judge.h, judge_exact_op.cpp, reproducer_lines.h)
//   report     the term's result and its rewrite distances (term_report.h); the run's text, JSON and
//              JUnit are verify/report/
// Each phase is timed by one PhaseTimer into RunTimes.
#include "verify/run/conformance_run.h"

#include <fmt/format.h>

#include <algorithm>

#include "verify/run/phase_timer.h"
#include "verify/run/precision_rules.h"
#include "verify/run/reference_pipeline.h"
#include "verify/run/run_cache.h"
#include "verify/run/stages/compile.h"
#include "verify/run/stages/cpp_run.h"
#include "verify/run/stages/dispatch.h"
#include "verify/run/stages/intervals.h"
#include "verify/run/stages/judge.h"
#include "verify/run/stages/plan.h"
#include "verify/run/stages/scan.h"
#include "verify/run/stages/term_report.h"

namespace brdf::verify {
namespace {

// What every term of a run shares.
struct RunContext {
  const VerifyOptions& options;
  RunResult& run;
  VulkanContext& ctx;
  const DeviationWaivers& waivers;
  const RunPlan& plan;
  ReferencePipeline& pipeline;
  CompiledCpp& cpp;
  KernelPrimer& primer;
};

// Term k's kernels and every GPU variant's results; adds its setup (compiles and first-dispatch waits).
void compile_and_dispatch(RunContext& r, size_t k, TermState& s, double& setup, double& carried) {
  RunTimes& times = r.run.times;
  {
    PhaseTimer timer({&times.compile, &setup});
    if (r.run.workgroup_size == 0) r.run.workgroup_size = choose_workgroup_size(r.ctx, s.term(), r.options.profile);
    s.kernels = r.primer.take(k, r.run.workgroup_size, carried);
  }
  setup += carried;
  // The driver compiles a pipeline at its first dispatch (lavapipe: LLVM): the primed one-element
  // dispatch. Waiting for it is the first-dispatch time, apart from the steady-state dispatches.
  DispatchTimes d;
  s.gpu = dispatch_variants(r.ctx, s.kernels, s.inputs, d);
  times.first_dispatch += d.first_dispatch, times.dispatch += d.dispatch;
  setup += d.first_dispatch;
}

// One fresh term through every stage. Its seconds run from the wait for its inputs to its last
// comparison, plus the making and priming of its kernels during the previous term, less the next term's
// during this one (so that seconds - setup_seconds is its steady state).
TermResult run_term(RunContext& r, size_t k) {
  RunTimes& times = r.run.times;
  const PlannedTerm& planned = r.plan.terms[k];
  PhaseTimer term_time;
  double setup = 0, carried = 0, ahead = 0;
  const InputSet* inputs = nullptr;
  {
    PhaseTimer timer(times.inputs);
    inputs = &r.pipeline.inputs(planned.slot);
  }
  TermState s{r.options, r.plan, planned, *inputs, {}, {}, {}, {}, {}, {}, {}, {}};
  if (r.plan.gpu) {
    compile_and_dispatch(r, k, s, setup, carried);
    ahead += r.primer.prime_next(k, false, r.run.workgroup_size);  // the next term's kernels, if its programs are ready
  } else {  // every variant without results (GpuResults::ran is false), sharing one empty batch
    s.gpu.batches.resize(gpu_variants().size());
    s.gpu.same_as.assign(gpu_variants().size(), 0);
  }
  {
    PhaseTimer timer(times.cpp);
    r.cpp.run_term(s);
  }
  {
    PhaseTimer timer(times.reference);
    ReferencePipeline::Values values = r.pipeline.values(planned.slot);
    s.exact = std::move(values.exact), s.own = std::move(values.ieee);
    if (on_half_grid(r.options.precision))  // the exact value rounded once more, to the nearest half
      for (auto& stream : s.exact)
        for (float& x : stream) x = round_to_half(x);
  }
  if (r.plan.gpu) ahead += r.primer.prime_next(k, true, r.run.workgroup_size);
  PhaseTimer intervals_time(times.intervals);
  s.intervals = select_intervals(s);
  TermWaivers waivers(r.waivers, s.module(), s.fn(), s.inputs.streams);  // (for failing samples only)
  intervals_time.stop();
  r.run.intervals_computed +=
      static_cast<size_t>(std::count(s.intervals.computed.begin(), s.intervals.computed.end(), 1));
  PhaseTimer compare_time(times.compare);
  TermResult tr = start_term_result(s);
  const TermScans scans = scan_term(s);
  judge_checked(s, scans, r.cpp, waivers, tr);
  judge_exact_ops(s, scans, r.cpp, tr);
  add_rewrite_distances(s, tr);
  compare_time.stop();
  // Destroying the kernels waits for the queue (ComputeKernel's destructor), so for whatever is left of
  // the next term's primed compiles: first-dispatch time, not this term's but the next one's setup.
  PhaseTimer destroy_time({&times.first_dispatch, &ahead});
  s.kernels.kernels.clear();
  r.primer.carry(destroy_time.stop());
  tr.seconds = term_time.seconds() - ahead + carried;
  tr.setup_seconds = setup;
  return tr;
}

}  // namespace

RunResult run_conformance_chunk(const VerifyOptions& o) {
  RunResult run;
  PhaseTimer total_time(run.times.total);
  run.profile = o.profile, run.seed = o.seed, run.samples = o.samples;
  const size_t term_count = shard_terms(o).size();
  auto say = [&](size_t done, const std::string& s) {
    if (o.progress) o.progress(done, term_count, s);
  };
  VulkanContext ctx(o.device, o.validation);
  run.device = ctx.device_info().name;
  run.precision = o.precision;
  run.fp16 = o.fp16_support ? *o.fp16_support : ctx.fp16_support();
  run.gpu_skipped = needs_shader_float16(o.precision) && !run.fp16.runs_fp16();
  // The known deviations are measured in fp32 (bench_exp2_probe): they waive nothing in fp16 or relaxed.
  const DeviationWaivers waivers(o.precision == spec::Precision::Fp32 ? o.deviations : std::vector<DeviceDeviation>{},
                                 ctx.device_info());
  run.deviations = waivers.entries();

  PhaseTimer setup_time(run.times.compile);
  if (o.exact_ops && !has_exact_ops(o.precision))
    run.op_probe.summary =
        "exact-op mode has no relaxed form (each operation may be fp16 or fp32: no bits to agree on)";
  else if (o.exact_ops && run.gpu_skipped)
    run.op_probe.summary = "the device has no shaderFloat16: the fp16 probe cannot run";
  else if (o.exact_ops)
    run.op_probe = probe_basic_ops(ctx, o.precision);
  else
    run.op_probe.summary = "exact-op mode not requested";
  if (!run.op_probe.correctly_rounded) say(0, "exact-op backends skipped: " + run.op_probe.summary);
  RunPlan plan = make_plan(o, run.device, run.op_probe.correctly_rounded, !run.gpu_skipped);
  // Inputs, exact and IEEE values come from a background thread, a few terms ahead of the loop below; it
  // starts now, so it also overlaps the C++ compilation.
  ReferencePipeline pipeline(plan.traced.module, std::move(plan.pipeline_terms));
  if (!plan.fresh.empty()) say(0, "compiling the emitted C++");
  CompiledCpp cpp(plan, o);
  KernelPrimer primer(ctx, pipeline, plan, run.times.compile);
  setup_time.stop();

  RunContext context{o, run, ctx, waivers, plan, pipeline, cpp, primer};
  for (size_t k = 0; k < plan.terms.size(); ++k) {
    const PlannedTerm& planned = plan.terms[k];
    say(k, planned.term->info.key());
    TermResult tr = planned.reused() ? o.cache->reuse(planned.cache_key, o.profile) : run_term(context, k);
    run.pass = run.pass && tr.pass;
    if (run.gpu_skipped)
      run.skipped_backends +=
          static_cast<size_t>(std::count_if(tr.backends.begin(), tr.backends.end(), [](const BackendResult& b) {
            return b.skipped && b.check != "exact" && b.backend != "cpp";
          }));
    if (!planned.reused() && plan.caching) o.cache->store(planned.cache_key, o.profile, tr);
    run.terms.push_back(std::move(tr));
    if (!planned.reused()) pipeline.release(planned.slot);
  }
  run.times.reference_busy = pipeline.exact_seconds();
  run.times.inputs_busy = pipeline.inputs_seconds();
  run.times.compile_busy = pipeline.programs_seconds();
  run.validation_messages = ctx.validation_messages();
  if (!run.validation_messages.empty()) run.pass = false;
  total_time.stop();
  return run;
}

}  // namespace brdf::verify
