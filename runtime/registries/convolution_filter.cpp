// SPDX-License-Identifier: Apache-2.0
// Convolution noise's filter on the host: the weights its parameters choose, and the range and
// checks the registry states from them.
#include "registries/convolution_filter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "noisefarm/error.h"
#include "noisefarm/noise_registry.h"

namespace noisefarm::detail {
namespace {

// The filter the parameters choose, rows top to bottom, before the weights are normalised.
Matrix chosenFilter(const Params& params) {
  const auto& filter = std::get<std::string>(params.at("filter"));
  if (filter == "box") return Matrix(3, std::vector<double>(3, 1.0 / 9.0));
  if (filter == "lecture") {
    Matrix k = {
        {0, 0, 5, 0, 0}, {0, 1, 10, 1, 0}, {1, 2, 10, 2, 1}, {0, 1, 10, 1, 0}, {0, 0, 5, 0, 0}};
    for (auto& row : k) {
      for (double& w : row) w /= 55.0;
    }
    return k;
  }
  if (filter == "gaussian") {
    const double sigma = std::get<double>(params.at("sigma"));
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    Matrix k(2 * radius + 1, std::vector<double>(2 * radius + 1));
    double sum = 0;
    for (int y = -radius; y <= radius; ++y) {
      for (int x = -radius; x <= radius; ++x) {
        sum += k[y + radius][x + radius] = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
      }
    }
    for (auto& row : k) {
      for (double& w : row) w /= sum;
    }
    return k;
  }
  return std::get<Matrix>(params.at("weights"));
}

double weightSum(const Matrix& k) {
  double sum = 0;
  for (const auto& row : k) sum = std::accumulate(row.begin(), row.end(), sum);
  return sum;
}

}  // namespace

// The filter as applied: a custom one divided by its sum when the job asks.
Matrix convolutionFilter(const Params& params) {
  Matrix k = chosenFilter(params);
  if (std::get<std::string>(params.at("filter")) == "custom" &&
      std::get<bool>(params.at("normalize_weights"))) {
    const double sum = weightSum(k);
    for (auto& row : k) {
      for (double& w : row) w /= sum;
    }
  }
  return k;
}

bool gaussianWhite(const Params& params) {
  return std::get<std::string>(params.at("distribution")) == "gaussian";
}

namespace {

// The filter applied `iterations` times, as one kernel: K * K * ... * K.
Matrix repeatedFilter(const Params& params) {
  const Matrix k = convolutionFilter(params);
  Matrix total = k;
  for (std::int64_t n = 1; n < std::get<std::int64_t>(params.at("iterations")); ++n) {
    Matrix next(total.size() + k.size() - 1,
                std::vector<double>(total[0].size() + k[0].size() - 1, 0.0));
    for (std::size_t y = 0; y < total.size(); ++y) {
      for (std::size_t x = 0; x < total[0].size(); ++x) {
        for (std::size_t j = 0; j < k.size(); ++j) {
          for (std::size_t i = 0; i < k[0].size(); ++i) next[y + j][x + i] += total[y][x] * k[j][i];
        }
      }
    }
    total = std::move(next);
  }
  return total;
}

}  // namespace

// A bound: |sum of K^n w| <= (sum |K|)^n max |w|, the largest white value being 1 (uniform) or
// 5.77 (gaussian, see kernels/noise/white.cl).
Range convolutionRange(int, const Params& params) {
  double absolute = 0;
  for (const auto& row : convolutionFilter(params)) {
    for (double w : row) absolute += std::fabs(w);
  }
  const double bound =
      std::pow(absolute, static_cast<double>(std::get<std::int64_t>(params.at("iterations")))) *
      (gaussianWhite(params) ? 5.77 : 1.0);
  return {static_cast<float>(-bound), static_cast<float>(bound)};
}

// Three standard deviations: the variance of white noise times the sum of the squared weights
// of the repeated filter.
Range convolutionDisplayRange(int, const Params& params) {
  double squares = 0;
  for (const auto& row : repeatedFilter(params)) {
    for (double w : row) squares += w * w;
  }
  const double sigma = std::sqrt(squares * (gaussianWhite(params) ? 1.0 : 1.0 / 3.0));
  return {static_cast<float>(-3 * sigma), static_cast<float>(3 * sigma)};
}

void checkConvolution(const Params& params, const KeyPlace& place) {
  const auto& filter = std::get<std::string>(params.at("filter"));
  // A key of another filter than the one chosen would be ignored: refused instead (one left at
  // its default cannot be told from one not given).
  const NoiseInfo& convolution = *findNoise("convolution");
  const auto refuseUnless = [&](const std::string& key, const char* wanted) {
    const auto spec = std::find_if(convolution.params.begin(), convolution.params.end(),
                                   [&](const KeySpec& param) { return param.name == key; });
    if (filter != wanted && params.at(key) != spec->default_value) {
      throw place.error(
          key, fmt::format(R"(applies only to filter = "{}" (filter is "{}"))", wanted, filter));
    }
  };
  refuseUnless("sigma", "gaussian");
  refuseUnless("weights", "custom");
  refuseUnless("normalize_weights", "custom");
  if (filter != "custom") return;
  const auto& k = std::get<Matrix>(params.at("weights"));
  if (k.size() % 2 == 0 || k[0].size() % 2 == 0) {
    throw place.error("weights",
                      fmt::format("the kernel is {}x{} (columns x rows): both must be odd, so that "
                                  "it has a centre pixel",
                                  k[0].size(), k.size()));
  }
  if (std::get<bool>(params.at("normalize_weights")) && std::fabs(weightSum(k)) < 1e-12) {
    throw place.error("weights",
                      "the weights sum to 0, so they cannot be normalised; set normalize_weights = "
                      "false");
  }
}

}  // namespace noisefarm::detail
