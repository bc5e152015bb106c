// verify/device/shader_compiler.h — GLSL/HLSL to SPIR-V with glslang (as a library), SPIRV-Tools validation,
// optimization, disassembly, instruction counts and the workgroup-size rewrite the compute harness needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace brdf::verify {

enum class ShaderLanguage { Glsl, Hlsl };

// "GLSL" or "HLSL".
std::string_view to_string(ShaderLanguage lang);

// Every failure of this module. what() is one line, e.g.
//   "ggx_d.glsl: GLSL compile error at line 12: 'foo' : undeclared identifier"
class CompileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CompileOptions {
  // HLSL only: run glslang's SPIR-V legalization (inlining, scalar replacement, copy propagation, dead
  // code elimination; what glslangValidator and DXC do by default). HLSL that passes resources through
  // functions or locals is not valid Vulkan SPIR-V without it. Float folding in these passes respects
  // `precise` (NoContraction). GLSL is never passed through the optimizer here.
  bool hlsl_legalize = true;
  // HLSL only: glslang's hlsl_functionality1 (HLSL semantic strings as decorations). The module then
  // declares SPV_GOOGLE_hlsl_functionality1 and SPV_GOOGLE_decorate_string, which a device must enable
  // (VulkanContext::hlsl_functionality1_enabled()); turn it off for devices without them.
  bool hlsl_functionality1 = true;
  // HLSL only: 16-bit types (glslang's --hlsl-enable-16bit-types, DXC's -enable-16bit-types): half is
  // binary16 (SPIR-V Float16) instead of float. The emitted fp16 HLSL needs it.
  bool hlsl_16bit_types = false;
};

// Compiles one compute shader (entry point "main") for Vulkan 1.1 / SPIR-V 1.3 with glslang's default
// resource limits. GLSL without a #version line is compiled as 450. `name` only labels errors.
// Throws CompileError naming `name`, the language and the line of the first error.
std::vector<uint32_t> compile_to_spirv(std::string_view source, ShaderLanguage lang, std::string_view name,
                                       const CompileOptions& options = {});

// Validates for SPV_ENV_VULKAN_1_1. Returns the first validator message (newlines folded to spaces),
// or nullopt when the module is valid.
std::optional<std::string> validate_spirv(const std::vector<uint32_t>& words);

// spirv-opt's performance passes (Optimizer::RegisterPerformancePasses) for Vulkan 1.1.
// Throws CompileError when the optimizer rejects the module.
std::vector<uint32_t> optimize_spirv(const std::vector<uint32_t>& words);

// Text form with friendly names, indented like spirv-dis. Throws CompileError on a malformed module.
std::string disassemble_spirv(const std::vector<uint32_t>& words);

struct InstructionCount {
  size_t total = 0;         // every instruction after the 5-word header
  size_t in_functions = 0;  // instructions strictly between OpFunction and OpFunctionEnd
                            // (OpFunctionParameter, OpLabel and the body; a static cost measure)
};

// Walks the word stream. Throws CompileError on a truncated or malformed stream.
InstructionCount count_instructions_detailed(const std::vector<uint32_t>& words);
size_t count_instructions(const std::vector<uint32_t>& words);

// The module without its debug instructions (OpSource*, OpString, OpName, OpMemberName, OpLine, OpNoLine,
// OpModuleProcessed) and with the generator word zeroed: two modules that are equal this way are the same
// program. Throws CompileError on a truncated or malformed stream.
std::vector<uint32_t> without_debug_instructions(const std::vector<uint32_t>& words);

// Makes workgroup size x a specialization constant with SpecId `spec_id` (y and z keep the module's
// LocalSize values), so that the caller chooses it at pipeline creation.
// - GLSL `layout(local_size_x_id = 0) in;` already has that form: the module is returned unchanged.
// - glslang's HLSL front end cannot take a specialization constant in [numthreads(...)]; for such a
//   module (LocalSize execution mode, no WorkgroupSize built-in) a WorkgroupSize built-in made of
//   OpSpecConstant x (default: the LocalSize x) and constants y, z is added. The SPIR-V rule that the
//   built-in takes precedence over LocalSize makes the specialization constant the effective size.
// Throws CompileError when x is fixed another way (a constant WorkgroupSize built-in) or `spec_id`
// already names a different specialization constant.
std::vector<uint32_t> make_workgroup_size_x_specializable(const std::vector<uint32_t>& words, uint32_t spec_id = 0);

}  // namespace brdf::verify
