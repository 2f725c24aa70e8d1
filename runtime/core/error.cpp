// SPDX-License-Identifier: Apache-2.0
// Messages of the runtime's exceptions (ClError's, which names OpenCL codes, is in cl/status.cpp).
#include "noisefarm/error.h"

#include <fmt/format.h>

namespace noisefarm {

Span<const ExitCodeMeaning> exitCodeMeanings() {
  static constexpr ExitCodeMeaning kMeanings[] = {
      {"0", "every requested frame is written (or was, with `--resume`)", "-"},
      {"1", "render failure: no device could render (an OpenCL error, a device out of memory)",
       "yes, elsewhere"},
      {"2",
       "bad job, arguments, environment or output location, found before any work (the message "
       "names the key, flag or path)",
       "no"},
      {"3",
       "output failure while writing: disk full, permissions, a file that may not be replaced, "
       "frames not whole for `preview`",
       "after fixing the storage"},
      {"129 / 130 / 143", "stopped by SIGHUP / SIGINT / SIGTERM: every frame written is whole",
       "yes, `--resume`"},
  };
  return kMeanings;
}

std::string exitCodesMarkdown() {
  std::string table = "| code | meaning | retry? |\n|---|---|---|\n";
  for (const ExitCodeMeaning& row : exitCodeMeanings())
    table += fmt::format("| {} | {} | {} |\n", row.code, row.meaning, row.retry);
  return table;
}

std::string exitCodesText() {
  std::string text;
  for (const ExitCodeMeaning& row : exitCodeMeanings()) {
    std::string line = fmt::format("  {:<16}{}", row.code, row.meaning);
    if (std::string_view(row.retry) != "-") line += fmt::format("; retry: {}", row.retry);
    std::erase(line, '`');
    text += line + "\n";
  }
  return text;
}

BuildError::BuildError(const std::string& device, const std::string& options,
                       const std::string& log)
    : Error(fmt::format("the OpenCL program did not build on device {} (options: \"{}\"):\n{}",
                        device, options, log),
            ExitCode::kRenderFailure) {}

JobError::JobError(const std::string& where, const std::string& key, const std::string& message)
    : Error(where.empty() ? fmt::format("{}: {}", key, message)
                          : fmt::format("{}: {}: {}", where, key, message),
            ExitCode::kBadInput),
      where_(where),
      key_(key),
      message_(message) {}

IoError::IoError(const std::string& path, const std::string& what)
    : Error(fmt::format("cannot write '{}': {}", path, what), ExitCode::kOutputFailure) {}

std::string printable(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      escaped += c;
    } else if (c == '\n') {
      escaped += "\\n";
    } else if (c == '\r') {
      escaped += "\\r";
    } else if (c == '\t') {
      escaped += "\\t";
    } else {
      escaped += fmt::format("\\x{:02x}", byte);
    }
  }
  return escaped;
}

}  // namespace noisefarm
