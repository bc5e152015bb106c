// tests/verify/pinned_bit_exact_test.cpp — on lavapipe, the pinned form (--precise) of every term built
// only from + - * /, sqrt, rcp, min, max, clamp, saturate, abs, select and comparisons (chosen from the IR,
// not by name) gives the compiled C++'s results bit for bit, in GLSL and HLSL, as emitted and optimized.
// Inputs are the usual random and edge values with -0 replaced by +0 (see below).
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "emit/emit.h"
#include "gen/passes/dependency_closure.h"
#include "spec/registry.h"
#include "tests/support/test_support.h"
#include "verify/backends/cpp_backend.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;

namespace {

// Whether every op the function (and its helpers) uses is correctly rounded on lavapipe.
bool exact_ops_only(const ir::Module& m, uint32_t fn) {
  for (uint32_t f : passes::dependency_closure(m, {fn})) {
    const ir::Graph& g = m.at(f).graph;
    for (ir::NodeId id = 0; id < g.size(); ++id) switch (g.node(id).op) {
        case ir::Op::Pow:
        case ir::Op::Exp:
        case ir::Op::Exp2:
        case ir::Op::Log:
        case ir::Op::Log2:
        case ir::Op::Rsqrt:
        case ir::Op::Normalize:
        case ir::Op::Lerp:  // GLSL's mix is x*(1-a) + y*a, the C++ lerp a + (b-a)*t
        case ir::Op::Dot:
        case ir::Op::Length: return false;
        default: break;
      }
  }
  return true;
}

}  // namespace

TEST_CASE("pinned_bit_exact_test: exactly rounded terms match the C++ bit for bit on lavapipe") {
  constexpr size_t kSamples = 1 << 14;
  verify::VulkanContext ctx(verify::DeviceSelector::lavapipe(), /*enable_validation=*/true);
  size_t checked = 0;
  for (auto profile : spec::kProfiles) {
    auto terms = spec::terms_in_profile(profile);
    spec::TracedModule tm = spec::trace_terms(terms);
    std::string header = emit::emit_terms(terms, {emit::Target::Cpp, profile, emit::Frame::Standalone, false});
    // As the verifier runs them: a term that samples a table (EnvBRDF) takes the sampled value from a buffer.
    emit::EmitOptions glsl_options{emit::Target::Glsl, profile, emit::Frame::Standalone, true};
    glsl_options.sampled_as_inputs = true;
    emit::EmitOptions hlsl_options = glsl_options;
    hlsl_options.target = emit::Target::Hlsl;
    std::string glsl = emit::emit_terms(terms, glsl_options);
    std::string hlsl = emit::emit_terms(terms, hlsl_options);
    verify::CppBackend cpp(header, tm.module, tm.term_functions);
    for (size_t k = 0; k < terms.size(); ++k) {
      const ir::Function& f = tm.module.at(tm.term_functions[k]);
      if (!exact_ops_only(tm.module, tm.term_functions[k])) continue;
      // Signed zeros aside: Vulkan leaves the sign of a zero from min/max/clamp open, and lavapipe's
      // max(-0, +0) and clamp(-0, 0, 1) differ from IEEE C++ (then 1/(4*max(NoL, NoV)) is +inf vs -inf).
      auto inputs = test::random_streams(terms[k]->info, kSamples, 99 + k);
      for (auto& stream : inputs)
        for (float& x : stream)
          if (x == 0) x = 0.0f;
      auto expected = cpp.run(k, inputs, kSamples);
      verify::KernelShape shape = verify::kernel_shape(f);
      for (bool use_glsl : {true, false}) {
        std::string src = use_glsl ? verify::glsl_kernel(glsl, f) : verify::hlsl_kernel(hlsl, f);
        auto lang = use_glsl ? verify::ShaderLanguage::Glsl : verify::ShaderLanguage::Hlsl;
        auto spirv = verify::compile_to_spirv(src, lang, f.name);
        for (bool optimized : {false, true}) {
          std::string what = fmt::format("{} {} {}{}", spec::to_string(profile), f.key(), use_glsl ? "GLSL" : "HLSL",
                                         optimized ? " optimized" : "");
          CAPTURE(what);
          verify::ComputeKernel kernel(ctx, optimized ? verify::optimize_spirv(spirv) : spirv, shape.inputs,
                                       shape.outputs);
          auto got = kernel.run(inputs, kSamples);
          size_t bad = 0;
          for (size_t c = 0; c < got.size(); ++c)
            for (size_t i = 0; i < kSamples; ++i)
              if (!test::same_bits(got[c][i], expected[c][i]) && bad++ == 0)
                MESSAGE(what << " element " << i << " component " << c << ": GPU " << got[c][i] << " C++ "
                             << expected[c][i]);
          CHECK(bad == 0);
          ++checked;
        }
      }
    }
  }
  MESSAGE("checked " << checked << " term x language x SPIR-V variants");
  CHECK(checked > 40);
  CHECK(ctx.validation_messages().empty());
}
