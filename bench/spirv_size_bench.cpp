// bench/spirv_size_bench.cpp — SPIR-V size of emitted vs hand-written GLSL per term, inside one compute wrapper.
//
// The terms are bench/CMakeLists.txt's BENCH_TERMS (those bench/reference ports), their parameters and
// results as the spec's registry gives them. For each term the same compute shader is built twice: once around the GLSL
// that `brdfgen emit
// --target glsl --terms T` wrote into the build dir, once around bench/reference/brdf_reference.glsl.
// Each is compiled with glslang, passed through spirv-opt's performance passes (optimize_spirv), validated,
// and its instructions counted. The claim checked: emitted <= reference (instructions in functions).
//
// Usage: bench_spirv_size [--glsl-dir DIR] [--reference FILE] [--disasm TERM]
// Exit status: 0 every term passes; 1 some emitted module is larger; 2 bad usage, I/O or compile error.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spec/registry.h"
#include "verify/device/shader_compiler.h"

namespace {

using brdf::verify::ShaderLanguage;

// One term of the ue4 profile: its name, parameter kinds ('f' float, 'v' vec3) and result kind.
struct Term {
  std::string name;
  std::string params;
  char result;
};

// The terms named in BRDFGEN_BENCH_TERMS (space-separated), in that order, from the registry; an error
// message instead when a name is not one term of the ue4 profile or a type is neither float nor float3.
std::vector<Term> bench_terms(std::string& error) {
  std::vector<Term> terms;
  std::istringstream names(BRDFGEN_BENCH_TERMS);
  for (std::string name; names >> name;) {
    const std::vector<const brdf::spec::Term*> found = brdf::spec::find_terms(brdf::spec::Profile::Ue4, name);
    if (found.size() != 1) {
      error = "BENCH_TERMS names " + name + ", which is not one term of the ue4 profile";
      return {};
    }
    auto kind = [](brdf::ir::Type t) {
      return t == brdf::ir::Type::f32() ? 'f' : t == brdf::ir::Type::f32(3) ? 'v' : '?';
    };
    Term t{name, "", kind(found[0]->info.result)};
    for (const brdf::spec::ParamInfo& p : found[0]->info.params) t.params += kind(p.type);
    if (t.result == '?' || t.params.find('?') != std::string::npos) {
      error = name + ": a parameter or the result is neither float nor float3";
      return {};
    }
    terms.push_back(std::move(t));
  }
  return terms;
}

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

// The compute wrapper: every float input in its own readonly std430 buffer (a vec3 takes three), every
// result component in its own writeonly buffer, one invocation per element, bounds-checked against a
// push-constant count. `functions` (the BRDF code) goes between the declarations and main().
std::string make_wrapper(const Term& t, const std::string& functions) {
  std::string decl, body, args;
  int binding = 0;
  auto buffer = [&](const char* access) {
    std::string b = std::to_string(binding);
    decl += "layout(std430, set = 0, binding = " + b + ") " + access + " buffer Buf" + b + " { float v[]; } buf" + b +
            ";\n";
    return "buf" + std::to_string(binding++) + ".v[bench_i]";
  };
  for (size_t p = 0; p < t.params.size(); ++p) {
    std::string var = "bench_p" + std::to_string(p);
    if (t.params[p] == 'f') {
      body += "\tfloat " + var + " = " + buffer("readonly") + ";\n";
    } else {
      std::string x = buffer("readonly"), y = buffer("readonly"), z = buffer("readonly");
      body += "\tvec3 " + var + " = vec3(" + x + ", " + y + ", " + z + ");\n";
    }
    args += (p ? ", " : "") + var;
  }
  if (t.result == 'f') {
    body += "\tfloat bench_r = " + t.name + "(" + args + ");\n";
    body += "\t" + buffer("writeonly") + " = bench_r;\n";
  } else {
    body += "\tvec3 bench_r = " + t.name + "(" + args + ");\n";
    for (const char* c : {"x", "y", "z"}) body += "\t" + buffer("writeonly") + " = bench_r." + c + ";\n";
  }
  return "#version 450\n"
         "layout(local_size_x = 64) in;\n"
         "layout(push_constant) uniform BenchPush { uint count; } bench_push;\n" +
         decl + "\n" + functions +
         "\nvoid main()\n{\n"
         "\tuint bench_i = gl_GlobalInvocationID.x;\n"
         "\tif (bench_i >= bench_push.count) return;\n" +
         body + "}\n";
}

struct Measured {
  brdf::verify::InstructionCount count;  // after optimize_spirv
  brdf::verify::InstructionCount unopt;  // glslang's output, for context only
  std::vector<uint32_t> words;
};

Measured measure(const std::string& source, const std::string& label) {
  std::vector<uint32_t> spirv = brdf::verify::compile_to_spirv(source, ShaderLanguage::Glsl, label);
  std::vector<uint32_t> opt = brdf::verify::optimize_spirv(spirv);
  if (auto err = brdf::verify::validate_spirv(opt))
    throw brdf::verify::CompileError(label + ": invalid SPIR-V: " + *err);
  return {brdf::verify::count_instructions_detailed(opt), brdf::verify::count_instructions_detailed(spirv),
          std::move(opt)};
}

}  // namespace

int main(int argc, char** argv) {
  std::string glsl_dir = BRDFGEN_BENCH_GLSL_DIR;
  std::string reference_path = BRDFGEN_BENCH_REFERENCE_GLSL;
  std::string disasm;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--glsl-dir" && i + 1 < argc) {
      glsl_dir = argv[++i];
    } else if (a == "--reference" && i + 1 < argc) {
      reference_path = argv[++i];
    } else if (a == "--disasm" && i + 1 < argc) {
      disasm = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--glsl-dir DIR] [--reference FILE] [--disasm TERM]\n", argv[0]);
      return 2;
    }
  }
  std::string error;
  const std::vector<Term> terms = bench_terms(error);
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  std::string reference;
  if (!read_file(reference_path, reference)) {
    std::fprintf(stderr, "cannot read %s\n", reference_path.c_str());
    return 2;
  }

  std::printf("SPIR-V instruction counts after optimize_spirv (spirv-opt performance passes)\n");
  std::printf(
      "(fn: instructions inside functions; all: whole module; unopt: glslang's output before\n"
      " optimization, for context only; the pass column compares optimized fn)\n");
  std::printf("%-22s %10s %10s %10s %10s %10s %10s  %s\n", "term", "emit fn", "ref fn", "emit all", "ref all",
              "emit unopt", "ref unopt", "emitted <= reference");
  int failed = 0;
  bool found_disasm = disasm.empty();
  try {
    for (const Term& t : terms) {
      std::string emitted;
      std::string path = glsl_dir + "/" + t.name + ".glsl";
      if (!read_file(path, emitted)) {
        std::fprintf(stderr, "cannot read %s (build the bench_spirv_inputs target)\n", path.c_str());
        return 2;
      }
      Measured e = measure(make_wrapper(t, emitted), t.name + " (emitted)");
      Measured r = measure(make_wrapper(t, reference), t.name + " (reference)");
      bool pass = e.count.in_functions <= r.count.in_functions;
      failed += pass ? 0 : 1;
      std::printf("%-22s %10zu %10zu %10zu %10zu %10zu %10zu  %s\n", t.name.c_str(), e.count.in_functions,
                  r.count.in_functions, e.count.total, r.count.total, e.unopt.in_functions, r.unopt.in_functions,
                  pass ? "pass" : "FAIL");
      if (disasm == t.name) {
        found_disasm = true;
        std::printf("\n---- %s emitted ----\n%s\n---- %s reference ----\n%s\n", t.name.c_str(),
                    brdf::verify::disassemble_spirv(e.words).c_str(), t.name.c_str(),
                    brdf::verify::disassemble_spirv(r.words).c_str());
      }
    }
  } catch (const brdf::verify::CompileError& err) {
    std::fprintf(stderr, "%s\n", err.what());
    return 2;
  }
  if (!found_disasm) std::fprintf(stderr, "--disasm: no term named %s in the bench list\n", disasm.c_str());
  const size_t n = terms.size();
  std::printf("%zu/%zu terms: emitted <= reference (instructions in functions)\n", n - failed, n);
  return failed ? 1 : 0;
}
