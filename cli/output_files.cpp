// cli/output_files.cpp — temp-then-rename writing.
#include "cli/output_files.h"

#include <fmt/format.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "cli/exit_status.h"

namespace brdf::cli {

void write_files_atomically(const std::vector<OutputFile>& files) {
  std::vector<std::string> temps;
  auto cleanup = [&] {
    for (const std::string& t : temps) std::remove(t.c_str());
  };
  for (const OutputFile& f : files) {
    std::string tmp = fmt::format("{}.tmp-brdfgen-{}", f.path, ::getpid());
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    if (!out) {
      int err = errno;
      cleanup();
      throw CliError{kOutputError, fmt::format("cannot write {}: {}", f.path, std::strerror(err))};
    }
    temps.push_back(tmp);
    bool ok = std::fwrite(f.contents.data(), 1, f.contents.size(), out) == f.contents.size();
    ok = (std::fclose(out) == 0) && ok;
    if (!ok) {
      int err = errno;
      cleanup();
      throw CliError{kOutputError, fmt::format("cannot write {}: {}", f.path, std::strerror(err))};
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temps[i].c_str(), files[i].path.c_str()) != 0) {
      int err = errno;
      cleanup();
      throw CliError{kOutputError, fmt::format("cannot write {}: {}", files[i].path, std::strerror(err))};
    }
  }
}

}  // namespace brdf::cli
