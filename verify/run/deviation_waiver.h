// verify/run/deviation_waiver.h — known device deviations (verify/device/device_deviation.h) applied to failing
// samples. A sample that fails its check is waived when it passes the same check against its Vulkan
// interval re-evaluated with each entry's op bound raised by the entry's excess, for the part of that op's
// operand interval that lies inside the entry's range (the rest of the operand keeps the plain bound); a
// result beyond the raised bound, or at an operand outside the range, still fails. Only failing samples
// are re-evaluated (one scalar interval evaluation each, once per sample for all the backends of a term),
// so a run without failures pays nothing. The C++ (check ieee) is never waived: it is not the device.
//
// Which ops an entry widens: the term's own exp and exp2 nodes (and those of the helpers it calls). pow's
// bound is inherited from the spec's formula exp2(y * log2(x)), which an entry for the driver's exp2 does
// not change: a deviation of the driver's pow would be an entry of its own.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "gen/ir/module.h"
#include "verify/device/device_deviation.h"
#include "verify/numbers/vulkan_interval.h"
#include "verify/run/backend_scan.h"

namespace brdf::verify {

// One failing sample that known deviations cover.
struct Waiver {
  size_t sample = 0;                     // index into the term's inputs
  std::vector<DeviceDeviation> entries;  // the entries whose op met its range at this sample
  std::vector<FloatInterval> allowed;    // per result component: the interval with those bounds raised
  std::string reproducer;                // the sample's one-line reproducer (filled by the run)
  // Filled by the run with the reproducer: the sample's flattened inputs, and per result component the
  // device's value and the exact value (the report's `device` findings).
  std::vector<float> inputs, value, exact;
};

// The entries that apply to one device.
class DeviationWaivers {
 public:
  DeviationWaivers() = default;  // none
  DeviationWaivers(const std::vector<DeviceDeviation>& entries, const DeviceInfo& device);
  // Exactly |entries|, whatever the device (tests).
  static DeviationWaivers of(std::vector<DeviceDeviation> entries);

  const std::vector<DeviceDeviation>& entries() const { return entries_; }
  // Whether function |fn| or a helper it calls evaluates an op some entry names (else nothing is waived).
  bool reaches(const ir::Module& m, uint32_t fn) const;
  // The Vulkan interval of one sample (|inputs|: one float per parameter component) with the entries'
  // bounds raised; |engaged| (one per entry) gets 1 for each entry whose op met its range.
  std::vector<FloatInterval> widened_interval(const ir::Module& m, uint32_t fn, std::span<const float> inputs,
                                              std::vector<char>& engaged) const;

 private:
  std::vector<DeviceDeviation> entries_;
};

// The plain Vulkan interval of one sample (the scalar evaluation; the run's batch evaluation gives the same).
std::vector<FloatInterval> sample_interval(const ir::Module& m, uint32_t fn, std::span<const float> inputs);

enum class Verdict { Pass, Waived, Fail };
struct SampleVerdict {
  Verdict verdict = Verdict::Pass;
  Waiver waiver;  // Waived: the entries and the raised interval (sample 0, no reproducer)
};

// The acceptance of one sample of |fn| under |check| (budget: the term's, for check budget): its inputs,
// a device's result and the C++'s (one float per result component).
SampleVerdict judge_sample(const DeviationWaivers& waivers, const ir::Module& m, uint32_t fn, Check check,
                           uint32_t budget, std::span<const float> inputs, std::span<const float> got,
                           std::span<const float> cpp);

// The waivers of one term's backends: its inputs (structure of arrays, one stream per parameter
// component); remembers each sample's raised interval across backends.
class TermWaivers {
 public:
  TermWaivers(const DeviationWaivers& waivers, const ir::Module& m, uint32_t fn,
              const std::vector<std::vector<float>>& inputs);

  struct Outcome {
    size_t waived = 0;         // failing samples covered
    std::vector<Waiver> kept;  // the first max_kept of them
  };
  // Takes the covered samples out of |scan| (a scan_checks result of |got| under |check| against |ref|):
  // its failures and failing list then count and list the others only (failing: the first max_failures).
  Outcome apply(Check check, uint32_t budget, const std::vector<std::vector<float>>& got, const ScanReference& ref,
                size_t max_failures, ScanResult& scan);
  // Whether a failing result at |inputs| (not a sample of the batch: the shrinker's candidates) is covered.
  bool covers(Check check, uint32_t budget, std::span<const float> inputs, std::span<const float> got,
              std::span<const float> cpp) const;

 private:
  struct Raised {
    std::vector<FloatInterval> allowed;
    std::vector<char> engaged;
  };
  const Raised& raised(size_t sample);

  const DeviationWaivers& waivers_;
  const ir::Module& module_;
  uint32_t fn_;
  const std::vector<std::vector<float>>& inputs_;
  bool reaches_ = false;
  std::unordered_map<size_t, Raised> memo_;
};

}  // namespace brdf::verify
