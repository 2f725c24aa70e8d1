// SPDX-License-Identifier: Apache-2.0
// Perlin gradient noise as materials use it by default: improved Perlin's mathematics (quintic
// fade, his gradient sets) with an integer hash of (corner, seed) in place of his permutation
// table, with its analytic gradient.
//
// Each lattice corner picks its gradient by the top bits of its corner hash h (common/hash.h):
// 3D the 12 cube-edge gradients by h >> 28, as his grad() (12..15 repeat four of them); 2D eight
// unit vectors at multiples of 45 degrees by h >> 28 (common/gradient.h: his 3D set on z = 0
// streaks along the axes); 4D the 32 tesseract edges by h >> 27; 1D
// +-(1 + ((h >> 28) & 7)) / 4, negative when bit 31 is set.
// Unlike perlin-improved: no table lookups, which PoCL cannot vectorise (a gather per corner and
// axis), and no period of 256 cells (the hash repeats after 2^32); the values are not his.
// Range: that of perlin-improved (the same gradients and fade) but in 2D, +-sqrt(2)/2 (unit
// gradients: at most the four corners' sqrt(2)/2 at a cell's centre).
#include "common/gradient.h"
#include "common/hash.h"
#include "common/interp.h"
#include "common/lattice.h"

// 2D and 3D over lanes (common/lanes.h), axis by axis: in a scalar program PoCL vectorises the
// work-item loop only when no vector-typed value is left, and its SLP pass would pack per-corner
// float3 arithmetic into vectors (docs/performance.md, "What stops PoCL vectorising"). The lanes
// differ in x alone, so the corners come in lines along x whose y and z parts (hash terms,
// offsets, fades) are scalars.

// Corner gradient h >> 28 of the cube edges dotted with the offset (x, y, z) from the corner,
// `line` holding y and z's part (nf_cube_edge_line_at), and the gradient itself (which a program
// rendering values alone drops).
NF_INLINE nf_lf perlin_corner(nf_lu h, nf_lf x, nf_cube_edge_line line, nf_lf* gx, nf_lf* gy,
                              nf_lf* gz) {
  nf_cube_edge_components(h >> 28, gx, gy, gz);
  return nf_cube_edge_line_dot(h >> 28, x, line);
}

// The line of corners x0 and x0 + 1 at offset (x, y, z) from the first: hx* the x axis' hash
// terms, hyz the line's (the rest of the hash), blended along x.
NF_INLINE nf_lf perlin_line(nf_lu hx0, nf_lu hx1, uint hyz, nf_lf x, float y, float z, nf_lf sx,
                            nf_lf dsx, nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  const nf_cube_edge_line line = nf_cube_edge_line_at(y, z);
  nf_lf bx, by, bz;
  nf_lf a = perlin_corner((hx0 ^ hyz) * NF_CORNER_MIX, x, line, gx, gy, gz);
  nf_lf b = perlin_corner((hx1 ^ hyz) * NF_CORNER_MIX, x - 1.0f, line, &bx, &by, &bz);
  return nf_lerp_gradient(a, b, sx, dsx, 0, gx, gy, gz, bx, by, bz);
}

// The square of lines y0 and y0 + 1 at offset z from the plane (hz the rest of the hash),
// blended along y.
NF_INLINE nf_lf perlin_square(nf_lu hx0, nf_lu hx1, uint hy0, uint hy1, uint hz, nf_lf x, float y,
                              float z, nf_lf sx, nf_lf dsx, float sy, float dsy, nf_lf* gx,
                              nf_lf* gy, nf_lf* gz) {
  nf_lf cx, cy, cz;
  nf_lf ab = perlin_line(hx0, hx1, hy0 ^ hz, x, y, z, sx, dsx, gx, gy, gz);
  nf_lf cd = perlin_line(hx0, hx1, hy1 ^ hz, x, y - 1.0f, z, sx, dsx, &cx, &cy, &cz);
  return nf_lerp_gradient(ab, cd, (nf_lf)(sy), (nf_lf)(dsy), 1, gx, gy, gz, cx, cy, cz);
}

// The hash term of lattice line `cell` of an axis (its multiplier `axis_key`), over lanes and
// for an axis they share.
NF_INLINE nf_lu perlin_axis(nf_li cell, int period, uint axis_key) {
  return NF_LANE_AS_UINT(nf_lane_wrap(cell, period)) * axis_key;
}

NF_INLINE uint perlin_axis_uniform(int cell, int period, uint axis_key) {
  return (uint)nf_wrap(cell, period) * axis_key;
}

// A 2D corner's octagon gradient dotted with the offset (x, y) from it, and the gradient.
NF_INLINE nf_lf perlin2_corner(nf_lu h, nf_lf x, float y, nf_lf* gx, nf_lf* gy) {
  nf_octagon_components(h, gx, gy);
  return *gx * x + *gy * y;
}

// The line of corners x0 and x0 + 1 at offset (x, y) from the first, blended along x.
NF_INLINE nf_lf perlin2_line(nf_lu hx0, nf_lu hx1, uint hy, nf_lf x, float y, nf_lf sx, nf_lf dsx,
                             nf_lf* gx, nf_lf* gy) {
  nf_lf gz = (nf_lf)(0.0f), bx, by, bz = (nf_lf)(0.0f);
  nf_lf a = perlin2_corner((hx0 ^ hy) * NF_CORNER_MIX, x, y, gx, gy);
  nf_lf b = perlin2_corner((hx1 ^ hy) * NF_CORNER_MIX, x - 1.0f, y, &bx, &by);
  return nf_lerp_gradient(a, b, sx, dsx, 0, gx, gy, &gz, bx, by, bz);
}

// The 2D noise: the corners' hashes as the 3D noise's on its z = 0 plane.
NF_INLINE nf_lf perlin2_lanes(nf_li cell_x, int cell_y, nf_lf x, float y, uint seed, int period_x,
                              int period_y, nf_lf* gx, nf_lf* gy) {
  nf_lf dsx, cx, cy, gz = (nf_lf)(0.0f), cz = (nf_lf)(0.0f);
  float dsy;
  nf_lf sx = nf_fade(NF_FADE_QUINTIC, x, &dsx);
  float sy = nf_fade_uniform(NF_FADE_QUINTIC, y, &dsy);
  const nf_lu hx0 = perlin_axis(cell_x, period_x, NF_CORNER_X);
  const nf_lu hx1 = perlin_axis(cell_x + 1, period_x, NF_CORNER_X);
  const uint seed_hash = nf_hash_u32(seed);
  const uint hy0 = perlin_axis_uniform(cell_y, period_y, NF_CORNER_Y) ^ seed_hash;
  const uint hy1 = perlin_axis_uniform(cell_y + 1, period_y, NF_CORNER_Y) ^ seed_hash;
  nf_lf ab = perlin2_line(hx0, hx1, hy0, x, y, sx, dsx, gx, gy);
  nf_lf cd = perlin2_line(hx0, hx1, hy1, x, y - 1.0f, sx, dsx, &cx, &cy);
  return nf_lerp_gradient(ab, cd, (nf_lf)(sy), (nf_lf)(dsy), 1, gx, gy, &gz, cx, cy, cz);
}

NF_INLINE nf_lf perlin3_lanes(nf_li cell_x, int cell_y, int cell_z, nf_lf x, float y, float z,
                              uint seed, int period_x, int period_y, int period_z, nf_lf* gx,
                              nf_lf* gy, nf_lf* gz) {
  const uint seed_hash = nf_hash_u32(seed);
  nf_lu hx0 = perlin_axis(cell_x, period_x, NF_CORNER_X);
  nf_lu hx1 = perlin_axis(cell_x + 1, period_x, NF_CORNER_X);
  uint hy0 = perlin_axis_uniform(cell_y, period_y, NF_CORNER_Y);
  uint hy1 = perlin_axis_uniform(cell_y + 1, period_y, NF_CORNER_Y);
  uint hz0 = perlin_axis_uniform(cell_z, period_z, NF_CORNER_Z) ^ seed_hash;
  uint hz1 = perlin_axis_uniform(cell_z + 1, period_z, NF_CORNER_Z) ^ seed_hash;
  nf_lf dsx;
  float dsy, dsz;
  nf_lf sx = nf_fade(NF_FADE_QUINTIC, x, &dsx);
  float sy = nf_fade_uniform(NF_FADE_QUINTIC, y, &dsy);
  float sz = nf_fade_uniform(NF_FADE_QUINTIC, z, &dsz);
  nf_lf fx, fy, fz;
  nf_lf near = perlin_square(hx0, hx1, hy0, hy1, hz0, x, y, z, sx, dsx, sy, dsy, gx, gy, gz);
  nf_lf far =
      perlin_square(hx0, hx1, hy0, hy1, hz1, x, y, z - 1.0f, sx, dsx, sy, dsy, &fx, &fy, &fz);
  return nf_lerp_gradient(near, far, (nf_lf)(sz), (nf_lf)(dsz), 2, gx, gy, gz, fx, fy, fz);
}

#if NF_LANES == 1
NF_INLINE float perlin1(int cell, float frac, uint seed, int period, float* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[2], dn[2];
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    uint h = (((uint)nf_wrap(cell + c, period) * NF_CORNER_X) ^ seed_hash) * NF_CORNER_MIX;
    float g = (float)(1u + ((h >> 28) & 7u)) * ((h >> 31) ? -0.25f : 0.25f);
    dn[c] = g;
    n[c] = g * (frac - (float)c);
  }
  float ds;
  float s = nf_fade(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend1(n, dn, s, ds, gradient);
}

NF_INLINE float perlin2(int2 cell, float2 frac, uint seed, int2 period, float2* gradient) {
  float gx, gy;
  float value = perlin2_lanes(cell.x, cell.y, frac.x, frac.y, seed, period.x, period.y, &gx, &gy);
  *gradient = (float2)(gx, gy);
  return value;
}

NF_INLINE float perlin3(int3 cell, float3 frac, uint seed, int3 period, float3* gradient) {
  float gx, gy, gz;
  float value = perlin3_lanes(cell.x, cell.y, cell.z, frac.x, frac.y, frac.z, seed, period.x,
                              period.y, period.z, &gx, &gy, &gz);
  *gradient = (float3)(gx, gy, gz);
  return value;
}

NF_INLINE float perlin4(int4 cell, float4 frac, uint seed, int4 period, float4* gradient) {
  const uint seed_hash = nf_hash_u32(seed);
  float n[16];
  float4 dn[16];
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    uint h = nf_corner_hash4(as_uint4(nf_corner4(cell, c, period)), seed_hash);
    dn[c] = nf_tesseract_edge_gradient(h >> 27);
    n[c] = dot(dn[c], nf_offset4(frac, c));
  }
  float4 ds;
  float4 s = nf_fade4(NF_FADE_QUINTIC, frac, &ds);
  return nf_blend4(n, dn, s, ds, gradient);
}
#endif  // NF_LANES == 1
