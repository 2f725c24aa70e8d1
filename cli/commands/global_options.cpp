// Options shared by every subcommand.
#include <fmt/format.h>

#include <cstdio>

#include "commands/commands.h"

namespace noisefarm::cli {

double GlobalOptions::millisecondsSinceStart() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
      .count();
}

void GlobalOptions::trace(const std::string& message) const {
  if (verbose) std::fprintf(stderr, "[%9.1f ms] %s\n", millisecondsSinceStart(), message.c_str());
}

}  // namespace noisefarm::cli
