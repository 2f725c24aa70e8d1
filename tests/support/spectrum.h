// SPDX-License-Identifier: Apache-2.0
// Power spectra of sampled noise for the spectral tests: a radix-2 FFT and angular statistics.
#pragma once

#include <complex>
#include <vector>

namespace noisefarm::test {

// In-place radix-2 FFT of `data` (its size a power of two).
void fft(std::vector<std::complex<double>>& data);

// |F|^2 of the n x n image `values` (row-major), n a power of two; the mean is removed first.
std::vector<double> powerSpectrum2d(const std::vector<float>& values, int n);

// The anisotropy of a 2D power spectrum: the mean power in 30-degree wedges around the axes
// over that around the diagonals, for radial frequencies in [k_min, k_max] (cycles per image).
// 1 for an isotropic noise; lattice artefacts push it away from 1.
double axisToDiagonalPower(const std::vector<double>& power, int n, double k_min, double k_max);

// The least-squares slope of log power[k] against log k over k in [k_begin, k_end].
double logLogSlope(const std::vector<double>& power, int k_begin, int k_end);

}  // namespace noisefarm::test
