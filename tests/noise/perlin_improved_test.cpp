// SPDX-License-Identifier: Apache-2.0
// perlin-improved: Ken Perlin's reference values, the independent reference, and its properties.
#include <catch2/catch.hpp>

#include <cmath>

#include "noisefarm/pattern.h"
#include "reference/perlin_improved_reference.h"
#include "support/golden.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("perlin-improved reproduces Perlin's reference implementation on every golden row",
          "[perlin-improved][golden]") {
  const test::GoldenTable golden = test::readGolden("perlin_improved_3d.csv");
  REQUIRE(golden.dimensions == 3);
  REQUIRE(golden.values.size() == 50);
  const std::vector<float> values = test::sample("perlin-improved", 3, golden.points);
  for (std::size_t i = 0; i < golden.values.size(); ++i) {
    INFO("row " << i + 1 << " at (" << golden.points[3 * i] << ", " << golden.points[3 * i + 1]
                << ", " << golden.points[3 * i + 2] << ")");
    CHECK(std::fabs(values[i] - golden.values[i]) <= 1e-5);
  }
}

TEST_CASE("perlin-improved agrees with the double-precision reference for several seeds",
          "[perlin-improved][reference]") {
  const std::uint32_t seed = GENERATE(0u, 1u, 77u, 4294967295u);
  const std::vector<double> points = test::randomPoints(20000, 3, -300.0, 300.0, seed + 1);
  const std::vector<float> values = test::sample("perlin-improved", 3, points, seed);
  const std::array<int, 512> table = reference::perlinPermutation(seed);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double expected =
        reference::perlinImproved(points[3 * i], points[3 * i + 1], points[3 * i + 2], table);
    worst = std::max(worst, std::fabs(values[i] - expected));
  }
  INFO("seed " << seed);
  CHECK(worst <= 1e-5);
}

TEST_CASE("perlin-improved is exactly zero at lattice points", "[perlin-improved]") {
  std::vector<double> points;
  for (int i = -20; i <= 20; ++i) points.insert(points.end(), {double(i), double(3 * i), -7.0 * i});
  for (float value : test::sample("perlin-improved", 3, points, 5)) CHECK(value == 0.0f);
}

TEST_CASE("perlin-improved stays in its documented range with mean near zero",
          "[perlin-improved]") {
  const Range range = parseNoiseSpec("perlin-improved", 3, 0, {}).range();
  const std::vector<double> points = test::randomPoints(1'000'000, 3, -1000.0, 1000.0);
  const std::vector<float> values = test::sample("perlin-improved", 3, points, 3);
  double sum = 0;
  float lo = 1, hi = -1;
  for (float v : values) {
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(lo >= range.min);
  CHECK(hi <= range.max);
  CHECK(std::fabs(sum / values.size()) < 0.02);
  // The range is not a loose bound: random points come close to it.
  CHECK(hi > 0.9f);
  CHECK(lo < -0.9f);
}

TEST_CASE("perlin-improved is periodic with period 256 on every axis", "[perlin-improved]") {
  const std::vector<double> points = test::randomPoints(1000, 3, 0.0, 256.0);
  std::vector<double> shifted = points;
  for (std::size_t i = 0; i < shifted.size(); ++i) shifted[i] += 256.0 * double(1 + i % 3);
  const std::vector<float> a = test::sample("perlin-improved", 3, points, 9);
  const std::vector<float> b = test::sample("perlin-improved", 3, shifted, 9);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::fabs(a[i] - b[i]) <= 1e-6);
}

TEST_CASE("perlin-improved in 1D and 4D agrees with the reference; 2D is 3D at z = 0",
          "[perlin-improved][reference]") {
  const std::uint32_t seed = GENERATE(0u, 13u);
  const std::array<int, 512> table = reference::perlinPermutation(seed);
  const std::vector<double> line = test::randomPoints(10000, 1, -500, 500, seed + 3);
  const std::vector<float> one = test::sample("perlin-improved", 1, line, seed);
  for (std::size_t i = 0; i < one.size(); ++i) {
    REQUIRE(std::fabs(one[i] - reference::perlinImproved1(line[i], table)) <= 1e-5);
  }
  const std::vector<double> space = test::randomPoints(10000, 4, -500, 500, seed + 4);
  const std::vector<float> four = test::sample("perlin-improved", 4, space, seed);
  for (std::size_t i = 0; i < four.size(); ++i) {
    REQUIRE(std::fabs(four[i] - reference::perlinImproved4(&space[4 * i], table)) <= 1e-5);
  }
  const std::vector<double> plane = test::randomPoints(10000, 2, -500, 500, seed + 5);
  std::vector<double> slice;
  for (std::size_t i = 0; i < plane.size(); i += 2)
    slice.insert(slice.end(), {plane[i], plane[i + 1], 0.0});
  CHECK(test::sample("perlin-improved", 2, plane, seed) ==
        test::sample("perlin-improved", 3, slice, seed));
}
