// tests/verify/model/reference_model_test.cpp — verify/model/reference_model.h: approximation and model at
// configurations worked by hand (Schlick against exact Fresnel, Vis_SmithJointApprox against
// Vis_SmithJoint, Diffuse_OrenNayar against the qualitative Oren–Nayar model), the statistics over sampled
// configurations, and the terms without a model.
#include "verify/model/reference_model.h"

#include <doctest/doctest.h>

#include <cmath>

#include "spec/registry.h"

using namespace brdf;

namespace {
const spec::Term& term(spec::Profile p, const char* name, size_t k = 0) { return *spec::find_terms(p, name).at(k); }
verify::ShadingConfiguration config(double nov, double nol, double voh, double roughness, double colour) {
  verify::ShadingConfiguration c{};
  c.nov = nov, c.nol = nol, c.voh = voh, c.noh = 1, c.roughness = roughness, c.colour = {colour, colour, colour};
  return c;
}
}  // namespace

TEST_CASE("reference_model_test: F_Schlick against the exact dielectric Fresnel at F0 0.04, VoH 0.5") {
  // Schlick: 0.04 + 0.96 * 0.5^5 = 0.07. Exact, n = 1.5: g = sqrt(2.25 + 0.25 - 1) = 1.22474;
  // 0.5 ((g - c)/(g + c))^2 (1 + ((c(g + c) - 1)/(c(g - c) + 1))^2) = 0.5 * 0.176567 * 1.010205 = 0.089185.
  const auto v = verify::model_values(term(spec::Profile::Ue4, "F_Schlick"), config(0.5, 0.5, 0.5, 0.5, 0.04));
  REQUIRE(v);
  REQUIRE(v->model.size() == 3);
  CHECK(v->approximation[0] == doctest::Approx(0.07).epsilon(1e-6));
  CHECK(v->model[0] == doctest::Approx(0.089185).epsilon(1e-5));
}

TEST_CASE(
    "reference_model_test: Vis_SmithJointApprox against Vis_SmithJoint: equal at roughness 1, 12% low at a2 = 1/4") {
  const spec::Term& approx = term(spec::Profile::Ue5, "Vis_SmithJointApprox");  // (a2, NoV, NoL)
  // a2 = 1: both are 0.5 / (NoL + NoV).
  const auto one = verify::model_values(approx, config(0.3, 0.7, 0.5, 1, 0.5));
  REQUIRE(one);
  CHECK(one->approximation[0] == doctest::Approx(0.5));
  CHECK(one->model[0] == doctest::Approx(0.5));
  // a2 = 1/4 (roughness 2^-1/2), NoV = NoL = 0.5: exact 0.5 / (2 * 0.5 * sqrt(0.5 * 0.375 + 0.25)) = 0.755929;
  // the approximation (a = 0.5) 0.5 / (2 * 0.5 * (0.5 * 0.5 + 0.5)) = 0.666667.
  const auto quarter = verify::model_values(approx, config(0.5, 0.5, 0.5, std::sqrt(0.5), 0.5));
  REQUIRE(quarter);
  CHECK(quarter->approximation[0] == doctest::Approx(0.666667).epsilon(1e-5));
  CHECK(quarter->model[0] == doctest::Approx(0.755929).epsilon(1e-5));
}

TEST_CASE("reference_model_test: Diffuse_OrenNayar against the qualitative Oren-Nayar model, sigma = Roughness^2") {
  // Roughness 2^-1/2: sigma = 1/2, sigma^2 = 1/4; A = 1 - 0.125 / 0.58 = 0.784483, B = 0.1125 / 0.34 = 0.330882.
  // Gotanda's fit multiplies by 1 + Roughness / 2 = 1.353553, the model does not.
  const spec::Term& on = term(spec::Profile::Ue4, "Diffuse_OrenNayar");
  const double r = std::sqrt(0.5), energy = 1 + r / 2;
  // theta_i = theta_r = 60 deg, V = L (phi_r - phi_i = 0, VoH = 1): sin(alpha) tan(beta) = (sqrt3/2) sqrt3 = 1.5;
  // (A + 1.5 B) / pi = 0.407693. Albedo 1 and 1/2 per channel.
  verify::ShadingConfiguration same = config(0.5, 0.5, 1, r, 1);
  same.colour = {1, 0.5, 0};
  const auto v = verify::model_values(on, same);
  REQUIRE(v);
  REQUIRE(v->model.size() == 3);
  CHECK(v->model[0] == doctest::Approx(0.407693).epsilon(1e-6));
  CHECK(v->model[1] == doctest::Approx(0.407693 / 2).epsilon(1e-6));
  CHECK(v->model[2] == 0);
  // theta_i = 30 deg, theta_r = 60 deg, phi_r - phi_i = 0 (VoL = cos 30 deg, VoH = cos 15 deg = 0.965926):
  // sin 60 tan 30 = 0.5, (A + 0.5 B) / pi = 0.302370. Gotanda's Cosri / max(NoL, NoV) is that same 0.5.
  const auto split = verify::model_values(on, config(0.5, std::sqrt(3.0) / 2, 0.965926, r, 1));
  REQUIRE(split);
  CHECK(split->model[0] == doctest::Approx(0.302370).epsilon(1e-5));
  CHECK(split->approximation[0] == doctest::Approx(0.302370 * energy).epsilon(1e-5));
  // Opposite azimuths (VoL = cos 120 deg, VoH = 1/2): the model's max(0, cos) drops B, A / pi = 0.249709; the fit
  // keeps B * Cosri = B * (-0.75): (A - 0.75 B) / pi * 1.353553 = 0.231074.
  const auto back = verify::model_values(on, config(0.5, 0.5, 0.5, r, 1));
  REQUIRE(back);
  CHECK(back->model[0] == doctest::Approx(0.249709).epsilon(1e-5));
  CHECK(back->approximation[0] == doctest::Approx(0.231074).epsilon(1e-5));
  const std::optional<verify::ModelError> e = verify::model_error(on, 256);
  REQUIRE(e);
  CHECK(e->model == "Oren-Nayar qualitative model");
  CHECK(e->samples == 256);
  CHECK(verify::no_model_reason(on).empty());
}

TEST_CASE("reference_model_test: statistics over sampled configurations, and terms without a model say why") {
  const std::optional<verify::ModelError> e =
      verify::model_error(term(spec::Profile::Ue5, "Vis_SmithJointApprox"), 512);
  REQUIRE(e);
  CHECK(e->model == "Vis_SmithJoint");
  CHECK(e->samples == 512);
  CHECK(e->max_rel >= e->mean_rel);
  CHECK(e->max_abs >= e->mean_abs);
  CHECK(e->mean_rel > 0);
  // Vis_Implicit (0.25 everywhere) is further from the model than the joint approximation.
  const std::optional<verify::ModelError> implicit = verify::model_error(term(spec::Profile::Ue5, "Vis_Implicit"), 512);
  REQUIRE(implicit);
  CHECK(implicit->mean_rel > 2 * e->mean_rel);
  CHECK_FALSE(verify::model_error(term(spec::Profile::Ue5, "Vis_SmithJoint"), 16));  // its own model
  CHECK_FALSE(verify::model_error(term(spec::Profile::Ue5, "D_GGX"), 16));           // none in the table
  const std::optional<verify::ModelError> env = verify::model_error(term(spec::Profile::Ue4, "EnvBRDFApprox"), 64);
  REQUIRE(env);
  CHECK(env->model == "split-sum pre-integrated GGX Smith Schlick");
  CHECK(env->mean_abs > 0.002);
  // EnvBRDF takes the table's AB: no function of the configuration, so no model error, and the page says why.
  const spec::Term& sampled = term(spec::Profile::Ue4, "EnvBRDF");
  CHECK_FALSE(verify::model_error(sampled, 16));
  CHECK(verify::no_model_reason(sampled) == "its input AB is read from a table, no function of the shading geometry");
  CHECK(verify::no_model_reason(term(spec::Profile::Ue5, "D_GGX")) == "no reference model in the spec");
}

TEST_CASE(
    "reference_model_test: in fp16 the approximation is brdf::half's, at half inputs, and the model stays exact") {
  // F_Schlick at F0 = 0.04, VoH = 0.5, each operation rounded to half: Fc = Pow5(0.5) = 0.03125 (exact);
  // saturate(50 F0) = 1; F0 is the half 0.040008544921875; (1 - Fc) F0 = 0.96875 F0 rounds to 0.03875732421875;
  // 0.03125 + that = 0.07000732421875 (a half; fp32 gives 0.07).
  const auto v = verify::model_values(term(spec::Profile::Ue4, "F_Schlick"), config(0.5, 0.5, 0.5, 0.5, 0.04),
                                      spec::Precision::Fp16);
  REQUIRE(v);
  CHECK(v->approximation[0] == 0.07000732421875);
  CHECK(v->model[0] == doctest::Approx(0.089185).epsilon(1e-5));  // the exact Fresnel, as in fp32
  // Over sampled configurations the half rounding adds to the model error's mean.
  const auto fp32 = verify::model_error(term(spec::Profile::Ue4, "F_Schlick"), 256);
  const auto fp16 = verify::model_error(term(spec::Profile::Ue4, "F_Schlick"), 256, 1, spec::Precision::Fp16);
  REQUIRE(fp32);
  REQUIRE(fp16);
  CHECK(fp16->samples == fp32->samples);
  CHECK(fp16->mean_abs != fp32->mean_abs);
  CHECK(fp16->mean_abs == doctest::Approx(fp32->mean_abs).epsilon(0.05));
}
