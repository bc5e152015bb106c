// verify/gpu_backend.cpp — emit, wrap, compile, validate and optimize one term per variant.
#include "verify/gpu_backend.h"

#include <fmt/format.h>
#include <chrono>

#include "emit/emit.h"
#include "spec/registry.h"
#include "verify/kernel_source.h"

namespace brdf::verify {

std::string GpuVariant::name() const {
  return fmt::format("{}/{}/{}", language == ShaderLanguage::Glsl ? "glsl" : "hlsl",
                     form == Form::Pinned ? "pinned" : "shipped",
                     spirv == SpirvVariant::Emitted ? "emitted" : "optimized");
}

const std::vector<GpuVariant>& gpu_variants() {
  static const std::vector<GpuVariant> v = [] {
    std::vector<GpuVariant> out;
    for (ShaderLanguage l : {ShaderLanguage::Glsl, ShaderLanguage::Hlsl})
      for (Form f : {Form::Pinned, Form::Shipped})
        for (SpirvVariant s : {SpirvVariant::Emitted, SpirvVariant::Optimized}) out.push_back({l, f, s});
    return out;
  }();
  return v;
}

GpuKernels build_gpu_kernels(VulkanContext& ctx, const spec::Term& term, spec::Profile profile,
                             const SourceMutator& mutate, uint32_t workgroup_size) {
  auto t0 = std::chrono::steady_clock::now();
  spec::TracedModule tm = spec::trace_terms({&term});
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  KernelShape shape = kernel_shape(f);
  GpuKernels out;
  for (const GpuVariant& v : gpu_variants()) {
    bool glsl = v.language == ShaderLanguage::Glsl;
    emit::EmitOptions o{glsl ? emit::Target::Glsl : emit::Target::Hlsl, profile, emit::Frame::Standalone,
                        v.form == Form::Pinned};
    std::string library = emit::emit_terms({&term}, o);
    if (mutate) library = mutate(term.info, v.language, v.form, std::move(library));
    std::string source = glsl ? glsl_kernel(library, f) : hlsl_kernel(library, f);
    std::string name = fmt::format("{} [{}]", term.info.key(), v.name());
    std::vector<uint32_t> spirv = compile_to_spirv(source, v.language, name);
    if (v.spirv == SpirvVariant::Optimized) spirv = optimize_spirv(spirv);
    if (auto err = validate_spirv(spirv)) throw CompileError(fmt::format("{}: SPIR-V validation: {}", name, *err));
    KernelOptions ko;
    ko.workgroup_size = workgroup_size;
    out.kernels.push_back(std::make_unique<ComputeKernel>(ctx, std::move(spirv), shape.inputs, shape.outputs, ko));
  }
  out.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace brdf::verify
