// SPDX-License-Identifier: Apache-2.0
// Ken Perlin's original gradient noise ("An Image Synthesizer", SIGGRAPH 1985), in two forms.
//
// Both use a seeded table G of 256 random unit gradients, uniform on the sphere (the circle in
// 2D, S^3 in 4D; random slopes in [-1, 1] in 1D), and a seeded permutation P: the gradient of
// lattice point (i, j, k) is G[P[(P[(P[i] + j) % 256] + k) % 256]].
// perlin-classic blends the corners' linear functions G . (p - corner) with the cubic
// smoothstep 3t^2 - 2t^3, 1D to 4D. perlin-wavelet is the lecture's worked example: the sum,
// over the 2^N corners, of wavelets (G . u) drop(u_x) drop(u_y) drop(u_z), u = p - corner and
// drop(t) = 1 - 3t^2 + 2|t|^3, 1D to 3D; since drop(t) = 1 - smoothstep(|t|), it is the same
// function written the other way, and its tests check that.
// Range: within [-1, 1] (|G| = 1); 0 at lattice points. Tileable.
#include "common/interp.h"
#include "common/lattice.h"

NF_INLINE uint perlin_classic_index1(int x, __constant uchar* perm) { return perm[x & 255]; }

NF_INLINE uint perlin_classic_index2(int2 c, __constant uchar* perm) {
  return perm[perm[c.x & 255] + (c.y & 255)];
}

NF_INLINE uint perlin_classic_index3(int3 c, __constant uchar* perm) {
  return perm[perm[perm[c.x & 255] + (c.y & 255)] + (c.z & 255)];
}

NF_INLINE uint perlin_classic_index4(int4 c, __constant uchar* perm) {
  return perm[perm[perm[perm[c.x & 255] + (c.y & 255)] + (c.z & 255)] + (c.w & 255)];
}

NF_INLINE float perlin_classic1(int cell, float frac, uint seed, __constant uchar* perm,
                                __constant float* gradients, int period, float* gradient) {
  (void)seed;  // the seed selects `perm` and `gradients`
  float n[2], dn[2];
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    dn[c] = gradients[perlin_classic_index1(nf_wrap(cell + c, period), perm)];
    n[c] = dn[c] * (frac - (float)c);
  }
  float ds;
  float s = nf_fade(NF_FADE_HERMITE, frac, &ds);
  return nf_blend1(n, dn, s, ds, gradient);
}

NF_INLINE float perlin_classic2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                                __constant float2* gradients, int2 period, float2* gradient) {
  (void)seed;
  float n[4];
  float2 dn[4];
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    dn[c] = gradients[perlin_classic_index2(nf_corner2(cell, c, period), perm)];
    n[c] = dot(dn[c], nf_offset2(frac, c));
  }
  float2 ds;
  float2 s = nf_fade2(NF_FADE_HERMITE, frac, &ds);
  return nf_blend2(n, dn, s, ds, gradient);
}

NF_INLINE float perlin_classic3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                                __constant float3* gradients, int3 period, float3* gradient) {
  (void)seed;
  float n[8];
  float3 dn[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    dn[c] = gradients[perlin_classic_index3(nf_corner3(cell, c, period), perm)];
    n[c] = dot(dn[c], nf_offset3(frac, c));
  }
  float3 ds;
  float3 s = nf_fade3(NF_FADE_HERMITE, frac, &ds);
  return nf_blend3(n, dn, s, ds, gradient);
}

NF_INLINE float perlin_classic4(int4 cell, float4 frac, uint seed, __constant uchar* perm,
                                __constant float4* gradients, int4 period, float4* gradient) {
  (void)seed;
  float n[16];
  float4 dn[16];
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    dn[c] = gradients[perlin_classic_index4(nf_corner4(cell, c, period), perm)];
    n[c] = dot(dn[c], nf_offset4(frac, c));
  }
  float4 ds;
  float4 s = nf_fade4(NF_FADE_HERMITE, frac, &ds);
  return nf_blend4(n, dn, s, ds, gradient);
}

// drop(t) = 1 - 3t^2 + 2|t|^3 and its derivative 6t(|t| - 1).
NF_INLINE float perlin_wavelet_drop(float t, float* slope) {
  float a = fabs(t);
  *slope = 6.0f * t * (a - 1.0f);
  return 1.0f + t * t * (2.0f * a - 3.0f);
}

NF_INLINE float perlin_wavelet1(int cell, float frac, uint seed, __constant uchar* perm,
                                __constant float* gradients, int period, float* gradient) {
  (void)seed;
  float value = 0.0f, g = 0.0f;
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    float G = gradients[perlin_classic_index1(nf_wrap(cell + c, period), perm)];
    float u = frac - (float)c, du;
    float drop = perlin_wavelet_drop(u, &du);
    value += G * u * drop;
    g += G * drop + G * u * du;
  }
  *gradient = g;
  return value;
}

NF_INLINE float perlin_wavelet2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                                __constant float2* gradients, int2 period, float2* gradient) {
  (void)seed;
  float value = 0.0f;
  float2 g = (float2)(0.0f);
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    float2 G = gradients[perlin_classic_index2(nf_corner2(cell, c, period), perm)];
    float2 u = nf_offset2(frac, c);
    float dx, dy;
    float wx = perlin_wavelet_drop(u.x, &dx), wy = perlin_wavelet_drop(u.y, &dy);
    float linear = dot(G, u);
    value += linear * wx * wy;
    g += G * (wx * wy) + linear * (float2)(dx * wy, wx * dy);
  }
  *gradient = g;
  return value;
}

NF_INLINE float perlin_wavelet3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                                __constant float3* gradients, int3 period, float3* gradient) {
  (void)seed;
  float value = 0.0f;
  float3 g = (float3)(0.0f);
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    float3 G = gradients[perlin_classic_index3(nf_corner3(cell, c, period), perm)];
    float3 u = nf_offset3(frac, c);
    float dx, dy, dz;
    float wx = perlin_wavelet_drop(u.x, &dx), wy = perlin_wavelet_drop(u.y, &dy);
    float wz = perlin_wavelet_drop(u.z, &dz);
    float linear = dot(G, u);
    value += linear * wx * wy * wz;
    g += G * (wx * wy * wz) + linear * (float3)(dx * wy * wz, wx * dy * wz, wx * wy * dz);
  }
  *gradient = g;
  return value;
}
