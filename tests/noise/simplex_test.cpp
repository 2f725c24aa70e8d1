// SPDX-License-Identifier: Apache-2.0
// simplex: Gustavson's reference values in 2D, 3D and 4D, rows near +-1000 included.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/simplex_reference.h"
#include "support/golden.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("simplex reproduces Gustavson's SimplexNoise.java on every golden row",
          "[simplex][golden]") {
  const int dims = GENERATE(2, 3, 4);
  const test::GoldenTable golden = test::readGolden("simplex_" + std::to_string(dims) + "d.csv");
  REQUIRE(golden.dimensions == dims);
  REQUIRE(golden.values.size() == 50);
  const std::vector<float> values = test::sample("simplex", dims, golden.points);
  for (std::size_t i = 0; i < golden.values.size(); ++i) {
    INFO(dims << "D row " << i + 1 << " at x = " << golden.points[dims * i]);
    CHECK(std::fabs(values[i] - golden.values[i]) <= 1e-5);
  }
}

TEST_CASE("simplex gradients match central differences inside simplices", "[simplex]") {
  // Gustavson's 3D and 4D kernels (radius^2 = 0.6) are slightly discontinuous across simplex
  // faces, so differences are taken only at points farther than 0.01 from every face: the
  // skewed coordinates' fractions keep away from 0, 1 and from each other (their order picks
  // the simplex).
  constexpr double kStep = 1e-3;
  const int dims = GENERATE(2, 3, 4);
  const double skew = (std::sqrt(dims + 1.0) - 1.0) / dims;
  const std::vector<double> candidates = test::randomPoints(5000, dims, -30.0, 30.0);
  std::vector<double> points;
  for (std::size_t start = 0; start < candidates.size(); start += dims) {
    const double* p = &candidates[start];
    double sum = 0;
    for (int a = 0; a < dims; ++a) sum += p[a];
    std::vector<double> f(dims);
    bool inside = true;
    for (int a = 0; a < dims; ++a) {
      const double s = p[a] + skew * sum;
      f[a] = s - std::floor(s);
      inside = inside && f[a] > 0.01 && f[a] < 0.99;
      for (int b = 0; b < a; ++b) inside = inside && std::fabs(f[a] - f[b]) > 0.01;
    }
    if (inside) points.insert(points.end(), p, p + dims);
  }
  REQUIRE(points.size() > 1000u * dims);
  const double worst = test::gradientError("simplex", dims, points, 0, {}, kStep);
  INFO(dims << "D");
  CHECK(worst < 1e-3);
}

TEST_CASE("simplex is zero at simplex vertices and depends on the seed", "[simplex]") {
  const int dims = GENERATE(2, 3, 4);
  const double unskew = (1.0 - 1.0 / std::sqrt(dims + 1.0)) / dims;
  std::vector<double> vertices;
  for (int i = -10; i <= 10; ++i) {
    std::vector<double> lattice = {double(i), double(3 * i - 1), double(-2 * i), double(i + 5)};
    double sum = 0;
    for (int a = 0; a < dims; ++a) sum += lattice[a];
    for (int a = 0; a < dims; ++a) vertices.push_back(lattice[a] - unskew * sum);
  }
  for (float value : test::sample("simplex", dims, vertices, 3)) CHECK(std::fabs(value) < 1e-6);
  const std::vector<double> points = test::randomPoints(1000, dims, -10.0, 10.0);
  CHECK(test::sample("simplex", dims, points, 1) != test::sample("simplex", dims, points, 2));
}

TEST_CASE("simplex agrees with the double-precision reference for several seeds",
          "[simplex][reference]") {
  const int dims = GENERATE(2, 3, 4);
  const std::uint32_t seed = GENERATE(0u, 21u);
  const std::vector<double> points = test::randomPoints(20000, dims, -2000, 2000, dims + seed);
  const std::vector<float> values = test::sample("simplex", dims, points, seed);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    worst = std::max(worst,
                     std::fabs(values[i] - reference::simplexNoise(&points[i * dims], dims, seed)));
  }
  INFO(dims << "D seed " << seed);
  CHECK(worst <= 1e-5);
}
