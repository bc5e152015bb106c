// verify/model/reference_model.cpp — configurations, the models, and the error statistics (see reference_model.h).
#include "verify/model/reference_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "gen/ir/dual_evaluator.h"
#include "gen/ir/half_evaluator.h"
#include "spec/registry.h"
#include "verify/model/split_sum.h"

namespace brdf::verify {
namespace {

using Vec = std::array<double, 3>;
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec normalized(Vec v) {
  const double l = std::sqrt(dot(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}

// The flattened arguments of |info| at |c|, by semantic.
std::vector<float> arguments(const spec::TermInfo& info, const ShadingConfiguration& c) {
  std::vector<float> a;
  auto put = [&](double v) { a.push_back(static_cast<float>(v)); };
  auto put3 = [&](const Vec& v) { put(v[0]), put(v[1]), put(v[2]); };
  for (const spec::ParamInfo& p : info.params) {
    switch (p.semantic) {
      case spec::Semantic::Roughness: put(c.roughness); break;
      case spec::Semantic::Alpha: put(c.roughness * c.roughness); break;
      case spec::Semantic::Alpha2: put(std::pow(c.roughness, 4)); break;
      case spec::Semantic::NoV: put(c.nov); break;
      case spec::Semantic::NoL: put(c.nol); break;
      case spec::Semantic::NoH: put(c.noh); break;
      case spec::Semantic::VoH:
      case spec::Semantic::LoH: put(c.voh); break;
      case spec::Semantic::XoH: put(c.xoh); break;
      case spec::Semantic::YoH: put(c.yoh); break;
      case spec::Semantic::XoV: put(c.xov); break;
      case spec::Semantic::XoL: put(c.xol); break;
      case spec::Semantic::YoV: put(c.yov); break;
      case spec::Semantic::YoL: put(c.yol); break;
      case spec::Semantic::HalfVector: put3(c.h); break;
      case spec::Semantic::TangentX: put3(c.x); break;
      case spec::Semantic::TangentY: put3(c.y); break;
      case spec::Semantic::DiffuseColor:
      case spec::Semantic::SpecularColor: put3(c.colour); break;
      case spec::Semantic::F90: put3({1, 1, 1}); break;
      case spec::Semantic::Weight: put((p.domain.lo + p.domain.hi) / 2); break;
      case spec::Semantic::Sampled: break;  // model_values declines such terms
    }
  }
  return a;
}

// In double, or (|half|) with brdf::half semantics at the arguments rounded to half.
std::vector<double> evaluate(const spec::Term& t, const ShadingConfiguration& c, bool half = false) {
  ir::Module m;
  const uint32_t fn = t.trace(m);
  std::vector<double> out;
  if (half) {
    std::vector<std::vector<float>> streams;
    for (float a : arguments(t.info, c)) streams.push_back({a});
    for (const std::vector<float>& r : ir::evaluate_half_streams(m, fn, streams, 1)) out.push_back(r[0]);
    return out;
  }
  ir::DualEvaluator e(m);
  for (const ir::Dual& d : ir::evaluate_dual(e, fn, arguments(t.info, c))) out.push_back(d.v);
  return out;
}

// The exact dielectric Fresnel for reflectance |f0| at normal incidence and cosine |c|.
double exact_fresnel(double f0, double c) {
  const double s = std::sqrt(std::min(f0, 1.0 - 1e-12)), n = (1 + s) / (1 - s);
  const double g = std::sqrt(n * n + c * c - 1);
  const double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * a * a * (1 + b * b);
}

// The qualitative Oren–Nayar model (Oren & Nayar 1994, TERMS.md's last table) for albedo |rho| at |c|, as a
// BRDF: TERMS.md writes it as the radiance L = ρ/π·cosθi·(A + B·max(0, cos(φr − φi))·sin α·tan β) under unit
// irradiance; Unreal's diffuse terms return the BRDF (the caller multiplies by NoL), so this is L / cosθi.
// θi, θr, φr − φi come from the configuration's N (= z), V and L: cosθi = NoL, cosθr = NoV, and
// cos(φr − φi) = (VoL − NoV·NoL) / (sinθi·sinθr) with VoL = 2·VoH² − 1 (H bisects V and L). σ is Gotanda's
// (spec/terms/diffuse.cpp, Diffuse_OrenNayar): s = a = Roughness², its s² standing for σ², so σ = Roughness².
double oren_nayar(double rho, const ShadingConfiguration& c) {
  const double theta_i = std::acos(std::clamp(c.nol, -1.0, 1.0)), theta_r = std::acos(std::clamp(c.nov, -1.0, 1.0));
  const double sin_i = std::sin(theta_i), sin_r = std::sin(theta_r);
  const double vol = 2 * c.voh * c.voh - 1;
  const double cos_phi = sin_i * sin_r > 0 ? std::clamp((vol - c.nov * c.nol) / (sin_i * sin_r), -1.0, 1.0) : 0;
  const double alpha = std::max(theta_i, theta_r), beta = std::min(theta_i, theta_r);
  const double sigma = c.roughness * c.roughness, s2 = sigma * sigma;
  const double a = 1 - 0.5 * s2 / (s2 + 0.33), b = 0.45 * s2 / (s2 + 0.09);
  return rho / std::numbers::pi * (a + b * std::max(0.0, cos_phi) * std::sin(alpha) * std::tan(beta));
}

const spec::Term* model_term(const std::string& name) {
  for (spec::Profile p : spec::kProfiles)
    if (const std::vector<const spec::Term*> t = spec::find_terms(p, name); !t.empty()) return t.front();
  return nullptr;
}

}  // namespace

std::vector<ShadingConfiguration> shading_configurations(size_t n, uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto hemisphere = [&] {
    const double z = u(g), phi = 2 * std::numbers::pi * u(g), s = std::sqrt(1 - z * z);
    return Vec{s * std::cos(phi), s * std::sin(phi), z};
  };
  std::vector<ShadingConfiguration> out;
  while (out.size() < n) {
    const Vec v = hemisphere(), l = hemisphere(), h = normalized({v[0] + l[0], v[1] + l[1], v[2] + l[2]});
    const double t = 2 * std::numbers::pi * u(g);
    const Vec x{std::cos(t), std::sin(t), 0}, y{-std::sin(t), std::cos(t), 0};
    ShadingConfiguration c{};
    c.nov = v[2], c.nol = l[2], c.noh = h[2], c.voh = dot(v, h);
    c.xoh = dot(x, h), c.yoh = dot(y, h), c.xov = dot(x, v), c.xol = dot(x, l), c.yov = dot(y, v), c.yol = dot(y, l);
    c.h = h, c.x = x, c.y = y;
    c.roughness = 1.0 / 64 + (1 - 1.0 / 64) * u(g);
    c.colour = {u(g), u(g), u(g)};
    out.push_back(c);
  }
  return out;
}

std::optional<ModelValues> model_values(const spec::Term& term, const ShadingConfiguration& c,
                                        spec::Precision precision) {
  const std::string& ref = term.info.reference;
  if (ref == term.info.name) return std::nullopt;
  // A value read from a table (EnvBRDF's AB) is no function of the configuration.
  for (const spec::ParamInfo& p : term.info.params)
    if (p.semantic == spec::Semantic::Sampled) return std::nullopt;
  ModelValues v{evaluate(term, c, precision != spec::Precision::Fp32), {}};
  if (ref == "F_Fresnel without the 0.99 clamp") {
    for (double f0 : c.colour) v.model.push_back(exact_fresnel(f0, c.voh));
  } else if (ref == "Oren-Nayar qualitative model") {
    for (double rho : c.colour) v.model.push_back(oren_nayar(rho, c));
  } else if (ref == kSplitSumReference) {
    const SplitSum s = integrate_split_sum(c.roughness, c.nov, 1024);
    const bool coloured = term.info.result.width == 3;
    for (size_t k = 0; k < v.approximation.size(); ++k) v.model.push_back((coloured ? c.colour[k] : 0.04) * s.a + s.b);
  } else if (const spec::Term* m = model_term(ref)) {
    v.model = evaluate(*m, c);
  } else {
    return std::nullopt;
  }
  if (v.model.size() != v.approximation.size()) return std::nullopt;  // (a scalar model of a colour term)
  return v;
}

std::string no_model_reason(const spec::Term& term) {
  for (const spec::ParamInfo& p : term.info.params)
    if (p.semantic == spec::Semantic::Sampled)
      return fmt::format("its input {} is read from a table, no function of the shading geometry", p.name);
  const std::string& ref = term.info.reference;
  if (ref.empty()) return "no reference model in the spec";
  if (ref == term.info.name) return "the term is its own model";
  if (model_values(term, shading_configurations(1, 1).front())) return "";
  return fmt::format("its model ({}) is not computed yet", ref);
}

std::optional<ModelError> model_error(const spec::Term& term, size_t samples, uint64_t seed,
                                      spec::Precision precision) {
  ModelError e{term.info.reference};
  size_t values = 0, rels = 0;
  for (const ShadingConfiguration& c : shading_configurations(samples, seed)) {
    const std::optional<ModelValues> v = model_values(term, c, precision);
    if (!v) return std::nullopt;
    bool finite = true;
    for (size_t k = 0; k < v->model.size(); ++k)
      finite = finite && std::isfinite(v->model[k]) && std::isfinite(v->approximation[k]);
    if (!finite) continue;
    ++e.samples;
    for (size_t k = 0; k < v->model.size(); ++k) {
      const double abs = std::fabs(v->approximation[k] - v->model[k]);
      e.max_abs = std::max(e.max_abs, abs), e.mean_abs += abs, ++values;
      if (v->model[k] != 0) {
        const double rel = abs / std::fabs(v->model[k]);
        e.max_rel = std::max(e.max_rel, rel), e.mean_rel += rel, ++rels;
      }
    }
  }
  if (values) e.mean_abs /= static_cast<double>(values);
  if (rels) e.mean_rel /= static_cast<double>(rels);
  return e;
}

}  // namespace brdf::verify
