// emit/table_sample.h — how a term that reads a parameter from a table (spec::TableSample) is printed:
// the signature each target gives it, the table's file-scope declarations, and the sample statement that
// opens its body. A target that samples (HLSL, GLSL) takes the coordinates; one that does not (C++), or
// any target with EmitOptions::sampled_as_inputs, takes the sampled value as the definition's input.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "gen/ir/type.h"

namespace brdf::emit {

// How a target spells a table and its sample; {texture}, {sampler}, {uv} and {lod} in |sample| are the
// table's names, the coordinates' vector and the mip level's literal.
struct TableSpelling {
  std::string_view texture_type;  // "Texture2D", "sampler2D"
  std::string_view sampler_type;  // "SamplerState"; empty where the texture is a combined sampler (GLSL)
  std::string_view sample;        // "Texture2DSampleLevel({texture}, {sampler}, {uv}, {lod})"
  bool file_scope = false;        // the table is declared at file scope (Unreal's frame), not passed in
};

// One parameter of an emitted function: a value, or a table (its texture or its sampler).
struct EmittedParam {
  enum Kind { Value, Texture, Sampler } kind = Value;
  std::string name;
  ir::Type type;          // Value: its type
  std::string type_name;  // Texture, Sampler: the target's spelling ("Texture2D", "sampler2D")
};

}  // namespace brdf::emit
