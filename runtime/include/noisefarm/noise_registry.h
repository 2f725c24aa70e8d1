// The registry of noise types: each noise is an OpenCL function registered once, and this table
// is what the CLI, job validation, program generation, tests, benchmarks and docs read.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/schema.h"

namespace noisefarm {

struct NoiseInfo {
  std::string name;             // stable name used in jobs and `sample`, e.g. "perlin-improved"
  std::string summary;          // one line for --help and docs
  std::string source;           // kernel file under kernels/, e.g. "noise/perlin_improved.cl"
  std::string function;         // OpenCL function prefix; the N-dimensional one is <function><N>
  std::vector<int> dimensions;  // supported dimensions, ascending
  // Measured range over 1e6 random points (see tests/noise/*): what `value` can reach.
  float range_min = -1.0f;
  float range_max = 1.0f;
  // The function takes `__constant uchar* perm`: a 512-entry seeded permutation table.
  bool uses_permutation = false;
  std::vector<KeySpec> params;  // noise-specific parameters, appended to the call in order

  bool supports(int dims) const;
  std::string dimensionsText() const;  // "1, 2, 3, 4"
};

std::span<const NoiseInfo> noiseRegistry();

// The entry named `name`, or nullptr.
const NoiseInfo* findNoise(std::string_view name);

// "white | perlin-improved": the names, for error messages and help.
std::string noiseNamesText();

}  // namespace noisefarm
