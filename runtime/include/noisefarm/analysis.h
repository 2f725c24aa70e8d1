// SPDX-License-Identifier: Apache-2.0
// Measuring a field of values (a noise, a material, a rendered frame, a sequence of them): its
// distribution, its radially averaged power spectrum and the spectrum's log-log slope,
// anisotropy, how well it tiles and how much consecutive frames agree. What `noisefarm analyze`
// prints and draws.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/span.h"

namespace noisefarm {

struct AnalysisOptions {
  int histogram_bins = 64;
  // The frequencies, in cycles per pixel, the slope is fitted over. Empty: from the spectrum's peak
  // to 0.25 (a quarter of the way to Nyquist's 0.5, above which a frame's own sampling shows), or
  // over every frequency when that leaves fewer than 4.
  std::optional<std::array<double, 2>> fit;
  // Each row is a signal of its own (1D noise): 1D spectra, averaged over the rows, and no
  // anisotropy or vertical seam.
  bool rows_independent = false;
};

struct Histogram {
  double min = 0, max = 0;  // the range the bins split evenly (the values' own)
  std::vector<std::int64_t> counts;
};

// The power spectral density S(f) of the mean-free field, radially averaged: S in value^2 per
// (cycle/pixel)^2 (per cycle/pixel in 1D), so that it integrates to the variance whatever the
// frame's size. Each frame is multiplied by a separable Hann window (sin^2) before its discrete
// Fourier transform, so that the jump between opposite edges of a frame that does not tile does
// not leak power along the axes.
struct RadialSpectrum {
  std::vector<double> frequency;  // bin centres, cycles per pixel: k / side (spectrumBinsWithin)
  std::vector<double> density;    // S at each (0 where a bin holds no coefficient)
  double peak_frequency = 0;      // where S is largest
  std::array<double, 2> fit_range{};  // the frequencies fitted over
  double slope = 0;      // of log S against log f over fit_range: -alpha for 1/f^alpha noise
  double intercept = 0;  // log S at f = 1 cycle per pixel, of the same fit
};

struct Analysis {
  int width = 0, height = 0;
  std::int64_t frames = 0;
  std::int64_t samples = 0;  // finite values measured
  std::int64_t non_finite = 0;
  double min = 0, max = 0, mean = 0, variance = 0;
  Histogram histogram;
  RadialSpectrum spectrum;
  // The first frame's values, width x height, rows top to bottom (for drawing).
  std::vector<float> first_frame;
  // The mean 2D density over the frames, (width / 2 + 1) x height, row-major, ky in DFT order
  // (empty for independent rows): for drawing.
  std::vector<double> density_2d;
  // Mean S within 15 degrees of the axes over that within 15 degrees of the diagonals, each
  // coefficient's S relative to the radial mean at its frequency, over the frequencies whose
  // radial mean is within 2 decades of the peak's (the power that shows): 1 for an isotropic
  // field, above 1 for one with structure along the axes. A statistic of the cells drawn:
  // for Perlin noise it scatters from seed to seed by about 0.2 in a frame of 32 x 32 lattice
  // cells, 0.1 in one of 64 x 64.
  // Absent for independent rows.
  std::optional<double> anisotropy;
  // How a frame meets itself when tiled: the RMS difference across the wrap (last column to
  // first; last row to first) over the RMS difference of neighbouring pixels inside it. About 1
  // for a frame that tiles, more where it does not. Absent where a frame is narrower (or
  // shorter) than 3 pixels.
  std::optional<double> seam_x, seam_y;
  // Pearson's correlation of each pair of consecutive frames' values.
  std::vector<double> temporal_correlation;
};

// How many of the spectrum's radial bins lie in `range` (cycles per pixel; what a fit has to
// work with): bins k / side for k = 1 .. side / 2, side = min(width, height), or the width for
// independent rows.
int spectrumBinsWithin(int width, int height, bool rows_independent, std::array<double, 2> range);

// Takes frames one by one and measures them together. Keeps every frame's values (the
// histogram's bins span the values of all of them); transforms them on `device`.
class FieldAnalyzer {
 public:
  // Throws Error (kBadInput) for a frame narrower than 2 pixels or a bin count below 1.
  FieldAnalyzer(const Device& device, int width, int height, AnalysisOptions options = {});
  ~FieldAnalyzer();
  FieldAnalyzer(const FieldAnalyzer&) = delete;
  FieldAnalyzer& operator=(const FieldAnalyzer&) = delete;

  // One frame's values, `pitch` floats from one row to the next.
  void add(Span<const float> values, int pitch);
  // Throws Error (kBadInput) when no frame, or no finite value, was added.
  Analysis finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace noisefarm
