// tests/emit/literal_folding_test.cpp — no shader front end computes a constant the IR does not: every
// float constant in the SPIR-V of every emitted GLSL and HLSL term (both profiles, plain and --precise,
// compiled as the verifier compiles them) is, bit for bit, a constant of the term's IR or the IR's float
// evaluation of one operation on such constants. glslang folds literal-only expressions in double and
// DXC evaluates HLSL literals in 64 bits, so a chain of literal operations printed as one expression
// (`21.0 / 20.0 * 0.96`) becomes a constant that no float evaluation gives.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <glslang/SPIRV/spirv.hpp>

#include <bit>
#include <map>
#include <set>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "gen/passes/dependency_closure.h"
#include "gen/passes/pass.h"
#include "spec/dsl.h"
#include "spec/registry.h"
#include "tests/support/precision_kernel.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {

// The printer's rule on its own, without the passes (which fold some literal arithmetic themselves).
Float chain(Float x) { return Float(21.0f) / 20.0f * 0.96f * x; }
Float one_op(Float x) { return Float(1.0f) / PI * x; }
Float inexact(Float x) { return exp(Float(2.0f)) * x; }

std::string emit_glsl(Float (*body)(Float), bool precise = false) {
  ir::Module m;
  uint32_t fn = dsl::trace_function(m, "f", {"x"}, body, ir::Origin::Term);
  emit::EmitOptions o{emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, precise};
  std::string file = emit::make_emitter(o.target)->emit_file({&m, {fn}, {nullptr}}, o);
  return file.substr(file.find("float f("));
}

// The bit patterns a term's SPIR-V may hold as float constants.
using Allowed = std::set<uint32_t>;

// The IR's float value of node |id| of function |fn|: evaluated as the result of a copy of the module
// in which that node is |fn|'s result (its operands are constants, so the arguments do not matter).
// In fp16 (|half|), the IR's fp16 evaluation (gen/ir/half_evaluator.h), as floats.
std::vector<float> float_value(const ir::Module& m, uint32_t fn, ir::NodeId id, bool half = false) {
  ir::Module copy;
  for (uint32_t i = 0; i < m.size(); ++i) copy.add(std::make_unique<ir::Function>(m.at(i)));
  ir::Function& f = copy.at(fn);
  f.result = id;
  f.result_type = f.graph.node(id).type;
  std::vector<float> out;
  if (half) {
    ir::Evaluator<ir::HalfOps> e(copy);
    std::vector<ir::Evaluator<ir::HalfOps>::V> args(f.params.size());
    auto r = e.run(fn, args);
    for (int c = 0; c < f.result_type.width; ++c) out.push_back(float(r.c[c]));
    return out;
  }
  ir::FloatEvaluator e(copy);
  std::vector<ir::FloatValue> args(f.params.size());
  ir::FloatValue r = e.run(fn, args);
  return {r.c.begin(), r.c.begin() + f.result_type.width};
}

void allow(Allowed& a, float v) { a.insert(std::bit_cast<uint32_t>(v)); }

// Every float constant of |term| and the functions it calls, and the float result of every operation
// whose operands are all constants; plus what the file and the spellings add: the named constants the
// file declares for every term (PI, a global constant whether this term uses it or not), 0 and 1 where
// the IR saturates (glslang spells saturate clamp(x, 0.0, 1.0)) and 1 where it takes a reciprocal
// (GLSL's 1.0 / x). The kernel wrapper adds no float constant (it indexes buffers with uints).
// In fp16 (|half|) every constant is its half value, and one operation on constants is the IR's fp16
// evaluation of it.
Allowed allowed_constants(const ir::Module& m, uint32_t term, bool half = false) {
  Allowed a;
  auto allow = [&](Allowed& set, float v) { ::allow(set, half ? round_to_half(v) : v); };
  for (uint32_t fn = 0; fn < m.size(); ++fn) {
    const ir::Graph& g = m.at(fn).graph;
    for (ir::NodeId id = 0; id < g.size(); ++id)
      if (g.node(id).op == ir::Op::Const && g.node(id).aux == 1) allow(a, g.node(id).value);
  }
  for (uint32_t fn : passes::dependency_closure(m, {term})) {
    const ir::Function& f = m.at(fn);
    for (ir::NodeId id = 0; id < f.graph.size(); ++id) {
      const ir::Node& n = f.graph.node(id);
      if (!n.type.is_float()) continue;
      if (n.op == ir::Op::Const) {
        allow(a, n.value);
        continue;
      }
      if (n.op == ir::Op::Saturate) allow(a, 0.0f), allow(a, 1.0f);
      if (n.op == ir::Op::Rcp) allow(a, 1.0f);
      if (n.op == ir::Op::Param || n.op == ir::Op::Call || n.nargs == 0) continue;
      bool on_constants = true;
      for (ir::NodeId arg : n.operands()) on_constants &= f.graph.node(arg).op == ir::Op::Const;
      if (!on_constants) continue;
      for (float v : float_value(m, fn, id, half)) allow(a, v);
    }
  }
  return a;
}

struct SpirvConstant {
  uint32_t bits;
  uint32_t width;
  spv::Op op;
};

// The float scalar constants of a module (OpConstant and OpSpecConstant of an OpTypeFloat type; the
// components of an OpConstantComposite are such constants too).
std::vector<SpirvConstant> float_constants(const std::vector<uint32_t>& words) {
  std::map<uint32_t, uint32_t> float_width;  // OpTypeFloat result id -> width
  std::vector<SpirvConstant> out;
  for (size_t at = 5; at < words.size();) {
    uint32_t count = words[at] >> spv::WordCountShift;
    auto op = static_cast<spv::Op>(words[at] & spv::OpCodeMask);
    REQUIRE_MESSAGE((count > 0 && at + count <= words.size()), "malformed SPIR-V at word " << at);
    if (op == spv::OpTypeFloat) float_width[words[at + 1]] = words[at + 2];
    if ((op == spv::OpConstant || op == spv::OpSpecConstant) && float_width.count(words[at + 1]))
      out.push_back({words[at + 3], float_width[words[at + 1]], op});
    at += count;
  }
  return out;
}

struct Variant {
  emit::Target target;
  bool precise;
  // HLSL: through glslang's legalization (spirv-opt) as the verifier runs it, or the front end's module.
  bool legalize = false;
};

// Compiles every term of |profile| in the standalone frame, wrapped in the verifier's kernel (which calls
// the term from main: glslang drops uncalled functions), and returns one line per float constant of the
// SPIR-V that is not allowed.
std::vector<std::string> foreign_constants(spec::Profile profile, Variant v) {
  auto terms = spec::terms_in_profile(profile);
  emit::EmitOptions o{v.target, profile, emit::Frame::Standalone, v.precise};
  std::string library = emit::emit_terms(terms, o);
  // The module the emitter printed: emit_terms traces the same terms and runs the same passes.
  spec::TracedModule tm = spec::trace_terms(terms);
  REQUIRE(passes::default_pipeline().run(tm.module) != passes::Status::Failure);
  const bool glsl = v.target == emit::Target::Glsl;
  std::vector<std::string> foreign;
  for (uint32_t fn : tm.term_functions) {
    const ir::Function& f = tm.module.at(fn);
    std::string name = fmt::format("{}/{}/{}{}{}", spec::to_string(profile), glsl ? "glsl" : "hlsl", f.key(),
                                   v.precise ? "/precise" : "", v.legalize ? "/legalized" : "");
    std::string src = glsl ? verify::glsl_kernel(library, f) : verify::hlsl_kernel(library, f);
    verify::CompileOptions co;
    co.hlsl_legalize = v.legalize;
    std::vector<uint32_t> spirv =
        verify::compile_to_spirv(src, glsl ? verify::ShaderLanguage::Glsl : verify::ShaderLanguage::Hlsl, name, co);
    Allowed allowed = allowed_constants(tm.module, fn);
    for (const SpirvConstant& c : float_constants(spirv)) {
      if (c.width != 32) {
        foreign.push_back(fmt::format("{}: a {}-bit float constant 0x{:x}", name, c.width, c.bits));
        continue;
      }
      if (!allowed.count(c.bits))
        foreign.push_back(fmt::format("{}: {} 0x{:08x} ({:.9g}) is no constant of the term's IR", name,
                                      c.op == spv::OpConstant ? "OpConstant" : "OpSpecConstant", c.bits,
                                      std::bit_cast<float>(c.bits)));
    }
  }
  return foreign;
}

// fp16: every term of |profile| in |target| at --precision fp16 (HLSL with 16-bit types), through the
// test's kernel (tests/support/precision_kernel.h); a 16-bit constant must be the half value of one of the
// IR's constants or the IR's fp16 result of one operation on them, and a 32-bit one (glslang's HLSL
// computes intrinsics in float) the float value of such a half.
std::vector<std::string> foreign_half_constants(spec::Profile profile, emit::Target target, bool precise,
                                                bool legalize) {
  auto terms = spec::terms_in_profile(profile);
  emit::EmitOptions o{target, profile, emit::Frame::Standalone, precise};
  o.precision = spec::Precision::Fp16;
  const std::string library = emit::emit_terms(terms, o);
  const spec::TracedModule tm = emit::prepare_terms(terms, o);
  const bool glsl = target == emit::Target::Glsl;
  const test::Language lang = glsl ? test::Language::Glsl : test::Language::Hlsl;
  std::vector<std::string> foreign;
  size_t halves = 0;
  for (uint32_t fn : tm.term_functions) {
    const ir::Function& f = tm.module.at(fn);
    std::string name = fmt::format("{}/{}/fp16/{}{}{}", spec::to_string(profile), glsl ? "glsl" : "hlsl", f.key(),
                                   precise ? "/precise" : "", legalize ? "/legalized" : "");
    verify::CompileOptions co;
    co.hlsl_legalize = legalize;
    co.hlsl_16bit_types = true;
    std::vector<uint32_t> spirv =
        verify::compile_to_spirv(test::precision_kernel(lang, library, f, spec::Precision::Fp16),
                                 glsl ? verify::ShaderLanguage::Glsl : verify::ShaderLanguage::Hlsl, name, co);
    Allowed allowed = allowed_constants(tm.module, fn, /*half=*/true);
    for (const SpirvConstant& c : float_constants(spirv)) {
      halves += c.width == 16;
      const float v = c.width == 16 ? half_to_float(static_cast<uint16_t>(c.bits)) : std::bit_cast<float>(c.bits);
      if (c.width != 16 && c.width != 32)
        foreign.push_back(fmt::format("{}: a {}-bit float constant 0x{:x}", name, c.width, c.bits));
      else if (!allowed.count(std::bit_cast<uint32_t>(v)))
        foreign.push_back(fmt::format("{}: {}-bit constant 0x{:x} ({:.9g}) is no fp16 constant of the term's IR", name,
                                      c.width, c.bits, v));
    }
  }
  if (halves < terms.size()) foreign.push_back(fmt::format("only {} 16-bit constants: not fp16 code", halves));
  return foreign;
}

void check_no_foreign_constants(spec::Profile profile, Variant v) {
  for (const std::string& line : foreign_constants(profile, v)) FAIL_CHECK(line);
}

}  // namespace

TEST_CASE("literal_folding_test: the printer breaks a chain of literal operations with a local") {
  CHECK(emit_glsl(&chain) ==
        "float f(float x)\n{\n"
        "\tfloat t0 = 21.0 / 20.0;\n"
        "\treturn t0 * 0.96 * x;\n"
        "}\n\n#endif // BRDFGEN_BRDF_GLSL\n");
  // One exact operation may fold: it reads as the one constant it is.
  CHECK(emit_glsl(&one_op).starts_with("float f(float x)\n{\n\treturn (1.0 / PI) * x;\n}"));
  // exp folded in double need not be the float library's exp: its literal operand becomes a local.
  CHECK(emit_glsl(&inexact).starts_with("float f(float x)\n{\n\tfloat t0 = 2.0;\n\treturn exp(t0) * x;\n}"));
  // Precise output breaks the chain the same way, each local precise, the returned value a local too.
  CHECK(emit_glsl(&chain, true)
            .starts_with("float f(float x)\n{\n"
                         "\tprecise float t0 = 21.0 / 20.0;\n"
                         "\tprecise float t1 = t0 * 0.96 * x;\n"
                         "\treturn t1;\n}"));
}

TEST_CASE("literal_folding_test: every float constant of the GLSL is one of the IR's") {
  for (auto p : spec::kProfiles)
    for (bool precise : {false, true}) check_no_foreign_constants(p, {emit::Target::Glsl, precise});
}

// The HLSL front end's module, plain and precise; and the precise module after glslang's legalization,
// as the verifier runs pinned HLSL: spirv-opt may fold there, but only in float and never where
// `precise` forbids rewriting. (Plain HLSL after legalization is not checked: spirv-opt rewrites
// non-precise arithmetic there, x - c to x + (-c) and x / c to x * (1 / c), the as-shipped reordering
// the verifier holds to the term's budget, which is no front end folding literals.)
TEST_CASE("literal_folding_test: every float constant of the HLSL is one of the IR's") {
  for (auto p : spec::kProfiles) {
    check_no_foreign_constants(p, {emit::Target::Hlsl, false});
    check_no_foreign_constants(p, {emit::Target::Hlsl, true});
    check_no_foreign_constants(p, {emit::Target::Hlsl, true, true});
  }
}

TEST_CASE("literal_folding_test: every float constant of the fp16 GLSL and HLSL is one of the IR's in half") {
  for (auto p : spec::kProfiles) {
    for (const std::string& line : foreign_half_constants(p, emit::Target::Glsl, false, false)) FAIL_CHECK(line);
    for (const std::string& line : foreign_half_constants(p, emit::Target::Glsl, true, false)) FAIL_CHECK(line);
    for (const std::string& line : foreign_half_constants(p, emit::Target::Hlsl, false, false)) FAIL_CHECK(line);
    for (const std::string& line : foreign_half_constants(p, emit::Target::Hlsl, true, true)) FAIL_CHECK(line);
  }
}

TEST_CASE("literal_folding_test: the check sees the term's constants, so it would see a folded one") {
  // The SPIR-V of Diffuse_Gotanda holds Unreal's fitted constants: the walk finds constants at all.
  auto terms = spec::find_terms(spec::Profile::Ue4, "Diffuse_Gotanda");
  REQUIRE(terms.size() == 1);
  std::string library =
      emit::emit_terms(terms, {emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, false});
  spec::TracedModule tm = spec::trace_terms(terms);
  std::vector<uint32_t> spirv =
      verify::compile_to_spirv(verify::glsl_kernel(library, tm.module.at(tm.term_functions[0])),
                               verify::ShaderLanguage::Glsl, "Diffuse_Gotanda");
  std::set<uint32_t> bits;
  for (const SpirvConstant& c : float_constants(spirv)) bits.insert(c.bits);
  CHECK(bits.count(std::bit_cast<uint32_t>(1.36053f)) == 1);
  CHECK(bits.count(std::bit_cast<uint32_t>(0.3726732f)) == 1);
  // ... and glslang's double folding of a literal chain is a value no float evaluation gives:
  // 21.0 / 20.0 * 0.96 folds to float(1.008) = 1.00800002, the float operations give 1.0079999.
  std::vector<uint32_t> chain = verify::compile_to_spirv(
      "#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer B { float x; };\n"
      "void main() { x = x * (21.0 / 20.0 * 0.96); }\n",
      verify::ShaderLanguage::Glsl, "chain");
  std::vector<SpirvConstant> folded = float_constants(chain);
  REQUIRE(folded.size() == 1);
  CHECK(std::bit_cast<float>(folded[0].bits) == 1.008f);
  volatile float a = 21.0f, b = 20.0f, c = 0.96f;  // evaluated in float at run time
  CHECK(std::bit_cast<float>(folded[0].bits) != a / b * c);
}
