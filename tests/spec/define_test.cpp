// tests/spec/define_test.cpp — define_term's checks of a term's table samples (spec/define.cpp): a sampled
// parameter needs exactly one TableSample that fits it, and the sample's inputs become scalar floats.
#include <doctest/doctest.h>

#include <string>

#include "spec/define.h"

using namespace brdf;
using namespace brdf::dsl;
using spec::Profile;

namespace {

Float3 body(Float3 SpecularColor, Float2 AB) { return SpecularColor * AB.x() + AB.y(); }

spec::TermInfo info() {
  const spec::TermFamily env{spec::Family::Environment};
  spec::TermInfo t =
      env("T", {Profile::Ue4}, {spec::colour("SpecularColor", spec::Semantic::SpecularColor), spec::sampled("AB")});
  t.samples = {{.param = "AB",
                .texture = "Table",
                .sampler = "TableSampler",
                .inputs = {spec::roughness("Roughness"), spec::cosine("NoV", spec::Semantic::NoV)},
                .uv = {"NoV", "Roughness"},
                .channels = "rg"}};
  return t;
}

std::string error_of(spec::TermInfo t) {
  try {
    spec::define_term(std::move(t), &body);
  } catch (const DslError& e) {
    CHECK(e.id() == Diag::TermSignature);
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("define_test: a fitting table sample is accepted and its inputs become floats") {
  spec::Term t = spec::define_term(info(), &body);
  REQUIRE(t.info.samples.size() == 1);
  CHECK(t.info.sample_of("AB") == &t.info.samples[0]);
  CHECK(t.info.sample_of("SpecularColor") == nullptr);
  for (const spec::ParamInfo& in : t.info.samples[0].inputs) CHECK(in.type == ir::Type::f32());
  CHECK(t.info.params[1].type == ir::Type::f32(2));
}

TEST_CASE("define_test: a table sample that does not fit is a BRDF0005 naming the term and parameter") {
  spec::TermInfo t = info();
  t.samples[0].channels = "rgb";
  CHECK(error_of(t) == "BRDF0005: T: the table sample of AB reads channels 'rgb', which do not fit float2");
  t = info();
  t.samples[0].uv = {"NoV", "NoL"};
  CHECK(error_of(t) == "BRDF0005: T: the table sample of AB samples at NoL, which is none of its inputs");
  t = info();
  t.samples[0].inputs[0].name = "SpecularColor";
  t.samples[0].uv = {"NoV", "SpecularColor"};
  CHECK(error_of(t) ==
        "BRDF0005: T: the table sample of AB has an input SpecularColor named like a parameter of the term");
  t = info();
  t.samples[0].param = "SpecularColor";
  CHECK(error_of(t) ==
        "BRDF0005: T: the table sample of SpecularColor is for a parameter whose semantic is not 'sampled'");
  t = info();
  t.samples.clear();
  CHECK(error_of(t) == "BRDF0005: T: parameter AB is sampled and has 0 table samples, not 1");
  t = info();
  t.samples.push_back(t.samples[0]);
  CHECK(error_of(t) == "BRDF0005: T: parameter AB is sampled and has 2 table samples, not 1");
}
