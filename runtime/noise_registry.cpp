// THE table of noise types. Adding a noise: its kernel file, one entry here, its test file and
// its section in docs/noise.md.
#include "noisefarm/noise_registry.h"

#include <fmt/format.h>

#include <algorithm>

namespace noisefarm {

std::span<const NoiseInfo> noiseRegistry() {
  static const std::vector<NoiseInfo> kRegistry = {
      {
          .name = "white",
          .summary = "independent uniform values in [-1, 1], one per lattice cell",
          .source = "noise/white.cl",
          .function = "white",
          .dimensions = {1, 2, 3, 4},
          .range_min = -1.0f,
          .range_max = 1.0f,
      },
      {
          .name = "perlin-improved",
          .summary = "Ken Perlin's improved gradient noise (2002), his reference table at seed 0",
          .source = "noise/perlin_improved.cl",
          .function = "perlin_improved",
          .dimensions = {3},
          .range_min = -1.04f,
          .range_max = 1.04f,
          .uses_permutation = true,
      },
  };
  return kRegistry;
}

bool NoiseInfo::supports(int dims) const {
  return std::find(dimensions.begin(), dimensions.end(), dims) != dimensions.end();
}

std::string NoiseInfo::dimensionsText() const {
  return fmt::format("{}", fmt::join(dimensions, " | "));
}

const NoiseInfo* findNoise(std::string_view name) {
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.name == name) return &noise;
  }
  return nullptr;
}

std::string noiseNamesText() {
  std::string text;
  for (const NoiseInfo& noise : noiseRegistry()) text += (text.empty() ? "" : " | ") + noise.name;
  return text;
}

}  // namespace noisefarm
