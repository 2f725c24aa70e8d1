// SPDX-License-Identifier: Apache-2.0
// THE table of fractals. Adding one: its accumulator in kernels/fractal/fractal.cl, one entry
// here, its tests in tests/fractal_test.cpp and its section in docs/patterns.md.
#include "noisefarm/fractal_registry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace noisefarm {
namespace {

using Params = std::map<std::string, Value>;

double sum(std::span<const double> amplitudes) {
  return std::accumulate(amplitudes.begin(), amplitudes.end(), 0.0);
}

// sqrt(sum a_i^2): how the spread of independent octaves adds up.
double energy(std::span<const double> amplitudes) {
  double squares = 0;
  for (double a : amplitudes) squares += a * a;
  return std::sqrt(squares);
}

float largest(Range r) { return std::max(std::fabs(r.min), std::fabs(r.max)); }

Range scaled(Range r, double factor) {
  return {static_cast<float>(r.min * factor), static_cast<float>(r.max * factor)};
}

}  // namespace

Span<const FractalInfo> fractalRegistry() {
  static const std::vector<FractalInfo> kRegistry = {
      {
          .name = "fbm",
          .summary = "fractional Brownian motion: sum gain^i noise(lacunarity^i x)",
          .accumulator = "fbm_octave",
          .range = [](Range basis, std::span<const double> a,
                      const Params&) { return scaled(basis, sum(a)); },
          .display_range = [](Range basis, std::span<const double> a,
                              const Params&) { return scaled(basis, energy(a)); },
      },
      {
          .name = "turbulence",
          .summary = "Perlin's turbulence: sum gain^i |noise(lacunarity^i x)|",
          .accumulator = "turbulence_octave",
          .range =
              [](Range basis, std::span<const double> a, const Params&) {
                return Range{0.0f, static_cast<float>(largest(basis) * sum(a))};
              },
          .display_range =
              [](Range basis, std::span<const double> a, const Params&) {
                return Range{0.0f, static_cast<float>(largest(basis) * energy(a))};
              },
      },
      {
          .name = "billow",
          .summary = "billowy puffs: sum gain^i (2 |noise| - 1), as libnoise's Billow",
          .accumulator = "billow_octave",
          .range =
              [](Range basis, std::span<const double> a, const Params&) {
                return scaled(Range{-1.0f, 2.0f * largest(basis) - 1.0f}, sum(a));
              },
      },
      {
          .name = "ridged",
          .summary = "Musgrave's ridged multifractal: squared ridges weighted by earlier octaves",
          .accumulator = "ridged_octave",
          .params = {{.name = "ridge_offset",
                      .type = ValueType::kNumber,
                      .default_value = 1.0,
                      .summary = "the ridges' height: each octave's signal is (ridge_offset - "
                                 "|noise|)^2",
                      .min = 0.0,
                      .max = 4.0},
                     {.name = "ridge_gain",
                      .type = ValueType::kNumber,
                      .default_value = 2.0,
                      .summary = "how strongly an octave's signal weights the next (weight = "
                                 "clamp(signal ridge_gain, 0, 1))",
                      .min = 0.0,
                      .max = 16.0}},
          // Each signal is a square times a weight in [0, 1].
          .range =
              [](Range basis, std::span<const double> a, const Params& params) {
                const double offset = std::get<double>(params.at("ridge_offset"));
                const double ridge = std::max(offset, std::fabs(largest(basis) - offset));
                return Range{0.0f, static_cast<float>(ridge * ridge * sum(a))};
              },
      },
  };
  return kRegistry;
}

const FractalInfo* findFractal(std::string_view name) {
  for (const FractalInfo& fractal : fractalRegistry()) {
    if (fractal.name == name) return &fractal;
  }
  return nullptr;
}

std::vector<KeySpec> fractalKeys(const FractalInfo& fractal) {
  std::vector<KeySpec> keys = {
      {.name = "octaves",
       .type = ValueType::kNumber,
       .default_value = 6.0,
       .summary = "octaves summed; a fraction fades the last one in; auto: those the frame's "
                  "pixels can show (k + 1 octaves, k the smallest integer with "
                  "lacunarity^-(k+1) < a pixel's size in noise space)",
       .min = 1.0,
       .max = 16.0,
       .choices = {"auto"}},
      {.name = "lacunarity",
       .type = ValueType::kNumber,
       .default_value = 2.0,
       .summary = "frequency ratio of successive octaves",
       .min = 1.01,
       .max = 16.0},
      {.name = "gain",
       .type = ValueType::kNumber,
       .default_value = 0.5,
       .summary = "amplitude ratio of successive octaves (persistence)",
       .min = 0.0,
       .max = 2.0},
      {.name = "hurst",
       .type = ValueType::kNumber,
       .default_value = std::string("none"),
       .summary = "H: when a number, sets gain = lacunarity^-H (2^-H at the default lacunarity)",
       .min = 0.0,
       .max = 2.0,
       .choices = {"none"}},
      {.name = "normalize",
       .type = ValueType::kBoolean,
       .default_value = false,
       .summary = "map the sum's documented range onto [-1, 1]"},
  };
  keys.insert(keys.end(), fractal.params.begin(), fractal.params.end());
  return keys;
}

}  // namespace noisefarm
