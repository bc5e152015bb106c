// verify/run/stages/intervals.h — the intervals stage: which samples of a term need their Vulkan acceptance
// interval (interval_selection.h: where a backend is not already shown to pass without it), those
// intervals, and from them each sample's derived bound and definedness.
#pragma once
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

// Reads state's GPU results (not the exact-op ones: those are held to the exact-op C++), C++, own and
// exact values.
TermIntervals select_intervals(const TermState& state);

}  // namespace brdf::verify
