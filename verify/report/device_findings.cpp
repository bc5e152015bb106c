// verify/report/device_findings.cpp — waived samples as findings (see device_findings.h).
#include "verify/report/device_findings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gen/ir/op.h"
#include "verify/numbers/ulp.h"
#include "verify/run/input_generator.h"

namespace brdf::verify {

std::vector<Finding> device_findings(const spec::TermInfo& term, const TermResult& run, bool half) {
  std::vector<Finding> out;
  for (const BackendResult& b : run.backends) {
    if (b.waived == 0 || b.waivers.empty()) continue;
    Finding f{term.key(), FindingKind::Device, Classification::Device, stream_names(term), {}, {}, {}, {}, {}};
    f.samples = b.waived;
    f.backend = b.backend;
    f.condition = std::nan("");
    bool first = true;
    for (const Waiver& w : b.waivers) {
      if (w.inputs.empty()) continue;
      if (first) f.lo = w.inputs, f.hi = w.inputs;
      for (size_t i = 0; i < w.inputs.size(); ++i)
        f.lo[i] = std::min(f.lo[i], w.inputs[i]), f.hi[i] = std::max(f.hi[i], w.inputs[i]);
      for (size_t c = 0; c < w.value.size() && c < w.exact.size(); ++c) {
        const uint64_t ulp = ulp_distance(w.value[c], w.exact[c], half);
        if (!first && ulp <= f.ulp) continue;
        f.inputs = w.inputs, f.component = static_cast<int>(c), f.value = w.value[c], f.exact = w.exact[c];
        f.ulp = ulp;
        std::vector<std::string> entries;
        for (const DeviceDeviation& d : w.entries)
          entries.push_back(fmt::format("{} on [{}, {}] (up to {} ULP past its Vulkan bound; {})",
                                        ir::op_info(d.op).token, d.lo, d.hi, d.excess_ulp, d.source));
        f.note = fmt::format("{}", fmt::join(entries, " and "));
        first = false;
      }
    }
    if (!first) out.push_back(std::move(f));
  }
  std::stable_sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) { return a.samples > b.samples; });
  return out;
}

}  // namespace brdf::verify
