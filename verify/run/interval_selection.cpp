// verify/run/interval_selection.cpp — the samples that need an interval, and their intervals on every core.
#include "verify/run/interval_selection.h"

#include <bit>

#include "verify/numbers/interval_lanes.h"
#include "verify/numbers/ulp.h"
#include "verify/run/parallel.h"

namespace brdf::verify {
namespace {
using Streams = std::vector<std::vector<float>>;
}  // namespace

std::vector<std::vector<FloatInterval>> intervals(const ir::Module& m, uint32_t fn, const Streams& in, size_t n,
                                                  const VulkanIntervalOps& ops) {
  std::vector<std::vector<FloatInterval>> out(m.at(fn).result_type.width, std::vector<FloatInterval>(n));
  parallel_ranges(n, [&](size_t b, size_t e) { evaluate_intervals(m, fn, ops, in, b, e, out); });
  return out;
}

std::vector<char> samples_needing_intervals(const std::vector<const Streams*>& gpu, const std::vector<uint32_t>& slack,
                                            const Streams& cpp, const Streams& own, const Streams& exact, size_t n) {
  std::vector<char> need(n, 0);
  for (size_t i = 0; i < n; i += kIntervalStride) need[i] = 1;
  for (size_t c = 0; c < cpp.size(); ++c)
    for (size_t i = 0; i < n; ++i) need[i] |= std::bit_cast<uint32_t>(cpp[c][i]) != std::bit_cast<uint32_t>(own[c][i]);
  // Branch-free loops over raw pointers (they vectorize): this runs for every result of every variant.
  char* out = need.data();
  for (size_t v = 0; v < gpu.size(); ++v) {
    bool seen = false;
    for (size_t u = 0; u < v; ++u) seen = seen || (gpu[u] == gpu[v] && slack[u] == slack[v]);
    if (seen) continue;
    for (size_t c = 0; c < cpp.size(); ++c) {
      const float *g = (*gpu[v])[c].data(), *y = cpp[c].data(), *e = exact[c].data();
      if (slack[v] != 0) {
        const int64_t allowed = slack[v];
        for (size_t i = 0; i < n; ++i) {
          // ulp_distance > allowed: two NaNs are 0 apart, a NaN and a number the farthest.
          const int64_t d = ordered_float(g[i]) - ordered_float(y[i]);
          const bool nan_g = g[i] != g[i], nan_y = y[i] != y[i];
          out[i] |= (nan_g != nan_y) | (!nan_g & !nan_y & ((d > allowed) | (d < -allowed)));
        }
      } else {  // pinned: the C++ value itself, or between it and the exact value (a NaN fails both)
        for (size_t i = 0; i < n; ++i) {
          const float x = g[i];
          const bool same = std::bit_cast<uint32_t>(x) == std::bit_cast<uint32_t>(y[i]);
          const bool between = ((y[i] <= x) & (x <= e[i])) | ((e[i] <= x) & (x <= y[i]));
          out[i] |= !same & !between;
        }
      }
    }
  }
  return need;
}

std::vector<std::vector<FloatInterval>> intervals_where(const ir::Module& m, uint32_t fn, const Streams& in,
                                                        const std::vector<char>& need, const VulkanIntervalOps& ops) {
  const size_t n = need.size();
  std::vector<size_t> index;
  for (size_t i = 0; i < n; ++i)
    if (need[i]) index.push_back(i);
  Streams packed(in.size(), std::vector<float>(index.size()));
  for (size_t s = 0; s < in.size(); ++s)
    for (size_t j = 0; j < index.size(); ++j) packed[s][j] = in[s][index[j]];
  const auto packed_out = intervals(m, fn, packed, index.size(), ops);
  std::vector<std::vector<FloatInterval>> out(packed_out.size(), std::vector<FloatInterval>(n));
  for (size_t c = 0; c < out.size(); ++c)
    for (size_t j = 0; j < index.size(); ++j) out[c][index[j]] = packed_out[c][j];
  return out;
}

}  // namespace brdf::verify
