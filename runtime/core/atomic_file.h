// SPDX-License-Identifier: Apache-2.0
// A file written under a temporary name in its destination folder and renamed into place only
// when complete, so readers never see a partial file under the final name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace noisefarm::detail {

// The temporary files of a final path share this marker: ".<name>.nftmp-XXXXXX".
inline constexpr const char* kTemporaryMarker = ".nftmp-";

// Throws IoError when `path` names anything but a regular file (a device, FIFO, socket, folder
// or symbolic link): outputs replace regular files or nothing, so that a job running as root
// cannot replace /dev/null or redirect a write through a link.
void checkReplaceable(const std::filesystem::path& path);

// Removes the temporary file of every AtomicFile alive in this process: for a process that must
// end now (a stop signal's deadline passed), so that it leaves nothing half-written.
void removeLiveTemporaries();

class AtomicFile {
 public:
  // Creates the temporary file, with `mode` less the umask once committed. Throws IoError,
  // also when the final path is not replaceable.
  explicit AtomicFile(std::filesystem::path final_path, unsigned mode = 0666);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t size);  // throws IoError (disk full: ENOSPC)
  void seek(std::uint64_t position);
  std::uint64_t position() const { return position_; }
  // Flushes to disk and renames onto the final path. Throws IoError.
  void commit();

  const std::filesystem::path& finalPath() const { return final_path_; }
  // For a child process that writes the file by name (ffmpeg): its file, made by this one.
  const std::filesystem::path& temporaryPath() const { return temporary_path_; }

 private:
  [[noreturn]] void fail(const char* what) const;

  std::filesystem::path final_path_;
  std::filesystem::path temporary_path_;
  int fd_ = -1;
  std::uint64_t position_ = 0;
};

}  // namespace noisefarm::detail
