// SPDX-License-Identifier: Apache-2.0
// White noise: one independent random value per lattice cell, 1D to 4D.
//
// With h = nf_hashN(cell, seed): distribution uniform is nf_hash_to_signed(h), in [-1, 1], mean
// 0, variance 1/3; gaussian is Box-Muller, sqrt(-2 ln u1) cos(2 pi u2) with u1 = ((h >> 8) + 1)
// / 2^24 and u2 = (H(h) >> 8) / 2^24, mean 0, variance 1, within +-5.77 (u1 >= 2^-24).
// Piecewise constant over each cell (so its gradient is 0): at frequency f a frame shows f cells
// per frame width. Tileable: the cell is wrapped by the period first.
#include "common/hash.h"
#include "common/lattice.h"

#define WHITE_GAUSSIAN 1

NF_INLINE float white_value(uint h, int distribution) {
  if (distribution != WHITE_GAUSSIAN) return nf_hash_to_signed(h);
  float u1 = (float)((h >> 8) + 1u) * 0x1p-24f;
  float u2 = (float)(nf_hash_u32(h) >> 8) * 0x1p-24f;
  return sqrt(-2.0f * log(u1)) * cospi(2.0f * u2);
}

NF_INLINE float white1(int cell, float frac, uint seed, int period, int distribution,
                       float* gradient) {
  (void)frac;
  *gradient = 0.0f;
  return white_value(nf_hash1(nf_wrap(cell, period), seed), distribution);
}

NF_INLINE float white2(int2 cell, float2 frac, uint seed, int2 period, int distribution,
                       float2* gradient) {
  (void)frac;
  *gradient = (float2)(0.0f);
  return white_value(nf_hash2(nf_corner2(cell, 0, period), seed), distribution);
}

NF_INLINE float white3(int3 cell, float3 frac, uint seed, int3 period, int distribution,
                       float3* gradient) {
  (void)frac;
  *gradient = (float3)(0.0f);
  return white_value(nf_hash3(nf_corner3(cell, 0, period), seed), distribution);
}

NF_INLINE float white4(int4 cell, float4 frac, uint seed, int4 period, int distribution,
                       float4* gradient) {
  (void)frac;
  *gradient = (float4)(0.0f);
  return white_value(nf_hash4(nf_corner4(cell, 0, period), seed), distribution);
}
