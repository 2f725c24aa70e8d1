// SPDX-License-Identifier: Apache-2.0
// colored and spectral: measured spectra (the log-log slope of the periodogram, radially
// averaged in 2D, over the middle two thirds of the frequencies), unit variance, coloured noise
// of alpha 0 being the white noise it filters, spectral synthesis against a direct inverse DFT
// of its spectrum, tiling and smooth evolution.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "reference/white_reference.h"
#include "support/spectrum.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

std::vector<float> render(const std::string& type, int width, int height, int dimensions,
                          const std::vector<std::string>& params, std::int64_t frame = 0,
                          std::uint32_t seed = 0) {
  std::vector<std::string> overrides = {"pattern.type=" + type,
                                        "pattern.dimensions=" + std::to_string(dimensions),
                                        "pattern.seed=" + std::to_string(seed)};
  for (const std::string& p : params) overrides.push_back("pattern." + p);
  return test::renderValues(width, height, overrides, frame);
}

// The log-log slope over bins k in [n/12, 5n/12]: the middle two thirds of 0 .. n/2.
double slopeOf(const std::vector<double>& power, int n) {
  return test::logLogSlope(power, n / 12, 5 * n / 12);
}

// The measured spectral slope of 1D noise: the periodogram of every row of frames of `seeds`.
double slope1d(const std::string& type, const std::string& exponent, double value) {
  const int n = 4096, rows = 8;
  std::vector<double> power(n / 2 + 1, 0.0);
  for (std::uint32_t seed = 0; seed < 4; ++seed) {
    const std::vector<float> v =
        render(type, n, rows, 1, {exponent + "=" + std::to_string(value)}, 0, seed);
    for (int row = 0; row < rows; ++row) {
      std::vector<std::complex<double>> signal(v.begin() + row * n, v.begin() + (row + 1) * n);
      test::fft(signal);
      for (int k = 0; k <= n / 2; ++k) power[k] += std::norm(signal[k]);
    }
  }
  return slopeOf(power, n);
}

// The same in 2D, radially averaged: the power of each integer radius.
double slope2d(const std::string& type, const std::string& exponent, double value) {
  const int n = 256;
  std::vector<double> radial(n / 2 + 1, 0.0);
  std::vector<int> counts(n / 2 + 1, 0);
  for (std::uint32_t seed = 0; seed < 4; ++seed) {
    const std::vector<double> power = test::powerSpectrum2d(
        render(type, n, n, 2, {exponent + "=" + std::to_string(value)}, 0, seed), n);
    for (int ky = 0; ky < n; ++ky) {
      for (int kx = 0; kx < n; ++kx) {
        const int fx = std::min(kx, n - kx), fy = std::min(ky, n - ky);
        const int r = static_cast<int>(std::lround(std::hypot(fx, fy)));
        if (r <= n / 2) {
          radial[r] += power[ky * n + kx];
          ++counts[r];
        }
      }
    }
  }
  for (int r = 1; r <= n / 2; ++r) radial[r] /= counts[r];
  return slopeOf(radial, n);
}

double variance(const std::vector<float>& values) {
  double sum = 0, squares = 0;
  for (float v : values) {
    sum += v;
    squares += double(v) * v;
  }
  const double n = static_cast<double>(values.size());
  return squares / n - (sum / n) * (sum / n);
}

}  // namespace

TEST_CASE("coloured noise has the spectrum 1/f^alpha, measured in 1D and 2D", "[colored]") {
  for (double alpha : {0.0, 0.5, 1.0, 1.5, 2.0}) {
    INFO("alpha " << alpha);
    CHECK(slope1d("colored", "alpha", alpha) == Approx(-alpha).margin(0.1));
    CHECK(slope2d("colored", "alpha", alpha) == Approx(-alpha).margin(0.1));
  }
}

TEST_CASE("coloured noise of alpha 0 is the gaussian white noise it filters", "[colored]") {
  const int width = 48, height = 30;
  const std::vector<float> values = render("colored", width, height, 2, {"alpha=0"}, 4, 6);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      REQUIRE(values[y * width + x] == Approx(reference::whiteGaussian3(x, y, 4, 6)).margin(2e-5));
    }
  }
}

TEST_CASE("coloured noise and spectral synthesis have unit variance", "[colored][spectral]") {
  double colored = 0, spectral = 0;
  for (std::int64_t frame = 0; frame < 4; ++frame) {
    colored += variance(render("colored", 512, 256, 2, {"alpha=1"}, frame)) / 4;
    spectral += variance(render("spectral", 512, 256, 2, {"beta=1"}, frame, frame)) / 4;
  }
  CHECK(colored == Approx(1.0).epsilon(0.05));
  CHECK(spectral == Approx(1.0).epsilon(0.05));
}

TEST_CASE("spectral synthesis has the spectrum 1/f^beta", "[spectral]") {
  for (double beta : {1.0, 2.0, 3.0}) {
    INFO("beta " << beta);
    CHECK(slope1d("spectral", "beta", beta) == Approx(-beta).margin(0.1));
    CHECK(slope2d("spectral", "beta", beta) == Approx(-beta).margin(0.1));
  }
}

TEST_CASE("spectral synthesis equals a direct inverse DFT of its Hermitian spectrum",
          "[spectral]") {
  const double beta = 2.5, evolution = 0.3, dispersion = 0.5, fps = 24;
  const std::int64_t frame = 7;
  const double time = frame / fps;
  for (int dimensions : {1, 2}) {
    const int width = dimensions == 2 ? 16 : 21, rows = dimensions == 2 ? 12 : 3;
    INFO(dimensions << "D");
    const std::vector<float> device =
        render("spectral", width, rows, dimensions, {"beta=2.5", "evolution=0.3", "dispersion=0.5"},
               frame, 4);
    // Bin (kx, ky) of the full spectrum, kx and ky signed: drawn from the white noise at
    // (|kx|, row, 0) and (|kx|, row, 1) of the half plane kx >= 0 (kx = 0 and the Nyquist column
    // with ky folded to its smaller index); the other half is its conjugate.
    auto frequency = [&](int kx, int ky) {
      return std::hypot(double(kx) / width, dimensions == 2 ? double(ky) / rows : 0.0);
    };
    auto halfBin = [&](int kx, int ky, int row) -> std::complex<double> {
      // kx in [0, width / 2], ky in [0, rows): the stored coefficient before the gain.
      const double f = frequency(kx, ky <= rows / 2 ? ky : ky - rows);
      if (f == 0) return 0.0;
      const bool real_column = kx == 0 || 2 * kx == width;
      const int partner = dimensions == 2 ? (rows - ky) % rows : ky;
      const int drawn = real_column && dimensions == 2 ? std::min(ky, partner) : ky;
      const int cell_y = dimensions == 2 ? drawn : row;
      const double a = reference::whiteGaussian3(kx, cell_y, 0, 4);
      const double u = reference::whiteUniform3(kx, cell_y, 1, 4);
      const double turns = 0.5 * u + evolution * time * std::pow(f * width, dispersion);
      std::complex<double> x = std::polar(a * std::pow(f, -beta / 2), 2 * std::numbers::pi * turns);
      if (real_column && partner == ky) x = x.real();
      if (real_column && drawn != ky) x = std::conj(x);
      return x;
    };
    double power = 0;  // the gain: unit variance over the full spectrum
    for (int ky = 0; ky < (dimensions == 2 ? rows : 1); ++ky) {
      for (int kx = 0; kx < width; ++kx) {
        const double f = frequency(std::min(kx, width - kx), std::min(ky, rows - ky));
        if (f > 0) power += std::pow(f, -beta);
      }
    }
    const double gain = 1 / std::sqrt(power);
    for (int row = 0; row < rows; ++row) {
      for (int x = 0; x < width; ++x) {
        // The inverse DFT over the full spectrum, the kx > width / 2 half as conjugates.
        std::complex<double> sum = 0;
        const int ky_end = dimensions == 2 ? rows : 1;
        for (int ky = 0; ky < ky_end; ++ky) {
          for (int kx = 0; kx < width; ++kx) {
            const bool mirrored = kx > width / 2;
            const int hx = mirrored ? width - kx : kx;
            const int hy = dimensions == 2 && mirrored ? (rows - ky) % rows : ky;
            std::complex<double> bin = halfBin(hx, hy, row);
            if (mirrored) bin = std::conj(bin);
            const double angle =
                2 * std::numbers::pi *
                (double(kx) * x / width + (dimensions == 2 ? double(ky) * row / rows : 0.0));
            sum += bin * std::polar(1.0, angle);
          }
        }
        REQUIRE(device[row * width + x] == Approx(gain * sum.real()).margin(2e-5));
      }
    }
  }
}

TEST_CASE("spectral synthesis tiles and evolves smoothly", "[spectral]") {
  const int width = 256, height = 128;
  const std::vector<float> v = render("spectral", width, height, 2, {"beta=3"}, 10);
  // Across the seam, neighbours differ as much as anywhere else.
  double seam = 0, inside = 0;
  for (int y = 0; y < height; ++y) {
    const double across = v[y * width] - v[y * width + width - 1];
    const double within = v[y * width + width / 2] - v[y * width + width / 2 - 1];
    seam += across * across;
    inside += within * within;
  }
  for (int x = 0; x < width; ++x) {
    const double across = v[x] - v[(height - 1) * width + x];
    seam += across * across;
  }
  CHECK(seam / (width + height) < 3 * inside / height);

  // A frame later (1/24 s) the image has barely moved; evolution 0 is a still image.
  const std::vector<float> next = render("spectral", width, height, 2, {"beta=3"}, 11);
  double change = 0;
  for (std::size_t i = 0; i < v.size(); ++i) change += (next[i] - v[i]) * (next[i] - v[i]);
  CHECK(change / v.size() < 0.05);
  CHECK(change > 0);
  CHECK(render("spectral", width, height, 2, {"beta=3", "evolution=0"}, 3) ==
        render("spectral", width, height, 2, {"beta=3", "evolution=0"}, 40));
}
