// verify/backends/kernel_source.h — wraps one emitted function in a compute shader over structure-of-arrays
// float buffers, in the interface verify/device/compute_harness.h documents: each parameter component is one
// input stream (a float3 takes three), each result component one output stream.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "emit/table_sample.h"
#include "gen/ir/module.h"
#include "spec/term.h"

namespace brdf::verify {

struct KernelShape {
  uint32_t inputs = 0;   // float streams in
  uint32_t outputs = 0;  // float streams out
};
KernelShape kernel_shape(const ir::Function& f);

// A GLSL 450 compute shader: #version, then |library| (an emitted GLSL include), then main() calling |f|.
// fp16: the buffers stay float; the kernel enables GL_EXT_shader_explicit_arithmetic_types_float16 before
// the library (the emitted file's banner asks the includer to), converts each input to float16_t (exact:
// the inputs are half values) and the result back to float. Relaxed (and fp32) pass floats. The function
// is called by its name in the file of that precision (CLikeEmitter::function_name: D_GGX_relaxed in GLSL).
std::string glsl_kernel(std::string_view library, const ir::Function& f,
                        spec::Precision precision = spec::Precision::Fp32);
// An HLSL compute shader for glslang's HLSL front end: |library| (an emitted .ush, after any fixture the
// caller prepends), then main() calling |f|. fp16: inputs converted to half, the result to float
// (compile with CompileOptions::hlsl_16bit_types).
std::string hlsl_kernel(std::string_view library, const ir::Function& f,
                        spec::Precision precision = spec::Precision::Fp32);

// The same wrappers calling |f| with the parameters its emitted text has (emit::emitted_signature): the
// values take the streams in turn, and each table passed in (texture, sampler) is a resource of the
// kernel, bound after the buffers. Such kernels compile and validate; the compute harness binds no
// textures, so the verifier runs the sampled-as-inputs form (EmitOptions::sampled_as_inputs).
std::string glsl_kernel(std::string_view library, const ir::Function& f, const std::vector<emit::EmittedParam>& params,
                        spec::Precision precision = spec::Precision::Fp32);
std::string hlsl_kernel(std::string_view library, const ir::Function& f, const std::vector<emit::EmittedParam>& params,
                        spec::Precision precision = spec::Precision::Fp32);

}  // namespace brdf::verify
