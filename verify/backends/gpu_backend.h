// verify/backends/gpu_backend.h — one term on the GPU in every variant the verifier compares: GLSL and HLSL, each
// pinned (--precise) and as shipped, each as emitted and after the SPIR-V performance passes; and each in
// exact-op mode (emit::EmitOptions::exact_ops, pinned, emitted SPIR-V only: see gpu_variants()).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"

namespace brdf::verify {

// Pinned: `precise`; Shipped: as engines ship it; ExactOp: pinned, with the inexact ops replaced by the
// software helpers of spec/exact_ops.h (held to the C++ of the same emission bit for bit).
enum class Form { Pinned, Shipped, ExactOp };
enum class SpirvVariant { Emitted, Optimized };

struct GpuVariant {
  ShaderLanguage language;
  Form form;
  SpirvVariant spirv;
  std::string name() const;  // "glsl/pinned/emitted"; "glsl/exact-op"
};
// The ten variants, in report order: the eight of {glsl, hlsl} × {pinned, shipped} × {emitted, optimized},
// then glsl/exact-op and hlsl/exact-op. Exact-op runs only the emitted SPIR-V: its helpers are written for
// `precise` (NoContraction), which spirv-opt's performance passes keep, so the optimized program would
// be held to the same bits at the cost of another compile and dispatch per language.
const std::vector<GpuVariant>& gpu_variants();
// The index in gpu_variants() of the variant named |name| ("hlsl/pinned/emitted"); throws
// std::out_of_range naming it when there is none.
size_t variant_index(std::string_view name);

// Rewrites an emitted library before it is wrapped (fault injection in tests); identity by default.
using SourceMutator = std::function<std::string(const spec::TermInfo&, ShaderLanguage, Form, std::string)>;

// One kernel per distinct program. A variant whose SPIR-V equals an earlier variant's once debug
// instructions are removed (without_debug_instructions) runs that variant's kernel: the same program
// gives the same results, so it is dispatched once. With HLSL this is common: glslang's legalization is
// spirv-opt already, and the performance passes often change nothing more.
struct GpuKernels {
  std::vector<std::unique_ptr<ComputeKernel>> kernels;  // parallel to gpu_variants(); null where shared
  std::vector<size_t> module_of;                        // per variant: the variant whose kernel it runs
  double compile_seconds = 0;                           // emit + glslang + validation + spirv-opt + pipelines

  ComputeKernel& kernel(size_t variant) { return *kernels[module_of[variant]]; }
};

// The part of a term's kernels that needs no device, so another thread may do it: every variant's
// validated SPIR-V (glslang runs once per language and form; the optimized variant is spirv-opt of the
// emitted one) and which earlier variant's program each one is.
struct GpuPrograms {
  std::vector<std::vector<uint32_t>> spirv;  // parallel to gpu_variants(); empty where shared
  std::vector<size_t> module_of;
  uint32_t inputs = 0, outputs = 0;  // the kernels' stream counts
  double seconds = 0;                // emit + glslang + validation + spirv-opt
};
// Throws CompileError naming the term, the backend and the line. Without |exact_ops| the exact-op
// variants are not compiled (their spirv is empty, and make_gpu_kernels makes no kernel for them).
// |precision|: the emission's (EmitOptions::precision) and the kernel wrapper's (kernel_source.h).
GpuPrograms compile_gpu_programs(const spec::Term& term, spec::Profile profile, const SourceMutator& mutate,
                                 bool exact_ops = true, spec::Precision precision = spec::Precision::Fp32);
// The kernels of compiled programs (lavapipe compiles each at its first dispatch); none for a variant
// whose program was not compiled.
GpuKernels make_gpu_kernels(VulkanContext& ctx, GpuPrograms programs, uint32_t workgroup_size);

}  // namespace brdf::verify
