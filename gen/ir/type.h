// gen/ir/type.h — IR value types: fp32 scalars and vectors of 2..4 components, and Bool.
#pragma once
#include <cstdint>
#include <string>

namespace brdf::ir {

enum class ScalarKind : uint8_t { F32, Bool };

struct Type {
  ScalarKind kind = ScalarKind::F32;
  uint8_t width = 1;  // 1 = scalar, 2..4 = vector

  static constexpr Type f32(uint8_t w = 1) { return {ScalarKind::F32, w}; }
  static constexpr Type boolean() { return {ScalarKind::Bool, 1}; }
  constexpr bool is_float() const { return kind == ScalarKind::F32; }
  constexpr bool is_scalar() const { return width == 1; }
  friend constexpr bool operator==(Type, Type) = default;
};

// "float", "float3", "bool": the IR's own spelling (also HLSL's).
std::string to_string(Type t);

}  // namespace brdf::ir
