// SPDX-License-Identifier: Apache-2.0
// Fourier spectral synthesis: a random half spectrum, inverse-transformed on the device. Bin k
// (f in cycles per pixel, radial in 2D) holds gain a f^(-beta/2) exp(i phi), a gaussian and the
// phase phi uniform, both from the white noise at cells (kx, ky, 0) and (kx, ky, 1); the phase
// advances by 2 pi evolution t (|f| width)^dispersion, so each wave drifts at a speed set by
// its frequency and a sequence evolves smoothly. The result is periodic with the frame.
//
// The image is real only if the spectrum is Hermitian, X(-k) = conj X(k). The half spectrum
// holds kx = 0 .. width / 2; within its columns kx = 0 and (for an even width) kx = width / 2,
// bins ky and rows - ky are each other's partners: both draw their randomness from the smaller
// index, the larger takes the conjugate, and bins that are their own partner keep the real part.
// In 1D every row is its own signal and its own spectrum.
#include "noise/white.cl"

#define SPECTRAL_UNIFORM 0
#define SPECTRAL_GAUSSIAN 1

// What does not change from frame to frame, once per frame size: for every bin of the half
// spectrum (amplitude, phase at time 0 in turns, turns per second, sign of the imaginary part:
// -1 for a conjugate partner, 0 for a bin that is its own partner).
__kernel void spectral_bins(__global float4* bins, int width, int rows, int two_dimensional,
                            float beta, float gain, float evolution, float dispersion, uint seed) {
  int kx = (int)get_global_id(0), ky = (int)get_global_id(1);
  bool real_column = kx == 0 || 2 * kx == width;
  int partner = two_dimensional ? (rows - ky) % rows : ky;
  int drawn = real_column ? min(ky, partner) : ky;
  int row = two_dimensional ? drawn : ky;  // the cell's y: its frequency, or its row in 1D
  float fy = two_dimensional ? (float)(ky <= rows / 2 ? ky : ky - rows) / (float)rows : 0.0f;
  float f = length((float2)((float)kx / (float)width, fy));
  float4 bin = (float4)(0.0f);
  if (f > 0.0f) {
    float3 unused;
    float a =
        white3((int3)(kx, row, 0), (float3)(0.0f), seed, (int3)(0), SPECTRAL_GAUSSIAN, &unused);
    float u =
        white3((int3)(kx, row, 1), (float3)(0.0f), seed, (int3)(0), SPECTRAL_UNIFORM, &unused);
    float imaginary = real_column && partner == ky ? 0.0f
                      : real_column && drawn != ky ? -1.0f
                                                   : 1.0f;
    // u in [-1, 1] is half a turn either way.
    bin = (float4)(gain * a * pow(f, -0.5f * beta), 0.5f * u,
                   evolution * pow(f * (float)width, dispersion), imaginary);
  }
  bins[ky * (width / 2 + 1) + kx] = bin;
}

// The spectrum at `time` seconds: one work-item a bin.
__kernel void spectral_spectrum(__global const float4* bins, __global float2* spectrum,
                                float time) {
  size_t i = get_global_id(0);
  float4 bin = bins[i];
  float turns = bin.y + bin.z * time;
  float twice = 2.0f * (turns - NF_FLOOR(turns));
  spectrum[i] = bin.x * (float2)(cospi(twice), bin.w * sinpi(twice));
}
