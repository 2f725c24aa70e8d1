// SPDX-License-Identifier: Apache-2.0
// Temporary-file-and-rename writing with every POSIX call checked.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <sys/file.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

#include "core/bounded_read.h"
#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

std::mutex g_live_mutex;
std::set<std::string> g_live_temporaries;
bool g_ending = false;  // removeLiveTemporaries ran: a temporary made after it goes at once

void setLive(const std::filesystem::path& temporary, bool live) {
  const std::lock_guard lock(g_live_mutex);
  if (live && g_ending) {
    ::unlink(temporary.c_str());
  } else if (live) {
    g_live_temporaries.insert(temporary.string());
  } else {
    g_live_temporaries.erase(temporary.string());
  }
}

}  // namespace

void removeLiveTemporaries() {
  const std::lock_guard lock(g_live_mutex);
  for (const std::string& temporary : g_live_temporaries) ::unlink(temporary.c_str());
  g_live_temporaries.clear();
  g_ending = true;
}

void checkReplaceable(const std::filesystem::path& path) {
  struct stat status {};
  if (::lstat(path.c_str(), &status) != 0 || S_ISREG(status.st_mode)) return;
  throw IoError(path.string(), fmt::format("is {}; noisefarm replaces only regular files",
                                           irregularKind(status.st_mode)));
}

AtomicFile::AtomicFile(std::filesystem::path final_path, unsigned mode)
    : final_path_(std::move(final_path)) {
  checkReplaceable(final_path_);
  std::string pattern = (final_path_.parent_path() /
                         ("." + final_path_.filename().string() + kTemporaryMarker + "XXXXXX"))
                            .string();
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);  // no child (ffmpeg) holds it, or its lock
  if (fd_ < 0) fail("cannot create a temporary file");
  temporary_path_ = pattern;
  setLive(temporary_path_, true);
  // Held until the file is renamed into place: it tells another run's clean-up
  // (removeStaleTemporaries) that this temporary's owner is alive. The kernel drops it when
  // the process dies, however it dies.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) fail("cannot lock the temporary file");
  // mkstemp creates 0600; frames are meant to be read by others, as with any file we create.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, static_cast<mode_t>(mode) & ~mask);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_path_.empty()) {
    ::unlink(temporary_path_.c_str());
    setLive(temporary_path_, false);
  }
}

void AtomicFile::fail(const char* what) const {
  throw IoError(final_path_.string(), fmt::format("{}: {}", what, std::strerror(errno)));
}

void AtomicFile::write(const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t written = ::write(fd_, bytes, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    bytes += written;
    size -= static_cast<std::size_t>(written);
    position_ += static_cast<std::uint64_t>(written);
  }
}

void AtomicFile::seek(std::uint64_t position) {
  if (::lseek(fd_, static_cast<off_t>(position), SEEK_SET) < 0) fail("seek failed");
  position_ = position;
}

void AtomicFile::commit() {
  if (::fsync(fd_) != 0) fail("fsync failed");
  checkReplaceable(final_path_);  // again: something may have appeared there meanwhile
  // Renamed while still open, so still locked: closed first, another run could take it for
  // stale and remove it.
  if (::rename(temporary_path_.c_str(), final_path_.c_str()) != 0) fail("rename failed");
  setLive(temporary_path_, false);
  temporary_path_.clear();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close failed");
}

}  // namespace noisefarm::detail
