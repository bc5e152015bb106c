// cli/output_files.h — writes generated files atomically: each goes to a temporary file beside its
// destination and is renamed into place only once every file of the batch is written, so a failure
// leaves no partial file and changes nothing that was already there.
#pragma once
#include <string>
#include <vector>

namespace brdf::cli {

struct OutputFile {
  std::string path;
  std::string contents;
};

// Throws CliError(kOutputError) naming the path and the reason.
void write_files_atomically(const std::vector<OutputFile>& files);

}  // namespace brdf::cli
