// verify/cpp_backend.cpp — driver generation, compilation and batch runs of the emitted C++.
#include "verify/cpp_backend.h"

#include <fmt/format.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "verify/kernel_source.h"
#include "verify/process.h"

#ifndef BRDFGEN_CXX_COMPILER
#define BRDFGEN_CXX_COMPILER "c++"
#endif

namespace brdf::verify {
namespace fs = std::filesystem;

std::string default_cxx_compiler() {
  if (const char* env = std::getenv("BRDFGEN_CXX"); env && *env) return env;
  if (fs::exists(BRDFGEN_CXX_COMPILER)) return BRDFGEN_CXX_COMPILER;
  return "c++";
}

namespace {

// The driver: `driver FN IN OUT N` reads FN's input streams (floats, SoA) from IN and writes its output
// streams to OUT.
std::string driver_source(const ir::Module& m, const std::vector<uint32_t>& fns) {
  std::string s =
      "#include \"brdf.h\"\n#include <cstdio>\n#include <cstdlib>\n#include <vector>\n\n"
      "static std::vector<float> in, out;\nstatic size_t n;\n"
      "static float I(size_t stream, size_t i) { return in[stream * n + i]; }\n\n";
  for (size_t k = 0; k < fns.size(); ++k) {
    const ir::Function& f = m.at(fns[k]);
    std::string args;
    uint32_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p) {
      int w = f.params[p].type.width;
      std::string a = w == 1 ? fmt::format("I({}, i)", stream) : fmt::format("brdf::float{}(", w);
      if (w > 1) {
        for (int c = 0; c < w; ++c) a += fmt::format("{}I({}, i)", c ? ", " : "", stream + c);
        a += ")";
      }
      stream += w;
      args += (p ? ", " : "") + a;
    }
    int w = f.result_type.width;
    s += fmt::format("static void run{}() {{\n  for (size_t i = 0; i < n; ++i) {{\n    auto r = brdf::{}({});\n", k,
                     f.name, args);
    if (w == 1) s += "    out[i] = r;\n";
    for (int c = 0; c < w && w > 1; ++c) s += fmt::format("    out[{} * n + i] = r.{};\n", c, "xyzw"[c]);
    s += "  }\n}\n";
  }
  s += "\nint main(int argc, char** argv) {\n  if (argc != 5) return 2;\n  int fn = std::atoi(argv[1]);\n"
       "  n = std::strtoull(argv[4], nullptr, 10);\n  size_t ins = 0, outs = 0;\n  switch (fn) {\n";
  for (size_t k = 0; k < fns.size(); ++k) {
    KernelShape sh = kernel_shape(m.at(fns[k]));
    s += fmt::format("    case {}: ins = {}; outs = {}; break;\n", k, sh.inputs, sh.outputs);
  }
  s += "    default: return 2;\n  }\n  in.resize(ins * n);\n  out.resize(outs * n);\n"
       "  FILE* fi = std::fopen(argv[2], \"rb\");\n"
       "  if (!fi || std::fread(in.data(), sizeof(float), in.size(), fi) != in.size()) return 3;\n"
       "  std::fclose(fi);\n  switch (fn) {\n";
  for (size_t k = 0; k < fns.size(); ++k) s += fmt::format("    case {}: run{}(); break;\n", k, k);
  s += "  }\n  FILE* fo = std::fopen(argv[3], \"wb\");\n"
       "  if (!fo || std::fwrite(out.data(), sizeof(float), out.size(), fo) != out.size()) return 4;\n"
       "  return std::fclose(fo) == 0 ? 0 : 4;\n}\n";
  return s;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw CppBackendError(fmt::format("cannot write {}", p.string()));
}

}  // namespace

CppBackend::CppBackend(const std::string& header_text, const ir::Module& module, const std::vector<uint32_t>& functions,
                       CppBackendOptions options) {
  dir_ = options.work_dir;
  if (dir_.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "brdfgen-cpp-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw CppBackendError("cannot create a temporary directory for the C++ backend");
    dir_ = tmpl;
    own_dir_ = true;
  }
  fs::create_directories(dir_);
  write_text(dir_ / "brdf.h", header_text);
  write_text(dir_ / "driver.cpp", driver_source(module, functions));
  for (uint32_t fn : functions) {
    KernelShape sh = kernel_shape(module.at(fn));
    shapes_.emplace_back(sh.inputs, sh.outputs);
  }
  exe_ = dir_ / "driver";
  std::vector<std::string> argv{options.compiler.empty() ? default_cxx_compiler() : options.compiler};
  argv.insert(argv.end(), options.flags.begin(), options.flags.end());
  argv.insert(argv.end(), {(dir_ / "driver.cpp").string(), "-o", exe_.string()});
  auto t0 = std::chrono::steady_clock::now();
  ProcessResult r = run_process(argv);
  compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.status != 0) {
    std::string first = r.output.substr(0, r.output.find('\n'));
    for (size_t at = 0; at < r.output.size();) {
      size_t end = r.output.find('\n', at);
      std::string line = r.output.substr(at, end == std::string::npos ? std::string::npos : end - at);
      if (line.find("error") != std::string::npos) {
        first = line;
        break;
      }
      if (end == std::string::npos) break;
      at = end + 1;
    }
    throw CppBackendError(fmt::format("emitted C++ does not compile ({}): {}", argv[0], first));
  }
}

CppBackend::~CppBackend() {
  if (own_dir_) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

std::vector<std::vector<float>> CppBackend::run(size_t k, const std::vector<std::vector<float>>& inputs, size_t n) {
  auto [ins, outs] = shapes_.at(k);
  if (inputs.size() != ins) throw std::invalid_argument("C++ backend: wrong number of input streams");
  {
    std::ofstream f(dir_ / "in.bin", std::ios::binary);
    for (const auto& s : inputs)
      f.write(reinterpret_cast<const char*>(s.data()), static_cast<std::streamsize>(n * sizeof(float)));
    if (!f) throw CppBackendError("C++ backend: cannot write inputs");
  }
  ProcessResult r = run_process(
      {exe_.string(), std::to_string(k), (dir_ / "in.bin").string(), (dir_ / "out.bin").string(), std::to_string(n)});
  if (r.status != 0) throw CppBackendError(fmt::format("C++ backend driver failed with status {}", r.status));
  std::vector<std::vector<float>> out(outs, std::vector<float>(n));
  std::ifstream f(dir_ / "out.bin", std::ios::binary);
  for (auto& s : out) f.read(reinterpret_cast<char*>(s.data()), static_cast<std::streamsize>(n * sizeof(float)));
  if (!f) throw CppBackendError("C++ backend: short output");
  return out;
}

}  // namespace brdf::verify
