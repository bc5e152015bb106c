// spec/term.h — a term's metadata, kept beside its definition: name, family, citation, API profiles,
// parameters (semantic and domain), the reference model it approximates, and its precisions.
#pragma once
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gen/ir/module.h"

namespace brdf::spec {

enum class Family { Diffuse, Ndf, Visibility, Fresnel, Environment };
// The API profiles: ue4 and ue5 are Unreal's signatures (the .ush is a drop-in for BRDF.ush); gltf holds
// the profile-independent terms glTF 2.0 scenes need (TERMS.md's last term table).
enum class Profile { Ue4, Ue5, Gltf };
// Every profile, in the order the outputs list them.
inline constexpr Profile kProfiles[] = {Profile::Ue4, Profile::Ue5, Profile::Gltf};
// A precision code is emitted and verified in. Fp16 is IEEE binary16 throughout (HLSL half with 16-bit
// types, GLSL float16_t, C++ brdf::half); Relaxed is fp16 code a device may run in fp16 or in fp32 per
// operation (GLSL mediump, HLSL min16float: SPIR-V RelaxedPrecision). A term lists Fp32 and Fp16; every
// term that lists Fp16 is also emitted and verified Relaxed.
enum class Precision { Fp32, Fp16, Relaxed };
// Every precision, in the order outputs list them.
inline constexpr Precision kPrecisions[] = {Precision::Fp32, Precision::Fp16, Precision::Relaxed};

// Which evaluation of its mathematics a term is: the one its profile ships (Unreal's, glTF's: the default
// output, which promises their results), or a stable variant of such a term: the same signature and the same
// mathematics evaluated another way, stable where the shipped one is not (issue 13 item 5). Variants are
// emitted, listed, verified and reported only where asked for (`--variant stable`).
enum class Variant { Shipped, Stable };
// Every variant, in the order outputs list them.
inline constexpr Variant kVariants[] = {Variant::Shipped, Variant::Stable};

std::string_view to_string(Family f);
std::string_view to_string(Variant v);  // "shipped", "stable"
std::optional<Variant> parse_variant(std::string_view s);
std::string_view to_string(Profile p);
std::string_view to_string(Precision p);  // "fp32", "fp16", "relaxed"
std::optional<Precision> parse_precision(std::string_view s);
// Whether |p|'s signatures are Unreal's, so that its HLSL belongs inside Unreal after Common.ush.
bool is_unreal(Profile p);

// What a parameter means; the input generator derives geometric ones from sampled N, V, L, X, Y.
enum class Semantic {
  Roughness,  // perceptual roughness r
  Alpha,      // GGX alpha = r^2 (ax, ay, alpha)
  Alpha2,     // alpha^2 = r^4
  NoV,
  NoL,
  NoH,
  VoH,
  LoH,  // cosines of unit vectors
  XoH,
  YoH,
  XoV,
  XoL,
  YoV,
  YoL,  // tangent-frame projections (X = tangent, Y = bitangent)
  HalfVector,
  TangentX,
  TangentY,  // unit vectors
  // Colours in [0,1]^3, by the role a scene gives them (scene/role_ranges.h maps a glTF material onto them).
  DiffuseColor,   // the diffuse albedo (DiffuseColor)
  Weight,         // a plain scalar weight
  SpecularColor,  // the Fresnel reflectance at normal incidence (SpecularColor, F0)
  F90,            // the Fresnel reflectance at grazing incidence
  Sampled,        // a value read from a table (TermInfo::samples says which and where): EnvBRDF's AB
};
std::string_view to_string(Semantic s);
bool is_colour(Semantic s);

struct Domain {
  enum Kind { Interval, UnitVector, Color, Geometric } kind;
  float lo = 0, hi = 1;  // Interval / Geometric: the value's range (of every component of a vector)
};

// The values a term's result may take, every component (issue 13: leaving it is a "range" finding).
struct OutputRange {
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  bool operator==(const OutputRange&) const = default;
};

struct ParamInfo {
  std::string name;  // "Roughness", as Unreal spells it
  ir::Type type;
  Semantic semantic;
  Domain domain;
};

// A parameter the shader reads from a table instead of taking it (Unreal's EnvBRDF reads AB from
// PreIntegratedGF): the term's definition takes the sampled value, and the emitted HLSL and GLSL take the
// coordinates and sample the table as the function's first statement:
//   float2 AB = Texture2DSampleLevel(PreIntegratedGF, PreIntegratedGFSampler, float2(NoV, Roughness), 0.0).rg;
// In the sampled signature the coordinates take the parameter's place (preceded by the table and its
// sampler where the target passes them as parameters). The C++ target, and the verifier's kernels, take
// the sampled value as the input it is in the definition (emit/table_sample.h).
struct TableSample {
  std::string param;              // the term parameter it gives: "AB" (a float vector of channels.size())
  std::string texture;            // "PreIntegratedGF": HLSL Texture2D, GLSL sampler2D
  std::string sampler;            // "PreIntegratedGFSampler": HLSL SamplerState (GLSL samplers are combined)
  std::vector<ParamInfo> inputs;  // the scalar parameters that replace it, in signature order: Roughness, NoV
  std::vector<std::string> uv;    // the texture coordinates, each an input's name: NoV, Roughness
  std::string channels;           // the components read, as a swizzle: "rg"
  float lod = 0;                  // the mip level
};

struct TermInfo {
  std::string name;  // emitted function name: "D_GGX"
  Family family;
  std::vector<Profile> profiles;  // the API profiles whose signature this definition is
  std::string citation;           // "[Walter et al. 2007, ...]"; may be empty
  std::vector<ParamInfo> params;
  ir::Type result;
  std::string reference;  // the model it approximates (TERMS.md's last table), or empty
  OutputRange output;     // a BRDF factor is >= 0; a Fresnel reflectance lies in [0, 1]
  std::vector<Precision> precisions{Precision::Fp32, Precision::Fp16};
  // The precision Unreal spells the signature in (4.19's BRDF.ush: EnvBRDFApprox and EnvBRDFApproxNonmetal
  // take and return half). Only the Unreal frame's fp32 output reads it; on desktop Unreal, half is float.
  Precision unreal_spelling = Precision::Fp32;
  // The most ULPs the as-shipped GPU result (no `precise`, default optimizations) may differ from the
  // C++ result on inputs where the Vulkan rules define the result; CI enforces it (brdfgen verify).
  uint32_t ulp_budget = 16;
  // The parameters the shader reads from tables (EnvBRDF's AB); most terms have none.
  std::vector<TableSample> samples{};
  // A variant's kind, the name of the term it is a variant of (the same profiles, parameters and result;
  // empty for a shipped term) and why it is stable where that term is not (emitted above the function).
  Variant variant = Variant::Shipped;
  std::string variant_of{};
  std::string variant_reason{};

  bool in_profile(Profile p) const;
  std::string key() const;        // "D_GGX(float,float)"
  std::string signature() const;  // "float D_GGX(float Roughness, float NoH)"
  // The table sample that gives parameter |param|; nullptr where the function takes it.
  const TableSample* sample_of(const std::string& param) const;
};

// A term: metadata plus the traced definition. trace(module) records it and returns its function index.
struct Term {
  TermInfo info;
  std::function<uint32_t(ir::Module&)> trace;
};

}  // namespace brdf::spec
