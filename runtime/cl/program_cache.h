// SPDX-License-Identifier: Apache-2.0
// noisefarm's own cache of built programs on disk: the binary a device's driver returns for a
// program, so that a later process hands the driver that binary instead of the source and skips
// its front end (PoCL preprocesses and parses the whole source just to find its own cache
// entry: a third of a warm start; docs/performance.md). The folder: $NOISEFARM_CACHE_DIR, else
// $XDG_CACHE_HOME/noisefarm, else ~/.cache/noisefarm; none when NOISEFARM_CACHE_DIR is "off"
// or no home is known.
//
// A binary is stored only for a program built from source a second time (the first build leaves
// a mark): asking PoCL for a binary compiles every kernel once more, for any work-group size
// (3.4 s of the default fire's 7 s cold start), a cost worth paying once for a job that is
// rendered again, not for each tweak of a job's keys. (Not at exit instead: devices held until
// static destruction would ask a driver already torn down.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace noisefarm::detail {

// The bytes of the cache's size limit: 256 MiB, or $NOISEFARM_CACHE_MIB (0: nothing kept).
// Throws JobError when that is not a whole number of MiB.
std::uintmax_t cacheBytes();

// The binary stored under `key` (the text naming the source, options, platform, device and
// driver), if a whole one is there under that very key, in a file this user owns and nobody
// else may write: anything else (truncated, another key's, a FIFO, a link) reads as none.
std::optional<std::vector<unsigned char>> loadProgramBinary(const std::string& key);

// Whether there is a cache folder to keep programs in (not when NOISEFARM_CACHE_DIR is "off" or
// no home is known): asking a driver for a binary no cache will keep costs it a compile.
bool programCacheOn();

// Whether the program under `key` was built from source before: true the second time on (until
// its binary is stored), false the first, which leaves the mark that makes it true next time.
bool programBuiltBefore(const std::string& key);

// Stores `binary` under `key`, written whole or not at all (temporary file, renamed), then
// removes its mark and the least recently used entries beyond 256 MiB ($NOISEFARM_CACHE_MIB).
// A cache that cannot be written (read-only home, full disk) is skipped: it only saves time.
void storeProgramBinary(const std::string& key, const std::vector<unsigned char>& binary);

// An exclusive lock on the cache folder while it lives, for processes that fill the caches on
// purpose (`noisefarm warm`): a farm node's tasks starting together take turns, so that the
// first compiles and the others find its programs. Holds nothing where the cache is off or its
// lock file cannot be opened (it only saves time).
class CacheLock {
 public:
  CacheLock();
  ~CacheLock();
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace noisefarm::detail
