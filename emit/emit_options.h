// emit/emit_options.h — what to emit: target language, API profile, HLSL frame, precise mode.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "spec/term.h"

namespace brdf::emit {

enum class Target { Hlsl, Glsl, Cpp };
// HLSL only: |Unreal| uses Common.ush's helpers and PI and defines none of them; |Standalone| brings its
// own prelude. GLSL and C++ files are always self-contained.
enum class Frame { Unreal, Standalone };

struct EmitOptions {
  Target target = Target::Hlsl;
  spec::Profile profile = spec::Profile::Ue4;
  Frame frame = Frame::Unreal;
  bool precise = false;  // every arithmetic result `precise` (HLSL, GLSL): no reordering or contraction
  // Exact-op mode (gen/passes/exact_op_pass.h): pow, exp, exp2, log, log2 and rsqrt become the software
  // helpers of spec/exact_ops.h, emitted alike for every target, and the composites are spelled out.
  // HLSL and GLSL keep the as-shipped expressions (what a compiler folds there, it folds here too) with
  // every local `precise` (the helpers' rounding tricks must not be reassociated); |precise| is ignored.
  // Unreal's helpers (Pow5, ClampedPow, ...) become the file's own, prefixed Exact (ExactPow5), in every
  // frame: Unreal's are not precise, and its ClampedPow calls the native pow.
  bool exact_ops = false;
  // The arithmetic's precision: fp32 (float), fp16 (HLSL half with 16-bit types, GLSL float16_t, C++
  // brdf::half) or relaxed (GLSL mediump, HLSL min16float; not C++).
  spec::Precision precision = spec::Precision::Fp32;
};

std::string_view to_string(Target t);
std::string_view to_string(Frame f);
std::optional<Target> parse_target(std::string_view s);
std::optional<Frame> parse_frame(std::string_view s);
std::optional<spec::Profile> parse_profile(std::string_view s);
// The HLSL frame |p|'s output gets unless one is asked for: unreal for Unreal's profiles, standalone for
// the others (gltf's terms are not Unreal's: nothing says they sit beside Common.ush).
Frame default_frame(spec::Profile p);
// The conventional file extension: "ush", "glsl", "h".
std::string_view file_extension(Target t);
// The file a directory output gets: "brdf.ush" in fp32, "brdf_fp16.ush", "brdf_relaxed.glsl" otherwise.
std::string file_name(Target t, spec::Precision p);

}  // namespace brdf::emit
