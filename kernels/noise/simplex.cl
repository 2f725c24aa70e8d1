// Simplex noise (Perlin 2001) as Stefan Gustavson explains it ("Simplex noise demystified",
// 2005) and implements it in SimplexNoise.java (2012-03-09), with its analytic gradient.
//
// Skew to the simplex lattice, find the simplex by ranking the fractions, and sum over its
// corners (1 + N of them) the radial falloff (r2 - |x_k|^2)^4 times the dot product with a
// gradient: r2 = 0.5 and scale 70 in 2D (grad3's xy parts), r2 = 0.6 and scale 32 in 3D
// (grad3), r2 = 0.6 and scale 27 in 4D (grad4). Gradients are picked through the permutation
// table (Perlin's at seed 0, reproducing Gustavson's values; shuffled for other seeds).
// Range: 2D about [-1, 1], 3D and 4D within [-1, 1]; 0 at simplex vertices. Not tileable: the
// skewed lattice does not line up with the axes.
//
// Precision: the skew F * sum(x) and unskew G * sum(i) of large coordinates are split into
// integer and fraction in 64-bit fixed point, so x0 keeps full float precision at any distance.
#include "common/gradient.h"

// n * c, with c = multiplier / 2^64 in (0, 1), as floor plus fraction in [0, 1): exact but for
// the fraction's rounding to float.
NF_INLINE int simplex_mul_split(int n, ulong multiplier, float* frac) {
  ulong magnitude = (ulong)(n < 0 ? -(long)n : (long)n);
  ulong whole = mul_hi(magnitude, multiplier);
  ulong fraction = magnitude * multiplier;
  if (n >= 0) {
    *frac = (float)(fraction >> 40) * 0x1p-24f;
    return (int)whole;
  }
  if (fraction == 0ul) {
    *frac = 0.0f;
    return -(int)whole;
  }
  *frac = (float)((0ul - fraction) >> 40) * 0x1p-24f;
  return -(int)whole - 1;
}

// One corner's contribution (r2 - |x|^2)^4 (g . x) and its gradient; 2D passes its vectors
// padded with zeros, which cost nothing once the compiler folds them (3D has its own, in
// scalars, below).
NF_INLINE float simplex_corner(float4 x, float4 g, float r2, float4* gradient) {
  float t = r2 - dot(x, x);
  if (t <= 0.0f) {
    *gradient = (float4)(0.0f);
    return 0.0f;
  }
  float t2 = t * t, gx = dot(g, x);
  *gradient = t2 * t * (t * g - 8.0f * gx * x);
  return t2 * t2 * gx;
}

NF_INLINE float simplex2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                         float2* gradient) {
  (void)seed;  // the seed selects `perm`
  const float F2 = 0.366025403784f, G2 = 0.211324865405f;
  int sum = cell.x + cell.y;
  float a, b;
  int A = simplex_mul_split(sum, 0x5db3d742c265539eul, &a);  // F2 * sum
  float2 skewed = frac + a + F2 * (frac.x + frac.y);
  int2 d = convert_int2(floor(skewed));
  int2 ij = cell + A + d;
  int B = simplex_mul_split(sum + 2 * A + d.x + d.y, 0x361962e9bf338ecbul, &b);  // G2 * sum(i)
  float2 x0 = convert_float2(B - A - d) + frac + b;

  int2 i1 = x0.x > x0.y ? (int2)(1, 0) : (int2)(0, 1);
  float2 x1 = x0 - convert_float2(i1) + G2;
  float2 x2 = x0 - 1.0f + 2.0f * G2;
  uint ii = (uint)ij.x & 255u, jj = (uint)ij.y & 255u;
  // perm[512 + i] is perm[i] % 12, Gustavson's permMod12: a table rather than a `urem`, which
  // the front end's SLP pass packs across corners and octaves into one vector instruction that
  // keeps PoCL's loop vectoriser off the whole kernel.
  uint g0 = perm[512u + ii + perm[jj]];
  uint g1 = perm[512u + ii + (uint)i1.x + perm[jj + (uint)i1.y]];
  uint g2 = perm[512u + ii + 1u + perm[jj + 1u]];
  float4 d0, d1, d2;
  float n = simplex_corner((float4)(x0, 0.0f, 0.0f),
                           (float4)(nf_cube_edge_gradient(g0).xy, 0.0f, 0.0f), 0.5f, &d0) +
            simplex_corner((float4)(x1, 0.0f, 0.0f),
                           (float4)(nf_cube_edge_gradient(g1).xy, 0.0f, 0.0f), 0.5f, &d1) +
            simplex_corner((float4)(x2, 0.0f, 0.0f),
                           (float4)(nf_cube_edge_gradient(g2).xy, 0.0f, 0.0f), 0.5f, &d2);
  *gradient = 70.0f * (d0 + d1 + d2).xy;
  return 70.0f * n;
}

// One corner of a 3D simplex, the cube edge gradient of hash h at offset (x, y, z): as
// simplex_corner, in scalars, which PoCL vectorises (a vector-typed value would stop it); the
// corner's gradient is added to (dx, dy, dz). Past the radius, t is clamped to 0, where both
// vanish, instead of branching.
NF_INLINE float simplex_corner3(uint h, float x, float y, float z, float* dx, float* dy,
                                float* dz) {
  float gx, gy, gz;
  nf_cube_edge_components(h, &gx, &gy, &gz);
  float t = fmax(0.6f - (x * x + y * y + z * z), 0.0f);
  float t2 = t * t, dot = gx * x + gy * y + gz * z;
  float slope = t2 * t, radial = 8.0f * dot;
  *dx += slope * (t * gx - radial * x);
  *dy += slope * (t * gy - radial * y);
  *dz += slope * (t * gz - radial * z);
  return t2 * t2 * dot;
}

NF_INLINE float simplex3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                         float3* gradient) {
  (void)seed;
  const float F3 = 1.0f / 3.0f, G3 = 1.0f / 6.0f;
  int sum = cell.x + cell.y + cell.z;
  float a, b;
  int A = simplex_mul_split(sum, 0x5555555555555555ul, &a);
  float skew = F3 * (frac.x + frac.y + frac.z);
  int dx = (int)NF_FLOOR(frac.x + a + skew), dy = (int)NF_FLOOR(frac.y + a + skew);
  int dz = (int)NF_FLOOR(frac.z + a + skew);
  int B = simplex_mul_split(sum + 3 * A + dx + dy + dz, 0x2aaaaaaaaaaaaaabul, &b);
  float x0 = (float)(B - A - dx) + frac.x + b, y0 = (float)(B - A - dy) + frac.y + b;
  float z0 = (float)(B - A - dz) + frac.z + b;

  // Gustavson's ranking of x0, y0, z0 picks the second and third corners; his branches,
  // as selects.
  bool xy = x0 >= y0, yz = y0 >= z0, xz = x0 >= z0;
  int i1 = xy && xz, j1 = !xy && yz, k1 = !yz && (!xy || !xz);
  int i2 = xy || (yz && xz), j2 = !xy || yz, k2 = !yz || (!xy && !xz);
  uint ii = (uint)(cell.x + A + dx) & 255u, jj = (uint)(cell.y + A + dy) & 255u;
  uint kk = (uint)(cell.z + A + dz) & 255u;  // perm[512 + i]: as in simplex2
  uint g0 = perm[512u + ii + perm[jj + perm[kk]]];
  uint g1 = perm[512u + ii + i1 + perm[jj + j1 + perm[kk + k1]]];
  uint g2 = perm[512u + ii + i2 + perm[jj + j2 + perm[kk + k2]]];
  uint g3 = perm[512u + ii + 1u + perm[jj + 1u + perm[kk + 1u]]];
  float gx = 0.0f, gy = 0.0f, gz = 0.0f;
  float n = simplex_corner3(g0, x0, y0, z0, &gx, &gy, &gz) +
            simplex_corner3(g1, x0 - (float)i1 + G3, y0 - (float)j1 + G3, z0 - (float)k1 + G3, &gx,
                            &gy, &gz) +
            simplex_corner3(g2, x0 - (float)i2 + 2.0f * G3, y0 - (float)j2 + 2.0f * G3,
                            z0 - (float)k2 + 2.0f * G3, &gx, &gy, &gz) +
            simplex_corner3(g3, x0 - 1.0f + 3.0f * G3, y0 - 1.0f + 3.0f * G3, z0 - 1.0f + 3.0f * G3,
                            &gx, &gy, &gz);
  *gradient = (float3)(32.0f * gx, 32.0f * gy, 32.0f * gz);
  return 32.0f * n;
}

NF_INLINE float simplex4(int4 cell, float4 frac, uint seed, __constant uchar* perm,
                         float4* gradient) {
  (void)seed;
  const float F4 = 0.309016994375f, G4 = 0.138196601125f;
  int sum = cell.x + cell.y + cell.z + cell.w;
  float a, b;
  int A = simplex_mul_split(sum, 0x4f1bbcdcbfa53e0bul, &a);
  float4 skewed = frac + a + F4 * (frac.x + frac.y + frac.z + frac.w);
  int4 d = convert_int4(floor(skewed));
  int4 ijkl = cell + A + d;
  int B = simplex_mul_split(sum + 4 * A + d.x + d.y + d.z + d.w, 0x2360da3a401226cbul, &b);
  float4 x0 = convert_float4(B - A - d) + frac + b;

  // Each coordinate's rank among the four (ties: the later one ranks higher, as Gustavson's).
  int4 rank = (int4)(0);
  if (x0.x > x0.y)
    rank.x++;
  else
    rank.y++;
  if (x0.x > x0.z)
    rank.x++;
  else
    rank.z++;
  if (x0.x > x0.w)
    rank.x++;
  else
    rank.w++;
  if (x0.y > x0.z)
    rank.y++;
  else
    rank.z++;
  if (x0.y > x0.w)
    rank.y++;
  else
    rank.w++;
  if (x0.z > x0.w)
    rank.z++;
  else
    rank.w++;
  int4 i1 = select((int4)(0), (int4)(1), rank >= 3);
  int4 i2 = select((int4)(0), (int4)(1), rank >= 2);
  int4 i3 = select((int4)(0), (int4)(1), rank >= 1);
  float4 x1 = x0 - convert_float4(i1) + G4;
  float4 x2 = x0 - convert_float4(i2) + 2.0f * G4;
  float4 x3 = x0 - convert_float4(i3) + 3.0f * G4;
  float4 x4 = x0 - 1.0f + 4.0f * G4;
  uint4 k = convert_uint4(ijkl) & 255u;
  uint4 k1 = k + convert_uint4(i1), k2 = k + convert_uint4(i2), k3 = k + convert_uint4(i3);
  uint4 k4 = k + 1u;
  uint g0 = perm[k.x + perm[k.y + perm[k.z + perm[k.w]]]] % 32u;
  uint g1 = perm[k1.x + perm[k1.y + perm[k1.z + perm[k1.w]]]] % 32u;
  uint g2 = perm[k2.x + perm[k2.y + perm[k2.z + perm[k2.w]]]] % 32u;
  uint g3 = perm[k3.x + perm[k3.y + perm[k3.z + perm[k3.w]]]] % 32u;
  uint g4 = perm[k4.x + perm[k4.y + perm[k4.z + perm[k4.w]]]] % 32u;
  float4 d0, d1, d2, d3, d4;
  float n = simplex_corner(x0, nf_tesseract_edge_gradient(g0), 0.6f, &d0) +
            simplex_corner(x1, nf_tesseract_edge_gradient(g1), 0.6f, &d1) +
            simplex_corner(x2, nf_tesseract_edge_gradient(g2), 0.6f, &d2) +
            simplex_corner(x3, nf_tesseract_edge_gradient(g3), 0.6f, &d3) +
            simplex_corner(x4, nf_tesseract_edge_gradient(g4), 0.6f, &d4);
  *gradient = 27.0f * (d0 + d1 + d2 + d3 + d4);
  return 27.0f * n;
}
