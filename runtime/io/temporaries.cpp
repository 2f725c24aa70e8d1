// What a killed run left of writing its files: the temporaries of AtomicFile.
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "noisefarm/output.h"

namespace noisefarm {

std::size_t removeStaleTemporaries(std::span<const std::filesystem::path> finals) {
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
      if (names.contains(prefix) && std::filesystem::remove(entry.path(), error)) ++removed;
    }
  }
  return removed;
}

}  // namespace noisefarm
