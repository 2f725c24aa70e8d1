// SPDX-License-Identifier: Apache-2.0
// perlin-classic and perlin-wavelet: the reference, zeros at lattice points, unit gradients
// uniform on the sphere, and the equality of the wavelet and interpolation forms.
#include <catch2/catch.hpp>

#include <cmath>

#include "noisefarm/pattern.h"
#include "reference/perlin_classic_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("perlin-classic agrees with the double-precision reference", "[perlin-classic]") {
  const int dims = GENERATE(1, 2, 3, 4);
  const std::uint32_t seed = GENERATE(0u, 9u);
  const std::vector<double> points = test::randomPoints(5000, dims, -300, 300, dims + seed);
  const std::vector<float> values = test::sample("perlin-classic", dims, points, seed);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    worst = std::max(
        worst, std::fabs(values[i] - reference::perlinClassic(&points[i * dims], dims, seed)));
  }
  INFO(dims << "D seed " << seed);
  CHECK(worst <= 1e-5);
}

TEST_CASE("the lecture's wavelet sum equals Perlin's interpolation form", "[perlin-wavelet]") {
  const int dims = GENERATE(1, 2, 3);
  const std::vector<double> points = test::randomPoints(10000, dims, -100, 100);
  const std::vector<float> wavelet = test::sample("perlin-wavelet", dims, points, 4);
  const std::vector<float> classic = test::sample("perlin-classic", dims, points, 4);
  for (std::size_t i = 0; i < wavelet.size(); ++i)
    REQUIRE(std::fabs(wavelet[i] - classic[i]) < 1e-6);
}

TEST_CASE("gradient noises are exactly zero at lattice points", "[perlin-classic]") {
  const std::string name = GENERATE("perlin-classic", "perlin-wavelet", "perlin-improved");
  const int dims = GENERATE(1, 2, 3);
  std::vector<double> points;
  for (int i = -15; i <= 15; ++i) {
    for (int a = 0; a < dims; ++a) points.push_back(double(i * (a + 2) - a));
  }
  INFO(name << " " << dims << "D");
  for (float v : test::sample(name, dims, points, 6)) CHECK(v == 0.0f);
}

TEST_CASE("perlin-classic's gradients are unit vectors spread evenly over the sphere",
          "[perlin-classic]") {
  const int dims = GENERATE(2, 3, 4);
  const std::vector<float> table = gradientTable(dims, 0);
  REQUIRE(table.size() == 256u * dims);
  std::vector<double> mean(dims, 0.0);
  for (std::size_t i = 0; i < 256; ++i) {
    double length = 0;
    for (int a = 0; a < dims; ++a) {
      length += double(table[i * dims + a]) * table[i * dims + a];
      mean[a] += table[i * dims + a] / 256.0;
    }
    CHECK(std::sqrt(length) == Approx(1.0).margin(1e-6));
  }
  // The mean of 256 uniform unit vectors has a standard error of 1/sqrt(256 dims).
  for (double m : mean) CHECK(std::fabs(m) < 4.0 / std::sqrt(256.0 * dims));
}
