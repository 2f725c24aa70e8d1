// SPDX-License-Identifier: Apache-2.0
// worley: every output and metric against a brute-force search over all feature points in a
// window, at jitter 1 (the hardest case) and below.
#include <catch2/catch.hpp>

#include <cmath>

#include "reference/worley_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

TEST_CASE("worley matches a brute-force search for every output and metric", "[sweep][worley]") {
  const int dims = GENERATE(2, 3);
  const std::string output = GENERATE("f1", "f2", "f2-f1", "cell-id", "edge", "smooth-f1");
  const std::string metric =
      GENERATE("euclidean", "euclidean-squared", "manhattan", "chebyshev", "minkowski");
  const double jitter = GENERATE(1.0, 0.6);
  reference::WorleyParams params{output, metric, 1.5, jitter, 0.1};
  const std::vector<double> points = test::randomPoints(dims == 2 ? 2000 : 400, dims, -50, 50);
  const std::vector<float> values = test::sample("worley", dims, points, 8,
                                                 {{"output", output},
                                                  {"metric", metric},
                                                  {"exponent", "1.5"},
                                                  {"jitter", std::to_string(jitter)}});
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double expected = reference::worleyNoise(&points[i * dims], dims, 8, params);
    worst = std::max(worst, std::fabs(values[i] - expected) / std::max(1.0, std::fabs(expected)));
  }
  INFO(dims << "D " << output << " " << metric << " jitter " << jitter);
  CHECK(worst <= 1e-5);
}
