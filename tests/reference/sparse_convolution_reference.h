// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of sparse convolution noise, from docs/noise.md.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "reference/hash_reference.h"

namespace noisefarm::reference {

struct Impulse {
  double position[3];  // within the cell
  double weight;
};

// The impulses of the lattice cell with hash h: the smallest n whose Poisson CDF reaches
// (h >> 8) / 2^24 (at most 24), each drawn from successive hashes of h + (j + 1) 0x9e3779b9.
inline std::vector<Impulse> cellImpulses(std::uint32_t h, double density) {
  const double u = (h >> 8) / 16777216.0;
  double probability = std::exp(-density), cdf = probability;
  int count = 0;
  while (u > cdf && count < 24) {
    ++count;
    probability *= density / count;
    cdf += probability;
  }
  std::vector<Impulse> impulses;
  for (int n = 0; n < count; ++n) {
    std::uint32_t q = lowbias32(h + static_cast<std::uint32_t>(n + 1) * 0x9e3779b9u);
    Impulse impulse{};
    for (double& x : impulse.position) {
      x = (q >> 8) / 16777216.0;
      q = lowbias32(q);
    }
    impulse.weight = hashToSigned(q);
    impulses.push_back(impulse);
  }
  return impulses;
}

// Sum over the impulses of the 3^N cells around p of weight * (1 - r^2)^3, over the standard
// deviation sqrt(density / 3 * integral of k^2).
inline double sparseConvolution(const double* p, int dims, std::uint32_t seed, double density) {
  double sum = 0;
  const int depth = dims == 3 ? 1 : 0;
  for (int k = -depth; k <= depth; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        const std::int64_t c[3] = {static_cast<std::int64_t>(std::floor(p[0])) + i,
                                   static_cast<std::int64_t>(std::floor(p[1])) + j,
                                   dims == 3 ? static_cast<std::int64_t>(std::floor(p[2])) + k : 0};
        for (const Impulse& impulse : cellImpulses(latticeHash(c, dims, seed), density)) {
          double r2 = 0;
          for (int a = 0; a < dims; ++a) {
            const double d = p[a] - (c[a] + impulse.position[a]);
            r2 += d * d;
          }
          if (r2 < 1) sum += impulse.weight * std::pow(1 - r2, 3);
        }
      }
    }
  }
  const double integral = dims == 2 ? std::numbers::pi / 7 : 0.285669;
  return sum / std::sqrt(density / 3 * integral);
}

}  // namespace noisefarm::reference
