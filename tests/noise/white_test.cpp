// SPDX-License-Identifier: Apache-2.0
// white: agreement with the reference hash, uniformity, and independence of neighbouring cells.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/hash_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

// White noise of `dimensions` at the centres of cells (i, j, k0, w0) for i, j in [0, side).
std::vector<float> whiteGrid(int dimensions, int side, std::uint32_t seed) {
  std::vector<double> points;
  points.reserve(static_cast<std::size_t>(side) * side * dimensions);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const double cell[4] = {i + 0.5, j + 0.5, 17.5, -3.5};
      if (dimensions == 1) {
        points.push_back(j * side + i + 0.5);
      } else {
        points.insert(points.end(), cell, cell + dimensions);
      }
    }
  }
  return test::sample("white", dimensions, points, seed);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  const double n = static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
    saa += a[i] * a[i];
    sbb += b[i] * b[i];
    sab += a[i] * b[i];
  }
  return (sab / n - sa / n * sb / n) /
         std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

// Pearson's chi-square statistic of observed counts against equal expected counts.
double chiSquare(const std::vector<double>& counts, double total) {
  const double expected = total / static_cast<double>(counts.size());
  double chi = 0;
  for (double c : counts) chi += (c - expected) * (c - expected) / expected;
  return chi;
}

// The 0.999 quantile of chi-square with 63 degrees of freedom.
constexpr double kChiSquare63At999 = 103.44;

}  // namespace

TEST_CASE("white noise equals the reference lattice hash in 1D to 4D", "[white][reference]") {
  const int dims = GENERATE(1, 2, 3, 4);
  const std::uint32_t seed = GENERATE(0u, 42u);
  const std::vector<double> points = test::randomPoints(5000, dims, -1e6, 1e6, dims);
  const std::vector<float> values = test::sample("white", dims, points, seed);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::int64_t cell[4];
    for (int axis = 0; axis < dims; ++axis) {
      cell[axis] = static_cast<std::int64_t>(std::floor(points[i * dims + axis]));
    }
    const double expected = reference::hashToSigned(reference::latticeHash(cell, dims, seed));
    // The kernel maps the hash in float: two roundings of at most half an ulp of [1, 2).
    REQUIRE(std::fabs(values[i] - expected) <= 2.5e-7);
  }
}

TEST_CASE("white noise is uniform on [-1, 1]: chi-square over 64 bins of 1e6 cells", "[white]") {
  const int dims = GENERATE(1, 2, 3, 4);
  const std::vector<float> values = whiteGrid(dims, 1000, 7);
  std::vector<double> counts(64, 0.0);
  double sum = 0;
  for (float v : values) {
    REQUIRE(v >= -1.0f);
    REQUIRE(v <= 1.0f);
    counts[std::min(63, static_cast<int>((v + 1.0f) * 32.0f))] += 1;
    sum += v;
  }
  INFO(dims << "D");
  CHECK(chiSquare(counts, static_cast<double>(values.size())) < kChiSquare63At999);
  CHECK(std::fabs(sum / values.size()) < 0.005);
}

TEST_CASE("neighbouring white noise cells are independent", "[white]") {
  const int dims = GENERATE(2, 3, 4);
  constexpr int kSide = 1000;
  const std::vector<float> values = whiteGrid(dims, kSide, 11);
  // Pairs of horizontal and of vertical neighbours.
  for (int direction = 0; direction < 2; ++direction) {
    std::vector<double> a, b;
    std::vector<double> joint(64, 0.0);
    for (int j = 0; j + 1 < kSide; ++j) {
      for (int i = 0; i + 1 < kSide; ++i) {
        const float here = values[j * kSide + i];
        const float next = direction == 0 ? values[j * kSide + i + 1] : values[(j + 1) * kSide + i];
        a.push_back(here);
        b.push_back(next);
        const int bin_here = std::min(7, static_cast<int>((here + 1.0f) * 4.0f));
        const int bin_next = std::min(7, static_cast<int>((next + 1.0f) * 4.0f));
        joint[bin_here * 8 + bin_next] += 1;
      }
    }
    INFO(dims << "D, direction " << direction);
    // Five standard errors of a correlation estimated from ~1e6 independent pairs.
    CHECK(std::fabs(correlation(a, b)) < 5.0 / std::sqrt(static_cast<double>(a.size())));
    CHECK(chiSquare(joint, static_cast<double>(a.size())) < kChiSquare63At999);
  }
}

TEST_CASE("white noise depends on the seed", "[white]") {
  const std::vector<float> a = whiteGrid(2, 100, 1);
  const std::vector<float> b = whiteGrid(2, 100, 2);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
  CHECK(same < a.size() / 1000);
}

TEST_CASE("gaussian white noise: Box-Muller of the cell hash, mean 0, variance 1, normal tails",
          "[white]") {
  const std::vector<double> points = test::randomPoints(1'000'000, 2, -1e5, 1e5);
  const std::vector<float> values =
      test::sample("white", 2, points, 4, {{"distribution", "gaussian"}});
  double sum = 0, squares = 0, fourth = 0;
  std::size_t within1 = 0, within2 = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    sum += v;
    squares += v * v;
    fourth += v * v * v * v;
    within1 += std::fabs(v) < 1.0;
    within2 += std::fabs(v) < 2.0;
    if (i < 1000) {  // the documented construction, computed independently
      std::int64_t cell[2] = {static_cast<std::int64_t>(std::floor(points[2 * i])),
                              static_cast<std::int64_t>(std::floor(points[2 * i + 1]))};
      const std::uint32_t h = reference::latticeHash(cell, 2, 4);
      const double u1 = ((h >> 8) + 1) / 16777216.0;
      const double u2 = (reference::lowbias32(h) >> 8) / 16777216.0;
      REQUIRE(v == Approx(std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2)).margin(2e-5));
    }
  }
  const double n = static_cast<double>(values.size());
  CHECK(std::fabs(sum / n) < 0.005);
  CHECK(squares / n == Approx(1.0).margin(0.01));
  CHECK(fourth / n == Approx(3.0).margin(0.05));  // a normal distribution's kurtosis
  CHECK(within1 / n == Approx(0.6827).margin(0.003));
  CHECK(within2 / n == Approx(0.9545).margin(0.002));
}
