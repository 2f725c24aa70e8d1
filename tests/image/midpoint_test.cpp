// midpoint: equal to a direct diamond-square on the power-of-two grid, for any frame size and in
// 1D; deterministic per seed; the structure function grows as distance^(2H).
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

// Diamond-square from its definition: cells of 2^k pixels (2^k >= the shorter side - 1) with
// gaussian corners; at each step s the centres, then the edge midpoints, take the mean of their
// neighbours at distance h = s/2 (three on the border) plus (h / cell)^H times a gaussian; the
// gaussian of grid point (x, y) is white noise at (x, y, frame). In 1D every row is a line.
std::vector<double> diamondSquare(int width, int height, int dimensions, double hurst, int frame,
                                  std::uint32_t seed) {
  const bool planar = dimensions == 2;
  const int cell = powerOfTwoAtLeast(std::max(1, (planar ? std::min(width, height) : width) - 1));
  const int gw = std::max(1, (width - 1 + cell - 1) / cell) * cell + 1;
  const int gh = planar ? std::max(1, (height - 1 + cell - 1) / cell) * cell + 1 : height;
  std::vector<double> g(static_cast<std::size_t>(gw) * gh, 0.0);
  auto noise = [&](int x, int y) { return reference::whiteGaussian3(x, y, frame, seed); };
  for (int y = 0; y < gh; y += planar ? cell : 1) {
    for (int x = 0; x < gw; x += cell) g[y * gw + x] = noise(x, y);
  }
  for (int s = cell; s >= 2; s /= 2) {
    const int h = s / 2;
    const double deviation = std::pow(double(h) / cell, hurst);
    if (!planar) {
      for (int y = 0; y < gh; ++y) {
        for (int x = h; x < gw; x += s) {
          g[y * gw + x] = 0.5 * (g[y * gw + x - h] + g[y * gw + x + h]) + deviation * noise(x, y);
        }
      }
      continue;
    }
    for (int y = h; y < gh; y += s) {
      for (int x = h; x < gw; x += s) {
        g[y * gw + x] = 0.25 * (g[(y - h) * gw + x - h] + g[(y - h) * gw + x + h] +
                                g[(y + h) * gw + x - h] + g[(y + h) * gw + x + h]) +
                        deviation * noise(x, y);
      }
    }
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
        g[y * gw + x] = sum / count + deviation * noise(x, y);
      }
    }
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

TEST_CASE("midpoint displacement's structure function grows as distance^(2H)", "[midpoint]") {
  for (double hurst : {0.3, 0.8}) {
    INFO("H " << hurst);
    // E (v(x + d) - v(x))^2 along rows, for d = 1, 2, ..., 32, over four seeds.
    std::vector<double> structure(6, 0.0);
    const int side = 257;
    for (std::uint32_t seed = 0; seed < 4; ++seed) {
      const std::vector<float> v = render(side, side, 2, hurst, 0, seed);
      for (int level = 0; level < 6; ++level) {
        const int d = 1 << level;
        double sum = 0;
        for (int y = 0; y < side; ++y) {
          for (int x = 0; x + d < side; ++x) {
            const double diff = v[y * side + x + d] - v[y * side + x];
            sum += diff * diff;
          }
        }
        structure[level] += sum / (side * (side - d));
      }
    }
    const double slope = std::log2(structure[5] / structure[1]) / 4.0;  // d = 2 to 32
    CHECK(slope == Approx(2 * hurst).margin(0.2));
  }
}
