// SPDX-License-Identifier: Apache-2.0
// Ken Perlin's improved noise (SIGGRAPH 2002, "Improving Noise"), with its analytic gradient.
//
// 3D is exactly his reference ImprovedNoise.java with the 2003 fix of grad(): quintic fade, the
// 12 cube-edge gradients picked by h & 15 (12..15 repeat four of them), and a 512-entry
// permutation: his published table for seed 0, a seeded shuffle of it otherwise. Corner hashes
// are perm[perm[perm[X] + Y] + Z] for the corner's cell (X, Y, Z) & 255.
// 2D is the 3D noise on the plane z = 0. 4D hashes perm[... + W] and picks one of the 32
// tesseract-edge gradients (one zero component, three of +-1) by h & 31. 1D uses the gradients
// +-(1 + (h & 7)) / 4, so its range is [-1, 1].
// Range: 3D and 2D about [-1.04, 1.04]; exactly 0 at lattice points; period 256 on every axis.
#include "common/gradient.h"
#include "common/interp.h"
#include "common/lattice.h"

NF_INLINE float perlin_improved1(int cell, float frac, uint seed, __constant uchar* perm,
                                 int period, float* gradient) {
  (void)seed;  // the seed selects `perm`
  float n[2], dn[2];
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    uint h = perm[(uint)nf_wrap(cell + c, period) & 255u];
    float g = (float)(1u + (h & 7u)) * ((h & 8u) ? -0.25f : 0.25f);
    dn[c] = g;
    n[c] = g * (frac - (float)c);
  }
  float ds;
  float s = nf_fade(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend1(n, dn, s, ds, gradient);
}

NF_INLINE float perlin_improved3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                                 int3 period, float3* gradient) {
  (void)seed;
  float n[8];
  float3 dn[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    uint3 k = convert_uint3(nf_corner3(cell, c, period)) & 255u;
    dn[c] = nf_cube_edge_gradient(perm[perm[perm[k.x] + k.y] + k.z]);
    n[c] = dot(dn[c], nf_offset3(frac, c));
  }
  float3 ds;
  float3 s = nf_fade3(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend3(n, dn, s, ds, gradient);
}

NF_INLINE float perlin_improved2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                                 int2 period, float2* gradient) {
  float3 g;
  float value =
      perlin_improved3((int3)(cell, 0), (float3)(frac, 0.0f), seed, perm, (int3)(period, 0), &g);
  *gradient = g.xy;
  return value;
}

NF_INLINE float perlin_improved4(int4 cell, float4 frac, uint seed, __constant uchar* perm,
                                 int4 period, float4* gradient) {
  (void)seed;
  float n[16];
  float4 dn[16];
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    uint4 k = convert_uint4(nf_corner4(cell, c, period)) & 255u;
    dn[c] = nf_tesseract_edge_gradient(perm[perm[perm[perm[k.x] + k.y] + k.z] + k.w]);
    n[c] = dot(dn[c], nf_offset4(frac, c));
  }
  float4 ds;
  float4 s = nf_fade4(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend4(n, dn, s, ds, gradient);
}
