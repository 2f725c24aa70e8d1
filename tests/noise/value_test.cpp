// SPDX-License-Identifier: Apache-2.0
// value: the interpolation schemes' defining properties, continuity, and the reference.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/value_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

const std::vector<std::string> kInterps = {"linear",      "cosine",   "hermite", "quintic",
                                           "catmull-rom", "composed", "wiener"};

std::vector<float> value(const std::vector<double>& points, int dims, const std::string& interp,
                         std::vector<float>* gradients = nullptr, std::uint32_t seed = 3) {
  return test::sample("value", dims, points, seed, {{"interp", interp}}, gradients);
}

}  // namespace

TEST_CASE("value noise agrees with the double-precision reference", "[value][reference]") {
  const std::string interp = GENERATE_COPY(from_range(kInterps));
  const int dims = GENERATE(1, 2, 3, 4);
  const std::vector<double> points = test::randomPoints(dims == 4 ? 500 : 5000, dims, -100, 100);
  const std::vector<float> values = value(points, dims, interp);
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    worst = std::max(
        worst, std::fabs(values[i] - reference::valueNoise(&points[i * dims], dims, 3, interp)));
  }
  INFO(interp << " " << dims << "D");
  CHECK(worst <= 1e-5);
}

TEST_CASE("value noise interpolates: at lattice points it is the white noise of the cell",
          "[value]") {
  const std::string interp = GENERATE_COPY(from_range(kInterps));
  std::vector<double> points;
  for (int i = -30; i <= 30; ++i) points.insert(points.end(), {double(i), double(7 - 2 * i)});
  const std::vector<float> white = test::sample("white", 2, points, 3);
  CHECK(value(points, 2, interp) == white);
}

TEST_CASE("blend functions: u + v = 1, u(0) = 1, v(1) = 1, zero end slopes where claimed",
          "[value]") {
  // In 1D the noise over the cell [0, 1] is u(t) a + v(t) b for lattice values a = f(0) and
  // b = f(1). Two seeds give two such equations, which determine u(t) and v(t) separately, so
  // each property below is measured, not assumed; their slopes come the same way from the
  // kernel's gradients.
  const std::vector<double> ends = {0.0, 1.0};
  std::vector<double> ts;
  for (int k = 0; k <= 100; ++k) ts.push_back(k / 100.0);
  for (const std::string interp : {"linear", "cosine", "hermite", "quintic"}) {
    INFO(interp);
    std::vector<float> ab[2], f[2], slopes[2];
    for (int s = 0; s < 2; ++s) {
      ab[s] = value(ends, 1, interp, nullptr, 3 + s);
      f[s] = value(ts, 1, interp, &slopes[s], 3 + s);
    }
    const double det = double(ab[0][0]) * ab[1][1] - double(ab[1][0]) * ab[0][1];
    REQUIRE(std::fabs(det) > 0.1);
    auto solve = [&](double f0, double f1, double& u, double& v) {
      u = (f0 * ab[1][1] - f1 * ab[0][1]) / det;
      v = (ab[0][0] * f1 - ab[1][0] * f0) / det;
    };
    for (std::size_t k = 0; k < ts.size(); ++k) {
      double u, v;
      solve(f[0][k], f[1][k], u, v);
      CHECK(u + v == Approx(1.0).margin(1e-5));
      CHECK(v == Approx(reference::valueWeights(interp, ts[k])[1]).margin(1e-5));
    }
    double u0, v0, u1, v1, du0, dv0, du1, dv1;
    solve(f[0].front(), f[1].front(), u0, v0);
    solve(f[0].back(), f[1].back(), u1, v1);
    solve(slopes[0].front(), slopes[1].front(), du0, dv0);
    solve(slopes[0].back(), slopes[1].back(), du1, dv1);
    CHECK(u0 == Approx(1.0).margin(1e-6));
    CHECK(v1 == Approx(1.0).margin(1e-6));
    const bool flat_ends = interp != std::string("linear");
    for (double slope : {du0, dv0, du1, dv1}) CHECK((std::fabs(slope) < 1e-5) == flat_ends);
  }
}

TEST_CASE("value noise is C0 everywhere and C1 across cell faces except when linear", "[value]") {
  constexpr double kEpsilon = 1e-4;
  const std::string interp = GENERATE_COPY(from_range(kInterps));
  INFO(interp);
  std::vector<double> below, above;
  for (int i = -20; i < 20; ++i) {
    const double y = 0.37 + 0.05 * i;
    below.insert(below.end(), {i - kEpsilon, y});
    above.insert(above.end(), {i + kEpsilon, y});
  }
  std::vector<float> gb, ga;
  const std::vector<float> vb = value(below, 2, interp, &gb), va = value(above, 2, interp, &ga);
  double value_jump = 0, slope_jump = 0;
  for (std::size_t i = 0; i < vb.size(); ++i) {
    value_jump = std::max(value_jump, double(std::fabs(va[i] - vb[i])));
    slope_jump = std::max(slope_jump, double(std::fabs(ga[2 * i] - gb[2 * i])));
  }
  CHECK(value_jump < 10 * kEpsilon);  // |f'| stays below 5, so no jump beyond 2 eps |f'|
  if (interp == "linear") {
    CHECK(slope_jump > 0.1);  // the slope changes at every face
  } else {
    CHECK(slope_jump < 0.01);
  }
}

TEST_CASE("composed interpolation is the Catmull-Rom cubic", "[value]") {
  const std::vector<double> points = test::randomPoints(5000, 3, -50, 50);
  const std::vector<float> composed = value(points, 3, "composed");
  const std::vector<float> catmull_rom = value(points, 3, "catmull-rom");
  for (std::size_t i = 0; i < composed.size(); ++i) {
    REQUIRE(std::fabs(composed[i] - catmull_rom[i]) < 1e-6);
  }
}

TEST_CASE("wiener interpolation's slope at a lattice point is the Wiener estimate", "[value]") {
  // For autocorrelation R(d) = exp(-d^2 / 2), the least-squares estimate of f'(k) from f(k - 1),
  // f(k), f(k + 1) is R(1) / (1 - R(2)) (f(k + 1) - f(k - 1)): 0.7015 against Catmull-Rom's 1/2.
  const double a = std::exp(-0.5) / (1 - std::exp(-2.0));
  std::vector<double> lattice, points;
  for (int k = -40; k <= 40; ++k) lattice.push_back(k);
  for (int k = -39; k <= 39; ++k) points.push_back(k);
  const std::vector<float> white = test::sample("white", 1, lattice, 3);
  std::vector<float> slopes;
  value(points, 1, "wiener", &slopes);
  for (std::size_t i = 0; i < points.size(); ++i) {
    CHECK(slopes[i] == Approx(a * (white[i + 2] - white[i])).margin(1e-5));
  }
}
