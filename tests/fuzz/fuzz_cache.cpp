// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a program cache entry, at the name of the key asked for. The
// reader must hand back nothing, or a payload no larger than the file that was stored under that
// very key; never crash, hang, or allocate more than the file's size.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "cl/program_cache.h"
#include "core/hash.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string key = "source 0\noptions -cl-std=CL1.2\nplatform fuzz\n";
  static const std::filesystem::path entry = [] {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / fmt::format("noisefarm-fuzz-cache-{}", ::getpid());
    std::filesystem::create_directories(folder / "programs");
    ::setenv("NOISEFARM_CACHE_DIR", folder.c_str(), 1);
    return folder / "programs" / fmt::format("{:016x}.bin", noisefarm::detail::fnv1a64(key));
  }();
  {
    std::ofstream file(entry, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ::chmod(entry.c_str(), 0644);
  const auto payload = noisefarm::detail::loadProgramBinary(key);
  if (payload && payload->size() > size) std::abort();
  return 0;
}
