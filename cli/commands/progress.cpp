// SPDX-License-Identifier: Apache-2.0
// `render`'s progress: a bar on a terminal, plain lines in a log.
#include "commands/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "noisefarm/error.h"

namespace noisefarm::cli {

Progress::Progress(std::size_t total, bool quiet, bool alf)
    : total_(total), quiet_(quiet), alf_(alf), bar_(isatty(1) != 0 && !alf) {
  if (!bar_) std::setvbuf(stdout, nullptr, _IOLBF, 0);
}

void Progress::frameDone(std::int64_t frame, const std::string& device, double seconds,
                         const std::filesystem::path& path) {
  ++done_;
  if (quiet_) return;
  const int percent = static_cast<int>(100 * done_ / total_);
  if (!bar_) {
    std::printf("Saved: '%s' (frame %lld, device %s, %.3f s)\nProgress: %d%% (%zu/%zu frames)\n",
                printable(path.string()).c_str(), static_cast<long long>(frame), device.c_str(),
                seconds, percent, done_, total_);
    if (alf_) std::printf("ALF_PROGRESS %d%%\n", percent);
    return;
  }
  ++per_device_[device];
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double fps = static_cast<double>(done_) / elapsed;
  const double eta = static_cast<double>(total_ - done_) / fps;
  std::string shares;
  for (const auto& [id, count] : per_device_) {
    shares += fmt::format("  {} {:.0f}%", id,
                          100.0 * static_cast<double>(count) / static_cast<double>(done_));
  }
  std::printf("\r[%s%s] %zu/%zu frames  %.1f frames/s  ETA %.0f s %s ",
              std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done_,
              total_, fps, eta, shares.c_str());
  if (done_ == total_) std::printf("\n");
  std::fflush(stdout);
}

}  // namespace noisefarm::cli
