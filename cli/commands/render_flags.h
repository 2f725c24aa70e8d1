// SPDX-License-Identifier: Apache-2.0
// The flags of `render` beside the job's (JobOptions): what it writes, how it runs on the
// farm, what it measures.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace noisefarm::cli {

struct RenderFlags {
  bool csv = false;
  std::string output = "files";
  std::string stats_path;
  std::size_t max_tile = 0;
  std::string chunk_text;
  bool resume = false;
  bool alf_progress = false;
  std::uint64_t max_memory_mib = 0;
  int writers = 0;

  void addTo(CLI::App& app);
};

}  // namespace noisefarm::cli
