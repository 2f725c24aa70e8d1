// SPDX-License-Identifier: Apache-2.0
// midpoint: equal to a direct diamond-square by successive random additions on the power-of-two
// grid, for any frame size and in 1D; deterministic per seed; the structure function grows as
// distance^(2H) along both axes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "reference/white_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

std::vector<float> render(int width, int height, int dimensions, double hurst, int frame,
                          std::uint32_t seed) {
  return test::renderValues(
      width, height,
      {"pattern.type=midpoint", "pattern.dimensions=" + std::to_string(dimensions),
       "pattern.hurst=" + std::to_string(hurst), "pattern.seed=" + std::to_string(seed)},
      frame);
}

int powerOfTwoAtLeast(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

// Diamond-square by successive random additions, from its definition: cells of 2^k pixels
// (2^k >= the shorter side - 1) with gaussian corners; at each step s the centres take the mean
// of their corners, then every point (i h, j h) with i + j even, h = s/2, adds
// k (h sqrt2 / cell)^H times a gaussian; the edge midpoints take the mean of their neighbours at
// distance h (three on the border), then every point (i h, j h) adds k (h / cell)^H times one;
// k = sqrt(1 - 2^(H - 1)). The corners' gaussians are white noise at (x, y, frame), the additions'
// at (x, y, frame, n) for the n-th sub-step. In 1D every row is a line: the midpoints, then
// every point (i h, row) adds sqrt(1 - 2^(2H - 2)) (h / cell)^H times a gaussian.
std::vector<double> diamondSquare(int width, int height, int dimensions, double hurst, int frame,
                                  std::uint32_t seed) {
  const bool planar = dimensions == 2;
  const int cell = powerOfTwoAtLeast(std::max(1, (planar ? std::min(width, height) : width) - 1));
  const int gw = std::max(1, (width - 1 + cell - 1) / cell) * cell + 1;
  const int gh = planar ? std::max(1, (height - 1 + cell - 1) / cell) * cell + 1 : height;
  std::vector<double> g(static_cast<std::size_t>(gw) * gh, 0.0);
  for (int y = 0; y < gh; y += planar ? cell : 1) {
    for (int x = 0; x < gw; x += cell) g[y * gw + x] = reference::whiteGaussian3(x, y, frame, seed);
  }
  int substep = 0;
  // Adds `deviation` times a gaussian to every point of spacing (sx, sy), only i + j even with
  // `diagonal`.
  auto add = [&](int sx, int sy, bool diagonal, double deviation) {
    ++substep;
    for (int y = 0; y < gh; y += sy) {
      for (int x = 0; x < gw; x += sx) {
        if (diagonal && (x / sx + y / sy) % 2 != 0) continue;
        g[y * gw + x] += deviation * reference::whiteGaussian4(x, y, frame, substep, seed);
      }
    }
  };
  const double k = std::sqrt(1.0 - std::pow(2.0, hurst - 1.0));
  for (int s = cell; s >= 2; s /= 2) {
    const int h = s / 2;
    if (!planar) {
      for (int y = 0; y < gh; ++y) {
        for (int x = h; x < gw; x += s) {
          g[y * gw + x] = 0.5 * (g[y * gw + x - h] + g[y * gw + x + h]);
        }
      }
      add(h, 1, false,
          std::sqrt(1.0 - std::pow(2.0, 2.0 * hurst - 2.0)) * std::pow(double(h) / cell, hurst));
      continue;
    }
    for (int y = h; y < gh; y += s) {
      for (int x = h; x < gw; x += s) {
        g[y * gw + x] = 0.25 * (g[(y - h) * gw + x - h] + g[(y - h) * gw + x + h] +
                                g[(y + h) * gw + x - h] + g[(y + h) * gw + x + h]);
      }
    }
    add(h, h, true, k * std::pow(std::sqrt(2.0) * h / cell, hurst));
    for (int y = 0; y < gh; y += h) {
      for (int x = (y / h) % 2 == 0 ? h : 0; x < gw; x += s) {
        double sum = 0;
        int count = 0;
        const int nx[] = {x - h, x + h, x, x}, ny[] = {y, y, y - h, y + h};
        for (int i = 0; i < 4; ++i) {
          if (nx[i] >= 0 && nx[i] < gw && ny[i] >= 0 && ny[i] < gh) {
            sum += g[ny[i] * gw + nx[i]];
            ++count;
          }
        }
        g[y * gw + x] = sum / count;
      }
    }
    add(h, h, false, k * std::pow(double(h) / cell, hurst));
  }
  std::vector<double> frame_values;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) frame_values.push_back(g[y * gw + x]);
  }
  return frame_values;
}

}  // namespace

TEST_CASE("midpoint displacement equals diamond-square on the power-of-two grid, any size",
          "[midpoint]") {
  struct Size {
    int width, height, dimensions;
  };
  for (const Size size : {Size{33, 20, 2}, Size{70, 70, 2}, Size{100, 7, 2}, Size{1, 1, 2},
                          Size{2, 3, 2}, Size{129, 4, 1}, Size{37, 2, 1}}) {
    INFO(size.width << "x" << size.height << ", " << size.dimensions << "D");
    const std::vector<float> device = render(size.width, size.height, size.dimensions, 0.7, 3, 17);
    const std::vector<double> expected =
        diamondSquare(size.width, size.height, size.dimensions, 0.7, 3, 17);
    REQUIRE(device.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      REQUIRE(device[i] == Approx(expected[i]).margin(1e-5));
    }
  }
}

TEST_CASE("midpoint displacement is deterministic per seed and frame", "[midpoint]") {
  const std::vector<float> first = render(64, 48, 2, 0.8, 0, 1);
  CHECK(first == render(64, 48, 2, 0.8, 0, 1));
  CHECK(first != render(64, 48, 2, 0.8, 0, 2));
  CHECK(first != render(64, 48, 2, 0.8, 1, 1));
}

TEST_CASE("midpoint displacement's structure function grows as distance^(2H) on both axes",
          "[midpoint]") {
  for (double hurst : {0.2, 0.3, 0.5, 0.8, 0.9}) {
    INFO("H " << hurst);
    // E (v(p + d) - v(p))^2 along rows and along columns, for d = 2 and 32, over eight seeds.
    const int side = 257;
    double structure[2][2] = {};  // [axis][d = 2, 32]
    for (std::uint32_t seed = 0; seed < 8; ++seed) {
      const std::vector<float> v = render(side, side, 2, hurst, 0, seed);
      for (int axis = 0; axis < 2; ++axis) {
        for (int lag = 0; lag < 2; ++lag) {
          const int d = lag == 0 ? 2 : 32;
          double sum = 0;
          for (int y = 0; y + (axis == 1 ? d : 0) < side; ++y) {
            for (int x = 0; x + (axis == 0 ? d : 0) < side; ++x) {
              const int other = axis == 0 ? y * side + x + d : (y + d) * side + x;
              const double diff = double(v[other]) - v[y * side + x];
              sum += diff * diff;
            }
          }
          structure[axis][lag] += sum;
        }
      }
    }
    for (int axis = 0; axis < 2; ++axis) {
      INFO((axis == 0 ? "along x" : "along y"));
      // Both sums over the same number of pairs up to (side - 32) / (side - 2): negligible.
      const double slope =
          std::log2(structure[axis][1] * (side - 2) / (structure[axis][0] * (side - 32))) / 4.0;
      CHECK(slope == Approx(2 * hurst).margin(0.1));
    }
  }
}
