// SPDX-License-Identifier: Apache-2.0
// FieldAnalyzer (`noisefarm analyze`): its statistics against direct computations, its spectrum
// against an independent windowed DFT written here, and what it measures of fields whose
// answer is known: sinusoids, white, coloured and periodic noise, random walks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "noisefarm/analysis.h"
#include "noisefarm/error.h"
#include "support/spectrum.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

Analysis analyse(const std::vector<std::vector<float>>& frames, int width, int height,
                 AnalysisOptions options = {}) {
  FieldAnalyzer analyzer(test::testDevice(), width, height, options);
  for (const std::vector<float>& frame : frames) analyzer.add(frame, width);
  return analyzer.finish();
}

std::vector<float> gaussianField(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> field(static_cast<std::size_t>(width) * height);
  for (float& v : field) v = normal(random);
  return field;
}

// cos(2 pi (kx x / width + ky y / height)) + offset.
std::vector<float> wave(int width, int height, int kx, int ky, double offset = 0) {
  std::vector<float> field(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      field[static_cast<std::size_t>(y) * width + x] =
          static_cast<float>(offset + std::cos(2 * std::numbers::pi *
                                               (double(kx) * x / width + double(ky) * y / height)));
    }
  }
  return field;
}

}  // namespace

TEST_CASE("analysis: range, mean, variance and histogram are those of the values", "[analysis]") {
  const int width = 96, height = 40;
  std::vector<float> a = gaussianField(width, height, 1), b = gaussianField(width, height, 2);
  for (float& v : b) v = 3.0f * v + 1.0f;
  b[17] = std::numeric_limits<float>::quiet_NaN();
  b[18] = std::numeric_limits<float>::infinity();
  AnalysisOptions options;
  options.histogram_bins = 10;
  const Analysis analysis = analyse({a, b}, width, height, options);

  std::vector<double> finite;
  for (const std::vector<float>* frame : {&a, &b}) {
    for (float v : *frame) {
      if (std::isfinite(v)) finite.push_back(v);
    }
  }
  const double lo = *std::min_element(finite.begin(), finite.end());
  const double hi = *std::max_element(finite.begin(), finite.end());
  double mean = 0;
  for (double v : finite) mean += v / finite.size();
  double variance = 0;
  for (double v : finite) variance += (v - mean) * (v - mean) / finite.size();
  CHECK(analysis.frames == 2);
  CHECK(analysis.samples == static_cast<std::int64_t>(finite.size()));
  CHECK(analysis.non_finite == 2);
  CHECK(analysis.min == lo);
  CHECK(analysis.max == hi);
  CHECK(analysis.mean == Approx(mean).epsilon(1e-12));
  CHECK(analysis.variance == Approx(variance).epsilon(1e-12));
  std::vector<std::int64_t> counts(10, 0);
  for (double v : finite) ++counts[std::min(9, static_cast<int>((v - lo) / (hi - lo) * 10))];
  CHECK(analysis.histogram.counts == counts);
  CHECK(analysis.histogram.min == lo);
  CHECK(analysis.histogram.max == hi);
}

TEST_CASE("analysis: the radial spectrum equals a windowed DFT computed independently",
          "[analysis]") {
  const int n = 64;
  const std::vector<float> field = gaussianField(n, n, 7);
  AnalysisOptions options;
  options.fit = std::array<double, 2>{4.0 / n, 0.25};
  const Analysis analysis = analyse({field}, n, n, options);

  // S(k) = |DFT(w (v - mean))|^2 / sum w^2, w(x, y) = sin^2(pi (x + 1/2) / n) sin^2(...).
  double mean = 0;
  for (float v : field) mean += v / double(field.size());
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = std::pow(std::sin(std::numbers::pi * (i + 0.5) / n), 2);
  std::vector<float> windowed(field.size());
  double energy = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      windowed[y * n + x] = static_cast<float>((field[y * n + x] - mean) * w[x] * w[y]);
      energy += std::pow(w[x] * w[y], 2);
    }
  }
  // powerSpectrum2d removes the windowed field's own mean, which moves only the DC coefficient,
  // left out of the bins.
  const std::vector<double> power = test::powerSpectrum2d(windowed, n);
  std::vector<double> radial(n / 2 + 1, 0.0), count(n / 2 + 1, 0.0);
  for (int ky = 0; ky < n; ++ky) {
    for (int kx = 0; kx < n; ++kx) {
      const double fx = kx <= n / 2 ? kx : kx - n, fy = ky <= n / 2 ? ky : ky - n;
      const auto bin = static_cast<int>(std::lround(std::hypot(fx, fy)));
      if (bin < 1 || bin > n / 2) continue;
      radial[bin] += power[ky * n + kx] / energy;
      count[bin] += 1;
    }
  }
  REQUIRE(analysis.spectrum.frequency.size() == static_cast<std::size_t>(n / 2));
  for (int bin = 1; bin <= n / 2; ++bin) {
    INFO("bin " << bin);
    CHECK(analysis.spectrum.frequency[bin - 1] == Approx(double(bin) / n));
    CHECK(analysis.spectrum.density[bin - 1] == Approx(radial[bin] / count[bin]).epsilon(1e-4));
  }
  // The fit: least squares over the bins in [4/n, 1/4].
  std::vector<double> bins_density(radial.size());
  for (int bin = 1; bin <= n / 2; ++bin) bins_density[bin] = radial[bin] / count[bin];
  CHECK(analysis.spectrum.slope == Approx(test::logLogSlope(bins_density, 4, n / 4)).epsilon(1e-3));
}

TEST_CASE("analysis: a wave's spectrum peaks at its frequency and integrates to its variance",
          "[analysis]") {
  const int width = 128, height = 64;
  const Analysis analysis = analyse({wave(width, height, 8, 4, 2.0)}, width, height);
  CHECK(analysis.mean == Approx(2.0).margin(1e-6));
  CHECK(analysis.variance == Approx(0.5).epsilon(1e-4));
  // (8/128, 4/64) cycles per pixel: 0.0884, the bin nearest it (1/64 apart).
  CHECK(analysis.spectrum.peak_frequency == Approx(6.0 / 64));
  // S integrates to the (windowed) variance: the sum over coefficients of S / (width height).
  double integral = 0;
  const int half = width / 2 + 1;
  for (int ky = 0; ky < height; ++ky) {
    for (int kx = 0; kx < half; ++kx) {
      const double multiplicity = kx == 0 || 2 * kx == width ? 1 : 2;
      integral += multiplicity * analysis.density_2d[ky * half + kx] / (width * height);
    }
  }
  CHECK(integral == Approx(0.5).epsilon(0.02));
}

TEST_CASE("analysis: anisotropy tells stripes along an axis from diagonal ones and from noise",
          "[analysis]") {
  const int n = 128;
  const Analysis vertical = analyse({wave(n, n, 10, 0)}, n, n);
  const Analysis diagonal = analyse({wave(n, n, 7, 7)}, n, n);
  AnalysisOptions everywhere;  // white noise's peak is anywhere: measure over every frequency
  everywhere.fit = std::array<double, 2>{2.0 / n, 0.5};
  const Analysis white =
      analyse({gaussianField(n, n, 3), gaussianField(n, n, 4)}, n, n, everywhere);
  REQUIRE(vertical.anisotropy);
  REQUIRE(diagonal.anisotropy);
  REQUIRE(white.anisotropy);
  CHECK(*vertical.anisotropy > 100);
  CHECK(*diagonal.anisotropy < 0.01);
  CHECK(*white.anisotropy == Approx(1.0).margin(0.1));
}

TEST_CASE("analysis: measured slopes of white, pink and brown noise, 2D and 1D", "[analysis]") {
  const int n = 256;
  AnalysisOptions options;
  options.fit = std::array<double, 2>{8.0 / n, 0.25};
  for (double alpha : {0.0, 1.0, 2.0}) {
    std::vector<std::vector<float>> frames;
    for (std::int64_t frame = 0; frame < 4; ++frame) {
      frames.push_back(test::renderValues(n, n,
                                          {"pattern.type=colored", "pattern.dimensions=2",
                                           "pattern.alpha=" + std::to_string(alpha)},
                                          frame));
    }
    const Analysis analysis = analyse(frames, n, n, options);
    INFO("alpha " << alpha);
    CHECK(analysis.spectrum.slope == Approx(-alpha).margin(0.1));
    REQUIRE(analysis.anisotropy);
    CHECK(*analysis.anisotropy == Approx(1.0).margin(0.15));
  }
  // Rows of their own: white noise and its running sum (a random walk, 1/f^2).
  const int length = 2048, rows = 16;
  std::vector<float> white = gaussianField(length, rows, 5), walk(white.size());
  for (int row = 0; row < rows; ++row) {
    double sum = 0;
    for (int x = 0; x < length; ++x) {
      sum += white[row * length + x];
      walk[row * length + x] = static_cast<float>(sum);
    }
  }
  AnalysisOptions rows_options;
  rows_options.rows_independent = true;
  rows_options.fit = std::array<double, 2>{16.0 / length, 0.25};
  const Analysis white_rows = analyse({white}, length, rows, rows_options);
  const Analysis walk_rows = analyse({walk}, length, rows, rows_options);
  CHECK(white_rows.spectrum.slope == Approx(0.0).margin(0.1));
  CHECK(walk_rows.spectrum.slope == Approx(-2.0).margin(0.15));
  CHECK_FALSE(walk_rows.anisotropy);
  CHECK_FALSE(walk_rows.seam_y);
  CHECK(walk_rows.density_2d.empty());
}

TEST_CASE("analysis: seams are about 1 where a frame tiles, large where it does not",
          "[analysis]") {
  const int n = 128;
  // White noise: every pair of pixels is independent, across the wrap too.
  const Analysis white = analyse({gaussianField(n, n, 9)}, n, n);
  REQUIRE(white.seam_x);
  REQUIRE(white.seam_y);
  CHECK(*white.seam_x == Approx(1.0).margin(0.15));
  CHECK(*white.seam_y == Approx(1.0).margin(0.15));
  // Perlin noise over exactly its period, and over a frame that is not one.
  const std::vector<std::string> tiled = {"pattern.type=perlin", "pattern.dimensions=2",
                                          "pattern.frequency=4", "pattern.period=[4, 4]"};
  const Analysis periodic = analyse({test::renderValues(n, n, tiled)}, n, n);
  CHECK(*periodic.seam_x == Approx(1.0).margin(0.3));
  CHECK(*periodic.seam_y == Approx(1.0).margin(0.3));
  const Analysis open =
      analyse({test::renderValues(
                  n, n, {"pattern.type=perlin", "pattern.dimensions=2", "pattern.frequency=4.5"})},
              n, n);
  CHECK(*open.seam_x > 5);
  CHECK(*open.seam_y > 5);
}

TEST_CASE("analysis: temporal correlation of consecutive frames", "[analysis]") {
  const int n = 64;
  const std::vector<float> a = gaussianField(n, n, 11), b = gaussianField(n, n, 12);
  std::vector<float> negated(a), shifted(a);
  for (float& v : negated) v = -v;
  for (float& v : shifted) v = 2.0f * v + 5.0f;
  const Analysis analysis = analyse({a, shifted, negated, b}, n, n);
  REQUIRE(analysis.temporal_correlation.size() == 3);
  CHECK(analysis.temporal_correlation[0] == Approx(1.0).margin(1e-9));
  CHECK(analysis.temporal_correlation[1] == Approx(-1.0).margin(1e-9));
  CHECK(std::fabs(analysis.temporal_correlation[2]) < 0.1);
  CHECK(analyse({a}, n, n).temporal_correlation.empty());
}

TEST_CASE("analysis: the bins a fit range holds, 1 / side apart up to Nyquist", "[analysis]") {
  // 2D: side = min(width, height); bins k / 32 for k = 8 (0.25) only.
  CHECK(spectrumBinsWithin(48, 32, false, {0.25, 0.26}) == 1);
  CHECK(spectrumBinsWithin(48, 32, false, {1.0 / 32, 0.5}) == 16);
  // Independent rows: the width, however few the rows.
  CHECK(spectrumBinsWithin(2048, 16, true, {16.0 / 2048, 0.25}) == 497);
  CHECK(spectrumBinsWithin(1024, 16, true, {0.001, 0.003}) == 2);
  CHECK(spectrumBinsWithin(64, 64, false, {0.6, 0.7}) == 0);
}

TEST_CASE("analysis: frames too narrow or given nothing are refused", "[analysis]") {
  CHECK_THROWS_AS(FieldAnalyzer(test::testDevice(), 1, 8), Error);
  FieldAnalyzer analyzer(test::testDevice(), 8, 8);
  CHECK_THROWS_AS(analyzer.finish(), Error);
  const std::vector<float> nan(64, std::numeric_limits<float>::quiet_NaN());
  analyzer.add(nan, 8);
  CHECK_THROWS_WITH(analyzer.finish(), Catch::Matchers::Contains("no value"));
}
