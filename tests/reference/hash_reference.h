// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of noisefarm's lattice hash and white noise, written
// from the definitions in docs/noise.md (it shares no code with kernels/).
#pragma once

#include <array>
#include <cstdint>

namespace noisefarm::reference {

// lowbias32 (C. Wellons, hash-prospector): xor-shift 16, multiply 0x7feb352d, xor-shift 15,
// multiply 0x846ca68b, xor-shift 16.
inline std::uint32_t lowbias32(std::uint32_t x) {
  x = (x ^ (x >> 16)) * 0x7feb352du;
  x = (x ^ (x >> 15)) * 0x846ca68bu;
  return x ^ (x >> 16);
}

// h = H(c0 + H(c1 + ... H(c_{n-1} + H(seed)))), with H = lowbias32, all arithmetic mod 2^32.
inline std::uint32_t latticeHash(const std::int64_t* cell, int dimensions, std::uint32_t seed) {
  std::uint32_t h = lowbias32(seed);
  for (int axis = dimensions - 1; axis >= 0; --axis) {
    h = lowbias32(static_cast<std::uint32_t>(cell[axis]) + h);
  }
  return h;
}

// The corner hash of perlin and of simplex at seeds other than 0: the corner's coordinates
// times one odd constant per axis, xor-ed with each other and with lowbias32(seed), then times a
// last odd constant, all mod 2^32.
inline std::uint32_t cornerHash(const std::int64_t* corner, int dims, std::uint32_t seed) {
  static constexpr std::array<std::uint32_t, 4> kAxis = {0x1DDE90C9u, 0x43C42E4Du, 0x668B6E2Fu,
                                                         0x3F8A6FC7u};
  std::uint32_t h = lowbias32(seed);
  for (int a = 0; a < dims; ++a) h ^= static_cast<std::uint32_t>(corner[a]) * kAxis[a];
  return h * 0x27D4EB2Du;
}

// The top 24 bits of h mapped linearly onto [-1, 1].
inline double hashToSigned(std::uint32_t h) { return (h >> 8) * (2.0 / 16777215.0) - 1.0; }

}  // namespace noisefarm::reference
