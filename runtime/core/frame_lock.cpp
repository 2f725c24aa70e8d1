// SPDX-License-Identifier: Apache-2.0
// Frame claims as open-file-description locks: they belong to the open file, not the process,
// so two claims in one process (the Python module's) exclude each other as two runs do, and the
// kernel (or the NFS server) drops them when their holder dies, however it dies.
#include "core/frame_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/frame_set.h"

namespace noisefarm::detail {
namespace {

// Consecutive frame numbers as [first, last] runs: one lock each.
std::vector<std::pair<std::int64_t, std::int64_t>> runsOf(std::span<const std::int64_t> frames) {
  std::vector<std::int64_t> sorted(frames.begin(), frames.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> runs;
  for (const std::int64_t frame : sorted) {
    if (!runs.empty() && frame <= runs.back().second + 1) {
      runs.back().second = std::max(runs.back().second, frame);
    } else {
      runs.emplace_back(frame, frame);
    }
  }
  return runs;
}

// The byte of frame `frame` (lock offsets are not negative).
off_t byteOf(std::int64_t frame) { return static_cast<off_t>(frame + kMaxFrameNumber); }

struct flock lockOf(short type, off_t start, off_t length) {
  struct flock lock {};
  lock.l_type = type;
  lock.l_whence = SEEK_SET;
  lock.l_start = start;
  lock.l_len = length;  // 0: to the end of any file
  return lock;
}

bool sameFile(int fd, const std::filesystem::path& path) {
  struct stat open {};
  struct stat named {};
  return ::fstat(fd, &open) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         open.st_dev == named.st_dev && open.st_ino == named.st_ino;
}

bool lockingUnsupported(int error) {
  return error == ENOLCK || error == EOPNOTSUPP || error == EINVAL || error == ENOSYS;
}

}  // namespace

FrameLock::FrameLock(std::filesystem::path path, std::span<const std::int64_t> frames)
    : path_(std::move(path)) {
  const auto runs = runsOf(frames);
  // A run that ends removes the file; one that opened it just before must open it again. And a
  // run that ends holds the whole file for an instant, so a conflict is tried a few times.
  constexpr int kAttempts = 20;
  for (int attempt = 1;; ++attempt) {
    const int fd =
        ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666);
    if (fd < 0) {
      throw IoError(path_.string(),
                    fmt::format("cannot open the frames' lock file: {}", std::strerror(errno)));
    }
    struct stat status {};
    if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) {
      ::close(fd);
      throw IoError(path_.string(), "the frames' lock file is not a regular file");
    }
    std::optional<std::pair<std::int64_t, std::int64_t>> busy;
    for (const auto& [first, last] : runs) {
      const struct flock wanted = lockOf(F_WRLCK, byteOf(first), byteOf(last) - byteOf(first) + 1);
      struct flock lock = wanted;
      if (::fcntl(fd, F_OFD_SETLK, &lock) == 0) continue;
      if (lockingUnsupported(errno)) {
        ::close(fd);
        return;
      }
      // Which of them another run holds (all, where it let go meanwhile).
      struct flock holder = wanted;
      if (::fcntl(fd, F_OFD_GETLK, &holder) != 0 || holder.l_type == F_UNLCK) holder = wanted;
      const std::int64_t held_first = holder.l_start - kMaxFrameNumber;
      const std::int64_t held_last =
          holder.l_len == 0 ? last : holder.l_start + holder.l_len - 1 - kMaxFrameNumber;
      busy.emplace(std::max(first, held_first), std::min(last, held_last));
      break;
    }
    if (!busy && sameFile(fd, path_)) {
      fd_ = fd;
      return;
    }
    ::close(fd);
    if (busy && attempt >= kAttempts) {
      const std::string which = busy->first == busy->second
                                    ? fmt::format("frame {} is", busy->first)
                                    : fmt::format("frames {}-{} are", busy->first, busy->second);
      throw Error(fmt::format("{} being rendered by another run (locked in '{}'): wait for it to "
                              "end, then render again (with --resume, only what it left)",
                              which, path_.string()),
                  ExitCode::kOutputFailure);
    }
    if (busy) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

FrameLock::~FrameLock() {
  if (fd_ < 0) return;
  // The whole file locked means no other run holds a frame: the file can go. One opening it
  // meanwhile finds it gone once it has its lock, and opens a new one.
  struct flock all = lockOf(F_WRLCK, 0, 0);
  if (::fcntl(fd_, F_OFD_SETLK, &all) == 0 && sameFile(fd_, path_)) ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace noisefarm::detail
