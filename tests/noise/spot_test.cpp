// SPDX-License-Identifier: Apache-2.0
// spot: every spot function, with fixed and flowing orientation, against the reference.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/spot_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("spot noise agrees with the double-precision reference", "[spot]") {
  const int dims = GENERATE(1, 2);
  const std::string spot = GENERATE("disk", "gaussian", "ellipse");
  const double flow = GENERATE(0.0, 1.5);
  const reference::SpotParams params{2.5, spot, 0.6, 0.3, 30.0, flow};
  const std::vector<double> points = test::randomPoints(4000, dims, -100, 100);
  const std::vector<float> values = test::sample("spot", dims, points, 7,
                                                 {{"density", "2.5"},
                                                  {"spot", spot},
                                                  {"size", "0.6"},
                                                  {"aspect", "0.3"},
                                                  {"orientation", "30"},
                                                  {"flow", std::to_string(flow)}});
  // Disks and ellipses are step functions: a point within float rounding of an edge may fall on
  // either side, so those compare by the share of points that agree.
  std::size_t agree = 0;
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double error =
        std::fabs(values[i] - reference::spotNoise(&points[i * dims], dims, 7, params));
    agree += error <= 1e-5;
    worst = std::max(worst, error);
  }
  INFO(dims << "D " << spot << " flow " << flow);
  if (spot == "gaussian") {
    CHECK(worst <= 1e-5);
  } else {
    CHECK(agree >= values.size() - values.size() / 1000);
  }
}
