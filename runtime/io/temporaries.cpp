// SPDX-License-Identifier: Apache-2.0
// What a killed run left of writing its files: the temporaries of AtomicFile whose writer is
// gone.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "noisefarm/output.h"

namespace noisefarm {
namespace {

// A temporary's writer holds a lock on it (AtomicFile): one that can be locked has no live
// owner. Locked for writing, as NFS needs for an exclusive lock; regular files only.
bool removeIfOwnerGone(const std::filesystem::path& temporary) {
  const int fd = ::open(temporary.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat status {};
  const bool stale =
      ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  const bool removed = stale && ::unlink(temporary.c_str()) == 0;
  ::close(fd);
  return removed;
}

}  // namespace

std::size_t removeStaleTemporaries(Span<const std::filesystem::path> finals) {
  // Each folder is listed once, however many frames it holds.
  std::map<std::filesystem::path, std::set<std::string>> prefixes;
  for (const std::filesystem::path& final : finals) {
    prefixes[final.parent_path()].insert("." + final.filename().string() +
                                         detail::kTemporaryMarker);
  }
  std::size_t removed = 0;
  for (const auto& [folder, names] : prefixes) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(
             folder.empty() ? std::filesystem::path(".") : folder, error)) {
      const std::string name = entry.path().filename().string();
      const std::size_t marker = name.find(detail::kTemporaryMarker);
      if (marker == std::string::npos) continue;
      const std::string prefix = name.substr(0, marker + std::strlen(detail::kTemporaryMarker));
      if (names.contains(prefix) && removeIfOwnerGone(entry.path())) ++removed;
    }
  }
  return removed;
}

void removeLiveTemporaries() { detail::removeLiveTemporaries(); }

}  // namespace noisefarm
