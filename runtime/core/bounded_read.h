// SPDX-License-Identifier: Apache-2.0
// Reading files that others may have written (job files, cache entries, input images, frames):
// only regular files, never blocking on the way, with a bound on what is read whatever the
// file claims to hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace noisefarm::detail {

// What a file that is not a regular one is, as messages name it: "a folder", "a FIFO",
// "a socket", "a symbolic link" (seen without following it) or "a device".
const char* irregularKind(unsigned mode);

// A regular file open for reading, closed with the object. Opened without blocking (a FIFO
// opened for reading waits for a writer for ever) and checked before a byte is read: a device
// or a FIFO could feed a reader without end.
class RegularFile {
 public:
  explicit RegularFile(const std::filesystem::path& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  bool ok() const { return problem_.empty(); }
  // Opened, but a folder, FIFO, socket or device.
  bool irregular() const { return irregular_; }
  // Why it is not open, to follow its name: "cannot be opened (No such file or directory)",
  // "is a FIFO" (a folder, a device, a socket); empty when open.
  const std::string& problem() const { return problem_; }
  int fd() const { return fd_; }
  std::uint64_t size() const { return size_; }

 private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string problem_;
  bool irregular_ = false;
};

// The bytes of the open file `fd` from where it stands, at most `max_bytes`: fewer where the
// file ends first or a read fails.
std::string readUpTo(int fd, std::size_t max_bytes);

}  // namespace noisefarm::detail
