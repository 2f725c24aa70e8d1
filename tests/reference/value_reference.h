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
