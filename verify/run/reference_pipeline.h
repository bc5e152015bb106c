// verify/run/reference_pipeline.h — the CPU work of a conformance run that does not depend on any backend:
// each term's inputs (once for all terms of one input key), exact values and IEEE float values, prepared on
// a background thread up to kAhead terms ahead of
// the caller. While the caller compiles and dispatches term k's shaders (single-threaded glslang, then the driver's
// LLVM at the first dispatch), the background thread finishes term k's exact values and goes on to the next terms'
// inputs and exact values, so neither core waits.
#pragma once
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gen/ir/module.h"
#include "verify/backends/gpu_backend.h"
#include "verify/run/input_generator.h"

namespace brdf::verify {

struct PipelineTerm {
  const spec::TermInfo* info;
  uint32_t fn;  // its function in the module
  InputOptions inputs;
  // The term's shader programs (compile_gpu_programs), compiled on whichever thread gets to them first;
  // null: none.
  std::function<GpuPrograms()> programs;
  // The IEEE values in fp16 (ir::evaluate_half_streams: the emitted brdf::half C++'s semantics) instead of
  // in float: an fp16 run's C++ is held to them.
  bool half_ieee = false;
};

class ReferencePipeline {
 public:
  // Starts the background thread on the first term. |module| and |terms| must outlive the pipeline.
  ReferencePipeline(const ir::Module& module, std::vector<PipelineTerm> terms);
  // Stops the background thread at its next chunk (a run that threw part way) and joins it.
  ~ReferencePipeline();
  ReferencePipeline(const ReferencePipeline&) = delete;
  ReferencePipeline& operator=(const ReferencePipeline&) = delete;

  // Term k's inputs, once they exist (waits); valid until release(k). Call with k = 0, 1, 2, ... in order.
  // inputs() and values() rethrow what stopped the background thread before it got there (std::bad_alloc).
  const InputSet& inputs(size_t k);
  // Term k's exact values and the IEEE float evaluation of its operations (which the C++ is held to),
  // one stream per result component each.
  struct Values {
    std::vector<std::vector<float>> exact, ieee;
  };
  // Works on term k's remaining chunks, waits for the background thread's, and hands them over.
  Values values(size_t k);
  // Term k's shader programs: compiled here unless the background thread already began them (then it
  // waits); rethrows their CompileError.
  GpuPrograms programs(size_t k);
  // Whether inputs(k) would return without waiting; whether programs(k) would also neither compile nor wait.
  bool inputs_ready(size_t k);
  bool programs_ready(size_t k);
  // Frees term k's inputs and lets the background thread start term k + 1 + kAhead.
  void release(size_t k);

  // Thread-seconds spent on exact values, and on inputs, so far.
  double exact_seconds() const { return exact_seconds_.load(); }
  double inputs_seconds() const { return inputs_seconds_.load(); }
  // Thread-seconds the background thread spent compiling shader programs.
  double programs_seconds() const { return programs_seconds_.load(); }

 private:
  static constexpr size_t kChunk = 4096;
  // Terms prepared beyond the one the caller works on: cheap terms finish fast, so one is too few to keep
  // the background thread busy; each costs its inputs and exact values (about 45 MB at 2^20 samples), and
  // memory first touched costs a page fault of about 10 us a page on a VM. Three alternating pairs of full
  // runs, 3 -> 2 (2026-12-16): wall 17.09/16.91/17.41 -> 16.68/16.73/15.78 s, peak RSS 680-807 -> 632-644
  // MiB. Once the caller's own phases had become faster, the background thread was more often the one
  // waited for, and 2 -> 3 paid again (2026-12-18, five pairs): 17.04/15.64/16.07/13.88/13.94 ->
  // 16.34/15.54/14.46/14.16/13.93 s, peak RSS 488-557 -> 518-584 MiB.
  static constexpr size_t kAhead = 3;
  struct Slot {
    std::shared_ptr<const InputSet> inputs;  // shared by the terms of one input key (see shared_inputs_)
    Values values;
    GpuPrograms programs;
    std::exception_ptr programs_error;
    bool programs_claimed = false, programs_done = false;  // (under mutex_)
    std::atomic<size_t> next{0};                           // the next unclaimed chunk's first sample
    size_t done = 0;                                       // samples finished (under mutex_)
    int workers = 0;                                       // threads inside work_on for this slot (under mutex_)
  };
  // The background thread: prepare_all(), its exception kept in |error_| for the caller's next wait.
  void background();
  void prepare_all();
  // Claims and evaluates chunks of |k| until none is left.
  void work_on(size_t k);
  // The fp16 evaluation of |fn| for elements [b, e) of |in| into |out| (PipelineTerm::half_ieee).
  void half_range(uint32_t fn, const std::vector<std::vector<float>>& in, size_t b, size_t e,
                  std::vector<std::vector<float>>& out) const;
  // Compiles term k's programs unless another thread has claimed them; true when this call did.
  bool compile_programs(size_t k);
  void add_seconds(std::atomic<double>& total, double s);

  const ir::Module& module_;
  std::vector<PipelineTerm> terms_;
  // Terms with the same input key (input_key and the options) have the same inputs, generated once: the
  // background thread keeps them here from the first such term to the last.
  std::vector<std::string> input_keys_;
  std::vector<size_t> last_with_key_;                                     // per term: the last term of its input key
  std::map<std::string, std::shared_ptr<const InputSet>> shared_inputs_;  // (background thread only)
  std::vector<std::unique_ptr<Slot>> slots_;
  std::mutex mutex_;
  std::condition_variable changed_;
  size_t released_ = 0;       // terms released so far (under mutex_)
  bool stop_ = false;         // (under mutex_)
  std::exception_ptr error_;  // what ended the background thread early, rethrown by inputs() and values()
  std::atomic<double> exact_seconds_{0}, inputs_seconds_{0}, programs_seconds_{0};
  std::thread thread_;  // last: starts once everything above is constructed
};

}  // namespace brdf::verify
