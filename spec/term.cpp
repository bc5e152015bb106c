// spec/term.cpp — names of families, profiles and semantics; which profiles are Unreal's; term keys and signatures.
#include "spec/term.h"

#include <algorithm>

namespace brdf::spec {

std::string_view to_string(Family f) {
  switch (f) {
    case Family::Diffuse: return "diffuse";
    case Family::Ndf: return "ndf";
    case Family::Visibility: return "visibility";
    case Family::Fresnel: return "fresnel";
    case Family::Environment: return "environment";
  }
  return "?";
}

std::string_view to_string(Variant v) {
  switch (v) {
    case Variant::Shipped: return "shipped";
    case Variant::Stable: return "stable";
  }
  return "?";
}

std::optional<Variant> parse_variant(std::string_view s) {
  for (Variant v : kVariants)
    if (to_string(v) == s) return v;
  return std::nullopt;
}

std::string_view to_string(Profile p) {
  switch (p) {
    case Profile::Ue4: return "ue4";
    case Profile::Ue5: return "ue5";
    case Profile::Gltf: return "gltf";
  }
  return "?";
}

std::string_view to_string(Precision p) {
  switch (p) {
    case Precision::Fp32: return "fp32";
    case Precision::Fp16: return "fp16";
    case Precision::Relaxed: return "relaxed";
  }
  return "?";
}

std::optional<Precision> parse_precision(std::string_view s) {
  for (Precision p : kPrecisions)
    if (to_string(p) == s) return p;
  return std::nullopt;
}

bool is_unreal(Profile p) {
  switch (p) {
    case Profile::Ue4:
    case Profile::Ue5: return true;
    case Profile::Gltf: return false;
  }
  return false;
}

std::string_view to_string(Semantic s) {
  switch (s) {
    case Semantic::Roughness: return "roughness";
    case Semantic::Alpha: return "alpha";
    case Semantic::Alpha2: return "alpha2";
    case Semantic::NoV: return "NoV";
    case Semantic::NoL: return "NoL";
    case Semantic::NoH: return "NoH";
    case Semantic::VoH: return "VoH";
    case Semantic::LoH: return "LoH";
    case Semantic::XoH: return "XoH";
    case Semantic::YoH: return "YoH";
    case Semantic::XoV: return "XoV";
    case Semantic::XoL: return "XoL";
    case Semantic::YoV: return "YoV";
    case Semantic::YoL: return "YoL";
    case Semantic::HalfVector: return "H";
    case Semantic::TangentX: return "X";
    case Semantic::TangentY: return "Y";
    case Semantic::DiffuseColor: return "diffuse colour";
    case Semantic::SpecularColor: return "specular colour";
    case Semantic::F90: return "F90";
    case Semantic::Weight: return "weight";
    case Semantic::Sampled: return "sampled";
  }
  return "?";
}

bool is_colour(Semantic s) { return s == Semantic::DiffuseColor || s == Semantic::SpecularColor || s == Semantic::F90; }

bool TermInfo::in_profile(Profile p) const { return std::find(profiles.begin(), profiles.end(), p) != profiles.end(); }

const TableSample* TermInfo::sample_of(const std::string& param) const {
  for (const TableSample& s : samples)
    if (s.param == param) return &s;
  return nullptr;
}

std::string TermInfo::key() const {
  std::vector<ir::Type> types;
  for (const ParamInfo& p : params) types.push_back(p.type);
  return ir::function_key(name, types);
}

std::string TermInfo::signature() const {
  std::string s = ir::to_string(result) + " " + name + "(";
  for (size_t i = 0; i < params.size(); ++i)
    s += (i ? ", " : "") + ir::to_string(params[i].type) + " " + params[i].name;
  return s + ")";
}

}  // namespace brdf::spec
