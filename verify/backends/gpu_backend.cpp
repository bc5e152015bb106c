// verify/backends/gpu_backend.cpp — emit, wrap, compile, validate and optimize one term per variant.
#include "verify/backends/gpu_backend.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "emit/emit.h"
#include "gen/ir/diagnostics.h"
#include "spec/registry.h"
#include "verify/backends/kernel_source.h"

namespace brdf::verify {

std::string GpuVariant::name() const {
  if (form == Form::ExactOp) return fmt::format("{}/exact-op", language == ShaderLanguage::Glsl ? "glsl" : "hlsl");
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
    for (ShaderLanguage l : {ShaderLanguage::Glsl, ShaderLanguage::Hlsl})
      out.push_back({l, Form::ExactOp, SpirvVariant::Emitted});
    return out;
  }();
  return v;
}

size_t variant_index(std::string_view name) {
  const auto& variants = gpu_variants();
  for (size_t v = 0; v < variants.size(); ++v)
    if (variants[v].name() == name) return v;
  throw std::out_of_range(fmt::format("no GPU variant named '{}'", name));
}

GpuPrograms compile_gpu_programs(const spec::Term& term, spec::Profile profile, const SourceMutator& mutate,
                                 bool exact_ops, spec::Precision precision) {
  auto t0 = std::chrono::steady_clock::now();
  spec::TracedModule tm = spec::trace_terms({&term});
  const ir::Function& f = tm.module.at(tm.term_functions[0]);
  const KernelShape shape = kernel_shape(f);
  GpuPrograms out;
  out.inputs = shape.inputs, out.outputs = shape.outputs;
  const std::vector<GpuVariant>& variants = gpu_variants();
  std::vector<std::vector<uint32_t>> programs;  // per variant, without debug instructions
  std::vector<uint32_t> emitted;                // the last (language, form)'s glslang output
  for (size_t k = 0; k < variants.size(); ++k) {
    const GpuVariant& v = variants[k];
    const bool glsl = v.language == ShaderLanguage::Glsl;
    const std::string name = fmt::format("{} [{}]", term.info.key(), v.name());
    if (v.form == Form::ExactOp && !exact_ops) {  // not compiled: a kernel of its own, never made
      programs.emplace_back();
      out.module_of.push_back(k);
      out.spirv.emplace_back();
      continue;
    }
    if (v.spirv == SpirvVariant::Emitted) {
      emit::EmitOptions o{glsl ? emit::Target::Glsl : emit::Target::Hlsl, profile, emit::Frame::Standalone,
                          v.form != Form::Shipped};
      o.exact_ops = v.form == Form::ExactOp;
      o.sampled_as_inputs = true;  // the kernel passes a sampled value in from its buffers
      o.precision = precision;
      std::string library = emit::emit_terms({&term}, o);
      if (mutate) library = mutate(term.info, v.language, v.form, std::move(library));
      std::string source = glsl ? glsl_kernel(library, f, precision) : hlsl_kernel(library, f, precision);
      CompileOptions co;
      co.hlsl_16bit_types = precision == spec::Precision::Fp16;
      emitted = compile_to_spirv(source, v.language, name, co);
    } else if (emitted.empty()) {
      internal_check(false) << "gpu_variants(): an optimized variant before its emitted one";
    }
    std::vector<uint32_t> spirv = v.spirv == SpirvVariant::Optimized ? optimize_spirv(emitted) : emitted;
    if (auto err = validate_spirv(spirv)) throw CompileError(fmt::format("{}: SPIR-V validation: {}", name, *err));
    programs.push_back(without_debug_instructions(spirv));
    const auto same = std::find(programs.begin(), programs.end() - 1, programs.back());
    out.module_of.push_back(static_cast<size_t>(same - programs.begin()));
    out.spirv.push_back(out.module_of.back() == k ? std::move(spirv) : std::vector<uint32_t>{});
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

GpuKernels make_gpu_kernels(VulkanContext& ctx, GpuPrograms programs, uint32_t workgroup_size) {
  auto t0 = std::chrono::steady_clock::now();
  GpuKernels out;
  out.module_of = programs.module_of;
  KernelOptions ko;
  ko.workgroup_size = workgroup_size;
  for (size_t k = 0; k < programs.spirv.size(); ++k) {
    if (out.module_of[k] != k || programs.spirv[k].empty()) {
      out.kernels.emplace_back();
      continue;
    }
    out.kernels.push_back(
        std::make_unique<ComputeKernel>(ctx, std::move(programs.spirv[k]), programs.inputs, programs.outputs, ko));
  }
  out.compile_seconds = programs.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace brdf::verify
