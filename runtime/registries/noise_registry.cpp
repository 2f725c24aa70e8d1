// SPDX-License-Identifier: Apache-2.0
// THE table of noise types. Adding a noise: its kernel file, one entry here, its test file and
// its section in docs/noise.md.
#include "noisefarm/noise_registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "registries/convolution_filter.h"

namespace noisefarm {
namespace {

using Params = std::map<std::string, Value>;

// Each point is a convex combination of earlier points (the means) plus the draws added to it,
// one a sub-step of deviation k 2^-(sH/2) at sub-step s (kernels/whole_image/midpoint.cl): a
// bound is the largest gaussian (`largest_white`) times the corner's 1 and every sub-step's
// deviation summed. A mean's variance is at most its neighbours', so a point's is at most the
// sub-steps' variances summed; the display range is three deviations of that times the share
// measured (over frames of 960 x 540, H from 0.05 to 0.95). With `largest_white` 0: the
// display range.
Range midpointRange(int dimensions, const Params& params, double largest_white) {
  const double hurst = std::get<double>(params.at("hurst"));
  // The sub-steps' deviations as a geometric series from 1 (the corners): 2D halves the
  // spacing's area a sub-step, 1D its length.
  const double ratio = dimensions == 2 ? std::pow(2.0, -hurst / 2.0) : std::pow(2.0, -hurst);
  const double k = dimensions == 2 ? std::sqrt(1.0 - std::pow(2.0, hurst - 1.0))
                                   : std::sqrt(1.0 - std::pow(2.0, 2.0 * hurst - 2.0));
  // Sub-step s >= 1 deviates k ratio^s; sums of ratio^s and ratio^2s from s = 1.
  const double deviations = 1.0 + k * ratio / (1.0 - ratio);
  const double variances = 1.0 + k * k * ratio * ratio / (1.0 - ratio * ratio);
  // Measured deviation over the bound's: 2D 0.32-0.41, 1D 0.62-0.82 (the corners of a 2D
  // frame's one or two cells are few, and a mean of them varies less than one).
  const double share = dimensions == 2 ? 0.4 : 0.8;
  const double bound =
      largest_white > 0 ? largest_white * deviations : 3.0 * share * std::sqrt(variances);
  return {static_cast<float>(-bound), static_cast<float>(bound)};
}

// A range that depends on neither dimension nor parameters.
auto fixedRange(float min, float max) {
  return [=](int, const Params&) { return Range{min, max}; };
}

// The range of Perlin's 2002 gradients and fade (perlin-improved, perlin): 1D a bound; 2D-4D
// beyond the extremes of 10^6 random points and, in 3D, of a local search (+-1.036).
Range improvedPerlinRange(int dims, const Params&) {
  static constexpr Range kByDimension[] = {
      {}, {-1.0f, 1.0f}, {-1.0f, 1.0f}, {-1.04f, 1.04f}, {-1.2f, 1.2f}};
  return kByDimension[dims];
}

// Perlin with a hashed lattice: perlin-improved's but in 2D, whose unit octagon gradients
// reach at most sqrt(2)/2 (the four corners' at a cell's centre).
Range hashedPerlinRange(int dims, const Params& params) {
  return dims == 2 ? Range{-0.7072f, 0.7072f} : improvedPerlinRange(dims, params);
}

// The interpolation schemes of value noise, in the order of kernels/common/interp.h's
// NF_FADE_* and kernels/noise/value.cl's VALUE_* numbers.
KeySpec interpKey() {
  return {
      .name = "interp",
      .type = ValueType::kString,
      .default_value = std::string("hermite"),
      .summary = "interpolation across a cell: 2^N-corner blends, or cubics through 4^N values",
      .choices = {"linear", "cosine", "hermite", "quintic", "catmull-rom", "composed", "wiener"}};
}

// Bounds of worley noise. Each metric is at most the distance in the norm of the offset: to
// the point's own feature (f1) or, for f2, the nearer of two own-and-adjacent features, with
// every coordinate offset below 1 and 2 respectively.
Range worleyRange(int dims, const Params& params) {
  const auto& output = std::get<std::string>(params.at("output"));
  const auto& metric = std::get<std::string>(params.at("metric"));
  const double p = std::get<double>(params.at("exponent"));
  auto norm = [&](const std::vector<double>& d) {
    double sum = 0, maximum = 0;
    for (double x : d) {
      sum += metric == "manhattan" ? x : metric == "minkowski" ? std::pow(x, p) : x * x;
      maximum = std::max(maximum, x);
    }
    if (metric == "chebyshev") return maximum;
    if (metric == "manhattan" || metric == "euclidean-squared") return sum;
    return metric == "minkowski" ? std::pow(sum, 1.0 / p) : std::sqrt(sum);
  };
  const auto f1 = static_cast<float>(norm(std::vector<double>(dims, 1.0)));
  std::vector<double> second(dims, 1.0);
  second[0] = 2.0;
  const auto f2 = static_cast<float>(norm(second));
  if (output == "cell-id") return {-1.0f, 1.0f};
  if (output == "f1" || output == "edge") return {0.0f, f1};
  if (output == "smooth-f1") {
    // -s log(n) with at most 7^N features in reach, up to f1.
    const double s = std::get<double>(params.at("smoothness"));
    return {static_cast<float>(-s * std::log(std::pow(7.0, dims))), f1};
  }
  return {0.0f, f2};
}

// Spot noise has variance density / 3 * integral of h^2 (intensities uniform in [-1, 1]).
Range spotDisplayRange(int dims, const Params& params) {
  const double size = std::get<double>(params.at("size"));
  const auto& spot = std::get<std::string>(params.at("spot"));
  const double sigma = size / 3;
  double integral = dims == 1 ? 2 * size : std::numbers::pi * size * size;  // the disk's
  if (spot == "gaussian")
    integral = dims == 1 ? sigma * std::sqrt(std::numbers::pi) : std::numbers::pi * sigma * sigma;
  if (spot == "ellipse" && dims == 2) integral *= std::get<double>(params.at("aspect"));
  const float deviations =
      static_cast<float>(3 * std::sqrt(std::get<double>(params.at("density")) / 3 * integral));
  return {-deviations, deviations};
}

// The bound of value noise's interpolation per axis: the largest absolute sum of its weights,
// 1 + a/2 at t = 1/2 for the cubics of slope a (p1 - p-1) at lattice points (kernels/noise/
// value.cl: Catmull-Rom's a = 1/2, Wiener's e^-1/2 / (1 - e^-2)).
double valueAxisBound(const Params& params) {
  const auto& interp = std::get<std::string>(params.at("interp"));
  if (interp == "catmull-rom" || interp == "composed") return 1.25;
  if (interp == "wiener") return 1 + 0.5 * std::exp(-0.5) / (1 - std::exp(-2.0));
  return 1;
}

}  // namespace

Span<const NoiseInfo> noiseRegistry() {
  static const std::vector<NoiseInfo> kRegistry = {
      {
          .name = "white",
          .summary = "an independent random value per lattice cell, uniform or gaussian",
          .source = "noise/white.cl",
          .function = "white",
          .dimensions = {1, 2, 3, 4},
          .range =
              [](int, const Params& params) {
                // Box-Muller's largest value, from the smallest u1 = 2^-24: sqrt(48 ln 2).
                return std::get<std::string>(params.at("distribution")) == "gaussian"
                           ? Range{-5.77f, 5.77f}
                           : Range{-1.0f, 1.0f};
              },
          .params = {{.name = "distribution",
                      .type = ValueType::kString,
                      .default_value = std::string("uniform"),
                      .summary = "uniform in [-1, 1], or gaussian with mean 0 and variance 1",
                      .choices = {"uniform", "gaussian"}}},
      },
      {
          .name = "value",
          .summary = "random values at lattice points, interpolated (7 schemes)",
          .source = "noise/value.cl",
          .function = "value",
          .dimensions = {1, 2, 3, 4},
          .range =
              [](int dims, const Params& params) {
                const auto bound = static_cast<float>(std::pow(valueAxisBound(params), dims));
                return Range{-bound, bound};
              },
          .lane_dimensions = {2, 3},
          .params = {interpKey()},
      },
      {
          .name = "perlin-improved",
          .summary = "Ken Perlin's improved gradient noise (2002), his reference table at seed 0",
          .source = "noise/perlin_improved.cl",
          .function = "perlin_improved",
          .dimensions = {1, 2, 3, 4},
          // 10^6 random points: 2D -0.89..0.98, 3D -0.94..1.00, 4D -1.06..1.08.
          .range = improvedPerlinRange,
          .uses_permutation = true,
      },
      {
          .name = "perlin",
          .summary = "improved Perlin noise with an integer hash in place of his table",
          .source = "noise/perlin.cl",
          .function = "perlin",
          .dimensions = {1, 2, 3, 4},
          // 10^6 random points: 1D -1.000..1.000, 2D -0.991..0.982, 3D -0.979..0.988, 4D
          // -1.066..1.088.
          .range = hashedPerlinRange,
          .lane_dimensions = {2, 3},
          .lane_vectors = 2,
      },
      {
          .name = "perlin-classic",
          .summary = "Perlin's 1985 gradient noise: seeded unit gradients, cubic fade",
          .source = "noise/perlin_classic.cl",
          .function = "perlin_classic",
          .dimensions = {1, 2, 3, 4},
          .range = fixedRange(-1.0f, 1.0f),
          .uses_permutation = true,
          .uses_gradients = true,
      },
      {
          .name = "perlin-wavelet",
          .summary = "the lecture's sum of corner wavelets (G . u) drop(u): perlin-classic again",
          .source = "noise/perlin_classic.cl",
          .function = "perlin_wavelet",
          .dimensions = {1, 2, 3},
          .range = fixedRange(-1.0f, 1.0f),
          .uses_permutation = true,
          .uses_gradients = true,
      },
      {
          .name = "value-gradient",
          .summary = "(1 - w) value + w gradient noise on one lattice, or their Hermite spline",
          .source = "noise/value_gradient.cl",
          .function = "value_gradient",
          .dimensions = {1, 2, 3},
          .range = fixedRange(-1.0f, 1.0f),
          .uses_permutation = true,
          .uses_gradients = true,
          .params = {{.name = "weight",
                      .type = ValueType::kNumber,
                      .default_value = 0.5,
                      .summary = "w: 0 is value noise, 1 gradient noise",
                      .min = 0.0,
                      .max = 1.0},
                     {.name = "mode",
                      .type = ValueType::kString,
                      .default_value = std::string("blend"),
                      .summary = "blend the two noises, or a Hermite spline with values and "
                                 "gradients as tangents",
                      .choices = {"blend", "hermite"}}},
      },
      {
          .name = "lattice-convolution",
          .summary = "lattice values convolved with a radial Catmull-Rom filter (no axis look)",
          .source = "noise/lattice_convolution.cl",
          .function = "lattice_convolution",
          .dimensions = {1, 2, 3},
          // max over p of sum |k(|p - c|)|: a bound, not a measurement
          .range =
              [](int dims, const Params&) {
                static constexpr float kBound[] = {0.0f, 1.25f, 1.55f, 2.3f};
                return Range{-kBound[dims], kBound[dims]};
              },
          .lattice_cells = false,  // its filter's pieces meet on spheres |p - c| = 1 and 2
      },
      {
          .name = "worley",
          .summary = "Worley's cellular noise: distances to jittered feature points (Voronoi)",
          .source = "noise/worley.cl",
          .function = "worley",
          .dimensions = {2, 3},
          .range = worleyRange,
          .lattice_cells = false,  // its value has creases along Voronoi borders
          .lane_dimensions = {2, 3},
          .params = {{.name = "output",
                      .type = ValueType::kString,
                      .default_value = std::string("f1"),
                      .summary = "what is returned: nearest or second-nearest distance, their "
                                 "difference, a value per cell, the distance to the border, or "
                                 "a smooth minimum",
                      .choices = {"f1", "f2", "f2-f1", "cell-id", "edge", "smooth-f1"}},
                     {.name = "metric",
                      .type = ValueType::kString,
                      .default_value = std::string("euclidean"),
                      .summary = "distance between point and feature",
                      .choices = {"euclidean", "euclidean-squared", "manhattan", "chebyshev",
                                  "minkowski"}},
                     {.name = "exponent",
                      .type = ValueType::kNumber,
                      .default_value = 3.0,
                      .summary = "p of the minkowski metric (sum |d|^p)^(1/p); p >= 1 keeps it a "
                                 "metric",
                      .min = 1.0,
                      .max = 32.0},
                     {.name = "jitter",
                      .type = ValueType::kNumber,
                      .default_value = 1.0,
                      .summary = "how far feature points stray from their cell's centre",
                      .min = 0.0,
                      .max = 1.0},
                     {.name = "smoothness",
                      .type = ValueType::kNumber,
                      .default_value = 0.1,
                      .summary = "s of smooth-f1 = -s log sum exp(-d / s); 0 would be f1",
                      .min = 0.005,
                      .max = 1.0}},
      },
      {
          .name = "sparse-convolution",
          .summary = "Lewis's Poisson impulses convolved with a compact kernel, unit variance",
          .source = "noise/sparse_convolution.cl",
          .function = "sparse_convolution",
          .dimensions = {2, 3},
          // A bound: at most 24 impulses in each of the 3^N cells in reach, |weight k| <= 1,
          // divided by the standard deviation.
          .range =
              [](int dims, const Params& params) {
                const double integral = dims == 2 ? std::numbers::pi / 7 : 0.285669;
                const double sigma =
                    std::sqrt(std::get<double>(params.at("density")) / 3 * integral);
                const auto bound = static_cast<float>(24 * std::pow(3, dims) / sigma);
                return Range{-bound, bound};
              },
          // Unit variance: +-3 holds all but the outermost fraction of a percent.
          .display_range = fixedRange(-3.0f, 3.0f),
          .params = {{.name = "density",
                      .type = ValueType::kNumber,
                      .default_value = 3.0,
                      .summary = "mean number of impulses per lattice cell",
                      .min = 0.05,
                      .max = 12.0}},
      },
      {
          .name = "spot",
          .summary =
              "van Wijk's spot noise: random disks, gaussians or ellipses, optionally in a flow",
          .source = "noise/spot.cl",
          .function = "spot",
          .dimensions = {1, 2},
          .range =
              [](int dims, const Params&) {  // 24 spots a cell, 3^N cells, |a h| <= 1
                const auto bound = static_cast<float>(24 * std::pow(3, dims));
                return Range{-bound, bound};
              },
          .display_range = spotDisplayRange,
          .lattice_cells = false,  // disks and ellipses have edges; the gaussian a rim
          .params = {{.name = "density",
                      .type = ValueType::kNumber,
                      .default_value = 2.0,
                      .summary = "mean number of spots per lattice cell",
                      .min = 0.05,
                      .max = 12.0},
                     {.name = "spot",
                      .type = ValueType::kString,
                      .default_value = std::string("gaussian"),
                      .summary = "the spot function",
                      .choices = {"disk", "gaussian", "ellipse"}},
                     {.name = "size",
                      .type = ValueType::kNumber,
                      .default_value = 0.5,
                      .summary = "spot radius (the ellipse's major semi-axis) in lattice cells",
                      .min = 0.01,
                      .max = 1.0},
                     {.name = "aspect",
                      .type = ValueType::kNumber,
                      .default_value = 0.3,
                      .summary = "the ellipse's minor / major axis",
                      .min = 0.01,
                      .max = 1.0},
                     {.name = "orientation",
                      .type = ValueType::kNumber,
                      .default_value = 0.0,
                      .summary = "the ellipses' angle in degrees, counter-clockwise from x",
                      .min = -360.0,
                      .max = 360.0},
                     {.name = "flow",
                      .type = ValueType::kNumber,
                      .default_value = 0.0,
                      .summary = "turn each ellipse by flow * 180 degrees * a smooth noise at it "
                                 "(0: all alike)",
                      .min = 0.0,
                      .max = 4.0}},
      },
      {
          .name = "simplex",
          .summary = "Perlin's simplex noise as Gustavson's reference, his values at seed 0",
          .source = "noise/simplex.cl",
          .function = "simplex",
          .dimensions = {2, 3, 4},
          // Beyond the extremes of 10^6 random points (2D +-0.998, 3D and 4D +-0.99).
          .range = fixedRange(-1.0f, 1.0f),
          .uses_permutation = true,
          .tileable = false,
          .lattice_cells = false,
          .lane_dimensions = {2, 3, 4},
      },
      {
          .name = "colored",
          .summary = "white noise filtered to a 1/f^alpha spectrum: pink, brown (whole image)",
          .source = "whole_image/colored.cl",
          .dimensions = {1, 2},
          // Unit variance and gaussian: beyond the extremes of 10^6 samples (its test checks).
          .range = fixedRange(-6.0f, 6.0f),
          .display_range = fixedRange(-3.0f, 3.0f),
          .tileable = false,
          .params = {{.name = "alpha",
                      .type = ValueType::kNumber,
                      .default_value = 1.0,
                      .summary = "the spectrum's exponent: S(f) ~ 1/f^alpha; 0 white, 1 pink, 2 "
                                 "brown",
                      .min = 0.0,
                      .max = 3.0}},
          .stage = "colored",
          .field_tiles = true,
      },
      {
          .name = "spectral",
          .summary = "Fourier spectral synthesis: a random 1/f^beta spectrum, evolving, "
                     "tileable (whole image)",
          .source = "whole_image/spectral.cl",
          .dimensions = {1, 2},
          .range = fixedRange(-6.0f, 6.0f),
          .display_range = fixedRange(-3.0f, 3.0f),
          .tileable = false,
          .params = {{.name = "beta",
                      .type = ValueType::kNumber,
                      .default_value = 3.0,
                      .summary = "the spectrum's exponent: power ~ 1/f^beta (2D fBm of Hurst "
                                 "exponent H has beta = 2H + 2: clouds near 3)",
                      .min = 0.0,
                      .max = 5.0},
                     {.name = "evolution",
                      .type = ValueType::kNumber,
                      .default_value = 0.25,
                      .summary = "turns per second the phase of the wave that fits once across "
                                 "the frame advances; 0 is a still image",
                      .min = 0.0,
                      .max = 100.0},
                     {.name = "dispersion",
                      .type = ValueType::kNumber,
                      .default_value = 0.5,
                      .summary = "how the phase speed grows with frequency: (cycles per frame "
                                 "width)^dispersion (0.5 as deep-water waves)",
                      .min = 0.0,
                      .max = 2.0}},
          .stage = "spectral",
          .field_tiles = true,
      },
      {
          .name = "convolution",
          .summary =
              "white noise on the pixel lattice averaged by a filter, iterated (whole image)",
          .source = "whole_image/convolution.cl",
          .dimensions = {2},
          .range = detail::convolutionRange,
          .display_range = detail::convolutionDisplayRange,
          .tileable = false,
          .params = {{.name = "filter",
                      .type = ValueType::kString,
                      .default_value = std::string("box"),
                      .summary = "K: the 3x3 box (1/9), a gaussian of sigma, the lecture's "
                                 "anisotropic 5x5 (1/55), or the job's weights",
                      .choices = {"box", "gaussian", "lecture", "custom"}},
                     {.name = "sigma",
                      .type = ValueType::kNumber,
                      .default_value = 1.0,
                      .summary = "standard deviation of the gaussian filter, in pixels (it "
                                 "spans 2 ceil(3 sigma) + 1 pixels)",
                      .min = 0.1,
                      .max = 5.0},
                     {.name = "weights",
                      .type = ValueType::kNumberMatrix,
                      .default_value = Matrix{{1, 2, 1}, {2, 4, 2}, {1, 2, 1}},
                      .summary = "the custom filter, rows top to bottom; odd width and height",
                      .min = -1e6,
                      .max = 1e6,
                      .max_length = 31},
                     {.name = "normalize_weights",
                      .type = ValueType::kBoolean,
                      .default_value = true,
                      .summary = "divide the custom filter by the sum of its weights"},
                     {.name = "iterations",
                      .type = ValueType::kInteger,
                      .default_value = std::int64_t{1},
                      .summary = "how many times the filter is applied",
                      .min = 1,
                      .max = 8},
                     {.name = "distribution",
                      .type = ValueType::kString,
                      .default_value = std::string("uniform"),
                      .summary = "of the white noise: uniform in [-1, 1], or gaussian with "
                                 "variance 1",
                      .choices = {"uniform", "gaussian"}}},
          .check = detail::checkConvolution,
          .stage = "convolution",
          .field_tiles = true,
      },
      {
          .name = "integral",
          .summary = "the n-th integral of white noise: prefix sums along rows (and columns in "
                     "2D) (whole image)",
          .source = "whole_image/integral.cl",
          .dimensions = {1, 2},
          // De-trended to unit RMS, beyond the extremes measured over 10^6 samples (its test
          // checks): a 2D sum's variance grows towards the far corner, the more so the higher
          // its order. Raw sums grow without bound (their display range grows with the frame).
          .range =
              [](int dims, const Params& params) {
                const auto order = static_cast<float>(std::get<std::int64_t>(params.at("order")));
                const float bound = dims == 1 ? 6.0f : 2.0f + 4.0f * order;
                return Range{-bound, bound};
              },
          .display_range = fixedRange(-3.0f, 3.0f),
          .tileable = false,
          .params = {{.name = "order",
                      .type = ValueType::kInteger,
                      .default_value = std::int64_t{1},
                      .summary = "n: how many times white noise is summed (1: a random walk)",
                      .min = 1,
                      .max = 4},
                     {.name = "detrend",
                      .type = ValueType::kBoolean,
                      .default_value = true,
                      .summary = "subtract each signal's least-squares line (1D rows) or plane "
                                 "(2D) and divide by its RMS, so long signals stay in range"}},
          .stage = "integral",
      },
      {
          .name = "midpoint",
          .summary = "midpoint displacement (diamond-square) fBm of Hurst exponent H (whole "
                     "image)",
          .source = "whole_image/midpoint.cl",
          .dimensions = {1, 2},
          .range = [](int dimensions,
                      const Params& params) { return midpointRange(dimensions, params, 5.77); },
          .display_range =
              [](int dimensions, const Params& params) {
                return midpointRange(dimensions, params, 0.0);
              },
          .tileable = false,
          .params = {{.name = "hurst",
                      .type = ValueType::kNumber,
                      .default_value = 0.8,
                      .summary = "H: the displacement at distance h has deviation h^H; low is "
                                 "rough, 1 is smooth",
                      .min = 0.05,
                      .max = 1.0}},
          .stage = "midpoint",
      },
  };
  return kRegistry;
}

bool NoiseInfo::supports(int dims) const {
  return std::find(dimensions.begin(), dimensions.end(), dims) != dimensions.end();
}

std::string NoiseInfo::dimensionsText() const {
  return fmt::format("{}", fmt::join(dimensions, " | "));
}

const NoiseInfo* findNoise(std::string_view name) {
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.name == name) return &noise;
  }
  return nullptr;
}

std::string noiseNamesText() {
  std::string text;
  for (const NoiseInfo& noise : noiseRegistry()) text += (text.empty() ? "" : " | ") + noise.name;
  return text;
}

}  // namespace noisefarm
