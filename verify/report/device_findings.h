// verify/report/device_findings.h — the report's `device` findings (issue 13 item 4): a known deviation of
// the device (verify/device/device_deviation.h) that a conformance run met, one finding per term and backend
// whose failing samples the deviation table waived: its worst waived sample, how many were waived, and which
// entry covered them. Classified "device": neither the formula's fault nor the mathematics'.
#pragma once
#include <vector>

#include "spec/term.h"
#include "verify/run/conformance_run.h"
#include "verify/stability/sweep.h"

namespace brdf::verify {

// |run|'s waived samples of |term| (its TermResult) as findings, one per backend that has any, most waived first.
// Half ULPs when |half| (no deviation applies outside fp32 today: the table is measured in fp32).
std::vector<Finding> device_findings(const spec::TermInfo& term, const TermResult& run, bool half = false);

}  // namespace brdf::verify
