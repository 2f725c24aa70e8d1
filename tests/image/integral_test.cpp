// SPDX-License-Identifier: Apache-2.0
// integral: equal to the sequential recurrence within float rounding, in 1D and 2D, for every
// order; de-trending leaves zero mean, zero slope and unit RMS; the spectrum of an n-th integral
// falls as 1/f^(2n).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "noisefarm/pattern.h"
#include "reference/white_reference.h"
#include "support/spectrum.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

constexpr double kFloatEpsilon = 1.0 / (1 << 23);

std::vector<float> render(int width, int height, int dimensions, int order, bool detrend, int frame,
                          std::uint32_t seed) {
  return test::renderValues(
      width, height,
      {"pattern.type=integral", "pattern.dimensions=" + std::to_string(dimensions),
       "pattern.order=" + std::to_string(order),
       std::string("pattern.detrend=") + (detrend ? "true" : "false"),
       "pattern.seed=" + std::to_string(seed)},
      frame);
}

// The 1D recurrence, one row after another: f^(n)(x) = random(x), f^(i)(x) = f^(i)(x - 1) +
// f^(i+1)(x), f^(i)(0) = random(-1 - i).
std::vector<double> reference1d(int width, int height, int order, int frame, std::uint32_t seed) {
  std::vector<double> out;
  for (int row = 0; row < height; ++row) {
    std::vector<double> f(order + 1);
    for (int i = 0; i < order; ++i) f[i] = reference::whiteUniform3(-1 - i, row, frame, seed);
    out.push_back(f[0]);
    for (int x = 1; x < width; ++x) {
      f[order] = reference::whiteUniform3(x, row, frame, seed);
      for (int i = order - 1; i >= 0; --i) f[i] += f[i + 1];
      out.push_back(f[0]);
    }
  }
  return out;
}

// The 2D form: each order composes the point's left and upper neighbours, p[x, y] = p[x - 1, y]
// + p[x, y - 1] - p[x - 1, y - 1] + q[x, y] with q the next order, q[0, 0] replaced by the
// order's initial value random(-1 - i, -1).
std::vector<double> reference2d(int width, int height, int order, int frame, std::uint32_t seed) {
  std::vector<double> q(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) q[y * width + x] = reference::whiteUniform3(x, y, frame, seed);
  }
  for (int i = order - 1; i >= 0; --i) {
    q[0] = reference::whiteUniform3(-1 - i, -1, frame, seed);
    std::vector<double> p(q.size());
    auto at = [&](int x, int y) { return x < 0 || y < 0 ? 0.0 : p[y * width + x]; };
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        p[y * width + x] = at(x - 1, y) + at(x, y - 1) - at(x - 1, y - 1) + q[y * width + x];
      }
    }
    q = std::move(p);
  }
  return q;
}

double largestAbs(const std::vector<double>& values) {
  double m = 0;
  for (double v : values) m = std::max(m, std::fabs(v));
  return m;
}

}  // namespace

TEST_CASE("1D integral noise equals the sequential recurrence within float rounding",
          "[integral]") {
  for (int order = 1; order <= 4; ++order) {
    INFO("order " << order);
    const int width = 700, height = 3;
    const std::vector<float> device = render(width, height, 1, order, false, 2, 5);
    const std::vector<double> expected = reference1d(width, height, order, 2, 5);
    // A sum of `width` terms in float is within width * epsilon of its largest partial sum,
    // for each of the `order` sums.
    const double tolerance = width * order * kFloatEpsilon * largestAbs(expected);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      REQUIRE(std::fabs(device[i] - expected[i]) <= tolerance);
    }
    CHECK(device != render(width, height, 1, order, false, 3, 5));  // frames differ
  }
}

TEST_CASE("2D integral noise equals the sequential composition within float rounding",
          "[integral]") {
  for (int order = 1; order <= 3; ++order) {
    INFO("order " << order);
    const int width = 90, height = 61;
    const std::vector<float> device = render(width, height, 2, order, false, 0, 9);
    const std::vector<double> expected = reference2d(width, height, order, 0, 9);
    const double tolerance = (width + height) * order * kFloatEpsilon * largestAbs(expected);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      REQUIRE(std::fabs(device[i] - expected[i]) <= tolerance);
    }
  }
}

TEST_CASE("de-trended integral noise has zero mean and slope and unit RMS", "[integral]") {
  for (int dimensions : {1, 2}) {
    for (int order : {1, 3}) {
      INFO(dimensions << "D, order " << order);
      const int width = 400, height = 50;
      const std::vector<float> values = render(width, height, dimensions, order, true, 1, 2);
      // 1D: every row by itself; 2D: the frame as a whole.
      const int signals = dimensions == 1 ? height : 1;
      const int length = width * height / signals;
      for (int s = 0; s < signals; ++s) {
        double sum = 0, squares = 0, along_x = 0, along_y = 0;
        for (int i = 0; i < length; ++i) {
          const double v = values[s * length + i];
          sum += v;
          squares += v * v;
          along_x += (i % width - 0.5 * (width - 1)) * v;
          along_y += (i / width - 0.5 * (length / width - 1)) * v;
        }
        CHECK(std::fabs(sum / length) < 1e-3);
        CHECK(std::sqrt(squares / length) == Approx(1.0).epsilon(1e-3));
        CHECK(std::fabs(along_x / (length * width)) < 1e-3);
        if (dimensions == 2) CHECK(std::fabs(along_y / (length * height)) < 1e-3);
      }
    }
  }
}

TEST_CASE("de-trended integral noise stays in its documented range", "[integral]") {
  for (int dimensions : {1, 2}) {
    for (int order = 1; order <= 4; ++order) {
      INFO(dimensions << "D, order " << order);
      const Range range =
          parseNoiseSpec("integral", dimensions, 0, {{"order", std::to_string(order)}}).range();
      // 10^6 samples: five frames of 400 x 500.
      for (std::uint32_t seed = 0; seed < 5; ++seed) {
        const std::vector<float> values = render(400, 500, dimensions, order, true, 0, seed);
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        CHECK(*lo >= range.min);
        CHECK(*hi <= range.max);
      }
    }
  }
}

TEST_CASE("the spectrum of the n-th integral of white noise falls as 1/f^(2n)", "[integral]") {
  for (int order : {1, 2}) {
    INFO("order " << order);
    const int width = 1024, rows = 64;
    const std::vector<float> values = render(width, rows, 1, order, true, 0, 1);
    std::vector<double> power(width / 2, 0.0);
    for (int row = 0; row < rows; ++row) {
      // A Hann window: the jump where a signal's ends meet would otherwise leak a 1/f^2
      // spectrum over the steeper one of higher orders.
      std::vector<std::complex<double>> signal(width);
      for (int x = 0; x < width; ++x) {
        const double hann = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * x / width);
        signal[x] = hann * values[row * width + x];
      }
      test::fft(signal);
      for (int k = 1; k < width / 2; ++k) power[k] += std::norm(signal[k]);
    }
    // Low frequencies, where the discrete integral's 1 / (2 sin(pi f))^2 is 1 / (2 pi f)^2
    // within 1.5%; far enough from 0 that de-trending does not matter.
    const double slope = test::logLogSlope(power, 8, 64);
    CHECK(slope == Approx(-2.0 * order).margin(0.25));
  }
}
