// SPDX-License-Identifier: Apache-2.0
// The program cache's files: HASH.bin (HASH: FNV-1a 64 of the key) holds "noisefarm-program
// 2\n", the sizes of the key and the payload and the payload's FNV-1a 64, then the key's text and
// the payload, so that damage, or an entry copied over another's, is caught here rather than by a
// driver handed the wrong binary; an empty HASH.built marks a program built from source once.
#include "cl/program_cache.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/hash.h"
#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

constexpr std::string_view kMagic = "noisefarm-program 2\n";
// Beyond this (or $NOISEFARM_CACHE_MIB), storing an entry removes the least recently used ones
// (PoCL's own cache grows to about this size over the test suite's 800 programs).
constexpr std::uintmax_t kDefaultCacheMib = 256;

}  // namespace

std::uintmax_t cacheBytes() {
  const char* text = std::getenv("NOISEFARM_CACHE_MIB");
  if (text == nullptr || *text == '\0') return kDefaultCacheMib << 20;
  std::uintmax_t mib = 0;
  const std::string_view value = text;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), mib);
  if (error != std::errc() || end != value.data() + value.size() || mib > (1u << 24)) {
    throw JobError("", "NOISEFARM_CACHE_MIB",
                   fmt::format("must be a whole number of MiB in [0, 16777216] (0: no cache), "
                               "got {:?}",
                               printable(value)));
  }
  return mib << 20;
}

namespace {

struct Header {
  std::uint64_t hash = 0;  // the payload's
  std::uint64_t size = 0;  // the payload's
  std::uint64_t key_size = 0;
};

// An entry's key is a few hundred bytes (a hash, options, the device's names); its payload, a
// driver's binary, a few MiB: a file beyond these is not read.
constexpr std::uint64_t kMaxKeyBytes = 1 << 16;
constexpr std::uint64_t kMaxPayloadBytes = std::uint64_t{1} << 30;

std::uint64_t payloadHash(const std::vector<unsigned char>& payload) {
  return fnv1a64(std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size()));
}

std::filesystem::path fileFor(const std::filesystem::path& folder, std::string_view key) {
  return folder / fmt::format("{:016x}.bin", fnv1a64(key));
}

std::filesystem::path markFor(const std::filesystem::path& folder, std::string_view key) {
  return folder / fmt::format("{:016x}.built", fnv1a64(key));
}

// Whether a cache file may be trusted: a regular file this user (or root) owns that nobody else
// may write. In a folder others share, anyone can put a file there; it is not handed to the
// driver (docs/reliability.md: a farm shares a cache by rendering under one account).
bool trusted(const struct stat& status) {
  return S_ISREG(status.st_mode) && (status.st_uid == ::geteuid() || status.st_uid == 0) &&
         (status.st_mode & (S_IWGRP | S_IWOTH)) == 0;
}

// A mark, empty, still takes a block of the disk; counted so, the marks of programs never built
// again are pruned with the entries.
constexpr std::uintmax_t kMarkBytes = 4096;

// Removes the least recently used entries while the folder holds more than cacheBytes().
void pruneProgramCache(const std::filesystem::path& folder) {
  struct Entry {
    std::filesystem::file_time_type used;
    std::uintmax_t bytes;
    std::filesystem::path path;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(folder, error)) {
    const bool mark = item.path().extension() == ".built";
    if (!mark && item.path().extension() != ".bin") continue;  // temporary files: their writers'
    const std::uintmax_t bytes = mark ? kMarkBytes : item.file_size(error);
    if (error) continue;
    entries.push_back({item.last_write_time(error), bytes, item.path()});
    total += bytes;
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.used < b.used; });
  const std::uintmax_t limit = cacheBytes();
  for (const Entry& entry : entries) {
    if (total <= limit) break;
    if (std::filesystem::remove(entry.path, error)) total -= entry.bytes;
  }
}

std::optional<std::filesystem::path> programCacheFolder() {
  if (const char* dir = std::getenv("NOISEFARM_CACHE_DIR"); dir != nullptr && *dir != '\0') {
    if (std::string_view(dir) == "off") return std::nullopt;
    return std::filesystem::path(dir) / "programs";
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') {
    return std::filesystem::path(xdg) / "noisefarm" / "programs";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
    return std::filesystem::path(home) / ".cache" / "noisefarm" / "programs";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<unsigned char>> loadProgramBinary(const std::string& key) {
  const std::optional<std::filesystem::path> folder = programCacheFolder();
  if (!folder) return std::nullopt;
  // Only a trusted regular file is read (a FIFO would block, a link could point anywhere), and
  // its header must agree with its size before anything is allocated.
  const int fd =
      ::open(fileFor(*folder, key).c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::string entry;
  struct stat status {};
  if (::fstat(fd, &status) == 0 && trusted(status) &&
      std::uint64_t(status.st_size) <=
          kMagic.size() + sizeof(Header) + kMaxKeyBytes + kMaxPayloadBytes) {
    entry = readUpTo(fd, std::size_t(status.st_size));
  }
  ::close(fd);
  const std::size_t key_start = kMagic.size() + sizeof(Header);
  if (entry.size() < key_start || std::string_view(entry).substr(0, kMagic.size()) != kMagic) {
    return std::nullopt;
  }
  Header header;
  std::memcpy(&header, entry.data() + kMagic.size(), sizeof header);
  const std::size_t payload_start = key_start + key.size();
  if (header.key_size != key.size() || entry.size() < payload_start ||
      header.size != entry.size() - payload_start ||
      std::string_view(entry).substr(key_start, key.size()) != key) {
    return std::nullopt;
  }
  std::vector<unsigned char> payload(entry.begin() + std::ptrdiff_t(payload_start), entry.end());
  if (payloadHash(payload) != header.hash) return std::nullopt;
  // Its time is when it was last used, for the pruning in storeProgramBinary.
  std::error_code ignored;
  std::filesystem::last_write_time(fileFor(*folder, key),
                                   std::filesystem::file_time_type::clock::now(), ignored);
  return payload;
}

bool programCacheOn() { return programCacheFolder().has_value(); }

bool programBuiltBefore(const std::string& key) {
  const std::optional<std::filesystem::path> folder = programCacheFolder();
  if (!folder) return false;
  std::error_code error;
  // An entry there, yet built from source: damaged or refused by the driver, so stored again.
  if (std::filesystem::exists(markFor(*folder, key), error) ||
      std::filesystem::exists(fileFor(*folder, key), error)) {
    return true;
  }
  std::filesystem::create_directories(*folder, error);
  // A mark that cannot be written leaves the program uncached: that only costs time. Created
  // new, never through a link (one dangling there could name any file).
  const int mark = ::open(markFor(*folder, key).c_str(),
                          O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (mark >= 0) ::close(mark);
  return false;
}

void storeProgramBinary(const std::string& key, const std::vector<unsigned char>& binary) {
  const std::optional<std::filesystem::path> folder = programCacheFolder();
  if (!folder || binary.empty()) return;
  try {
    std::error_code error;
    std::filesystem::create_directories(*folder, error);
    // Nobody else may write it, whatever the umask: loadProgramBinary trusts no other file.
    AtomicFile file(fileFor(*folder, key), 0644);
    const Header header{payloadHash(binary), binary.size(), key.size()};
    file.write(kMagic.data(), kMagic.size());
    file.write(&header, sizeof header);
    file.write(key.data(), key.size());
    file.write(binary.data(), binary.size());
    file.commit();
  } catch (const IoError&) {
    return;  // not cached: the next process builds from the source again
  }
  std::error_code ignored;
  std::filesystem::remove(markFor(*folder, key), ignored);
  pruneProgramCache(*folder);
}

CacheLock::CacheLock() {
  const std::optional<std::filesystem::path> folder = programCacheFolder();
  if (!folder) return;
  std::error_code error;
  std::filesystem::create_directories(*folder, error);
  // Never through a link, and not waiting on a FIFO: a regular file or no lock.
  fd_ = ::open((*folder / "warm.lock").c_str(),
               O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  struct stat status {};
  if (fd_ >= 0 && (::fstat(fd_, &status) != 0 || !S_ISREG(status.st_mode))) {
    ::close(fd_);
    fd_ = -1;
  }
  // The lock is released when the holder's process ends, however it ends.
  while (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
  }
}

CacheLock::~CacheLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace noisefarm::detail
