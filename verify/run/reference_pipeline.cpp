// verify/run/reference_pipeline.cpp — the background thread a few terms ahead, and the chunks it shares with the
// caller.
#include "verify/run/reference_pipeline.h"

#include <fmt/format.h>
#include <mpfr.h>

#include <algorithm>
#include <stdexcept>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/half_evaluator.h"
#include "verify/numbers/exact_reference.h"
#include "verify/run/phase_timer.h"

namespace brdf::verify {
namespace {

std::string input_key_of(const PipelineTerm& t) {
  return fmt::format("{}|{} {} {} {} {}", input_key(*t.info), t.inputs.seed, t.inputs.random, t.inputs.max_extremes,
                     t.inputs.first, t.inputs.extremes);
}
std::vector<std::string> input_keys(const std::vector<PipelineTerm>& terms) {
  std::vector<std::string> keys;
  for (const PipelineTerm& t : terms) keys.push_back(input_key_of(t));
  return keys;
}
std::vector<size_t> last_with_key(const std::vector<std::string>& keys) {
  std::vector<size_t> last(keys.size());
  std::map<std::string, size_t> at;
  for (size_t k = keys.size(); k-- > 0;) last[k] = at.try_emplace(keys[k], k).first->second;
  return last;
}
}  // namespace

ReferencePipeline::ReferencePipeline(const ir::Module& module, std::vector<PipelineTerm> terms)
    : module_(module),
      terms_(std::move(terms)),
      input_keys_(input_keys(terms_)),
      last_with_key_(last_with_key(input_keys_)),
      thread_([this] { background(); }) {}

ReferencePipeline::~ReferencePipeline() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    for (auto& s : slots_)
      if (s) s->next = SIZE_MAX / 2;  // no further chunk is claimed
  }
  changed_.notify_all();
  thread_.join();
}

void ReferencePipeline::add_seconds(std::atomic<double>& total, double s) {
  double t = total.load();
  while (!total.compare_exchange_weak(t, t + s)) {
  }
}

void ReferencePipeline::background() {
  try {
    prepare_all();
  } catch (...) {  // (std::bad_alloc for a sample count too large for this machine's memory, say)
    {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
    changed_.notify_all();
  }
  mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);  // this thread's MPFR caches (constants), freed as it ends
}

void ReferencePipeline::prepare_all() {
  for (size_t k = 0; k < terms_.size(); ++k) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || k < released_ + 1 + kAhead; });
      if (stop_) break;
    }
    PhaseTimer timer;
    auto slot = std::make_unique<Slot>();
    const std::string& key = input_keys_[k];
    if (auto shared = shared_inputs_.find(key); shared != shared_inputs_.end()) {
      slot->inputs = shared->second;
    } else {
      slot->inputs = std::make_shared<const InputSet>(generate_inputs(*terms_[k].info, terms_[k].inputs));
      if (last_with_key_[k] != k) shared_inputs_.emplace(key, slot->inputs);
    }
    if (last_with_key_[k] == k) shared_inputs_.erase(key);
    const size_t n = slot->inputs->n, width = module_.at(terms_[k].fn).result_type.width;
    slot->values.exact.resize(width), slot->values.ieee.resize(width);  // (zeroed in place, not copied)
    for (size_t c = 0; c < width; ++c) slot->values.exact[c].resize(n), slot->values.ieee[c].resize(n);
    add_seconds(inputs_seconds_, timer.stop());
    {
      std::lock_guard lock(mutex_);
      if (stop_) break;
      slots_.push_back(std::move(slot));
    }
    changed_.notify_all();
    PhaseTimer programs_timer;
    if (compile_programs(k)) add_seconds(programs_seconds_, programs_timer.stop());
    work_on(k);
  }
}

void ReferencePipeline::half_range(uint32_t fn, const std::vector<std::vector<float>>& in, size_t b, size_t e,
                                   std::vector<std::vector<float>>& out) const {
  std::vector<std::vector<float>> part(in.size());
  for (size_t s = 0; s < in.size(); ++s) part[s].assign(in[s].begin() + b, in[s].begin() + e);
  const auto r = ir::evaluate_half_streams(module_, fn, part, e - b);
  for (size_t c = 0; c < r.size(); ++c) std::copy(r[c].begin(), r[c].end(), out[c].begin() + b);
}

void ReferencePipeline::work_on(size_t k) {
  Slot* slot;
  {
    std::lock_guard lock(mutex_);
    slot = slots_[k].get();
    if (!slot) return;  // released already: the caller took every chunk while this thread was away
    ++slot->workers;    // release() frees the slot only once no thread is left in here
  }
  PhaseTimer timer;
  const InputSet& inputs = *slot->inputs;
  const size_t n = inputs.n;
  ExactReference ref(module_);
  for (size_t b; (b = slot->next.fetch_add(kChunk)) < n;) {
    const size_t e = std::min(n, b + kChunk);
    ref.evaluate_range(terms_[k].fn, inputs.streams, b, e, slot->values.exact, nullptr);
    if (terms_[k].half_ieee)
      half_range(terms_[k].fn, inputs.streams, b, e, slot->values.ieee);
    else
      ir::evaluate_float_range(module_, terms_[k].fn, inputs.streams, b, e, slot->values.ieee);
    {
      std::lock_guard lock(mutex_);
      slot->done += e - b;
    }
    changed_.notify_all();
  }
  add_seconds(exact_seconds_, timer.stop());
  {
    std::lock_guard lock(mutex_);
    --slot->workers;
  }
  changed_.notify_all();
}

bool ReferencePipeline::compile_programs(size_t k) {
  Slot* slot;
  {
    std::lock_guard lock(mutex_);
    slot = slots_[k].get();
    if (!slot || slot->programs_claimed || !terms_[k].programs) return false;  // (!slot: released already)
    slot->programs_claimed = true;
  }
  GpuPrograms p;
  std::exception_ptr error;
  try {
    p = terms_[k].programs();
  } catch (...) {
    error = std::current_exception();
  }
  {
    std::lock_guard lock(mutex_);
    slot->programs = std::move(p);
    slot->programs_error = error;
    slot->programs_done = true;
  }
  changed_.notify_all();
  return true;
}

GpuPrograms ReferencePipeline::programs(size_t k) {
  inputs(k);
  if (!terms_[k].programs) throw std::logic_error("reference pipeline: term without programs");
  compile_programs(k);
  std::unique_lock lock(mutex_);
  Slot& slot = *slots_[k];
  changed_.wait(lock, [&] { return slot.programs_done; });
  if (slot.programs_error) std::rethrow_exception(slot.programs_error);
  return std::move(slot.programs);
}

bool ReferencePipeline::inputs_ready(size_t k) {
  std::lock_guard lock(mutex_);
  return k < slots_.size();
}

bool ReferencePipeline::programs_ready(size_t k) {
  std::lock_guard lock(mutex_);
  return k < slots_.size() && slots_[k]->programs_done;
}

const InputSet& ReferencePipeline::inputs(size_t k) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return k < slots_.size() || error_; });
  if (k >= slots_.size()) std::rethrow_exception(error_);
  return *slots_[k]->inputs;
}

ReferencePipeline::Values ReferencePipeline::values(size_t k) {
  inputs(k);
  work_on(k);
  std::unique_lock lock(mutex_);
  Slot& slot = *slots_[k];
  changed_.wait(lock, [&] { return slot.done == slot.inputs->n || error_; });
  if (slot.done != slot.inputs->n) std::rethrow_exception(error_);
  return std::move(slot.values);
}

void ReferencePipeline::release(size_t k) {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return slots_[k]->workers == 0; });  // a worker past its last chunk
    slots_[k].reset();
    released_ = k + 1;
  }
  changed_.notify_all();
}

}  // namespace brdf::verify
