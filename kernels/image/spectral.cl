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

__kernel void spectral_spectrum(__global float2* spectrum, int width, int rows,
                                int two_dimensional, float beta, float gain, float evolution,
                                float dispersion, float time, uint seed) {
  int kx = (int)get_global_id(0), ky = (int)get_global_id(1);
  int half_width = width / 2 + 1;
  bool real_column = kx == 0 || 2 * kx == width;
  int partner = two_dimensional ? (rows - ky) % rows : ky;
  int drawn = real_column ? min(ky, partner) : ky;
  int row = two_dimensional ? drawn : ky;  // the cell's y: its frequency, or its row in 1D
  float fy = two_dimensional ? (float)(ky <= rows / 2 ? ky : ky - rows) / (float)rows : 0.0f;
  float f = length((float2)((float)kx / (float)width, fy));
  float2 value = (float2)(0.0f);
  if (f > 0.0f) {
    float3 unused;
    float a = white3((int3)(kx, row, 0), (float3)(0.0f), seed, (int3)(0), SPECTRAL_GAUSSIAN,
                     &unused);
    float u = white3((int3)(kx, row, 1), (float3)(0.0f), seed, (int3)(0), SPECTRAL_UNIFORM,
                     &unused);
    // In turns: u in [-1, 1] is half a turn either way.
    float turns = 0.5f * u + evolution * time * pow(f * (float)width, dispersion);
    float amplitude = gain * a * pow(f, -0.5f * beta);
    float twice = 2.0f * (turns - floor(turns));
    value = amplitude * (float2)(cospi(twice), sinpi(twice));
    if (real_column && partner == ky) value.y = 0.0f;
    if (real_column && drawn != ky) value.y = -value.y;
  }
  spectrum[ky * half_width + kx] = value;
}
