// tests/verify/run/input_generator_test.cpp — the verifier's input generator: reproducible from its seed,
// streams named per parameter component, random samples inside their domains, log-uniform and bit-pattern
// shares reaching tiny values, geometric samples consistent with one configuration, and the extreme set.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <set>

#include "spec/define.h"
#include "spec/registry.h"
#include "verify/run/input_generator.h"

using namespace brdf;
using spec::Profile;
using verify::InputSet;
using verify::SampleKind;

namespace {
const spec::TermInfo& term(Profile p, const char* name) {
  std::vector<const spec::Term*> t = spec::find_terms(p, name);
  REQUIRE(t.size() == 1);
  return t[0]->info;
}

InputSet generate(const spec::TermInfo& t, size_t random, uint64_t seed = 1, size_t max_extremes = 4096) {
  return verify::generate_inputs(t, {.random = random, .seed = seed, .max_extremes = max_extremes});
}

const std::vector<float>& stream(const InputSet& s, const std::string& name) {
  auto it = std::find(s.stream_names.begin(), s.stream_names.end(), name);
  REQUIRE(it != s.stream_names.end());
  return s.streams[static_cast<size_t>(it - s.stream_names.begin())];
}

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// The extreme set's values of one stream, as bit patterns.
std::set<uint32_t> extreme_bits(const InputSet& s, const std::string& name) {
  std::set<uint32_t> out;
  for (size_t i = s.random_count; i < s.n; ++i) out.insert(bits(stream(s, name)[i]));
  return out;
}

// A term that takes every geometric semantic (the generator is generic over metadata, not over names).
spec::TermInfo all_geometry_term() {
  using spec::Semantic;
  spec::TermInfo t;
  t.name = "AllGeometry";
  for (auto [name, s] : {std::pair{"NoV", Semantic::NoV},
                         {"NoL", Semantic::NoL},
                         {"NoH", Semantic::NoH},
                         {"VoH", Semantic::VoH},
                         {"LoH", Semantic::LoH}})
    t.params.push_back(spec::cosine(name, s));
  for (auto [name, s] : {std::pair{"XoH", Semantic::XoH},
                         {"YoH", Semantic::YoH},
                         {"XoV", Semantic::XoV},
                         {"XoL", Semantic::XoL},
                         {"YoV", Semantic::YoV},
                         {"YoL", Semantic::YoL}})
    t.params.push_back(spec::projection(name, s));
  for (spec::ParamInfo& p : t.params) p.type = ir::Type::f32();
  return t;
}
}  // namespace

TEST_CASE("input generator: the same seed gives the same streams, another seed others") {
  const spec::TermInfo& burley = term(Profile::Ue4, "Diffuse_Burley");
  InputSet a = generate(burley, 4096, 7), b = generate(burley, 4096, 7), c = generate(burley, 4096, 8);
  InputSet prefix = generate(burley, 1000, 7);
  REQUIRE(a.n == b.n);
  size_t differ = 0, total = 0;
  for (size_t s = 0; s < a.streams.size(); ++s) {
    for (size_t i = 0; i < a.n; ++i) CHECK(bits(a.streams[s][i]) == bits(b.streams[s][i]));
    for (size_t i = 0; i < 1000; ++i) CHECK(bits(a.streams[s][i]) == bits(prefix.streams[s][i]));
    for (size_t i = 0; i < a.random_count; ++i, ++total) differ += bits(a.streams[s][i]) != bits(c.streams[s][i]);
  }
  CHECK(differ > total * 3 / 4);
  CHECK(a.kinds == b.kinds);
}

TEST_CASE("input generator: one stream per parameter component, named after it") {
  InputSet ggx = generate(term(Profile::Ue4, "D_GGX"), 100);
  CHECK(ggx.stream_names == std::vector<std::string>{"Roughness", "NoH"});
  InputSet aniso = generate(term(Profile::Ue4, "D_GGXaniso"), 100);
  CHECK(aniso.stream_names == std::vector<std::string>{"RoughnessX", "RoughnessY", "NoH", "H.x", "H.y", "H.z", "X.x",
                                                       "X.y", "X.z", "Y.x", "Y.y", "Y.z"});
  for (const InputSet* s : {&ggx, &aniso}) {
    CHECK(s->streams.size() == s->stream_names.size());
    CHECK(s->random_count == 100);
    CHECK(s->kinds.size() == s->n);
    for (const std::vector<float>& v : s->streams) CHECK(v.size() == s->n);
  }
}

TEST_CASE("input generator: random samples lie in their domains, for every term") {
  for (Profile profile : spec::kProfiles)
    for (const spec::Term* t : spec::terms_in_profile(profile)) {
      INFO(t->info.key());
      InputSet s = generate(t->info, 4000);
      size_t stream_index = 0;
      for (const spec::ParamInfo& p : t->info.params) {
        const double lo = p.domain.lo, hi = p.domain.hi;
        const bool exact = p.domain.kind == spec::Domain::Interval || p.domain.kind == spec::Domain::Color;
        size_t out = 0;
        for (int c = 0; c < p.type.width; ++c, ++stream_index)
          for (size_t i = 0; i < s.random_count; ++i) {
            float x = s.streams[stream_index][i];
            out += exact ? !(x >= lo && x <= hi) : !(x >= lo - 1e-6 && x <= hi + 1e-6);
          }
        CHECK_MESSAGE(out == 0, p.name);
        if (p.domain.kind == spec::Domain::UnitVector)
          for (size_t i = 0; i < s.random_count; ++i) {
            double x = s.streams[stream_index - 3][i], y = s.streams[stream_index - 2][i],
                   z = s.streams[stream_index - 1][i];
            REQUIRE(std::fabs(x * x + y * y + z * z - 1) < 1e-6);
          }
      }
    }
  InputSet ggx = generate(term(Profile::Ue4, "D_GGX"), 1 << 16);
  const std::vector<float>& r = stream(ggx, "Roughness");
  CHECK(std::all_of(r.begin(), r.begin() + (1 << 16), [](float x) { return x >= 0 && x <= 1; }));
}

TEST_CASE("input generator: the log-uniform and bit-pattern shares reach tiny values") {
  InputSet s = generate(term(Profile::Ue4, "D_GGX"), 60000);
  const std::vector<float>& r = stream(s, "Roughness");
  size_t tiny_log = 0, near_one_log = 0, subnormal_bits = 0, log_count = 0;
  for (size_t i = 0; i < s.random_count; ++i) {
    if (s.kinds[i] == SampleKind::LogUniform) {
      ++log_count;
      tiny_log += r[i] > 0 && r[i] < 1e-6f;
      near_one_log += r[i] < 1 && r[i] > 1 - 1e-6f;
    }
    if (s.kinds[i] == SampleKind::BitPattern) subnormal_bits += r[i] > 0 && r[i] < std::numeric_limits<float>::min();
  }
  MESSAGE("log-uniform samples: " << log_count << ", below 1e-6: " << tiny_log
                                  << ", subnormal bit patterns: " << subnormal_bits);
  CHECK(log_count == 60000 / 5);  // the 20% share, exactly
  CHECK(tiny_log > log_count / 20);
  CHECK(near_one_log > 0);
  CHECK(subnormal_bits > 0);
}

TEST_CASE("input generator: geometric samples are the dot products of one configuration") {
  InputSet s = generate(all_geometry_term(), 40000);
  size_t geometric = 0, grazing = 0, mirror = 0;
  auto at = [&](const char* name, size_t i) { return static_cast<double>(stream(s, name)[i]); };
  for (size_t i = 0; i < s.random_count; ++i) {
    if (s.kinds[i] != SampleKind::Geometric) continue;
    ++geometric;
    double NoV = at("NoV", i), NoL = at("NoL", i), NoH = at("NoH", i), VoH = at("VoH", i), LoH = at("LoH", i);
    double XoV = at("XoV", i), XoL = at("XoL", i), YoV = at("YoV", i), YoL = at("YoL", i);
    double XoH = at("XoH", i), YoH = at("YoH", i);
    INFO("sample " << i);
    REQUIRE(NoV >= 0);  // V and L are sampled in N's hemisphere
    REQUIRE(NoL >= 0);
    REQUIRE(std::fabs(VoH - LoH) <= 3e-7);
    REQUIRE(std::fabs(2 * VoH * NoH - (NoV + NoL)) <= 1e-6);
    REQUIRE(std::fabs(XoV * XoV + YoV * YoV + NoV * NoV - 1) <= 1e-6);
    REQUIRE(std::fabs(XoL * XoL + YoL * YoL + NoL * NoL - 1) <= 1e-6);
    REQUIRE(std::fabs(XoH * XoH + YoH * YoH + NoH * NoH - 1) <= 1e-6);
    REQUIRE(std::fabs(2 * VoH * VoH - 1 - (XoV * XoL + YoV * YoL + NoV * NoL)) <= 1e-6);  // VoL two ways
    grazing += NoV < 1e-4;
    mirror += NoH > 1 - 1e-7;
  }
  CHECK(geometric == 40000 * 2 / 5);  // the 40% share, exactly
  CHECK(grazing > 0);
  CHECK(mirror > 0);
}

TEST_CASE("input generator: Diffuse_Burley's geometric samples fit one configuration, uniform ones need not") {
  InputSet s = generate(term(Profile::Ue4, "Diffuse_Burley"), 1 << 14);
  // The angle between V and L (VoL = 2 VoH² - 1) lies between |θv - θl| and θv + θl.
  auto violation = [&](size_t i) {
    double tv = std::acos(std::min(1.0, double(stream(s, "NoV")[i]))),
           tl = std::acos(std::min(1.0, double(stream(s, "NoL")[i])));
    double voh = stream(s, "VoH")[i], tvl = std::acos(std::clamp(2 * voh * voh - 1, -1.0, 1.0));
    return tvl < std::fabs(tv - tl) - 1e-3 || tvl > tv + tl + 1e-3;
  };
  size_t geometric_bad = 0, uniform_bad = 0;
  for (size_t i = 0; i < s.random_count; ++i) {
    if (s.kinds[i] == SampleKind::Geometric) geometric_bad += violation(i);
    if (s.kinds[i] == SampleKind::Uniform) uniform_bad += violation(i);
  }
  CHECK(geometric_bad == 0);
  CHECK(uniform_bad > 0);  // the check can fail: independent cosines violate it
}

TEST_CASE("input generator: D_GGXaniso's H, X, Y are unit vectors and X, Y a frame around N") {
  InputSet s = generate(term(Profile::Ue4, "D_GGXaniso"), 1 << 15);
  auto vec = [&](const char* name, size_t i) {
    std::string n(name);
    return std::array<double, 3>{stream(s, n + ".x")[i], stream(s, n + ".y")[i], stream(s, n + ".z")[i]};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  size_t geometric = 0;
  for (size_t i = 0; i < s.random_count; ++i) {
    auto H = vec("H", i), X = vec("X", i), Y = vec("Y", i);
    INFO("sample " << i);
    for (const auto& v : {H, X, Y}) REQUIRE(std::fabs(dot(v, v) - 1) <= 1e-6);
    if (s.kinds[i] != SampleKind::Geometric) continue;
    ++geometric;
    REQUIRE(std::fabs(dot(X, Y)) <= 1e-6);
    std::array<double, 3> N{X[1] * Y[2] - X[2] * Y[1], X[2] * Y[0] - X[0] * Y[2], X[0] * Y[1] - X[1] * Y[0]};
    REQUIRE(std::fabs(dot(N, H) - stream(s, "NoH")[i]) <= 1e-6);
  }
  CHECK(geometric > 0);
}

TEST_CASE("input generator: the extreme set") {
  const spec::TermInfo& ggx = term(Profile::Ue4, "D_GGX");
  InputSet s = generate(ggx, 10);
  std::set<uint32_t> r = extreme_bits(s, "Roughness");
  const float inf = std::numeric_limits<float>::infinity();
  for (float x : {std::numeric_limits<float>::quiet_NaN(), inf, -inf, -0.0f, 0.0f, 1.0f, 0.5f, -1.0f,
                  std::numeric_limits<float>::denorm_min(), std::bit_cast<float>(0x007fffffu), 65504.0f, 0x1p-14f,
                  0x1p-24f, std::nextafter(0.0f, -1.0f), std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f)})
    CHECK_MESSAGE(r.count(bits(x)), x);
  // One at a time: every Roughness extreme appears with NoH at its nominal value (the first row's).
  const std::vector<float>& R = stream(s, "Roughness");
  const std::vector<float>& NoH = stream(s, "NoH");
  for (uint32_t x : r) {
    bool found = false;
    for (size_t i = s.random_count; i < s.n; ++i) found |= bits(R[i]) == x && bits(NoH[i]) == bits(NoH[s.random_count]);
    CHECK(found);
  }
  // Unit vectors get the special vectors, the zero vector among them.
  InputSet aniso = generate(term(Profile::Ue4, "D_GGXaniso"), 0);
  bool zero_h = false;
  for (size_t i = 0; i < aniso.n; ++i)
    zero_h |= stream(aniso, "H.x")[i] == 0 && stream(aniso, "H.y")[i] == 0 && stream(aniso, "H.z")[i] == 0;
  CHECK(zero_h);

  for (const char* name : {"D_GGX", "Diffuse_Burley", "Vis_SmithJointAniso"}) {
    const spec::TermInfo& t = term(Profile::Ue5, name);
    for (size_t max : {size_t{4096}, size_t{100}, size_t{0}}) {
      InputSet e = generate(t, 5, 3, max), again = generate(t, 5, 3, max);
      const size_t count = e.n - e.random_count;
      if (max == 4096) MESSAGE(std::string(name) << " (ue5): " << count << " extreme rows");
      CHECK(count <= max);
      std::set<std::vector<uint32_t>> rows;
      for (size_t i = e.random_count; i < e.n; ++i) {
        std::vector<uint32_t> row;
        for (const std::vector<float>& v : e.streams) row.push_back(bits(v[i]));
        rows.insert(row);
        CHECK(e.kinds[i] == SampleKind::Extreme);
      }
      CHECK(rows.size() == count);  // no duplicate rows
      for (size_t k = 0; k < e.streams.size(); ++k)
        for (size_t i = 0; i < e.n; ++i) REQUIRE(bits(e.streams[k][i]) == bits(again.streams[k][i]));
    }
  }
}

// A vector parameter with an interval domain (EnvBRDF's sampled AB in [0, 1]²): a stream per component,
// each drawn on its own over the interval, and each component's extremes with the other one nominal.
TEST_CASE("input generator: a sampled float2 draws each component over its interval") {
  const spec::TermInfo& env = term(Profile::Ue4, "EnvBRDF");
  InputSet s = generate(env, 20000);
  CHECK(s.stream_names ==
        std::vector<std::string>{"SpecularColor.x", "SpecularColor.y", "SpecularColor.z", "AB.x", "AB.y"});
  const std::vector<float>&x = stream(s, "AB.x"), &y = stream(s, "AB.y");
  size_t equal = 0, tiny_x = 0, tiny_y = 0;
  for (size_t i = 0; i < s.random_count; ++i) {
    REQUIRE((x[i] >= 0 && x[i] <= 1 && y[i] >= 0 && y[i] <= 1));
    equal += x[i] == y[i];
    tiny_x += x[i] < 1e-6f, tiny_y += y[i] < 1e-6f;
  }
  CHECK(equal < 10);  // independent components, not one value twice
  CHECK(tiny_x > 100);
  CHECK(tiny_y > 100);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bool x_alone = false, y_alone = false, both = false;
  for (size_t i = s.random_count; i < s.n; ++i) {
    x_alone |= std::isnan(x[i]) && y[i] == 0.5f;
    y_alone |= x[i] == 0.5f && std::isnan(y[i]);
    both |= bits(x[i]) == bits(nan) && bits(y[i]) == bits(nan);
  }
  CHECK(x_alone);
  CHECK(y_alone);
  CHECK(both);
}
