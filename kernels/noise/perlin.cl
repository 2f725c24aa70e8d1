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

// 2D and 3D in scalars alone: PoCL vectorises the work-item loop only when no vector-typed
// value is left, and its SLP pass packs the per-corner float3 arithmetic into vectors
// (docs/performance.md, "What stops PoCL vectorising").

// Corner gradient h >> 28 of the cube edges dotted with the offset (x, y, z) from the
// corner, and the gradient itself.
NF_INLINE float perlin_corner(uint h, float x, float y, float z, float* gx, float* gy, float* gz) {
  nf_cube_edge_components(h >> 28, gx, gy, gz);
  return *gx * x + *gy * y + *gz * z;
}

// a + s (b - a) for two (value, gradient) pairs, s the fade of the coordinate on `axis` (0, 1,
// 2) with slope ds; the result's gradient into (a_x, a_y, a_z).
NF_INLINE float perlin_lerp(float a, float b, float s, float ds, int axis, float* ax, float* ay,
                            float* az, float bx, float by, float bz) {
  *ax += s * (bx - *ax) + (axis == 0 ? ds * (b - a) : 0.0f);
  *ay += s * (by - *ay) + (axis == 1 ? ds * (b - a) : 0.0f);
  *az += s * (bz - *az) + (axis == 2 ? ds * (b - a) : 0.0f);
  return a + s * (b - a);
}

// The square of corners (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1) at offset
// z from the plane: hx*, hy* the axes' hash terms, hz the rest of the hash.
NF_INLINE float perlin_square(uint hx0, uint hx1, uint hy0, uint hy1, uint hz, float x, float y,
                              float z, float sx, float dsx, float sy, float dsy, float* gx,
                              float* gy, float* gz) {
  float bx, by, bz, cx, cy, cz, dx, dy, dz;
  float a = perlin_corner((hx0 ^ hy0 ^ hz) * NF_PERLIN_MIX, x, y, z, gx, gy, gz);
  float b = perlin_corner((hx1 ^ hy0 ^ hz) * NF_PERLIN_MIX, x - 1.0f, y, z, &bx, &by, &bz);
  float c = perlin_corner((hx0 ^ hy1 ^ hz) * NF_PERLIN_MIX, x, y - 1.0f, z, &cx, &cy, &cz);
  float d = perlin_corner((hx1 ^ hy1 ^ hz) * NF_PERLIN_MIX, x - 1.0f, y - 1.0f, z, &dx, &dy, &dz);
  float ab = perlin_lerp(a, b, sx, dsx, 0, gx, gy, gz, bx, by, bz);
  float cd = perlin_lerp(c, d, sx, dsx, 0, &cx, &cy, &cz, dx, dy, dz);
  return perlin_lerp(ab, cd, sy, dsy, 1, gx, gy, gz, cx, cy, cz);
}

NF_INLINE float perlin2(int2 cell, float2 frac, uint seed, int2 period, float2* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  uint hx0 = (uint)nf_wrap(cell.x, period.x) * NF_PERLIN_X;
  uint hx1 = (uint)nf_wrap(cell.x + 1, period.x) * NF_PERLIN_X;
  uint hy0 = (uint)nf_wrap(cell.y, period.y) * NF_PERLIN_Y;
  uint hy1 = (uint)nf_wrap(cell.y + 1, period.y) * NF_PERLIN_Y;
  float dsx, dsy;
  float sx = nf_fade(NF_FADE_QUINTIC, frac.x, &dsx), sy = nf_fade(NF_FADE_QUINTIC, frac.y, &dsy);
  float gx, gy, gz;
  float value = perlin_square(hx0, hx1, hy0, hy1, seed_hash, frac.x, frac.y, 0.0f, sx, dsx, sy, dsy,
                              &gx, &gy, &gz);
  *gradient = (float2)(gx, gy);
  return value;
}

NF_INLINE float perlin3(int3 cell, float3 frac, uint seed, int3 period, float3* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  uint hx0 = (uint)nf_wrap(cell.x, period.x) * NF_PERLIN_X;
  uint hx1 = (uint)nf_wrap(cell.x + 1, period.x) * NF_PERLIN_X;
  uint hy0 = (uint)nf_wrap(cell.y, period.y) * NF_PERLIN_Y;
  uint hy1 = (uint)nf_wrap(cell.y + 1, period.y) * NF_PERLIN_Y;
  uint hz0 = ((uint)nf_wrap(cell.z, period.z) * NF_PERLIN_Z) ^ seed_hash;
  uint hz1 = ((uint)nf_wrap(cell.z + 1, period.z) * NF_PERLIN_Z) ^ seed_hash;
  float dsx, dsy, dsz;
  float sx = nf_fade(NF_FADE_QUINTIC, frac.x, &dsx), sy = nf_fade(NF_FADE_QUINTIC, frac.y, &dsy);
  float sz = nf_fade(NF_FADE_QUINTIC, frac.z, &dsz);
  float gx, gy, gz, fx, fy, fz;
  float near = perlin_square(hx0, hx1, hy0, hy1, hz0, frac.x, frac.y, frac.z, sx, dsx, sy, dsy, &gx,
                             &gy, &gz);
  float far = perlin_square(hx0, hx1, hy0, hy1, hz1, frac.x, frac.y, frac.z - 1.0f, sx, dsx, sy,
                            dsy, &fx, &fy, &fz);
  float value = perlin_lerp(near, far, sz, dsz, 2, &gx, &gy, &gz, fx, fy, fz);
  *gradient = (float3)(gx, gy, gz);
  return value;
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
