// SPDX-License-Identifier: Apache-2.0
// Independent double-precision reference of worley noise by brute force: every feature point
// of the cells within 5 of the point's cell, from the definitions in docs/noise.md.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reference/hash_reference.h"

namespace noisefarm::reference {

struct WorleyParams {
  std::string output = "f1";
  std::string metric = "euclidean";
  double exponent = 3.0;
  double jitter = 1.0;
  double smoothness = 0.1;
};

inline double worleyDistance(const std::array<double, 3>& d, const WorleyParams& w) {
  double sum = 0, maximum = 0;
  for (double x : d) {
    const double a = std::fabs(x);
    maximum = std::max(maximum, a);
    sum += w.metric == "manhattan" ? a : w.metric == "minkowski" ? std::pow(a, w.exponent) : a * a;
  }
  if (w.metric == "chebyshev") return maximum;
  if (w.metric == "manhattan" || w.metric == "euclidean-squared") return sum;
  return w.metric == "minkowski" ? std::pow(sum, 1.0 / w.exponent) : std::sqrt(sum);
}

// Worley noise at p (2 or 3 coordinates). A 2D point lies at z = 0.5 of the lattice plane 0,
// whose features have z = 0.5.
inline double worleyNoise(const double* p, int dims, std::uint32_t seed, const WorleyParams& w) {
  struct Feature {
    double distance;
    std::array<double, 3> position;
    std::uint32_t hash;
  };
  const std::array<double, 3> q = {p[0], p[1], dims == 3 ? p[2] : 0.5};
  std::vector<Feature> features;
  const int reach = 5, depth = dims == 3 ? reach : 0;
  for (int k = -depth; k <= depth; ++k) {
    for (int j = -reach; j <= reach; ++j) {
      for (int i = -reach; i <= reach; ++i) {
        const std::int64_t c[3] = {static_cast<std::int64_t>(std::floor(q[0])) + i,
                                   static_cast<std::int64_t>(std::floor(q[1])) + j,
                                   dims == 3 ? static_cast<std::int64_t>(std::floor(q[2])) + k : 0};
        std::uint32_t h = latticeHash(c, 3, seed);
        const std::uint32_t cell_hash = h;
        std::array<double, 3> u{};
        for (int a = 0; a < 3; ++a) {
          u[a] = (h >> 8) / 16777216.0;
          h = lowbias32(h);
        }
        if (dims == 2) u[2] = 0.5;
        std::array<double, 3> x{}, d{};
        for (int a = 0; a < 3; ++a) {
          x[a] = c[a] + 0.5 + w.jitter * (u[a] - 0.5);
          d[a] = q[a] - x[a];
        }
        features.push_back({worleyDistance(d, w), x, cell_hash});
      }
    }
  }
  std::sort(features.begin(), features.end(),
            [](const Feature& a, const Feature& b) { return a.distance < b.distance; });
  const Feature& a = features[0];
  if (w.output == "f1") return a.distance;
  if (w.output == "f2") return features[1].distance;
  if (w.output == "f2-f1") return features[1].distance - a.distance;
  if (w.output == "cell-id") return hashToSigned(lowbias32(a.hash ^ 0x9e3779b9u));
  if (w.output == "smooth-f1") {
    double sum = 0;
    for (const Feature& f : features) sum += std::exp(-f.distance / w.smoothness);
    return -w.smoothness * std::log(sum);
  }
  if (w.metric != "euclidean") return (features[1].distance - a.distance) / 2;
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t n = 1; n < features.size(); ++n) {  // distance to each bisector
    const Feature& b = features[n];
    double length = 0, along = 0;
    for (int t = 0; t < 3; ++t)
      length += (b.position[t] - a.position[t]) * (b.position[t] - a.position[t]);
    length = std::sqrt(length);
    for (int t = 0; t < 3; ++t) {
      along +=
          ((a.position[t] + b.position[t]) / 2 - q[t]) * (b.position[t] - a.position[t]) / length;
    }
    edge = std::min(edge, along);
  }
  return edge;
}

}  // namespace noisefarm::reference
