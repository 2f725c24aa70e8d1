// Messages of the runtime's exceptions (ClError's, which names OpenCL codes, is in cl/status.cpp).
#include "noisefarm/error.h"

#include <fmt/format.h>

namespace noisefarm {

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
