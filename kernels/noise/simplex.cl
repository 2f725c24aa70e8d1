// SPDX-License-Identifier: Apache-2.0
// Simplex noise (Perlin 2001) as Stefan Gustavson explains it ("Simplex noise demystified",
// 2005) and implements it in SimplexNoise.java (2012-03-09), with its analytic gradient.
//
// Skew to the simplex lattice, find the simplex by ranking the fractions, and sum over its
// corners (1 + N of them) the radial falloff (r2 - |x_k|^2)^4 times the dot product with a
// gradient: r2 = 0.5 and scale 70 in 2D (grad3's xy parts), r2 = 0.6 and scale 32 in 3D
// (grad3), r2 = 0.6 and scale 27 in 4D (grad4). Seed 0 picks gradients through Perlin's
// permutation table, reproducing Gustavson's values; other seeds by the top bits of the corner
// hash h of common/hash.h, no table: grad3[((h >> 4) * 12) >> 28] (2D, 3D), grad4[h >> 27]
// (4D).
// Range: 2D about [-1, 1], 3D and 4D within [-1, 1]; 0 at simplex vertices. Not tileable: the
// skewed lattice does not line up with the axes.
//
// Precision: the skew F * sum(x) and unskew G * sum(i) of large coordinates are split into
// integer and fraction exactly (3D: sum / 3, the unskew's integer part following from it; 2D
// and 4D in 64-bit fixed point), so x0 keeps full float precision at any distance.
#include "common/gradient.h"
#include "common/hash.h"
#include "common/lanes.h"

// Over lanes (common/lanes.h), the scalar simplex2, simplex3 and simplex4 their wrappers.

// floor(n / 3), its remainder in [0, 3) (a float) stored to *rest: F3 = 1/3 makes the skew an
// exact division, so no fixed point is needed. With n = 65536 h + low (h = n >> 16, low its low
// 16 bits) and 65536 = 3 * 21845 + 1, n = 3 * 21845 h + (h + low): what is left to divide lies
// in [-2^15, 2^17), exact in floats (for every 32-bit n, checked exhaustively), instead of a
// vector integer division (two 32 x 32 -> 64-bit multiplies, a permute and a floor's fix-up).
NF_INLINE nf_li simplex_divide3(nf_li n, nf_lf* rest) {
  const nf_li high = n >> 16, left = high + (n & 0xffff);
  const nf_lf numerator = NF_LANE_FLOAT(left);
  const nf_lf quotient = NF_LANE_FLOOR(numerator * (1.0f / 3.0f));
  *rest = numerator - 3.0f * quotient;
  return 21845 * high + NF_LANE_INT(quotient);
}

// 1 where the comparison `mask` holds, else 0: a corner's step along an axis, or one term of a
// coordinate's rank.
NF_INLINE nf_li simplex_step(nf_li mask) { return NF_LANE_SELECT((nf_li)(0), (nf_li)(1), mask); }

// grad3[floor(12 (h >> 4) / 2^28)] of a corner hash h: its top bits, evenly over the 12 edges,
// in 32-bit integer arithmetic.
NF_INLINE nf_lu simplex_grad3_index(nf_lu h) { return ((h >> 4) * 12u) >> 28; }

// The gradient index of corner (i, j, k) of the skewed lattice, in grad3 order: Perlin's table
// at seed 0 (perm[512 + i] is perm[i] % 12, Gustavson's permMod12), else the corner hash.
NF_INLINE nf_lu simplex_gradient3(nf_li i, nf_li j, nf_li k, uint seed, uint seed_hash,
                                  __constant uchar* perm) {
  if (seed == 0u) {
    nf_lu index = NF_LANE_AS_UINT(k) & 255u;
    index = (NF_LANE_AS_UINT(j) & 255u) + NF_LANE_GATHER(perm, index);
    index = 512u + (NF_LANE_AS_UINT(i) & 255u) + NF_LANE_GATHER(perm, index);
    return NF_LANE_GATHER(perm, index);
  }
  const nf_lu none = (nf_lu)(0u);
  return simplex_grad3_index(
      nf_corner_hash(NF_LANE_AS_UINT(i), NF_LANE_AS_UINT(j), NF_LANE_AS_UINT(k), none, seed_hash));
}

#if NF_LANES == 16
// The gradient indices of the 12 corners i0..i0 + 2 by j0..j0 + 1 by k0..k0 + 1, corner
// (i0 + a, j0 + b, k0 + c) in lane a + 3 b + 6 c (the last 4 lanes repeat the first). At seed 0,
// the table's first two steps take 2 and 4 values, looked up once each rather than a lane each.
NF_INLINE nf_lu simplex_corner_table3(int i0, int j0, int k0, uint seed, uint seed_hash,
                                      __constant uchar* perm) {
  const int16 a = (int16)(0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 0, 0, 0);
  const int16 b = (int16)(0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0);
  const int16 c = (int16)(0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0);
  if (seed != 0u) return simplex_gradient3(i0 + a, j0 + b, k0 + c, seed, seed_hash, perm);
  const uint k_near = perm[(uint)k0 & 255u], k_far = perm[(uint)(k0 + 1) & 255u];
  const uint jk00 = perm[((uint)j0 & 255u) + k_near], jk10 = perm[((uint)(j0 + 1) & 255u) + k_near];
  const uint jk01 = perm[((uint)j0 & 255u) + k_far], jk11 = perm[((uint)(j0 + 1) & 255u) + k_far];
  const uint16 jk = select(select((uint16)(jk00), (uint16)(jk10), b != 0),
                           select((uint16)(jk01), (uint16)(jk11), b != 0), c != 0);
  const uint16 index = 512u + (as_uint16(i0 + a) & 255u) + jk;
  return NF_LANE_GATHER(perm, index);
}
#endif

// One corner's contribution (0.6 - |x|^2)^4 (g . x), g grad3[index], at offset (x, y, z); its
// gradient is added to (dx, dy, dz). Past the radius, t is 0, where both vanish, instead of a
// branch.
NF_INLINE nf_lf simplex_corner3(nf_lu index, nf_lf x, nf_lf y, nf_lf z, nf_lf* dx, nf_lf* dy,
                                nf_lf* dz) {
  nf_lf gx, gy, gz;
  nf_cube_edge_components(index, &gx, &gy, &gz);
  nf_lf t = 0.6f - (x * x + y * y + z * z);
  t = NF_LANE_SELECT((nf_lf)(0.0f), t, t > 0.0f);
  nf_lf t2 = t * t, dot = nf_cube_edge_dot(index, x, y, z);
  nf_lf slope = t2 * t, radial = 8.0f * dot;
  *dx += slope * (t * gx - radial * x);
  *dy += slope * (t * gy - radial * y);
  *dz += slope * (t * gz - radial * z);
  return t2 * t2 * dot;
}

// The offset from a corner along an axis: x0 - 1 where the corner steps along it (`mask`),
// else x0 (the same bits as x0 - 0).
NF_INLINE nf_lf simplex_back(nf_lf x0, nf_li mask) { return NF_LANE_SELECT(x0, x0 - 1.0f, mask); }

NF_INLINE nf_lf simplex3_lanes(nf_li cell_x, int cell_y, int cell_z, nf_lf x, float y, float z,
                               uint seed, __constant uchar* perm, nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  const float G3 = 1.0f / 6.0f;
  nf_lf rest;
  nf_li A = simplex_divide3(cell_x + cell_y + cell_z, &rest);  // the cell's F3 * sum
  nf_lf a = rest * (1.0f / 3.0f);
  nf_lf skew = (1.0f / 3.0f) * (x + y + z);
  nf_lf step_x = NF_LANE_FLOOR(x + a + skew), step_y = NF_LANE_FLOOR(y + a + skew);
  nf_lf step_z = NF_LANE_FLOOR(z + a + skew);
  nf_li dx = NF_LANE_INT(step_x), dy = NF_LANE_INT(step_y), dz = NF_LANE_INT(step_z);
  // The corner i = cell + A + d unskews to i - G3 * sum(i), and G3 * sum(i) = (sum + 3 A + dx +
  // dy + dz) / 6 = A + (rest + dx + dy + dz) / 6: A cancels from x0, leaving small numbers
  // (exact in floats) instead of a second division.
  nf_lf b = (rest + step_x + step_y + step_z) * (1.0f / 6.0f);
  nf_lf x0 = (x - step_x) + b, y0 = (y - step_y) + b, z0 = (z - step_z) + b;

  // Gustavson's ranking of x0, y0, z0 picks the second and third corners; his branches, as
  // masks (common/lanes.h: a comparison is -1 in a vector lane, 1 in a scalar). Corner 1 steps
  // along the largest coordinate's axis, corner 2 along all but the smallest's.
  nf_li xy = x0 >= y0, yz = y0 >= z0, xz = x0 >= z0;
  nf_li yx = xy == 0, zy = yz == 0, zx = xz == 0;
  nf_li i1 = xy & xz, j1 = yx & yz, k1 = zy & (yx | zx);
  nf_li i2 = xy | (yz & xz), j2 = yx | yz, k2 = zy | (yx & zx);
  nf_li i = cell_x + A + dx, j = cell_y + A + dy, k = cell_z + A + dz;
  const uint seed_hash = nf_hash_u32(seed);
  nf_lu g0, g1, g2, g3;
  // Where the lanes' cells differ by at most one along i and not at all along j and k (at
  // frequencies well below a cell a pixel), their corners are 12 of the lattice, i0..i0 + 2 by
  // j0..j0 + 1 by k0..k0 + 1: their gradients are computed once, lane l taking corner l, and
  // each lane picks its four (common/lanes.h's nf_lane_table).
#if NF_LANES == 16
  const nf_lane_table table = nf_lane_table_for(i, 0, NF_LANES - 2);
  if (table.fits && !NF_LANE_ANY((j != j.s0) | (k != k.s0))) {
    const nf_lu corners = simplex_corner_table3(i.s0, j.s0, k.s0, seed, seed_hash, perm);
    const nf_lu at = NF_LANE_AS_UINT(table.index);
    // Corner (a, b, c) in lane a + 3 b + 6 c: corner 1 steps along one axis, corner 2 along
    // all but one.
    const nf_lu one = (nf_lu)(1u), three = (nf_lu)(3u), six = (nf_lu)(6u);
    const nf_lu at1 = at + NF_LANE_SELECT(NF_LANE_SELECT(six, three, j1), one, i1);
    const nf_lu at2 = at + 10u - NF_LANE_SELECT(NF_LANE_SELECT(six, three, j2 == 0), one, i2 == 0);
    const nf_lu at3 = at + 10u;
    g0 = NF_LANE_PICK(uint, corners, at);
    g1 = NF_LANE_PICK(uint, corners, at1);
    g2 = NF_LANE_PICK(uint, corners, at2);
    g3 = NF_LANE_PICK(uint, corners, at3);
  } else
#endif
  {
    g0 = simplex_gradient3(i, j, k, seed, seed_hash, perm);
    g1 = simplex_gradient3(i + simplex_step(i1), j + simplex_step(j1), k + simplex_step(k1), seed,
                           seed_hash, perm);
    g2 = simplex_gradient3(i + simplex_step(i2), j + simplex_step(j2), k + simplex_step(k2), seed,
                           seed_hash, perm);
    g3 = simplex_gradient3(i + 1, j + 1, k + 1, seed, seed_hash, perm);
  }
  *gx = (nf_lf)(0.0f);
  *gy = (nf_lf)(0.0f);
  *gz = (nf_lf)(0.0f);
  nf_lf n = simplex_corner3(g0, x0, y0, z0, gx, gy, gz) +
            simplex_corner3(g1, simplex_back(x0, i1) + G3, simplex_back(y0, j1) + G3,
                            simplex_back(z0, k1) + G3, gx, gy, gz) +
            simplex_corner3(g2, simplex_back(x0, i2) + 2.0f * G3, simplex_back(y0, j2) + 2.0f * G3,
                            simplex_back(z0, k2) + 2.0f * G3, gx, gy, gz) +
            simplex_corner3(g3, x0 - 1.0f + 3.0f * G3, y0 - 1.0f + 3.0f * G3, z0 - 1.0f + 3.0f * G3,
                            gx, gy, gz);
  *gx *= 32.0f;
  *gy *= 32.0f;
  *gz *= 32.0f;
  return 32.0f * n;
}

// n * c, with c = multiplier / 2^64 in (0, 1) (below 1/2), as floor plus fraction in [0, 1):
// exact but for the fraction's rounding down to 24 bits. n c 2^64 = (n m_hi 2^32 + n m_lo), a
// 96-bit number from two signed 32 x 64-bit products; its top 32 bits are the floor and the 24
// below them the fraction.
NF_INLINE nf_li simplex_mul_split(nf_li n, ulong multiplier, nf_lf* frac) {
  const nf_ll wide = NF_LANE_LONG(n);
  const nf_ll low = wide * (long)(multiplier & 0xffffffffUL);
  const nf_ll high = wide * (long)(multiplier >> 32) + (low >> 32);
  *frac = NF_LANE_FLOAT(NF_LANE_INT((high >> 8) & 0xffffffL)) * 0x1p-24f;
  return NF_LANE_INT(high >> 32);
}

// simplex_gradient3's 2D twin. perm[512 + i] is perm[i] % 12: a table rather than a `urem`,
// which the front end's SLP pass packs across corners and octaves into one vector instruction
// that keeps PoCL's loop vectoriser off the whole kernel.
NF_INLINE nf_lu simplex_gradient2(nf_li i, nf_li j, uint seed, uint seed_hash,
                                  __constant uchar* perm) {
  if (seed == 0u) {
    nf_lu index =
        512u + (NF_LANE_AS_UINT(i) & 255u) + NF_LANE_GATHER(perm, NF_LANE_AS_UINT(j) & 255u);
    return NF_LANE_GATHER(perm, index);
  }
  const nf_lu none = (nf_lu)(0u);
  return simplex_grad3_index(
      nf_corner_hash(NF_LANE_AS_UINT(i), NF_LANE_AS_UINT(j), none, none, seed_hash));
}

// One 2D corner's contribution (0.5 - |x|^2)^4 (g . x), g grad3[index]'s xy part, and its
// gradient added to (dx, dy).
NF_INLINE nf_lf simplex_corner2(nf_lu index, nf_lf x, nf_lf y, nf_lf* dx, nf_lf* dy) {
  nf_lf gx, gy, gz;
  nf_cube_edge_components(index, &gx, &gy, &gz);
  nf_lf t = 0.5f - (x * x + y * y);
  t = NF_LANE_SELECT((nf_lf)(0.0f), t, t > 0.0f);
  nf_lf t2 = t * t, dot = gx * x + gy * y;
  nf_lf slope = t2 * t, radial = 8.0f * dot;
  *dx += slope * (t * gx - radial * x);
  *dy += slope * (t * gy - radial * y);
  return t2 * t2 * dot;
}

NF_INLINE nf_lf simplex2_lanes(nf_li cell_x, int cell_y, nf_lf x, float y, uint seed,
                               __constant uchar* perm, nf_lf* gx, nf_lf* gy) {
  const float F2 = 0.366025403784f, G2 = 0.211324865405f;
  nf_li sum = cell_x + cell_y;
  nf_lf a, b;
  nf_li A = simplex_mul_split(sum, 0x5db3d742c265539eul, &a);  // F2 * sum
  nf_lf skew = F2 * (x + y);
  nf_li dx = NF_LANE_INT(NF_LANE_FLOOR(x + a + skew));
  nf_li dy = NF_LANE_INT(NF_LANE_FLOOR(y + a + skew));
  nf_li i = cell_x + A + dx, j = cell_y + A + dy;
  nf_li B = simplex_mul_split(sum + 2 * A + dx + dy, 0x361962e9bf338ecbul, &b);  // G2 * sum(i)
  nf_lf x0 = NF_LANE_FLOAT(B - A - dx) + x + b, y0 = NF_LANE_FLOAT(B - A - dy) + y + b;

  nf_li i1 = simplex_step(x0 > y0), j1 = 1 - i1;
  const uint seed_hash = nf_hash_u32(seed);
  nf_lu g0 = simplex_gradient2(i, j, seed, seed_hash, perm);
  nf_lu g1 = simplex_gradient2(i + i1, j + j1, seed, seed_hash, perm);
  nf_lu g2 = simplex_gradient2(i + 1, j + 1, seed, seed_hash, perm);
  *gx = (nf_lf)(0.0f);
  *gy = (nf_lf)(0.0f);
  nf_lf n = simplex_corner2(g0, x0, y0, gx, gy) +
            simplex_corner2(g1, x0 - NF_LANE_FLOAT(i1) + G2, y0 - NF_LANE_FLOAT(j1) + G2, gx, gy) +
            simplex_corner2(g2, x0 - 1.0f + 2.0f * G2, y0 - 1.0f + 2.0f * G2, gx, gy);
  *gx *= 70.0f;
  *gy *= 70.0f;
  return 70.0f * n;
}

// simplex_gradient3's 4D twin, in grad4 order.
NF_INLINE nf_lu simplex_gradient4(nf_li i, nf_li j, nf_li k, nf_li l, uint seed, uint seed_hash,
                                  __constant uchar* perm) {
  if (seed == 0u) {
    nf_lu index = (NF_LANE_AS_UINT(k) & 255u) + NF_LANE_GATHER(perm, NF_LANE_AS_UINT(l) & 255u);
    index = (NF_LANE_AS_UINT(j) & 255u) + NF_LANE_GATHER(perm, index);
    index = (NF_LANE_AS_UINT(i) & 255u) + NF_LANE_GATHER(perm, index);
    return NF_LANE_GATHER(perm, index) % 32u;
  }
  return nf_corner_hash(NF_LANE_AS_UINT(i), NF_LANE_AS_UINT(j), NF_LANE_AS_UINT(k),
                        NF_LANE_AS_UINT(l), seed_hash) >>
         27;
}

// One 4D corner's contribution (0.6 - |x|^2)^4 (g . x), g grad4[index], and its gradient added
// to (dx, dy, dz, dw).
NF_INLINE nf_lf simplex_corner4(nf_lu index, nf_lf x, nf_lf y, nf_lf z, nf_lf w, nf_lf* dx,
                                nf_lf* dy, nf_lf* dz, nf_lf* dw) {
  nf_lf gx, gy, gz, gw;
  nf_tesseract_edge_components(index, &gx, &gy, &gz, &gw);
  nf_lf t = 0.6f - (x * x + y * y + z * z + w * w);
  t = NF_LANE_SELECT((nf_lf)(0.0f), t, t > 0.0f);
  nf_lf t2 = t * t, dot = gx * x + gy * y + gz * z + gw * w;
  nf_lf slope = t2 * t, radial = 8.0f * dot;
  *dx += slope * (t * gx - radial * x);
  *dy += slope * (t * gy - radial * y);
  *dz += slope * (t * gz - radial * z);
  *dw += slope * (t * gw - radial * w);
  return t2 * t2 * dot;
}

NF_INLINE nf_lf simplex4_lanes(nf_li cell_x, int cell_y, int cell_z, int cell_w, nf_lf x, float y,
                               float z, float w, uint seed, __constant uchar* perm, nf_lf* gx,
                               nf_lf* gy, nf_lf* gz, nf_lf* gw) {
  const float F4 = 0.309016994375f, G4 = 0.138196601125f;
  nf_li sum = cell_x + cell_y + cell_z + cell_w;
  nf_lf a, b;
  nf_li A = simplex_mul_split(sum, 0x4f1bbcdcbfa53e0bul, &a);
  nf_lf skew = F4 * (x + y + z + w);
  nf_li dx = NF_LANE_INT(NF_LANE_FLOOR(x + a + skew));
  nf_li dy = NF_LANE_INT(NF_LANE_FLOOR(y + a + skew));
  nf_li dz = NF_LANE_INT(NF_LANE_FLOOR(z + a + skew));
  nf_li dw = NF_LANE_INT(NF_LANE_FLOOR(w + a + skew));
  nf_li i = cell_x + A + dx, j = cell_y + A + dy, k = cell_z + A + dz, l = cell_w + A + dw;
  nf_li B = simplex_mul_split(sum + 4 * A + dx + dy + dz + dw, 0x2360da3a401226cbul, &b);
  nf_lf x0 = NF_LANE_FLOAT(B - A - dx) + x + b, y0 = NF_LANE_FLOAT(B - A - dy) + y + b;
  nf_lf z0 = NF_LANE_FLOAT(B - A - dz) + z + b, w0 = NF_LANE_FLOAT(B - A - dw) + w + b;

  // Each coordinate's rank among the four (ties: the later one ranks higher, as Gustavson's);
  // corner n steps along the axes ranked 4 - n or above.
  const nf_li one = (nf_li)(1);
  nf_li xy = simplex_step(x0 > y0), xz = simplex_step(x0 > z0), xw = simplex_step(x0 > w0);
  nf_li yz = simplex_step(y0 > z0), yw = simplex_step(y0 > w0), zw = simplex_step(z0 > w0);
  nf_li rank_x = xy + xz + xw, rank_y = (one - xy) + yz + yw;
  nf_li rank_z = (one - xz) + (one - yz) + zw, rank_w = (one - xw) + (one - yw) + (one - zw);
  const uint seed_hash = nf_hash_u32(seed);
  *gx = *gy = *gz = *gw = (nf_lf)(0.0f);
  nf_lf value = (nf_lf)(0.0f);
  for (int n = 0; n < 5; ++n) {  // corner 0 is the cell's, 4 the opposite one
    nf_li si = simplex_step(rank_x >= 4 - n), sj = simplex_step(rank_y >= 4 - n);
    nf_li sk = simplex_step(rank_z >= 4 - n), sl = simplex_step(rank_w >= 4 - n);
    nf_lu index = simplex_gradient4(i + si, j + sj, k + sk, l + sl, seed, seed_hash, perm);
    // n G4 rounded on its own, as a literal would be: within one expression the compiler may
    // fuse it into a multiply-add where the loop is not unrolled, and round differently.
    const float unskew = (float)n * G4;
    value += simplex_corner4(index, x0 - NF_LANE_FLOAT(si) + unskew,
                             y0 - NF_LANE_FLOAT(sj) + unskew, z0 - NF_LANE_FLOAT(sk) + unskew,
                             w0 - NF_LANE_FLOAT(sl) + unskew, gx, gy, gz, gw);
  }
  *gx *= 27.0f;
  *gy *= 27.0f;
  *gz *= 27.0f;
  *gw *= 27.0f;
  return 27.0f * value;
}

#if NF_LANES == 1
NF_INLINE float simplex2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                         float2* gradient) {
  float gx, gy;
  float value = simplex2_lanes(cell.x, cell.y, frac.x, frac.y, seed, perm, &gx, &gy);
  *gradient = (float2)(gx, gy);
  return value;
}

NF_INLINE float simplex3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                         float3* gradient) {
  float gx, gy, gz;
  float value =
      simplex3_lanes(cell.x, cell.y, cell.z, frac.x, frac.y, frac.z, seed, perm, &gx, &gy, &gz);
  *gradient = (float3)(gx, gy, gz);
  return value;
}

NF_INLINE float simplex4(int4 cell, float4 frac, uint seed, __constant uchar* perm,
                         float4* gradient) {
  float gx, gy, gz, gw;
  float value = simplex4_lanes(cell.x, cell.y, cell.z, cell.w, frac.x, frac.y, frac.z, frac.w, seed,
                               perm, &gx, &gy, &gz, &gw);
  *gradient = (float4)(gx, gy, gz, gw);
  return value;
}
#endif  // NF_LANES == 1
