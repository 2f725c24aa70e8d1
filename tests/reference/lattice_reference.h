// SPDX-License-Identifier: Apache-2.0
// Independent double-precision references of value-gradient (Hermite mode) and lattice
// convolution noise, from the formulas in docs/noise.md.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "reference/hash_reference.h"
#include "reference/perlin_classic_reference.h"

namespace noisefarm::reference {

inline double latticeValue(const std::int64_t* c, int dims, std::uint32_t seed) {
  return hashToSigned(latticeHash(c, dims, seed));
}

// The tensor-product cubic Hermite spline with values (1 - w) v_c and tangents w G_c.
inline double valueGradientHermite(const double* p, int dims, std::uint32_t seed, double w) {
  const std::array<int, 512> perm = perlinPermutation(seed);
  auto h00 = [](double t) { return 2 * t * t * t - 3 * t * t + 1; };
  auto h01 = [](double t) { return -2 * t * t * t + 3 * t * t; };
  auto h10 = [](double t) { return t * t * t - 2 * t * t + t; };
  auto h11 = [](double t) { return t * t * t - t * t; };
  double sum = 0;
  for (int corner = 0; corner < (1 << dims); ++corner) {
    std::int64_t c[4];
    std::array<double, 4> t{}, value_weight{}, tangent_weight{};
    int n = 0;
    for (int a = 0; a < dims; ++a) {
      const int bit = (corner >> a) & 1;
      c[a] = static_cast<std::int64_t>(std::floor(p[a])) + bit;
      t[a] = p[a] - std::floor(p[a]);
      value_weight[a] = bit ? h01(t[a]) : h00(t[a]);
      tangent_weight[a] = bit ? h11(t[a]) : h10(t[a]);
      n = perm[(n + (c[a] & 255)) % 256];
    }
    const std::vector<double> g = classicGradient(dims, seed, static_cast<std::uint32_t>(n));
    double values = 1;
    for (int a = 0; a < dims; ++a) values *= value_weight[a];
    sum += (1 - w) * latticeValue(c, dims, seed) * values;
    for (int a = 0; a < dims; ++a) {
      double tangent = w * g[a] * tangent_weight[a];
      for (int b = 0; b < dims; ++b) {
        if (b != a) tangent *= value_weight[b];
      }
      sum += tangent;
    }
  }
  return sum;
}

// The sum over lattice points c within distance 2 of v_c k(|p - c|), k the Catmull-Rom filter.
inline double latticeConvolution(const double* p, int dims, std::uint32_t seed) {
  auto k = [](double r) {
    if (r < 1) return 1.5 * r * r * r - 2.5 * r * r + 1;
    if (r < 2) return -0.5 * r * r * r + 2.5 * r * r - 4 * r + 2;
    return 0.0;
  };
  double sum = 0;
  int total = 1;
  for (int a = 0; a < dims; ++a) total *= 5;
  for (int index = 0; index < total; ++index) {  // offsets -2..2 per axis: a superset
    std::int64_t c[4];
    double r2 = 0;
    for (int a = 0, rest = index; a < dims; ++a, rest /= 5) {
      c[a] = static_cast<std::int64_t>(std::floor(p[a])) + rest % 5 - 2;
      r2 += (p[a] - c[a]) * (p[a] - c[a]);
    }
    sum += latticeValue(c, dims, seed) * k(std::sqrt(r2));
  }
  return sum;
}

}  // namespace noisefarm::reference
