// Perlin gradient noise as materials use it by default: improved Perlin's mathematics (quintic
// fade, his gradient sets) with an integer hash of (corner, seed) in place of his permutation
// table, with its analytic gradient.
//
// Corner (X, Y, Z, W) of the lattice picks its gradient by the top bits of
//   h = ((X * 0x1DDE90C9) ^ (Y * 0x43C42E4D) ^ (Z * 0x668B6E2F) ^ (W * 0x3F8A6FC7) ^ H(seed))
//       * 0x27D4EB2D   (mod 2^32, coordinates as two's-complement uint, H = nf_hash_u32)
// with the axes a dimension lacks left out. 3D: the 12 cube-edge gradients by h >> 28, as his
// grad() (12..15 repeat four of them). 2D is the 3D noise on z = 0 (its four corners there).
// 4D: the 32 tesseract edges by h >> 27. 1D: +-(1 + ((h >> 28) & 7)) / 4, negative when bit 31
// is set.
// Unlike perlin-improved: no table lookups, which PoCL cannot vectorise (a gather per corner and
// axis), and no period of 256 cells (the hash repeats after 2^32); the values are not his.
// Range: that of perlin-improved (the same gradients and fade).
#include "common/gradient.h"
#include "common/hash.h"
#include "common/interp.h"
#include "common/lattice.h"

#define NF_PERLIN_X 0x1DDE90C9u
#define NF_PERLIN_Y 0x43C42E4Du
#define NF_PERLIN_Z 0x668B6E2Fu
#define NF_PERLIN_W 0x3F8A6FC7u
#define NF_PERLIN_MIX 0x27D4EB2Du

NF_INLINE float perlin1(int cell, float frac, uint seed, int period, float* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[2], dn[2];
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    uint h = (((uint)nf_wrap(cell + c, period) * NF_PERLIN_X) ^ seed_hash) * NF_PERLIN_MIX;
    float g = (float)(1u + ((h >> 28) & 7u)) * ((h >> 31) ? -0.25f : 0.25f);
    dn[c] = g;
    n[c] = g * (frac - (float)c);
  }
  float ds;
  float s = nf_fade(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend1(n, dn, s, ds, gradient);
}

NF_INLINE float perlin2(int2 cell, float2 frac, uint seed, int2 period, float2* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[4];
  float2 dn[4];
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    uint2 k = as_uint2(nf_corner2(cell, c, period));
    uint h = ((k.x * NF_PERLIN_X) ^ (k.y * NF_PERLIN_Y) ^ seed_hash) * NF_PERLIN_MIX;
    dn[c] = nf_cube_edge_gradient(h >> 28).xy;
    n[c] = dot(dn[c], nf_offset2(frac, c));
  }
  float2 ds;
  float2 s = nf_fade2(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend2(n, dn, s, ds, gradient);
}

NF_INLINE float perlin3(int3 cell, float3 frac, uint seed, int3 period, float3* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[8];
  float3 dn[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    uint3 k = as_uint3(nf_corner3(cell, c, period));
    uint h = ((k.x * NF_PERLIN_X) ^ (k.y * NF_PERLIN_Y) ^ (k.z * NF_PERLIN_Z) ^ seed_hash) *
             NF_PERLIN_MIX;
    dn[c] = nf_cube_edge_gradient(h >> 28);
    n[c] = dot(dn[c], nf_offset3(frac, c));
  }
  float3 ds;
  float3 s = nf_fade3(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend3(n, dn, s, ds, gradient);
}

NF_INLINE float perlin4(int4 cell, float4 frac, uint seed, int4 period, float4* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[16];
  float4 dn[16];
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    uint4 k = as_uint4(nf_corner4(cell, c, period));
    uint h = ((k.x * NF_PERLIN_X) ^ (k.y * NF_PERLIN_Y) ^ (k.z * NF_PERLIN_Z) ^
              (k.w * NF_PERLIN_W) ^ seed_hash) *
             NF_PERLIN_MIX;
    dn[c] = nf_tesseract_edge_gradient(h >> 27);
    n[c] = dot(dn[c], nf_offset4(frac, c));
  }
  float4 ds;
  float4 s = nf_fade4(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend4(n, dn, s, ds, gradient);
}
