// noisefarm's own cache of built programs on disk: the binary a device's driver returns for a
// program, so that a later process hands the driver that binary instead of the source and skips
// its front end (PoCL preprocesses and parses the whole source just to find its own cache
// entry: a third of a warm start; docs/performance.md). The folder: $NOISEFARM_CACHE_DIR, else
// $XDG_CACHE_HOME/noisefarm, else ~/.cache/noisefarm; none when NOISEFARM_CACHE_DIR is "off"
// or no home is known.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace noisefarm::detail {

// The binary stored under `key` (which names the source, options, device and driver), if a
// whole one is there: a file that is truncated or not what was stored reads as none.
std::optional<std::vector<unsigned char>> loadProgramBinary(std::uint64_t key);

// Stores `binary` under `key`, written whole or not at all (temporary file, renamed), then
// removes the least recently used entries beyond 256 MiB ($NOISEFARM_CACHE_MIB). A cache that
// cannot be written (read-only home, full disk) is skipped: it only ever saves time.
void storeProgramBinary(std::uint64_t key, const std::vector<unsigned char>& binary);

}  // namespace noisefarm::detail
