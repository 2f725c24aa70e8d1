// Independent double-precision reference of noisefarm's lattice hash and white noise, written
// from the definitions in docs/noise.md (it shares no code with kernels/).
#pragma once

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

// The top 24 bits of h mapped linearly onto [-1, 1].
inline double hashToSigned(std::uint32_t h) { return (h >> 8) * (2.0 / 16777215.0) - 1.0; }

}  // namespace noisefarm::reference
