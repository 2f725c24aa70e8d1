// SPDX-License-Identifier: Apache-2.0
// Opening files to read as regular files only, and a read loop with a bound, retried on signals.
#include "core/bounded_read.h"

#include <fcntl.h>
#include <unistd.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace noisefarm::detail {

const char* irregularKind(unsigned mode) {
  return S_ISDIR(mode)    ? "a folder"
         : S_ISLNK(mode)  ? "a symbolic link"
         : S_ISFIFO(mode) ? "a FIFO"
         : S_ISSOCK(mode) ? "a socket"
                          : "a device";
}

RegularFile::RegularFile(const std::filesystem::path& path)
    : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
  struct stat status {};
  if (fd_ < 0 || ::fstat(fd_, &status) != 0) {
    problem_ = std::string("cannot be opened (") + std::strerror(errno) + ")";
  } else if (!S_ISREG(status.st_mode)) {
    irregular_ = true;
    problem_ = std::string("is ") + irregularKind(status.st_mode);
  } else {
    size_ = static_cast<std::uint64_t>(status.st_size);
    return;
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

RegularFile::~RegularFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string readUpTo(int fd, std::size_t max_bytes) {
  std::string bytes(max_bytes, '\0');
  std::size_t length = 0;
  while (length < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + length, bytes.size() - length);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    length += static_cast<std::size_t>(got);
  }
  bytes.resize(length);
  return bytes;
}

}  // namespace noisefarm::detail
