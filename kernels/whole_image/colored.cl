// SPDX-License-Identifier: Apache-2.0
// Coloured noise: gaussian white noise filtered in the frequency domain, its power spectral
// density S(f) proportional to 1/f^alpha (0 white, 1 pink, 2 brown). A frame's white noise is
// the gaussian white noise at cells (x, y, frame); it is transformed (rows alone in 1D, the
// frame in 2D), each coefficient multiplied by gain |f|^(-alpha/2) with f in cycles per pixel
// (radial in 2D), and transformed back: the convolution is circular, so frames tile.
#include "noise/white.cl"

#define COLORED_GAUSSIAN 1

__kernel void colored_white(__global float* values, int width, int frame, uint seed) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  float3 unused;
  values[y * width + x] =
      white3((int3)(x, y, frame), (float3)(0.0f), seed, (int3)(0), COLORED_GAUSSIAN, &unused);
}

// The frequency, in cycles per pixel, of half-spectrum bin (kx, ky) of a width x rows transform;
// in 1D every row is its own transform and only kx counts.
NF_INLINE float2 nf_bin_frequency(int kx, int ky, int width, int rows, int two_dimensional) {
  float fy = two_dimensional ? (float)(ky <= rows / 2 ? ky : ky - rows) / (float)rows : 0.0f;
  return (float2)((float)kx / (float)width, fy);
}

// The filter's gain at every bin of the half spectrum (width / 2 + 1 bins a row), computed once
// per frame size. The mean (f = 0) has no finite gain for alpha > 0 and is removed; white noise
// (alpha 0) keeps it.
__kernel void colored_gains(__global float* gains, int width, int rows, int two_dimensional,
                            float alpha, float gain) {
  int kx = (int)get_global_id(0), ky = (int)get_global_id(1);
  float2 f = nf_bin_frequency(kx, ky, width, rows, two_dimensional);
  float f2 = dot(f, f);
  gains[ky * (width / 2 + 1) + kx] =
      f2 > 0.0f ? gain * pow(f2, -0.25f * alpha) : (alpha == 0.0f ? gain : 0.0f);
}

// Filters the half spectrum of a frame: one work-item a bin.
__kernel void colored_filter(__global float2* spectrum, __global const float* gains) {
  size_t i = get_global_id(0);
  spectrum[i] *= gains[i];
}
