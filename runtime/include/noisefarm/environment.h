// SPDX-License-Identifier: Apache-2.0
// The environment variables noisefarm reads and the files it keeps: the one table that
// `noisefarm --help` and the manual page's ENVIRONMENT and FILES sections show (a test checks
// that every variable the sources read is in it).
#pragma once

#include <string>

#include "noisefarm/span.h"

namespace noisefarm {

struct EnvironmentEntry {
  const char* name;  // a variable, or for files a path ("$NOISEFARM_CACHE_DIR/programs/")
  const char* meaning;
};
Span<const EnvironmentEntry> environmentVariables();
Span<const EnvironmentEntry> keptFiles();

// A table as plain lines ("  NAME  meaning"), wrapped to `width` columns.
std::string entriesText(Span<const EnvironmentEntry> entries, std::size_t width = 96);

}  // namespace noisefarm
