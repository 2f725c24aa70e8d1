// SPDX-License-Identifier: Apache-2.0
// Lattice convolution noise (Ebert et al., "Texturing and Modeling", ch. 2, vcnoise): the
// random values of the lattice points (value noise's) convolved with the radially symmetric
// Catmull-Rom filter k(r) = 1.5r^3 - 2.5r^2 + 1 (r < 1), -0.5r^3 + 2.5r^2 - 4r + 2
// (1 <= r < 2), 0 beyond: f(p) = sum over lattice points c with |p - c| < 2 of v_c k(|p - c|),
// 4^N of them, 1D to 3D. A radial filter removes value noise's axis-aligned look.
// Range: bounded by max sum |k| = 1.25 (1D), 1.53 (2D), 2.27 (3D); 1e6 random points stay
// well inside. Tileable.
#include "common/hash.h"
#include "common/lattice.h"

// k(r) from r^2, and k'(r) / r (finite at r = 0, where k'(0) = 0).
NF_INLINE float lattice_convolution_filter(float r2, float* slope_over_r) {
  float r = sqrt(r2);
  if (r < 1.0f) {
    *slope_over_r = 4.5f * r - 5.0f;
    return r2 * (1.5f * r - 2.5f) + 1.0f;
  }
  if (r < 2.0f) {
    *slope_over_r = -1.5f * r + 5.0f - 4.0f / r;
    return r * (r * (2.5f - 0.5f * r) - 4.0f) + 2.0f;
  }
  *slope_over_r = 0.0f;
  return 0.0f;
}

NF_INLINE float lattice_convolution1(int cell, float frac, uint seed, int period, float* gradient) {
  float value = 0.0f, g = 0.0f;
#pragma unroll
  for (int i = -1; i <= 2; ++i) {
    float d = frac - (float)i, slope;
    float k = lattice_convolution_filter(d * d, &slope);
    float v = nf_hash_to_signed(nf_hash1(nf_wrap(cell + i, period), seed));
    value += v * k;
    g += v * slope * d;
  }
  *gradient = g;
  return value;
}

NF_INLINE float lattice_convolution2(int2 cell, float2 frac, uint seed, int2 period,
                                     float2* gradient) {
  float value = 0.0f;
  float2 g = (float2)(0.0f);
#pragma unroll
  for (int j = -1; j <= 2; ++j) {
#pragma unroll
    for (int i = -1; i <= 2; ++i) {
      float2 d = frac - (float2)((float)i, (float)j);
      float slope;
      float k = lattice_convolution_filter(dot(d, d), &slope);
      int2 c = (int2)(nf_wrap(cell.x + i, period.x), nf_wrap(cell.y + j, period.y));
      float v = nf_hash_to_signed(nf_hash2(c, seed));
      value += v * k;
      g += v * slope * d;
    }
  }
  *gradient = g;
  return value;
}

NF_INLINE float lattice_convolution3(int3 cell, float3 frac, uint seed, int3 period,
                                     float3* gradient) {
  float value = 0.0f;
  float3 g = (float3)(0.0f);
  for (int k = -1; k <= 2; ++k) {
#pragma unroll
    for (int j = -1; j <= 2; ++j) {
#pragma unroll
      for (int i = -1; i <= 2; ++i) {
        float3 d = frac - (float3)((float)i, (float)j, (float)k);
        float slope;
        float w = lattice_convolution_filter(dot(d, d), &slope);
        int3 c = (int3)(nf_wrap(cell.x + i, period.x), nf_wrap(cell.y + j, period.y),
                        nf_wrap(cell.z + k, period.z));
        float v = nf_hash_to_signed(nf_hash3(c, seed));
        value += v * w;
        g += v * slope * d;
      }
    }
  }
  *gradient = g;
  return value;
}
