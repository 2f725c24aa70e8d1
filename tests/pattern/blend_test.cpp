// SPDX-License-Identifier: Apache-2.0
// Blend nodes against their definition evaluated from their children alone: (1 - w) a + w b and
// its gradient likewise, a itself at w = 0, values within the documented range, and a weight
// outside [0, 1] refused by its path.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/renderer.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

std::vector<float> sampleOf(const PatternNode& node, const std::vector<double>& points,
                            std::vector<float>* gradients) {
  return samplePattern(test::testDevice(), node, points, gradients);
}

PatternNode blendOf(double weight) {
  return test::patternOf({"pattern.type=blend", "pattern.weight=" + std::to_string(weight),
                          "pattern.a.type=simplex", "pattern.b.type=worley"});
}

}  // namespace

TEST_CASE("a blend is (1 - w) a + w b of its children, its gradient likewise", "[pattern]") {
  const std::vector<double> points = test::randomPoints(2000, 3, -20, 20);
  std::vector<float> a_gradients, b_gradients;
  const std::vector<float> a =
      sampleOf(test::patternOf({"pattern.type=simplex"}), points, &a_gradients);
  const std::vector<float> b =
      sampleOf(test::patternOf({"pattern.type=worley"}), points, &b_gradients);
  for (const double w : {0.0, 0.3, 0.75, 1.0}) {
    INFO("weight " << w);
    std::vector<float> gradients;
    const std::vector<float> blend = sampleOf(blendOf(w), points, &gradients);
    REQUIRE(blend.size() == a.size());
    for (std::size_t i = 0; i < blend.size(); ++i) {
      REQUIRE(blend[i] == Approx((1 - w) * a[i] + w * b[i]).margin(1e-6));
      if (w == 0) REQUIRE(blend[i] == a[i]);
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::size_t k = i * 3 + axis;
        REQUIRE(gradients[k] == Approx((1 - w) * a_gradients[k] + w * b_gradients[k]).margin(1e-5));
      }
    }
  }
}

TEST_CASE("a blend's values lie in its documented range", "[pattern]") {
  const PatternNode blend = blendOf(0.3);
  const Range range = blend.range(0);
  CHECK(range.min < range.max);
  const std::vector<double> points = test::randomPoints(20000, 3, -1000, 1000);
  for (const float v : sampleOf(blend, points, nullptr)) {
    REQUIRE(v >= range.min);
    REQUIRE(v <= range.max);
  }
}

TEST_CASE("a blend's weight outside [0, 1] is refused by its path", "[pattern]") {
  CHECK_THROWS_WITH(test::patternOf({"pattern.type=blend", "pattern.weight=1.5"}),
                    Contains("pattern.weight") && Contains("[0, 1]"));
}
