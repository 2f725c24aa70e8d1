// SPDX-License-Identifier: Apache-2.0
// What `render` prints as frames are written: a redrawn bar on a terminal, lines for farm
// software in a log.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace noisefarm::cli {

// On a terminal one redrawn bar (with each device's share: frames finish on several devices at
// once, so the rate is frames over wall time). In a log, lines farm software parses: per frame
// `Saved: '<path>'` and `Progress: NN%` (as Blender's are matched), with `ALF_PROGRESS NN%` for
// Tractor when asked.
class Progress {
 public:
  Progress(std::size_t total, bool quiet, bool alf);

  void frameDone(std::int64_t frame, const std::string& device, double seconds,
                 const std::filesystem::path& path);

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::map<std::string, std::size_t> per_device_;  // frames each device rendered
  bool quiet_;
  bool alf_;
  bool bar_;
};

}  // namespace noisefarm::cli
