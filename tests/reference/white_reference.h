// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of white noise at lattice cells, from its definition in
// docs/noise.md: uniform is the hash mapped onto [-1, 1]; gaussian is Box-Muller of two hashes.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "reference/hash_reference.h"

namespace noisefarm::reference {

inline double whiteUniform3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed) {
  const std::int64_t cell[3] = {x, y, z};
  return hashToSigned(latticeHash(cell, 3, seed));
}

// Box-Muller of the cell's hash and its lowbias32.
inline double gaussianOfHash(std::uint32_t h) {
  const double u1 = ((h >> 8) + 1.0) / 16777216.0;
  const double u2 = (lowbias32(h) >> 8) / 16777216.0;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

inline double whiteGaussian3(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed) {
  const std::int64_t cell[3] = {x, y, z};
  return gaussianOfHash(latticeHash(cell, 3, seed));
}

inline double whiteGaussian4(std::int64_t x, std::int64_t y, std::int64_t z, std::int64_t w,
                             std::uint32_t seed) {
  const std::int64_t cell[4] = {x, y, z, w};
  return gaussianOfHash(latticeHash(cell, 4, seed));
}

}  // namespace noisefarm::reference
