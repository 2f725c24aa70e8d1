// SPDX-License-Identifier: Apache-2.0
// Spectral analysis helpers for the tests.
#include "support/spectrum.h"

#include <cmath>
#include <numbers>
#include <numeric>

namespace noisefarm::test {

void fft(std::vector<std::complex<double>>& data) {
  const std::size_t n = data.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  for (std::size_t length = 2; length <= n; length <<= 1) {
    const std::complex<double> step = std::polar(1.0, -2.0 * std::numbers::pi / length);
    for (std::size_t start = 0; start < n; start += length) {
      std::complex<double> w = 1.0;
      for (std::size_t k = 0; k < length / 2; ++k, w *= step) {
        const std::complex<double> even = data[start + k], odd = w * data[start + k + length / 2];
        data[start + k] = even + odd;
        data[start + k + length / 2] = even - odd;
      }
    }
  }
}

std::vector<double> powerSpectrum2d(const std::vector<float>& values, int n) {
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  std::vector<std::complex<double>> grid(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) grid[i] = values[i] - mean;
  std::vector<std::complex<double>> line(n);
  for (int y = 0; y < n; ++y) {  // rows, then columns
    for (int x = 0; x < n; ++x) line[x] = grid[y * n + x];
    fft(line);
    for (int x = 0; x < n; ++x) grid[y * n + x] = line[x];
  }
  for (int x = 0; x < n; ++x) {
    for (int y = 0; y < n; ++y) line[y] = grid[y * n + x];
    fft(line);
    for (int y = 0; y < n; ++y) grid[y * n + x] = line[y];
  }
  std::vector<double> power(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) power[i] = std::norm(grid[i]);
  return power;
}

double axisToDiagonalPower(const std::vector<double>& power, int n, double k_min, double k_max) {
  double axis = 0, diagonal = 0;
  int axis_count = 0, diagonal_count = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double kx = x <= n / 2 ? x : x - n, ky = y <= n / 2 ? y : y - n;
      const double k = std::hypot(kx, ky);
      if (k < k_min || k > k_max) continue;
      // Angle folded into [0, 45] degrees: 0 on an axis, 45 on a diagonal.
      double angle = std::atan2(std::fabs(ky), std::fabs(kx)) * 180.0 / std::numbers::pi;
      if (angle > 45.0) angle = 90.0 - angle;
      if (angle < 15.0) {
        axis += power[y * n + x];
        ++axis_count;
      } else if (angle > 30.0) {
        diagonal += power[y * n + x];
        ++diagonal_count;
      }
    }
  }
  return (axis / axis_count) / (diagonal / diagonal_count);
}

double logLogSlope(const std::vector<double>& power, int k_begin, int k_end) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (int k = k_begin; k <= k_end; ++k, ++count) {
    const double x = std::log(double(k)), y = std::log(power[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

}  // namespace noisefarm::test
