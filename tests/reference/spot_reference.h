// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of spot noise, from docs/noise.md.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "reference/sparse_convolution_reference.h"
#include "reference/value_reference.h"

namespace noisefarm::reference {

struct SpotParams {
  double density = 2.0;
  std::string spot = "gaussian";
  double size = 0.5, aspect = 0.3, orientation = 0.0, flow = 0.0;
};

inline double spotShape(double dx, double dy, double angle, const SpotParams& s) {
  const double r2 = dx * dx + dy * dy;
  if (r2 >= s.size * s.size) return 0;
  if (s.spot == "gaussian") {
    const double sigma = s.size / 3;
    return std::exp(-r2 / (2 * sigma * sigma)) - std::exp(-4.5);
  }
  if (s.spot == "ellipse") {
    const double u = (std::cos(angle) * dx + std::sin(angle) * dy) / s.size;
    const double v = (std::cos(angle) * dy - std::sin(angle) * dx) / (s.size * s.aspect);
    return u * u + v * v < 1 ? 1 : 0;
  }
  return 1;
}

// Sum over the spots of the 3^N cells around p of intensity * h(p - position).
inline double spotNoise(const double* p, int dims, std::uint32_t seed, const SpotParams& s) {
  SpotParams shape = s;
  if (dims == 1 && shape.spot == "ellipse") shape.spot = "disk";
  double sum = 0;
  for (int j = dims == 2 ? -1 : 0; j <= (dims == 2 ? 1 : 0); ++j) {
    for (int i = -1; i <= 1; ++i) {
      const std::int64_t c[2] = {static_cast<std::int64_t>(std::floor(p[0])) + i,
                                 dims == 2 ? static_cast<std::int64_t>(std::floor(p[1])) + j : 0};
      for (const Impulse& spot : cellImpulses(latticeHash(c, dims, seed), s.density)) {
        double angle = s.orientation * std::numbers::pi / 180;
        const double x = c[0] + spot.position[0], y = c[1] + spot.position[1];
        if (dims == 2 && s.flow > 0) {
          const double at[2] = {x, y};
          angle += s.flow * std::numbers::pi * valueNoise(at, 2, seed + 1, "hermite");
        }
        sum += spot.weight * spotShape(p[0] - x, dims == 2 ? p[1] - y : 0.0, angle, shape);
      }
    }
  }
  return sum;
}

}  // namespace noisefarm::reference
