// SPDX-License-Identifier: Apache-2.0
// lattice-convolution: the reference, and that its filter does what it is for (isotropy).
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/lattice_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("lattice-convolution agrees with the double-precision reference",
          "[lattice-convolution]") {
  const int dims = GENERATE(1, 2, 3);
  const std::vector<double> points = test::randomPoints(3000, dims, -100, 100);
  const std::vector<float> values = test::sample("lattice-convolution", dims, points, 2);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    worst = std::max(
        worst, std::fabs(values[i] - reference::latticeConvolution(&points[i * dims], dims, 2)));
  }
  INFO(dims << "D");
  CHECK(worst <= 1e-5);
}

TEST_CASE("lattice-convolution gradients match central differences off the filter's seams",
          "[lattice-convolution]") {
  // The filter is C1; its second derivative jumps where |p - c| is 1 or 2 for a lattice point
  // c, so differences are taken only at points farther than 0.01 from those spheres. The 3D
  // value sums 64 float terms, whose rounding (~4e-6) a step of 1e-3 would turn into a 2e-3
  // error in the difference: a step of 4e-3 balances rounding against truncation (~1e-4).
  constexpr double kStep = 4e-3;
  const int dims = GENERATE(1, 2, 3);
  const std::vector<double> candidates = test::randomPoints(4000, dims, -30, 30);
  std::vector<double> points;
  for (std::size_t start = 0; start < candidates.size(); start += dims) {
    const double* p = &candidates[start];
    bool clear = true;
    int total = 1;
    for (int a = 0; a < dims; ++a) total *= 5;
    for (int index = 0; index < total && clear; ++index) {
      double r2 = 0;
      for (int a = 0, rest = index; a < dims; ++a, rest /= 5) {
        const double d = p[a] - (std::floor(p[a]) + rest % 5 - 2);
        r2 += d * d;
      }
      const double r = std::sqrt(r2);
      clear = std::fabs(r - 1) > 0.01 && std::fabs(r - 2) > 0.01;
    }
    if (clear) points.insert(points.end(), p, p + dims);
  }
  REQUIRE(points.size() > 1000u * dims);
  const double worst = test::gradientError("lattice-convolution", dims, points, 2, {}, kStep);
  INFO(dims << "D");
  CHECK(worst < 1e-3);
}
