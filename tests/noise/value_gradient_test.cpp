// SPDX-License-Identifier: Apache-2.0
// value-gradient: the blend's end points are value and gradient noise, the Hermite mode meets
// its lattice values and tangents, and both agree with the reference.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/lattice_reference.h"
#include "reference/value_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

std::vector<float> valueGradient(const std::vector<double>& points, int dims, double weight,
                                 const std::string& mode, std::vector<float>* gradients = nullptr) {
  return test::sample("value-gradient", dims, points, 5,
                      {{"weight", std::to_string(weight)}, {"mode", mode}}, gradients);
}

}  // namespace

TEST_CASE("value-gradient runs from value noise (w = 0) to gradient noise (w = 1)",
          "[value-gradient]") {
  const int dims = GENERATE(1, 2, 3);
  const std::vector<double> points = test::randomPoints(5000, dims, -100, 100);
  const std::vector<float> value = test::sample("value", dims, points, 5, {{"interp", "hermite"}});
  const std::vector<float> gradient = test::sample("perlin-classic", dims, points, 5);
  const std::vector<float> w0 = valueGradient(points, dims, 0.0, "blend");
  const std::vector<float> w1 = valueGradient(points, dims, 1.0, "blend");
  const std::vector<float> w25 = valueGradient(points, dims, 0.25, "blend");
  for (std::size_t i = 0; i < points.size() / dims; ++i) {
    REQUIRE(std::fabs(w0[i] - value[i]) < 1e-6);
    REQUIRE(std::fabs(w1[i] - gradient[i]) < 1e-6);
    REQUIRE(std::fabs(w25[i] - (0.75 * value[i] + 0.25 * gradient[i])) < 1e-6);
  }
}

TEST_CASE("value-gradient's Hermite mode agrees with the reference", "[value-gradient]") {
  const int dims = GENERATE(1, 2, 3);
  const double weight = GENERATE(0.25, 0.75);
  const std::vector<double> points = test::randomPoints(5000, dims, -100, 100);
  const std::vector<float> values = valueGradient(points, dims, weight, "hermite");
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double expected = reference::valueGradientHermite(&points[i * dims], dims, 5, weight);
    worst = std::max(worst, std::fabs(values[i] - expected));
  }
  CHECK(worst <= 1e-5);
}

TEST_CASE("the Hermite spline takes the lattice values and gradients as tangents",
          "[value-gradient]") {
  const int dims = GENERATE(1, 2, 3);
  std::vector<double> points;
  for (int i = -10; i <= 10; ++i) {
    for (int a = 0; a < dims; ++a) points.push_back(double(2 * i + a));
  }
  std::vector<float> gradients, classic_gradients, zero_tangents;
  const std::vector<float> values = valueGradient(points, dims, 0.5, "hermite", &gradients);
  const std::vector<float> lattice = test::sample("white", dims, points, 5);
  test::sample("perlin-classic", dims, points, 5, {}, &classic_gradients);
  for (std::size_t i = 0; i < values.size(); ++i) {
    CHECK(values[i] == Approx(0.5 * lattice[i]).margin(1e-6));
    for (int a = 0; a < dims; ++a) {
      CHECK(gradients[i * dims + a] == Approx(0.5 * classic_gradients[i * dims + a]).margin(1e-5));
    }
  }
}
