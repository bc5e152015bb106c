// verify/run/reproducer.h — failing inputs as one-line reproducers (hex and decimal), and shrinking a failing
// input to the simplest one that still fails.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace brdf::verify {

// "0x3f000000 (0.5)"
std::string hex_and_decimal(float x);

// How simple an input is: the significant bits of its components (0, ±1, ±0.5 count as 0 or 1 bit;
// NaN and infinities as 1). Shrinking lowers this.
int complexity(const std::vector<float>& sample);

// Returns the index of the first candidate that still fails, or -1. Candidates are whole samples.
using BatchPredicate = std::function<int(const std::vector<std::vector<float>>& candidates)>;

// Shrinks |failing| (one sample, one float per stream): repeatedly tries, for each component, simpler
// values (0, 1, 0.5, |domain_lo|, |domain_hi|, the value rounded to fewer mantissa bits) and keeps the
// first simpler candidate that still fails, until none does or |max_rounds| pass.
std::vector<float> shrink(std::vector<float> failing, const std::vector<float>& domain_lo,
                          const std::vector<float>& domain_hi, const BatchPredicate& still_fails, int max_rounds = 12);

}  // namespace brdf::verify
