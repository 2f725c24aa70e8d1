// SPDX-License-Identifier: Apache-2.0
// A run's claim on the frames it renders, shared with every process and host that sees the
// output folder (an NFS farm's too): one byte per frame number locked in a hidden file beside
// the frames, so that a second run of the same frames is refused while the first lives.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace noisefarm::detail {

class FrameLock {
 public:
  // Takes `frames` in the lock file at `path` (created as needed). Throws Error with exit code 3
  // naming the frames another live run holds, IoError where the file cannot be opened. Where
  // the file system has no locks, holds nothing and says so in unsupported().
  FrameLock(std::filesystem::path path, std::span<const std::int64_t> frames);
  // Releases the frames, and removes the file when no other run holds any.
  ~FrameLock();
  FrameLock(const FrameLock&) = delete;
  FrameLock& operator=(const FrameLock&) = delete;

  bool unsupported() const { return fd_ < 0; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace noisefarm::detail
