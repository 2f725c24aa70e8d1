// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of value noise, from the formulas in docs/noise.md.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "reference/hash_reference.h"

namespace noisefarm::reference {

// The weight of the lattice value at each offset of `offsets` (relative to the cell's lower
// corner) along one axis, for a fraction t.
inline std::vector<double> valueWeights(const std::string& interp, double t) {
  auto fade = [&](double s) { return std::vector<double>{1.0 - s, s}; };
  if (interp == "linear") return fade(t);
  if (interp == "cosine") return fade((1.0 - std::cos(std::numbers::pi * t)) / 2.0);
  if (interp == "hermite") return fade(3 * t * t - 2 * t * t * t);  // H01(t) = -2t^3 + 3t^2
  if (interp == "quintic") return fade(t * t * t * (t * (6 * t - 15) + 10));
  if (interp == "wiener") {
    // The cubic Hermite spline through p0 and p1 whose slopes are the least-squares estimates
    // of f'(0) and f'(1) from the three values around each, for a process of autocorrelation
    // R(d) = exp(-d^2 / 2): slope weights a = R^-1 c over offsets -1, 0, 1, with
    // R_ij = R(i - j) and c_k = cov(f'(0), f(k)) = -R'(k) = k R(k), solved here by elimination.
    const auto r = [](double d) { return std::exp(-d * d / 2); };
    double m[3][4];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] = r(i - j);
      m[i][3] = (i - 1) * r(i - 1);
    }
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) {
        if (row == col) continue;
        const double factor = m[row][col] / m[col][col];
        for (int k = col; k < 4; ++k) m[row][k] -= factor * m[col][k];
      }
    }
    double a[3];
    for (int i = 0; i < 3; ++i) a[i] = m[i][3] / m[i][i];
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
    const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
    // f(t) = h00 p0 + h10 (a . p[-1..1]) + h01 p1 + h11 (a . p[0..2]).
    return {h10 * a[0], h00 + h10 * a[1] + h11 * a[0], h01 + h10 * a[2] + h11 * a[1], h11 * a[2]};
  }
  // Catmull-Rom: f(t) = 1/2 [2p0 + (p1 - p-1) t + (2p-1 - 5p0 + 4p1 - p2) t^2
  //                         + (3p0 - p-1 - 3p1 + p2) t^3]; "composed" is the same polynomial.
  return {0.5 * (-t + 2 * t * t - t * t * t), 0.5 * (2 - 5 * t * t + 3 * t * t * t),
          0.5 * (t + 4 * t * t - 3 * t * t * t), 0.5 * (-t * t + t * t * t)};
}

inline double valueNoise(const double* p, int dims, std::uint32_t seed, const std::string& interp) {
  std::vector<std::vector<double>> weights;
  std::array<std::int64_t, 4> base{};
  int first = 0;
  for (int a = 0; a < dims; ++a) {
    const double whole = std::floor(p[a]);
    base[a] = static_cast<std::int64_t>(whole);
    weights.push_back(valueWeights(interp, p[a] - whole));
  }
  const int taps = static_cast<int>(weights[0].size());
  if (taps == 4) first = -1;
  int total = 1;
  for (int a = 0; a < dims; ++a) total *= taps;
  double sum = 0;
  for (int index = 0; index < total; ++index) {
    std::int64_t corner[4];
    double weight = 1;
    for (int a = 0, rest = index; a < dims; ++a, rest /= taps) {
      corner[a] = base[a] + first + rest % taps;
      weight *= weights[a][rest % taps];
    }
    sum += weight * hashToSigned(latticeHash(corner, dims, seed));
  }
  return sum;
}

}  // namespace noisefarm::reference
