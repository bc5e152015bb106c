// tests/verify/run/half_inputs_test.cpp — inputs of fp16 and relaxed runs (InputOptions::half): every value a
// half, and the extreme set on the half grid (domain ends and their half neighbours, 2^-24, 2^-14 - 2^-24,
// 2^-14, 65504, signed zeros).
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include "gen/ir/half.h"
#include "spec/registry.h"
#include "verify/run/input_generator.h"

using namespace brdf;

namespace {
bool has_bits(const std::vector<float>& v, float x) {
  return std::any_of(v.begin(), v.end(),
                     [&](float y) { return std::bit_cast<uint32_t>(y) == std::bit_cast<uint32_t>(x); });
}
}  // namespace

TEST_CASE("half_inputs_test: every input of every ue5 term is a half value") {
  for (const spec::Term* t : spec::terms_in_profile(spec::Profile::Ue5)) {
    CAPTURE(t->info.key());
    verify::InputOptions o;
    o.random = 2048;
    o.half = true;
    const verify::InputSet set = verify::generate_inputs(t->info, o);
    for (const std::vector<float>& s : set.streams)
      for (float x : s)
        if (!std::isnan(x)) REQUIRE(std::bit_cast<uint32_t>(round_to_half(x)) == std::bit_cast<uint32_t>(x));
  }
}

TEST_CASE("half_inputs_test: the extreme set of a [0, 1] parameter on the half grid") {
  const spec::Term* t = spec::find_terms(spec::Profile::Ue4, "Vis_Kelemen").at(0);  // one parameter, VoH in [0, 1]
  REQUIRE(t->info.params.size() == 1);
  CHECK(t->info.params[0].domain.lo == 0.0f);
  CHECK(t->info.params[0].domain.hi == 1.0f);
  verify::InputOptions o;
  o.random = 0;
  o.half = true;
  const std::vector<float> x = verify::generate_inputs(t->info, o).streams.at(0);
  for (float v : {0.0f, -0.0f, 1.0f, 0.99951171875f /* one half below 1 */, 1.0009765625f /* one above */,
                  0x1p-24f /* the smallest half, one above 0 */, -0x1p-24f /* one below 0 */, 0x1p-14f - 0x1p-24f,
                  0x1p-14f, 65504.0f, 0.5f, std::numeric_limits<float>::infinity()}) {
    CAPTURE(v);
    CHECK(has_bits(x, v));
  }
  // No float neighbour of a domain end and no float subnormal: those are not halves.
  CHECK_FALSE(has_bits(x, std::nextafter(1.0f, 2.0f)));
  CHECK_FALSE(has_bits(x, std::numeric_limits<float>::denorm_min()));
  // The float set has them.
  o.half = false;
  const std::vector<float> f = verify::generate_inputs(t->info, o).streams.at(0);
  CHECK(has_bits(f, std::nextafter(1.0f, 2.0f)));
  CHECK(has_bits(f, std::numeric_limits<float>::denorm_min()));
}

TEST_CASE("half_inputs_test: a domain end that is not a half becomes the half just inside it") {
  // 0.02 lies between the halves 0.0199890137 and 0.0200042725.
  spec::TermInfo info;
  info.params.push_back({"r", ir::Type::f32(1), spec::Semantic::Roughness, {spec::Domain::Interval, 0.02f, 1.0f}});
  verify::InputOptions o;
  o.random = 0;
  o.half = true;
  const std::vector<float> x = verify::generate_inputs(info, o).streams.at(0);
  CHECK(has_bits(x, 0.0200042725f));  // the smallest half >= 0.02
  CHECK(has_bits(x, 0.0199890137f));  // one half outside
  CHECK(has_bits(x, 0.0200195312f));  // one half inside
  CHECK_FALSE(has_bits(x, 0.02f));
}
