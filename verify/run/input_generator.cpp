// verify/run/input_generator.cpp — seeded inputs for a term from its parameter metadata: uniform, log-uniform,
// bit-pattern and geometrically consistent samples, then an extreme set combined one-at-a-time and in pairs.
#include "verify/run/input_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_set>

#include "gen/ir/half.h"
#include "verify/run/parallel.h"

namespace brdf::verify {
namespace {
using spec::Domain;
using spec::ParamInfo;
using spec::Semantic;

constexpr double kLogSpan = 24;                    // log-uniform: x = a + (b - a) * 2^(-u * 24)
constexpr uint64_t kExtremeStream = ~uint64_t{0};  // the Rng stream that picks extreme-set subsets

uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// xoshiro256**, one independent stream per (seed, index).
class Rng {
 public:
  Rng(uint64_t seed, uint64_t index) {
    uint64_t x = splitmix(seed) ^ (index + 0x632BE59BD9B4E019ull);
    for (uint64_t& w : s_) w = splitmix(x);
  }
  uint64_t next() {
    uint64_t r = std::rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0], s_[3] ^= s_[1], s_[1] ^= s_[2], s_[0] ^= s_[3], s_[2] ^= t, s_[3] = std::rotl(s_[3], 45);
    return r;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  uint64_t below(uint64_t n) { return next() % n; }
  bool chance(double p) { return uniform() < p; }

 private:
  uint64_t s_[4];
};

// 2^-t for 0 <= t < 1024 with IEEE operations only (no libm, so the same inputs on every platform):
// 2^-t = 2^-e · 2^(-k/16) · 2^-g with e = floor(t), k/16 <= t - e < (k+1)/16 (every step exact), the 16
// values 2^(-k/16) tabulated at compile time and 2^-g = e^y, y = -g ln 2 in (-0.0434, 0], by its Taylor
// series to y^7 (truncation < 4e-16; the result is rounded to float).
constexpr double kLn2 = 0.6931471805599453;
constexpr double taylor_exp(double y, int terms) {  // Horner, coefficients 1/n!
  double r = 1;
  for (int n = terms; n >= 1; --n) r = 1 + y * r / n;
  return r;
}
constexpr auto kExp2Sixteenths = [] {  // 2^(-k/16): 24 series terms at |y| <= 0.65, far below double's ulp
  std::array<double, 16> v{};
  for (int k = 0; k < 16; ++k) v[k] = taylor_exp(-k / 16.0 * kLn2, 24);
  return v;
}();
constexpr auto kInverseFactorial = [] {
  std::array<double, 8> c{};
  double f = 1;
  for (int n = 0; n < 8; ++n) c[n] = 1 / f, f *= n + 1;
  return c;
}();
double exp2_neg(double t) {
  const double e = std::floor(t), f = t - e, k = std::floor(f * 16), y = -(f - k / 16) * kLn2;
  double r = kInverseFactorial[7];
  for (int n = 6; n >= 0; --n) r = r * y + kInverseFactorial[n];
  const double scale = std::bit_cast<double>(static_cast<uint64_t>(1023 - static_cast<int>(e)) << 52);  // 2^-e
  return kExp2Sixteenths[static_cast<size_t>(k)] * r * scale;
}

float sample_scalar(SampleKind kind, float lo, float hi, Rng& g) {
  const double L = lo, H = hi;
  if (kind == SampleKind::Uniform) return static_cast<float>(L + (H - L) * g.uniform());
  if (!(L < H)) return lo;
  if (kind == SampleKind::LogUniform) {
    // 3/4 toward the domain point nearest 0, 1/4 toward the far end (cosines near 1, projections near ±1).
    double a = std::clamp(0.0, L, H);
    double b = a == L ? H : a == H ? L : (g.chance(0.5) ? L : H);
    double t = exp2_neg(g.uniform() * kLogSpan);
    if (g.chance(0.25)) std::swap(a, b);
    return static_cast<float>(a + (b - a) * t);
  }
  // Bit patterns: magnitudes of the negative part, then of the positive part, each a range of uint32.
  auto bits = [](float f) { return std::bit_cast<uint32_t>(f); };
  uint64_t n_lo = lo < 0 ? bits(hi < 0 ? -hi : 0.0f) : 0, n_count = lo < 0 ? bits(-lo) - n_lo + 1 : 0;
  uint64_t p_lo = hi >= 0 ? bits(lo > 0 ? lo : 0.0f) : 0, p_count = hi >= 0 ? bits(hi) - p_lo + 1 : 0;
  uint64_t r = g.below(n_count + p_count);
  if (r < n_count) return -std::bit_cast<float>(static_cast<uint32_t>(n_lo + r));
  return std::bit_cast<float>(static_cast<uint32_t>(p_lo + r - n_count));
}

struct Vec {
  double x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(Vec a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec normalize(Vec a) { return a * (1 / std::sqrt(dot(a, a))); }
void put(Vec v, float* out) {
  out[0] = static_cast<float>(v.x), out[1] = static_cast<float>(v.y), out[2] = static_cast<float>(v.z);
}

// A point of the open unit disk (x, y) with s = x² + y² in (min_s, 1).
Vec disk(Rng& g, double min_s = 0) {
  for (;;) {
    double x = 2 * g.uniform() - 1, y = 2 * g.uniform() - 1, s = x * x + y * y;
    if (s < 1 && s > min_s) return {x, y, s};
  }
}
Vec sphere(Rng& g) {  // uniform on the unit sphere (Marsaglia 1972)
  Vec d = disk(g);
  double k = 2 * std::sqrt(1 - d.z);
  return {d.x * k, d.y * k, 1 - 2 * d.z};
}
Vec circle(Rng& g) {  // uniform on the unit circle (z = 0)
  Vec d = disk(g, 1e-6);
  double k = 1 / std::sqrt(d.z);
  return {d.x * k, d.y * k, 0};
}
// A direction of the upper hemisphere (local frame, z up): 40% cosine-weighted, 40% uniform, 20% grazing
// (cos θ log-uniform in [2^-24, 1]).
Vec hemisphere(Rng& g) {
  double pick = g.uniform();
  if (pick < 0.4) {
    Vec d = disk(g);
    return {d.x, d.y, std::sqrt(1 - d.z)};
  }
  if (pick < 0.8) {
    Vec s = sphere(g);
    return {s.x, s.y, std::fabs(s.z)};
  }
  double c = exp2_neg(g.uniform() * kLogSpan), s = std::sqrt(1 - c * c);
  Vec e = circle(g);
  return {e.x * s, e.y * s, c};
}

struct Frame {
  Vec t, b, n;
  Vec to_world(Vec v) const { return t * v.x + b * v.y + n * v.z; }
};
Frame basis(Vec n) {  // [Duff et al. 2017, "Building an Orthonormal Basis, Revisited"]
  double sign = std::copysign(1.0, n.z), a = -1 / (sign + n.z), b = n.x * n.y * a;
  return {{1 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
}

struct Geometry {
  Vec n, v, l, h, x, y;
};
Geometry complete(Vec n, Vec v, Vec l, Vec x) { return {n, v, l, normalize(v + l), x, cross(n, x)}; }

// One configuration: N = +z or uniform (50/50); V in N's hemisphere; L likewise (85%) or near the
// mirror direction of V (15%: NoH near 1, the peak of every NDF); X, Y a randomly rotated tangent frame.
Geometry random_geometry(Rng& g) {
  for (;;) {
    Vec n = g.chance(0.5) ? Vec{0, 0, 1} : sphere(g);
    Frame f = basis(n);
    Vec v = f.to_world(hemisphere(g)), l = f.to_world(hemisphere(g));
    if (g.chance(0.15)) {  // a perturbation that falls below the horizon keeps the mirror direction itself
      Vec r = n * (2 * dot(n, v)) - v, c = normalize(r + sphere(g) * (0.5 * exp2_neg(g.uniform() * kLogSpan)));
      l = dot(n, c) > 0 ? c : r;
    }
    Vec s = v + l, e = circle(g);
    if (dot(s, s) == 0) continue;
    return complete(n, v, l, f.t * e.x + f.b * e.y);
  }
}

// The in-domain configuration the extreme set holds fixed while it varies other parameters.
const Geometry& nominal_geometry() {
  static const Geometry q = complete({0, 0, 1}, {0.36, 0.48, 0.8}, {-0.6, 0, 0.8}, {0.8, 0.6, 0});
  return q;
}

// Each geometric semantic as the dot product of two vectors of the configuration, or as a vector of it.
struct DotOf {
  Semantic semantic;
  Vec Geometry::*a;
  Vec Geometry::*b;
};
using G = Geometry;
constexpr DotOf kDots[] = {{Semantic::NoV, &G::n, &G::v}, {Semantic::NoL, &G::n, &G::l}, {Semantic::NoH, &G::n, &G::h},
                           {Semantic::VoH, &G::v, &G::h}, {Semantic::LoH, &G::l, &G::h}, {Semantic::XoH, &G::x, &G::h},
                           {Semantic::YoH, &G::y, &G::h}, {Semantic::XoV, &G::x, &G::v}, {Semantic::XoL, &G::x, &G::l},
                           {Semantic::YoV, &G::y, &G::v}, {Semantic::YoL, &G::y, &G::l}};
constexpr std::pair<Semantic, Vec Geometry::*> kVectors[] = {
    {Semantic::HalfVector, &G::h}, {Semantic::TangentX, &G::x}, {Semantic::TangentY, &G::y}};

// Writes the parameter's components; |q| is the sample's configuration (geometric samples only).
bool from_geometry(const ParamInfo& p, const Geometry& q, float* out) {
  for (const DotOf& d : kDots)
    if (p.type.width == 1 && p.semantic == d.semantic) return out[0] = static_cast<float>(dot(q.*d.a, q.*d.b)), true;
  for (const auto& [semantic, member] : kVectors)
    if (p.type.width == 3 && p.semantic == semantic) {
      return put(q.*member, out), true;
    }
  return false;
}

void fill_param(const ParamInfo& p, SampleKind kind, const Geometry* q, Rng& g, float* out) {
  if (q) {
    if (from_geometry(p, *q, out)) return;
    kind = g.chance(0.5) ? SampleKind::Uniform : SampleKind::LogUniform;
  }
  const int w = p.type.width;
  if (p.domain.kind != Domain::UnitVector || w != 3) {
    for (int c = 0; c < w; ++c) out[c] = sample_scalar(kind, p.domain.lo, p.domain.hi, g);
    return;
  }
  for (int tries = 0;; ++tries) {  // unit vectors: uniform on the sphere, or components drawn by |kind|, normalized
    Vec v = kind == SampleKind::Uniform || tries > 16 ? sphere(g)
                                                      : Vec{sample_scalar(kind, p.domain.lo, p.domain.hi, g),
                                                            sample_scalar(kind, p.domain.lo, p.domain.hi, g),
                                                            sample_scalar(kind, p.domain.lo, p.domain.hi, g)};
    if (dot(v, v) == 0) continue;
    return put(normalize(v), out);
  }
}

bool is_geometric(const ParamInfo& p) {
  return p.domain.kind == Domain::Geometric || p.domain.kind == Domain::UnitVector;
}

// The slot patterns of the random part (see SampleKind).
constexpr SampleKind U = SampleKind::Uniform, B = SampleKind::LogUniform, C = SampleKind::BitPattern,
                     D = SampleKind::Geometric;
constexpr SampleKind kWithGeometry[20] = {D, U, B, D, C, U, D, B, U, D, C, B, D, U, D, B, C, U, D, D};
constexpr SampleKind kWithoutGeometry[20] = {U, B, C, U, B, U, C, B, U, B, U, C, B, U, B, U, C, B, U, C};

// Distinct bit patterns, in the order given.
std::vector<float> distinct(const std::vector<float>& v) {
  std::vector<float> out;
  for (float f : v)
    if (std::none_of(out.begin(), out.end(),
                     [&](float o) { return std::bit_cast<uint32_t>(o) == std::bit_cast<uint32_t>(f); }))
      out.push_back(f);
  return out;
}

// Domain ends, one ULP inside and outside them, subnormals, fp16 limits, signed zero, NaN, ±inf, ±1, 0.5;
// negative subnormals and fp16 limits where the domain has negatives. Distinct bit patterns, fixed order.
std::vector<float> scalar_extremes(float lo, float hi) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const float sub_min = std::numeric_limits<float>::denorm_min(), sub_max = std::bit_cast<float>(0x007fffffu);
  std::vector<float> v = {lo, hi, std::nextafter(lo, hi), std::nextafter(hi, lo)};
  v.insert(v.end(), {std::nextafter(lo, -inf), std::nextafter(hi, inf), sub_min, sub_max});
  if (lo < 0) v.insert(v.end(), {-sub_min, -sub_max});
  v.insert(v.end(), {65504.0f, 0x1p-14f, 0x1p-24f});
  if (lo < 0) v.insert(v.end(), {-65504.0f, -0x1p-14f, -0x1p-24f});
  v.insert(v.end(), {0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN(), inf, -inf, 1.0f, -1.0f, 0.5f});
  return distinct(v);
}

// The next half after the half value |x| toward |to| (ties: none; x == to gives x).
float next_half(float x, float to) {
  if (x == to || x != x) return x;
  const uint16_t h = half_from_float(x);
  if ((h & 0x7fffu) == 0) return half_to_float(to > 0 ? 0x0001 : 0x8001);  // from either zero
  const bool away = (to > x) == ((h & 0x8000u) == 0);                      // away from zero
  return half_to_float(static_cast<uint16_t>(away ? h + 1 : h - 1));
}

// The same set on the half grid (fp16 and relaxed runs): the domain's ends as the halves just inside it,
// one half ULP inside and outside them, the half subnormals (2^-24 and the largest, 2^-14 - 2^-24), the
// smallest normal 2^-14, the largest finite 65504, signed zeros, NaN, ±inf, ±1, 0.5.
std::vector<float> half_extremes(float lo, float hi) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  float lo_h = round_to_half(lo), hi_h = round_to_half(hi);
  if (lo_h < lo) lo_h = next_half(lo_h, inf);
  if (hi_h > hi) hi_h = next_half(hi_h, -inf);
  const float sub_min = 0x1p-24f, sub_max = 0x1p-14f - 0x1p-24f;
  std::vector<float> v = {lo_h, hi_h, next_half(lo_h, hi_h), next_half(hi_h, lo_h)};
  v.insert(v.end(), {next_half(lo_h, -inf), next_half(hi_h, inf), sub_min, sub_max});
  if (lo < 0) v.insert(v.end(), {-sub_min, -sub_max});
  v.insert(v.end(), {65504.0f, 0x1p-14f});
  if (lo < 0) v.insert(v.end(), {-65504.0f, -0x1p-14f});
  v.insert(v.end(), {0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN(), inf, -inf, 1.0f, -1.0f, 0.5f});
  return distinct(v);
}

void to_half(std::vector<float>& v) {
  for (float& x : v) x = round_to_half(x);
}

std::vector<float> nominal_value(const ParamInfo& p) {
  std::vector<float> v(p.type.width);
  if (from_geometry(p, nominal_geometry(), v.data())) return v;
  if (p.domain.kind == Domain::UnitVector && p.type.width == 3) return {0, 0, 1};
  std::fill(v.begin(), v.end(), static_cast<float>((static_cast<double>(p.domain.lo) + p.domain.hi) / 2));
  return v;
}

// Every extreme value of one parameter: scalars, or per component (the others nominal) plus, for unit
// vectors, the axes, (1,1,1)/√3 and zero, and for other vectors each scalar extreme in every component.
std::vector<std::vector<float>> param_extremes(const ParamInfo& p, const std::vector<float>& nominal, bool half) {
  std::vector<float> xs = half ? half_extremes(p.domain.lo, p.domain.hi) : scalar_extremes(p.domain.lo, p.domain.hi);
  std::vector<std::vector<float>> out;
  const size_t w = nominal.size();
  for (size_t c = 0; c < w; ++c)
    for (float x : xs) {
      out.push_back(nominal);
      out.back()[c] = x;
    }
  if (w == 1) return out;
  if (p.domain.kind == Domain::UnitVector && w == 3) {
    const float d = static_cast<float>(1 / std::sqrt(3.0));
    for (int axis = 0; axis < 3; ++axis)
      for (float s : {1.0f, -1.0f}) {
        out.push_back({0, 0, 0});
        out.back()[axis] = s;
      }
    out.push_back({d, d, d});
    out.push_back({0, 0, 0});
  } else {
    for (float x : xs) out.push_back(std::vector<float>(w, x));
  }
  return out;
}

// The extreme set's rows: nominal, one-at-a-time, then pairs; a candidate list longer than the remaining
// budget is sampled (a seeded shuffle, kept in candidate order). Rows are distinct by bit pattern.
class ExtremeRows {
 public:
  ExtremeRows(size_t budget, uint64_t seed) : budget_(budget), rng_(seed, kExtremeStream) {}

  template <class RowOf>
  void add(size_t count, RowOf row_of) {
    std::vector<size_t> order(count);
    for (size_t i = 0; i < count; ++i) order[i] = i;
    if (count > budget_ - rows_.size())  // sample: a seeded shuffle
      for (size_t i = count; i > 1; --i) std::swap(order[i - 1], order[rng_.below(i)]);
    std::vector<std::pair<size_t, std::vector<float>>> taken;
    for (size_t i = 0; i < count && rows_.size() + taken.size() < budget_; ++i) {
      std::vector<float> row = row_of(order[i]);
      std::string key(row.size() * sizeof(float), '\0');
      if (!row.empty()) std::memcpy(key.data(), row.data(), key.size());  // (a term may take no parameters)
      if (seen_.insert(std::move(key)).second) taken.emplace_back(order[i], std::move(row));
    }
    std::sort(taken.begin(), taken.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& t : taken) rows_.push_back(std::move(t.second));
  }
  std::vector<std::vector<float>>& rows() { return rows_; }

 private:
  size_t budget_;
  Rng rng_;
  std::unordered_set<std::string> seen_;
  std::vector<std::vector<float>> rows_;
};

// The extreme set of |term|: the nominal row, every parameter's every extreme with the others nominal,
// then every pair of extremes of two parameters, as far as max_extremes allows.
std::vector<std::vector<float>> extreme_rows(const spec::TermInfo& term, const std::vector<size_t>& offset,
                                             const InputOptions& options) {
  const size_t np = term.params.size();
  std::vector<float> nominal;
  std::vector<std::vector<std::vector<float>>> options_of(np);
  for (size_t p = 0; p < np; ++p) {
    std::vector<float> v = nominal_value(term.params[p]);
    if (options.half) to_half(v);
    nominal.insert(nominal.end(), v.begin(), v.end());
    options_of[p] = param_extremes(term.params[p], v, options.half);
    if (options.half)
      for (std::vector<float>& o : options_of[p]) to_half(o);  // (the unit vectors' axes and diagonal)
  }
  auto with = [&](std::vector<float> row, size_t p, const std::vector<float>& v) {
    std::copy(v.begin(), v.end(), row.begin() + static_cast<std::ptrdiff_t>(offset[p]));
    return row;
  };
  ExtremeRows extremes(options.max_extremes, options.seed);
  extremes.add(1, [&](size_t) { return nominal; });
  std::vector<std::pair<size_t, size_t>> singles, pairs;
  for (size_t p = 0; p < np; ++p)
    for (size_t o = 0; o < options_of[p].size(); ++o) singles.emplace_back(p, o);
  extremes.add(singles.size(), [&](size_t i) {
    return with(nominal, singles[i].first, options_of[singles[i].first][singles[i].second]);
  });
  std::vector<size_t> pair_start{0};
  for (size_t p = 0; p < np; ++p)
    for (size_t r = p + 1; r < np; ++r) {
      pairs.emplace_back(p, r);
      pair_start.push_back(pair_start.back() + options_of[p].size() * options_of[r].size());
    }
  extremes.add(pair_start.back(), [&](size_t i) {
    size_t k = static_cast<size_t>(std::upper_bound(pair_start.begin(), pair_start.end(), i) - pair_start.begin()) - 1;
    auto [p, r] = pairs[k];
    size_t j = i - pair_start[k], nr = options_of[r].size();
    return with(with(nominal, p, options_of[p][j / nr]), r, options_of[r][j % nr]);
  });
  return std::move(extremes.rows());
}

}  // namespace

std::string_view to_string(SampleKind k) {
  static constexpr std::string_view kNames[] = {"uniform", "log-uniform", "bit-pattern", "geometric", "extreme"};
  return kNames[static_cast<size_t>(k)];
}

std::vector<std::string> stream_names(const spec::TermInfo& term) {
  static const char* const kComponent[] = {".x", ".y", ".z", ".w"};
  std::vector<std::string> names;
  for (const ParamInfo& p : term.params)
    for (int c = 0; c < p.type.width; ++c) names.push_back(p.type.width == 1 ? p.name : p.name + kComponent[c]);
  return names;
}

std::string input_key(const spec::TermInfo& term) {
  std::string key;
  for (const ParamInfo& p : term.params) {
    // Colours are drawn alike whatever their role: the key keeps the value it had when one semantic (then at
    // DiffuseColor's place) named them all, so seeds, and so inputs, do not change.
    const spec::Semantic drawn = spec::is_colour(p.semantic) ? spec::Semantic::DiffuseColor : p.semantic;
    key += fmt::format("{} {} {} {} {:a} {:a};", p.name, ir::to_string(p.type), static_cast<int>(drawn),
                       static_cast<int>(p.domain.kind), p.domain.lo, p.domain.hi);
  }
  return key;
}

bool in_domain(const ParamInfo& p, const float* v) {
  for (int c = 0; c < p.type.width; ++c)  // (a colour's domain is [0, 1], a unit vector's [-1, 1]: spec/define.h)
    if (!(v[c] >= p.domain.lo && v[c] <= p.domain.hi)) return false;
  return true;
}

std::vector<char> outside_domain_samples(const spec::TermInfo& term, const InputSet& inputs) {
  std::vector<char> outside(inputs.n, 0);
  std::vector<float> v(4);
  size_t stream = 0;
  for (const ParamInfo& p : term.params) {
    for (size_t i = 0; i < inputs.n; ++i) {
      for (int c = 0; c < p.type.width; ++c) v[c] = inputs.streams[stream + c][i];
      if (!in_domain(p, v.data())) outside[i] = 1;
    }
    stream += p.type.width;
  }
  return outside;
}

InputSet generate_inputs(const spec::TermInfo& term, const InputOptions& options) {
  InputSet set;
  set.stream_names = stream_names(term);
  const size_t width = set.stream_names.size(), np = term.params.size();
  std::vector<size_t> offset(np + 1, 0);
  for (size_t p = 0; p < np; ++p) offset[p + 1] = offset[p] + term.params[p].type.width;
  const std::vector<std::vector<float>> extremes =
      options.extremes ? extreme_rows(term, offset, options) : std::vector<std::vector<float>>{};
  set.random_count = options.random;
  set.n = options.random + extremes.size();
  set.streams.resize(width);
  for (std::vector<float>& stream : set.streams) stream.resize(set.n);  // (not copies of one zeroed stream)
  set.kinds.assign(set.n, SampleKind::Extreme);
  set.classes.assign(set.n, InputClass::Extreme);

  const bool geometric = std::any_of(term.params.begin(), term.params.end(), is_geometric);
  const SampleKind* slots = geometric ? kWithGeometry : kWithoutGeometry;
  // Sample i depends only on (seed, i): every core fills a range of a large set.
  auto fill = [&](size_t begin, size_t end) {
    std::vector<float> row(width);
    for (size_t i = begin; i < end; ++i) {
      Rng g(options.seed, options.first + i);
      const SampleKind kind = set.kinds[i] = slots[(options.first + i) % 20];
      Geometry q;  // (not std::optional: that zeroes its storage for every sample)
      const bool geometric_sample = kind == SampleKind::Geometric;
      if (geometric_sample) q = random_geometry(g);
      bool inside = true;
      for (size_t p = 0; p < np; ++p) {
        fill_param(term.params[p], kind, geometric_sample ? &q : nullptr, g, &row[offset[p]]);
        if (options.half)
          for (size_t s = offset[p]; s < offset[p + 1]; ++s) row[s] = round_to_half(row[s]);
        inside = inside && in_domain(term.params[p], &row[offset[p]]);
      }
      set.classes[i] = inside ? InputClass::InDomain : InputClass::Extreme;
      for (size_t s = 0; s < width; ++s) set.streams[s][i] = row[s];
    }
  };
  parallel_ranges(options.random, fill, /*min_range=*/4096);
  for (size_t i = 0; i < extremes.size(); ++i)
    for (size_t s = 0; s < width; ++s) set.streams[s][options.random + i] = extremes[i][s];
  return set;
}

}  // namespace brdf::verify
