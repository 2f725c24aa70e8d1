// SPDX-License-Identifier: Apache-2.0
// sparse-convolution: the reference, and the unit variance its scaling promises.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/sparse_convolution_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("sparse-convolution agrees with the double-precision reference", "[sparse-convolution]") {
  const int dims = GENERATE(2, 3);
  const double density = GENERATE(0.5, 3.0, 10.0);
  const std::vector<double> points = test::randomPoints(3000, dims, -100, 100);
  const std::vector<float> values =
      test::sample("sparse-convolution", dims, points, 6, {{"density", std::to_string(density)}});
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double expected = reference::sparseConvolution(&points[i * dims], dims, 6, density);
    worst = std::max(worst, std::fabs(values[i] - expected));
  }
  INFO(dims << "D density " << density);
  CHECK(worst <= 1e-4);  // unit-variance values up to ~4, so 1e-5 relative
}

TEST_CASE("sparse-convolution has mean 0 and variance 1 at every density", "[sparse-convolution]") {
  const int dims = GENERATE(2, 3);
  const double density = GENERATE(0.5, 3.0, 10.0);
  const std::vector<double> points = test::randomPoints(300000, dims, -3000, 3000);
  const std::vector<float> values =
      test::sample("sparse-convolution", dims, points, 2, {{"density", std::to_string(density)}});
  double sum = 0, squares = 0;
  for (float v : values) {
    sum += v;
    squares += double(v) * v;
  }
  const double n = static_cast<double>(values.size());
  INFO(dims << "D density " << density);
  CHECK(std::fabs(sum / n) < 0.02);
  CHECK(squares / n == Approx(1.0).margin(0.03));
}
