// value: the interpolation schemes' defining properties, continuity, and the reference.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/value_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

const std::vector<std::string> kInterps = {"linear",  "cosine",      "hermite",
                                           "quintic", "catmull-rom", "composed"};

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
  // In 1D the noise between lattice values a = f(0) and b = f(1) is a + v(t) (b - a), so v and
  // u = 1 - v are read off the kernel, and v'(t) from its gradient.
  const std::vector<double> ends = {0.0, 1.0};
  for (const std::string interp : {"linear", "cosine", "hermite", "quintic"}) {
    INFO(interp);
    const std::vector<float> ab = value(ends, 1, interp);
    REQUIRE(std::fabs(ab[1] - ab[0]) > 0.1f);
    std::vector<double> ts;
    for (int k = 0; k <= 100; ++k) ts.push_back(k / 100.0);
    std::vector<float> slopes;
    const std::vector<float> f = value(ts, 1, interp, &slopes);
    const double a = ab[0], b = ab[1];
    for (std::size_t k = 0; k < ts.size(); ++k) {
      const double v = (f[k] - a) / (b - a);
      const double u = 1.0 - v;
      CHECK(std::fabs(u + v - 1.0) < 1e-12);
      CHECK(v == Approx(reference::valueWeights(interp, ts[k])[1]).margin(2e-6));
    }
    CHECK(f.front() == Approx(a).margin(1e-7));  // u(0) = 1
    CHECK(f.back() == Approx(b).margin(1e-7));   // v(1) = 1
    const bool flat_ends = interp != std::string("linear");
    CHECK((std::fabs(slopes.front()) < 1e-5) == flat_ends);  // u'(0) = v'(0) = 0
    CHECK((std::fabs(slopes.back()) < 1e-5) == flat_ends);   // u'(1) = v'(1) = 0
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
