// SPDX-License-Identifier: Apache-2.0
// Isotropy of every 2D noise: the power spectrum along the axes against along the diagonals.
// Run with -s to see each noise's ratio (docs/noise.md quotes them).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>

#include "noisefarm/noise_registry.h"
#include "support/spectrum.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

// The mean axis/diagonal power ratio of `name` in 2D over 4 seeds, at 16 pixels per lattice
// cell, for radial frequencies of 0.25 to 2 cycles per cell.
double anisotropy(const std::string& name, const std::map<std::string, std::string>& params = {}) {
  constexpr int kSize = 256, kPixelsPerCell = 16;
  std::vector<double> points;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      points.insert(points.end(), {(x + 0.5) / kPixelsPerCell, (y + 0.5) / kPixelsPerCell});
    }
  }
  double sum = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const std::vector<float> values = test::sample(name, 2, points, seed, params);
    const std::vector<double> power = test::powerSpectrum2d(values, kSize);
    sum += test::axisToDiagonalPower(power, kSize, 0.25 * kSize / kPixelsPerCell,
                                     2.0 * kSize / kPixelsPerCell);
  }
  return sum / 4;
}

}  // namespace

TEST_CASE("radially filtered, simplex and 2D perlin noise are more isotropic than value noise",
          "[sweep][isotropy]") {
  std::map<std::string, double> ratio;
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.name == "white" || !noise.supports(2) || noise.wholeImage()) continue;
    ratio[noise.name] = anisotropy(noise.name);
    std::printf("isotropy: %-20s axis/diagonal power %.3f\n", noise.name.c_str(),
                ratio[noise.name]);
  }
  const double value = std::fabs(ratio.at("value") - 1);
  CHECK(value > 0.05);  // the measure sees value noise's axis-aligned look
  CHECK(std::fabs(ratio.at("lattice-convolution") - 1) < value);
  CHECK(std::fabs(ratio.at("simplex") - 1) < value);
  // perlin's 2D octagon gradients (1.05), where the cube edges on z = 0 gave it 1.25 and give
  // perlin-improved, Perlin's own 2D, 1.12.
  CHECK(std::fabs(ratio.at("perlin") - 1) < 0.07);
}
