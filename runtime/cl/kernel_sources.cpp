// SPDX-License-Identifier: Apache-2.0
// Kernel source lookup and #include resolution.
#include "cl/kernel_sources.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

// Resolves includes line by line; OpenCL compilers see no include path, only this text.
void appendResolved(std::string& out, std::string_view source, std::string_view name,
                    std::set<std::string, std::less<>>& included) {
  constexpr std::string_view kDirective = "#include \"";
  out += fmt::format("#line 1 \"{}\"\n", name);
  int line_number = 0;
  std::size_t start = 0;
  while (start < source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    std::string_view line = source.substr(start, end - start);
    ++line_number;
    start = end + 1;
    if (!line.starts_with(kDirective)) {
      out.append(line);
      out += '\n';
      continue;
    }
    std::size_t close = line.find('"', kDirective.size());
    if (close == std::string_view::npos) {
      throw Error(fmt::format("{}:{}: malformed #include", name, line_number),
                  ExitCode::kRenderFailure);
    }
    std::string path(line.substr(kDirective.size(), close - kDirective.size()));
    if (included.insert(path).second) {
      appendResolved(out, kernelFile(path), path, included);
    }
    out += fmt::format("#line {} \"{}\"\n", line_number + 1, name);
  }
}

}  // namespace

std::string kernelFile(std::string_view path) {
  if (const char* dir = std::getenv("NOISEFARM_KERNEL_DIR"); dir != nullptr && *dir != '\0') {
    std::ifstream file(std::string(dir) + "/" + std::string(path), std::ios::binary);
    if (!file) {
      throw Error(fmt::format("kernel file '{}' not found in NOISEFARM_KERNEL_DIR={}", path, dir),
                  ExitCode::kRenderFailure);
    }
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  }
  for (const EmbeddedFile& file : embeddedKernels()) {
    if (file.path == path) return std::string(file.text);
  }
  throw Error(fmt::format("kernel file '{}' is not embedded in this build", path),
              ExitCode::kRenderFailure);
}

std::string resolveIncludes(std::string_view source, std::string_view source_name) {
  std::string out;
  std::set<std::string, std::less<>> included;
  appendResolved(out, source, source_name, included);
  return out;
}

}  // namespace noisefarm::detail
