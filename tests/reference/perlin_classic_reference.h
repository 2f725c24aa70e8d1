// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of perlin-classic (Perlin 1985) with noisefarm's
// documented seeded tables (docs/noise.md).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "reference/hash_reference.h"
#include "reference/perlin_improved_reference.h"

namespace noisefarm::reference {

// Gradient i of the table for `dims` and `seed`, from uniforms u_k = (H(i + H(k + H(seed))) >> 8)
// / 2^24: 1D 2u0 - 1; 2D the angle 2 pi u0; 3D z = 2u0 - 1 and the angle 2 pi u1; 4D Shoemake's
// quaternion from u0, u1, u2.
inline std::vector<double> classicGradient(int dims, std::uint32_t seed, std::uint32_t i) {
  auto u = [&](std::uint32_t k) {
    return (lowbias32(i + lowbias32(k + lowbias32(seed))) >> 8) / 16777216.0;
  };
  const double tau = 2 * std::numbers::pi;
  switch (dims) {
    case 1:
      return {2 * u(0) - 1};
    case 2:
      return {std::cos(tau * u(0)), std::sin(tau * u(0))};
    case 3: {
      const double z = 2 * u(0) - 1, r = std::sqrt(1 - z * z);
      return {r * std::cos(tau * u(1)), r * std::sin(tau * u(1)), z};
    }
    default: {
      const double a = std::sqrt(1 - u(0)), b = std::sqrt(u(0));
      return {a * std::sin(tau * u(1)), a * std::cos(tau * u(1)), b * std::sin(tau * u(2)),
              b * std::cos(tau * u(2))};
    }
  }
}

// Sum over the cell's corners of smoothstep weights times G[n] . (p - corner), with
// n = P[(P[(P[i] + j) % 256] + k) % 256] (and so on for 4D).
inline double perlinClassic(const double* p, int dims, std::uint32_t seed) {
  const std::array<int, 512> perm = perlinPermutation(seed);
  std::array<std::int64_t, 4> base{};
  std::array<double, 4> t{};
  for (int a = 0; a < dims; ++a) {
    base[a] = static_cast<std::int64_t>(std::floor(p[a]));
    t[a] = p[a] - std::floor(p[a]);
  }
  double sum = 0;
  for (int corner = 0; corner < (1 << dims); ++corner) {
    int n = 0;
    double weight = 1, dot = 0;
    std::array<double, 4> offset{};
    for (int a = 0; a < dims; ++a) {
      const int bit = (corner >> a) & 1;
      n = perm[(n + ((base[a] + bit) & 255)) % 256];
      const double s = 3 * t[a] * t[a] - 2 * t[a] * t[a] * t[a];
      weight *= bit ? s : 1 - s;
      offset[a] = t[a] - bit;
    }
    const std::vector<double> g = classicGradient(dims, seed, static_cast<std::uint32_t>(n));
    for (int a = 0; a < dims; ++a) dot += g[a] * offset[a];
    sum += weight * dot;
  }
  return sum;
}

}  // namespace noisefarm::reference
