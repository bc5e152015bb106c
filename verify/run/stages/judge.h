// verify/run/stages/judge.h — the judge stage: each backend's verdict from its scan, with the failing
// samples that known device deviations cover waived, a reproducer line per failing sample (shrunk to the
// simplest input that still fails), and the line of the sample farthest from the exact value.
#pragma once
#include "verify/run/deviation_waiver.h"
#include "verify/run/stages/cpp_run.h"
#include "verify/run/stages/scan.h"

namespace brdf::verify {

// A backend's counts and statistics from its scan, and |pass| from its failures.
void take_scan(BackendResult& b, const ScanResult& scan, size_t n, bool keep_statistics);

// The checked GPU variants (interval, budget), then the C++ (ieee), appended to |tr|.
void judge_checked(TermState& state, const TermScans& scans, CompiledCpp& cpp, TermWaivers& waivers, TermResult& tr);

// Exact-op mode: each exact-op GPU result bit for bit the exact-op C++, and that C++ the IR's float
// evaluation of the rewritten term; or, where the mode is skipped, those backends as skipped.
void judge_exact_ops(TermState& state, const TermScans& scans, CompiledCpp& cpp, TermResult& tr);

}  // namespace brdf::verify
