// SPDX-License-Identifier: Apache-2.0
// convolution: every filter equals a direct double-precision convolution of the same white
// noise, iterated; the variance its filter implies; parameter errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "reference/white_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

using Filter = std::vector<std::vector<double>>;

// The frame straight from the definition: out(p) = sum_q K(q) w(p - q), K's centre at q = 0,
// applied `iterations` times to the uniform white noise at cells (x, y, frame), on a window wide
// enough that every output pixel sees the infinite plane.
std::vector<double> referenceFrame(const Filter& k, int iterations, int width, int height,
                                   int frame, std::uint32_t seed) {
  const int rx = static_cast<int>(k[0].size() / 2), ry = static_cast<int>(k.size() / 2);
  int halo_x = iterations * rx, halo_y = iterations * ry;
  int w = width + 2 * halo_x, h = height + 2 * halo_y;
  std::vector<double> plane(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      plane[y * w + x] = reference::whiteUniform3(x - halo_x, y - halo_y, frame, seed);
    }
  }
  for (int n = 0; n < iterations; ++n) {
    const int ow = w - 2 * rx, oh = h - 2 * ry;
    std::vector<double> out(static_cast<std::size_t>(ow) * oh, 0.0);
    for (int y = 0; y < oh; ++y) {
      for (int x = 0; x < ow; ++x) {
        double sum = 0;
        for (int qy = -ry; qy <= ry; ++qy) {
          for (int qx = -rx; qx <= rx; ++qx) {
            // out(x, y) in window coordinates sits at plane (x + rx, y + ry).
            sum += k[qy + ry][qx + rx] * plane[(y + ry - qy) * w + (x + rx - qx)];
          }
        }
        out[y * ow + x] = sum;
      }
    }
    plane = std::move(out);
    w = ow;
    h = oh;
  }
  return plane;
}

double largestError(const std::vector<float>& device, const std::vector<double>& reference) {
  double worst = 0;
  for (std::size_t i = 0; i < device.size(); ++i) {
    worst = std::max(worst, std::fabs(device[i] - reference[i]));
  }
  return worst;
}

std::vector<float> render(int width, int height, const std::vector<std::string>& params, int frame,
                          std::uint32_t seed) {
  std::vector<std::string> overrides = {"pattern.type=convolution", "pattern.dimensions=2",
                                        "pattern.seed=" + std::to_string(seed)};
  for (const std::string& p : params) overrides.push_back("pattern." + p);
  return test::renderValues(width, height, overrides, frame);
}

}  // namespace

TEST_CASE("box-filtered noise equals a CPU convolution of the same white noise to 1e-6",
          "[convolution]") {
  const Filter box(3, std::vector<double>(3, 1.0 / 9.0));
  for (int iterations : {1, 2, 3}) {
    INFO("iterations " << iterations);
    const std::vector<float> device =
        render(67, 45, {"iterations=" + std::to_string(iterations)}, 5, 11);
    CHECK(largestError(device, referenceFrame(box, iterations, 67, 45, 5, 11)) < 1e-6);
  }
}

TEST_CASE("the lecture's, gaussian and custom filters convolve, not correlate", "[convolution]") {
  Filter lecture = {
      {0, 0, 5, 0, 0}, {0, 1, 10, 1, 0}, {1, 2, 10, 2, 1}, {0, 1, 10, 1, 0}, {0, 0, 5, 0, 0}};
  for (auto& row : lecture) {
    for (double& w : row) w /= 55;
  }
  CHECK(largestError(render(40, 33, {"filter=\"lecture\"", "iterations=2"}, 0, 3),
                     referenceFrame(lecture, 2, 40, 33, 0, 3)) < 2e-6);

  // Lopsided, so that a flipped or transposed filter would differ; not normalised.
  const Filter custom = {{0, 0, 0.5, 0, 1}, {0, 2, 0, 0, 0}, {0, 0, 1, 0, -3}};
  CHECK(
      largestError(render(31, 29,
                          {"filter=\"custom\"", "weights=[[0,0,0.5,0,1],[0,2,0,0,0],[0,0,1,0,-3]]",
                           "normalize_weights=false"},
                          2, 8),
                   referenceFrame(custom, 1, 31, 29, 2, 8)) < 1e-5);

  const double sigma = 1.3;
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  Filter gaussian(2 * radius + 1, std::vector<double>(2 * radius + 1));
  double sum = 0;
  for (int y = -radius; y <= radius; ++y) {
    for (int x = -radius; x <= radius; ++x) {
      sum += gaussian[y + radius][x + radius] = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
    }
  }
  for (auto& row : gaussian) {
    for (double& w : row) w /= sum;
  }
  CHECK(largestError(render(50, 20, {"filter=\"gaussian\"", "sigma=1.3"}, 1, 1),
                     referenceFrame(gaussian, 1, 50, 20, 1, 1)) < 2e-6);
}

TEST_CASE("convolution noise has the variance of white noise times the filter's energy",
          "[convolution]") {
  // The box once: uniform white noise has variance 1/3, the filter energy 9 (1/9)^2.
  const std::vector<float> values = render(512, 512, {}, 0, 4);
  double sum = 0, squares = 0;
  for (float v : values) {
    sum += v;
    squares += double(v) * v;
  }
  const double n = static_cast<double>(values.size());
  const double variance = squares / n - (sum / n) * (sum / n);
  CHECK(variance == Approx(1.0 / 27.0).epsilon(0.03));
}

TEST_CASE("bad convolution filters are job errors naming pattern.weights", "[convolution][job]") {
  auto error = [](const std::vector<std::string>& extra) {
    std::vector<std::string> overrides = {"pattern.type=convolution", "pattern.filter=\"custom\""};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    return test::jobErrorOf(overrides);
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(error({"pattern.weights=[[1,1],[1,1]]"}),
             Contains("pattern.weights") && Contains("must be odd"));
  CHECK_THAT(error({"pattern.weights=[[1,2,1],[2,4,2]]"}), Contains("odd"));
  CHECK_THAT(error({"pattern.weights=[[1,2,1],[2,\"x\",2],[1,2,1]]"}),
             Contains("pattern.weights") && Contains("row 2, column 2"));
  CHECK_THAT(error({"pattern.weights=[[1,2,1],[2,4]]"}), Contains("pattern.weights"));
  CHECK_THAT(error({"pattern.weights=[[1,-1,0]]"}), Contains("sum to 0"));
  CHECK(error({"pattern.weights=[[1,-1,0]]", "pattern.normalize_weights=false"}).empty());
}
