// verify/device/shader_compiler.cpp — glslang compilation, SPIRV-Tools validate/optimize/disassemble, and the
// SPIR-V word-stream walks (instruction counts, workgroup-size specialization rewrite).
#include "verify/device/shader_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <mutex>

namespace brdf::verify {
namespace {

void init_glslang_once() {
  static std::once_flag flag;
  std::call_once(flag, [] { glslang::InitializeProcess(); });
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

// glslang writes "ERROR: <string>:<line>: <message>" (or "ERROR: <message>" for link errors).
std::string first_error(std::string_view name, ShaderLanguage lang, std::string_view log) {
  std::string_view first;
  for (size_t pos = 0; pos < log.size();) {
    size_t end = log.find('\n', pos);
    if (end == std::string_view::npos) end = log.size();
    std::string_view line = log.substr(pos, end - pos);
    if (line.starts_with("ERROR: ")) {
      first = line.substr(7);
      break;
    }
    pos = end + 1;
  }
  if (first.empty()) {  // no tagged error: report the log's first non-empty line
    std::string_view rest = log.substr(0, log.find('\n'));
    first = rest.empty() ? std::string_view("unknown error") : rest;
  }
  // "<string number>:<line>: message"
  size_t c1 = first.find(':');
  size_t c2 = c1 == std::string_view::npos ? c1 : first.find(':', c1 + 1);
  auto all_digits = [](std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (c2 != std::string_view::npos && all_digits(first.substr(0, c1)) &&
      all_digits(first.substr(c1 + 1, c2 - c1 - 1))) {
    std::string_view line_no = first.substr(c1 + 1, c2 - c1 - 1);
    std::string_view message = first.substr(c2 + 1);
    while (!message.empty() && message.front() == ' ') message.remove_prefix(1);
    return fmt::format("{}: {} compile error at line {}: {}", name, to_string(lang), line_no,
                       one_line(std::string(message)));
  }
  return fmt::format("{}: {} compile error: {}", name, to_string(lang), one_line(std::string(first)));
}

struct Instruction {
  size_t pos;  // index of the first word
  uint32_t words;
  uint32_t opcode;
};

constexpr uint32_t kMagic = spv::MagicNumber;

// An instruction's first word: its word count and opcode.
constexpr uint32_t first_word(uint32_t count, spv::Op op) { return count << spv::WordCountShift | op; }

std::vector<Instruction> parse_instructions(const std::vector<uint32_t>& words) {
  if (words.size() < 5 || words[0] != kMagic)
    throw CompileError(
        fmt::format("malformed SPIR-V: {} words, magic {:#010x}", words.size(), words.empty() ? 0u : words[0]));
  std::vector<Instruction> out;
  for (size_t pos = 5; pos < words.size();) {
    uint32_t count = words[pos] >> spv::WordCountShift;
    if (count == 0 || pos + count > words.size())
      throw CompileError(fmt::format("malformed SPIR-V: bad instruction word count {} at word {}", count, pos));
    out.push_back({pos, count, words[pos] & spv::OpCodeMask});
    pos += count;
  }
  return out;
}

// Opcodes that come before the types/constants/globals section (SPIR-V logical layout 2.4).
bool is_preamble(uint32_t op) {
  switch (op) {
    case spv::OpSourceContinued:
    case spv::OpSource:
    case spv::OpSourceExtension:
    case spv::OpName:
    case spv::OpMemberName:
    case spv::OpString:
    case spv::OpExtension:
    case spv::OpExtInstImport:
    case spv::OpMemoryModel:
    case spv::OpEntryPoint:
    case spv::OpExecutionMode:
    case spv::OpCapability:
    case spv::OpDecorate:
    case spv::OpMemberDecorate:
    case spv::OpDecorationGroup:
    case spv::OpGroupDecorate:
    case spv::OpGroupMemberDecorate:
    case spv::OpModuleProcessed:
    case spv::OpExecutionModeId:
    case spv::OpDecorateId:
    case spv::OpDecorateString:
    case spv::OpMemberDecorateString: return true;
    default: return false;
  }
}

}  // namespace

std::string_view to_string(ShaderLanguage lang) { return lang == ShaderLanguage::Glsl ? "GLSL" : "HLSL"; }

std::vector<uint32_t> compile_to_spirv(std::string_view source, ShaderLanguage lang, std::string_view name,
                                       const CompileOptions& options) {
  init_glslang_once();
  const bool hlsl = lang == ShaderLanguage::Hlsl;
  glslang::TShader shader(EShLangCompute);
  const char* text = source.data();
  const int length = static_cast<int>(source.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEntryPoint("main");
  shader.setSourceEntryPoint("main");
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan,
                     100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  if (hlsl && options.hlsl_functionality1) shader.setEnvTargetHlslFunctionality1();
  auto messages =
      static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules | (hlsl ? EShMsgReadHlsl : EShMsgDefault) |
                               (hlsl && options.hlsl_16bit_types ? EShMsgHlslEnable16BitTypes : EShMsgDefault));

  if (!shader.parse(GetDefaultResources(), hlsl ? 100 : 450, false, messages))
    throw CompileError(first_error(name, lang, shader.getInfoLog()));
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throw CompileError(first_error(name, lang, program.getInfoLog()));

  glslang::SpvOptions spv_options;
  spv_options.disableOptimizer = !(hlsl && options.hlsl_legalize);
  spv::SpvBuildLogger logger;
  std::vector<uint32_t> spirv;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv, &logger, &spv_options);
  if (spirv.empty())
    throw CompileError(
        fmt::format("{}: {} SPIR-V generation failed: {}", name, to_string(lang), one_line(logger.getAllMessages())));
  return spirv;
}

std::optional<std::string> validate_spirv(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
  std::optional<std::string> first;
  tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* msg) {
    if (!first && level <= SPV_MSG_ERROR) first = one_line(msg);
  });
  if (tools.Validate(words)) return std::nullopt;
  return first ? first : std::optional<std::string>("invalid SPIR-V (no validator message)");
}

std::vector<uint32_t> optimize_spirv(const std::vector<uint32_t>& words) {
  spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_1);
  std::string first;
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* msg) {
    if (first.empty() && level <= SPV_MSG_ERROR) first = one_line(msg);
  });
  optimizer.RegisterPerformancePasses();
  std::vector<uint32_t> out;
  if (!optimizer.Run(words.data(), words.size(), &out))
    throw CompileError("spirv-opt failed: " + (first.empty() ? std::string("no message") : first));
  return out;
}

std::string disassemble_spirv(const std::vector<uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
  std::string first;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&, const char* msg) {
    if (first.empty()) first = one_line(msg);
  });
  std::string text;
  if (!tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    throw CompileError("SPIR-V disassembly failed: " + first);
  return text;
}

InstructionCount count_instructions_detailed(const std::vector<uint32_t>& words) {
  InstructionCount count;
  bool inside = false;
  for (const Instruction& insn : parse_instructions(words)) {
    ++count.total;
    if (insn.opcode == spv::OpFunction) {
      inside = true;
    } else if (insn.opcode == spv::OpFunctionEnd) {
      inside = false;
    } else if (inside) {
      ++count.in_functions;
    }
  }
  return count;
}

size_t count_instructions(const std::vector<uint32_t>& words) { return count_instructions_detailed(words).total; }

std::vector<uint32_t> without_debug_instructions(const std::vector<uint32_t>& words) {
  const std::vector<Instruction> insns = parse_instructions(words);
  std::vector<uint32_t> out(words.begin(), words.begin() + 5);
  out[2] = 0;  // the generator
  for (const Instruction& insn : insns) {
    switch (insn.opcode) {
      case spv::OpSourceContinued:
      case spv::OpSource:
      case spv::OpSourceExtension:
      case spv::OpName:
      case spv::OpMemberName:
      case spv::OpString:
      case spv::OpLine:
      case spv::OpNoLine:
      case spv::OpModuleProcessed: continue;  // debug
      default: out.insert(out.end(), words.begin() + insn.pos, words.begin() + insn.pos + insn.words);
    }
  }
  return out;
}

std::vector<uint32_t> make_workgroup_size_x_specializable(const std::vector<uint32_t>& words, uint32_t spec_id) {
  const std::vector<Instruction> insns = parse_instructions(words);
  uint32_t uint_id = 0, uvec3_id = 0, builtin_id = 0;
  std::optional<std::array<uint32_t, 3>> local_size;
  std::map<uint32_t, uint32_t> spec_ids;                         // target id -> SpecId
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> composites;  // id -> (opcode, first constituent)
  size_t globals_begin = words.size(), functions_begin = words.size();
  for (const Instruction& insn : insns) {
    const uint32_t* w = &words[insn.pos];
    auto arg = [&](uint32_t i) { return i < insn.words ? w[i] : 0u; };
    const uint32_t op = insn.opcode;
    if (op == spv::OpExecutionMode && arg(2) == spv::ExecutionModeLocalSize && insn.words >= 6)
      local_size = {{w[3], w[4], w[5]}};
    if (op == spv::OpDecorate && arg(2) == spv::DecorationBuiltIn && arg(3) == spv::BuiltInWorkgroupSize)
      builtin_id = arg(1);
    if (op == spv::OpDecorate && arg(2) == spv::DecorationSpecId) spec_ids[arg(1)] = arg(3);
    if (op == spv::OpTypeInt && arg(2) == 32 && arg(3) == 0 && uint_id == 0) uint_id = arg(1);  // 32-bit unsigned
    if (op == spv::OpTypeVector && uint_id != 0 && arg(2) == uint_id && arg(3) == 3 && uvec3_id == 0) uvec3_id = arg(1);
    if ((op == spv::OpConstantComposite || op == spv::OpSpecConstantComposite) && insn.words >= 4)
      composites[arg(2)] = {op, arg(3)};
    if (globals_begin == words.size() && !is_preamble(op)) globals_begin = insn.pos;
    if (op == spv::OpFunction && functions_begin == words.size()) functions_begin = insn.pos;
  }
  if (builtin_id != 0) {
    auto it = composites.find(builtin_id);
    if (it != composites.end() && it->second.first == spv::OpSpecConstantComposite) {
      auto spec = spec_ids.find(it->second.second);
      if (spec != spec_ids.end() && spec->second == spec_id) return words;
    }
    throw CompileError(
        fmt::format("workgroup size x is not specialization constant {}: the module fixes it "
                    "with a WorkgroupSize built-in",
                    spec_id));
  }
  if (!local_size) throw CompileError("SPIR-V module has no LocalSize execution mode (not a compute shader?)");
  for (const auto& [target, id] : spec_ids)
    if (id == spec_id)
      throw CompileError(
          fmt::format("specialization constant {} is already used by %{}; it is reserved for "
                      "the workgroup size x",
                      spec_id, target));

  uint32_t bound = words[3];
  std::vector<uint32_t> globals;
  if (uint_id == 0) {
    uint_id = bound++;
    globals.insert(globals.end(), {first_word(4, spv::OpTypeInt), uint_id, 32u, 0u});  // 32-bit unsigned
  }
  if (uvec3_id == 0) {
    uvec3_id = bound++;
    globals.insert(globals.end(), {first_word(4, spv::OpTypeVector), uvec3_id, uint_id, 3u});
  }
  const uint32_t x = bound++, y = bound++, z = bound++, size = bound++;
  globals.insert(globals.end(), {first_word(4, spv::OpSpecConstant), uint_id, x, (*local_size)[0]});
  globals.insert(globals.end(), {first_word(4, spv::OpConstant), uint_id, y, (*local_size)[1]});
  globals.insert(globals.end(), {first_word(4, spv::OpConstant), uint_id, z, (*local_size)[2]});
  globals.insert(globals.end(), {first_word(6, spv::OpSpecConstantComposite), uvec3_id, size, x, y, z});
  const std::vector<uint32_t> decorations = {
      first_word(4, spv::OpDecorate), x,    spv::DecorationSpecId,  spec_id,
      first_word(4, spv::OpDecorate), size, spv::DecorationBuiltIn, spv::BuiltInWorkgroupSize};

  std::vector<uint32_t> out(words.begin(), words.begin() + static_cast<std::ptrdiff_t>(globals_begin));
  out.insert(out.end(), decorations.begin(), decorations.end());
  out.insert(out.end(), words.begin() + static_cast<std::ptrdiff_t>(globals_begin),
             words.begin() + static_cast<std::ptrdiff_t>(functions_begin));
  out.insert(out.end(), globals.begin(), globals.end());
  out.insert(out.end(), words.begin() + static_cast<std::ptrdiff_t>(functions_begin), words.end());
  out[3] = bound;
  return out;
}

}  // namespace brdf::verify
