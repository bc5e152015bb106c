// verify/backends/cpp_backend.cpp — driver generation, compilation and batch runs of the emitted C++.
#include "verify/backends/cpp_backend.h"

#include <fmt/format.h>
#include <sys/mman.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "emit/emit.h"
#include "verify/backends/kernel_source.h"
#include "verify/backends/process.h"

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

// The driver: `driver FD` maps the shared memory file FD and answers requests "FN N BYTES OUT" on stdin,
// one per line: FN's N-element input streams (floats, SoA) are at the start of the first BYTES of FD, its
// output streams from float OUT on (after the inputs, and after earlier requests' outputs when several
// functions of one signature run on the same inputs); it replies "ok" on stdout. It stays up for the whole run, so a
// term costs no process start and no file copies.
std::string driver_source(const std::vector<CppUnit>& units) {
  std::string s = "#include \"brdf.h\"\n";
  for (size_t u = 1; u < units.size(); ++u)
    s += fmt::format("namespace {} {{\n#include \"brdf{}.h\"\n}}  // namespace {}\n", units[u].wrap, u, units[u].wrap);
  s += "#include <sys/mman.h>\n#include <cstdio>\n#include <cstdlib>\n\n"
       "static const float* in;\nstatic float* out;\nstatic size_t n;\n"
       "static float I(size_t stream, size_t i) { return in[stream * n + i]; }\n\n";
  struct Called {
    const ir::Function* f;
    std::string ns;  // its namespace prefix
    spec::Precision precision;
  };
  std::vector<Called> fns;
  for (const CppUnit& u : units)
    for (uint32_t fn : u.functions)
      fns.push_back({&u.module->at(fn), u.wrap.empty() ? "" : u.wrap + "::", u.precision});
  const std::unique_ptr<emit::CLikeEmitter> cpp = emit::make_emitter(emit::Target::Cpp);
  for (size_t k = 0; k < fns.size(); ++k) {
    const ir::Function& f = *fns[k].f;
    const std::string ns = fns[k].ns + "brdf::";
    const bool half = fns[k].precision == spec::Precision::Fp16;
    // One input element: I(s, i) in fp32, brdf::half(I(s, i)) in fp16; a result component: r or float(r).
    auto in = [&](uint32_t s) { return half ? fmt::format("{}half(I({}, i))", ns, s) : fmt::format("I({}, i)", s); };
    auto result = [&](std::string r) { return half ? "float(" + r + ")" : r; };
    std::string args;
    uint32_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p) {
      int w = f.params[p].type.width;
      std::string a = w == 1 ? in(stream) : fmt::format("{}{}{}(", ns, half ? "half" : "float", w);
      if (w > 1) {
        for (int c = 0; c < w; ++c) a += (c ? ", " : "") + in(stream + c);
        a += ")";
      }
      stream += w;
      args += (p ? ", " : "") + a;
    }
    int w = f.result_type.width;
    s += fmt::format("static void run{}() {{\n  for (size_t i = 0; i < n; ++i) {{\n    auto r = {}{}({});\n", k, ns,
                     cpp->emitted_name(f, fns[k].precision), args);
    if (w == 1) s += fmt::format("    out[i] = {};\n", result("r"));
    for (int c = 0; c < w && w > 1; ++c)
      s += fmt::format("    out[{} * n + i] = {};\n", c, result(fmt::format("r.{}", "xyzw"[c])));
    s += "  }\n}\n";
  }
  s += "\nint main(int argc, char** argv) {\n  if (argc != 2) return 2;\n  const int fd = std::atoi(argv[1]);\n"
       "  void* map = MAP_FAILED;\n  size_t mapped = 0, count = 0, bytes = 0, at = 0;\n  unsigned fn = 0;\n"
       "  while (std::scanf(\"%u %zu %zu %zu\", &fn, &count, &bytes, &at) == 4) {\n"
       "    if (bytes != mapped) {\n      if (map != MAP_FAILED) munmap(map, mapped);\n"
       "      map = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_POPULATE, fd, 0);\n"
       "      if (map == MAP_FAILED) return 3;\n      mapped = bytes;\n    }\n"
       "    size_t ins = 0;\n    switch (fn) {\n";
  for (size_t k = 0; k < fns.size(); ++k) {
    KernelShape sh = kernel_shape(*fns[k].f);
    s += fmt::format("      case {}: ins = {}; break;\n", k, sh.inputs);
  }
  s += "      default: return 2;\n    }\n    n = count;\n    in = static_cast<const float*>(map);\n"
       "    if (at < ins * n) return 2;\n    out = static_cast<float*>(map) + at;\n    switch (fn) {\n";
  for (size_t k = 0; k < fns.size(); ++k) s += fmt::format("      case {}: run{}(); break;\n", k, k);
  s += "    }\n    std::printf(\"ok\\n\");\n    std::fflush(stdout);\n  }\n  return 0;\n}\n";
  return s;
}

// The file's contents; empty when it cannot be read.
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw CppBackendError(fmt::format("cannot write {}", p.string()));
}

}  // namespace

CppBackend::CppBackend(const std::string& header_text, const ir::Module& module, const std::vector<uint32_t>& functions,
                       CppBackendOptions options)
    : CppBackend(std::vector<CppUnit>{{header_text, &module, functions, ""}}, std::move(options)) {}

CppBackend::CppBackend(std::vector<CppUnit> units, CppBackendOptions options) {
  try {
    build(units, options);
  } catch (...) {  // the destructor does not run for a constructor that throws
    if (own_dir_) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
    throw;
  }
}

void CppBackend::build(const std::vector<CppUnit>& units, const CppBackendOptions& options) {
  dir_ = options.work_dir;
  if (dir_.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "brdfgen-cpp-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw CppBackendError("cannot create a temporary directory for the C++ backend");
    dir_ = tmpl;
    own_dir_ = true;
  }
  fs::create_directories(dir_);
  for (const CppUnit& unit : units)
    for (uint32_t fn : unit.functions) {
      KernelShape sh = kernel_shape(unit.module->at(fn));
      shapes_.emplace_back(sh.inputs, sh.outputs);
    }
  exe_ = dir_ / "driver";
  std::vector<std::string> argv{options.compiler.empty() ? default_cxx_compiler() : options.compiler};
  argv.insert(argv.end(), options.flags.begin(), options.flags.end());
  argv.insert(argv.end(), {(dir_ / "driver.cpp").string(), "-o", exe_.string()});
  // What the driver is built from: the sources and the command. A kept directory whose driver was built
  // from the same is used as it is.
  const std::string driver = driver_source(units);
  std::string stamp = driver;
  for (const CppUnit& unit : units) stamp += '\0' + unit.header_text;
  for (const std::string& arg : argv) stamp += '\0' + arg;
  const fs::path stamp_path = dir_ / "driver.stamp";
  if (!own_dir_ && fs::exists(exe_) && read_text(stamp_path) == stamp) return;
  fs::remove(stamp_path);
  for (size_t u = 0; u < units.size(); ++u)
    write_text(dir_ / (u == 0 ? std::string("brdf.h") : fmt::format("brdf{}.h", u)), units[u].header_text);
  write_text(dir_ / "driver.cpp", driver);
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
  write_text(stamp_path, stamp);
}

CppBackend::~CppBackend() {
  driver_.reset();  // closes its input; it exits
  if (map_) munmap(map_, capacity_);
  if (shm_ >= 0) close(shm_);
  if (own_dir_) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

std::vector<std::vector<float>> CppBackend::run(size_t k, const std::vector<std::vector<float>>& inputs, size_t n) {
  return std::move(run_many({k}, inputs, n)[0]);
}

std::vector<std::vector<std::vector<float>>> CppBackend::run_many(const std::vector<size_t>& ks,
                                                                  const std::vector<std::vector<float>>& inputs,
                                                                  size_t n) {
  const size_t ins = shapes_.at(ks.at(0)).first;
  size_t outs = 0;  // all of them together
  for (size_t k : ks) {
    if (shapes_.at(k).first != ins) throw std::invalid_argument("C++ backend: run_many over different signatures");
    outs += shapes_[k].second;
  }
  if (inputs.size() != ins) throw std::invalid_argument("C++ backend: wrong number of input streams");
  std::vector<std::vector<std::vector<float>>> out;  // filled from the shared memory below, in one pass
  for (size_t k : ks) out.emplace_back(shapes_[k].second);
  if (n == 0) return out;
  if (shm_ < 0) {  // shared with the driver: inherited (no close-on-exec)
    shm_ = memfd_create("brdfgen-cpp", 0);
    if (shm_ < 0) throw CppBackendError("C++ backend: cannot create shared memory");
  }
  const size_t bytes = (ins + outs) * n * sizeof(float);
  if (bytes > capacity_) {
    // Room for the widest function at this n (twice its outputs: run_many runs a term as emitted and in
    // exact-op mode) and a sixteenth more (the terms' extreme sets differ in size), so that a run maps
    // once: every new mapping faults each of its pages in again, at about 10 us a page on a VM.
    // MAP_POPULATE faults them in at once, for about half of that.
    size_t widest = 0;
    for (auto [i, o] : shapes_) widest = std::max<size_t>(widest, i + 2 * o);
    const size_t page = 4096,
                 want = std::max({bytes, capacity_ + capacity_ / 2, widest * (n + n / 16) * sizeof(float)});
    const size_t capacity = (want + page - 1) / page * page;
    if (map_) munmap(map_, capacity_);
    map_ = nullptr;
    if (ftruncate(shm_, static_cast<off_t>(capacity)) != 0)
      throw CppBackendError("C++ backend: cannot grow shared memory");
    void* m = mmap(nullptr, capacity, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_POPULATE, shm_, 0);
    if (m == MAP_FAILED) throw CppBackendError("C++ backend: cannot map shared memory");
    map_ = m, capacity_ = capacity;
  }
  float* base = static_cast<float*>(map_);
  for (size_t s = 0; s < ins; ++s) std::memcpy(base + s * n, inputs[s].data(), n * sizeof(float));
  if (!driver_) {
    try {
      driver_ = std::make_unique<ChildProcess>(std::vector<std::string>{exe_.string(), std::to_string(shm_)});
    } catch (const std::runtime_error& e) {
      throw CppBackendError(fmt::format("C++ backend: {}", e.what()));
    }
  }
  size_t at = ins * n;
  for (size_t j = 0; j < ks.size(); ++j) {
    std::string reply;
    if (!driver_->send(fmt::format("{} {} {} {}", ks[j], n, capacity_, at)) || !driver_->receive(reply) ||
        reply != "ok") {
      const int status = driver_->wait();
      driver_.reset();
      throw CppBackendError(fmt::format("C++ backend driver failed with status {}", status));
    }
    for (auto& stream : out[j]) stream.assign(base + at, base + at + n), at += n;
  }
  return out;
}

}  // namespace brdf::verify
