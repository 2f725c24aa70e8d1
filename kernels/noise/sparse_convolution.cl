// SPDX-License-Identifier: Apache-2.0
// Sparse convolution noise (J. P. Lewis, "Algorithms for Solid Noise Synthesis", SIGGRAPH 1989),
// 2D and 3D, with its gradient.
//
// Each lattice cell holds a Poisson-distributed number of impulses (mean `density`, at most
// 24), each at a uniform random position in the cell with a uniform random weight in [-1, 1],
// all from the cell's hash h: the count inverts the Poisson CDF at (h >> 8) / 2^24; impulse j
// draws its coordinates and weight from successive hashes of h + (j + 1) * 0x9e3779b9. The
// impulses are convolved with the compact kernel k(r) = (1 - r^2)^3 (r < 1 cell), so a point
// visits its own and the neighbouring cells only. The sum is divided by its standard
// deviation sqrt(density / 3 * integral k^2) (pi / 7 in 2D, 0.285669 in 3D): unit variance.
// Tileable.
#include "common/hash.h"
#include "common/lattice.h"

#define SPARSE_MAX_IMPULSES 24

NF_INLINE int sparse_impulse_count(uint h, float density) {
  float u = (float)(h >> 8) * 0x1p-24f;
  float p = exp(-density), cdf = p;
  int n = 0;
  while (u > cdf && n < SPARSE_MAX_IMPULSES) {
    ++n;
    p *= density / (float)n;
    cdf += p;
  }
  return n;
}

// Impulse j of the cell whose hash is h: its position within the cell (z = 0 when planar) and
// its weight in [-1, 1].
NF_INLINE float sparse_impulse(uint h, int j, int planar, float3* position) {
  uint last;
  float3 x = nf_hash_to_unit3(nf_hash_u32(h + (uint)(j + 1) * 0x9e3779b9u), &last);
  if (planar) x.z = 0.0f;
  *position = x;
  return nf_hash_to_signed(nf_hash_u32(last));
}

// The impulses of the cell at `offset` (relative to the point's cell corner) added to the sum.
NF_INLINE void sparse_cell(int3 cell, int3 offset, int3 period, float3 frac, uint seed,
                           float density, int planar, float* value, float3* gradient) {
  int3 c = nf_wrap3(cell + offset, period);
  uint h = planar ? nf_hash2(c.xy, seed) : nf_hash3(c, seed);
  int count = sparse_impulse_count(h, density);
  for (int j = 0; j < count; ++j) {
    float3 x;
    float weight = sparse_impulse(h, j, planar, &x);
    float3 d = frac - (convert_float3(offset) + x);
    if (planar) d.z = 0.0f;
    float r2 = dot(d, d);
    if (r2 >= 1.0f) continue;
    float s = 1.0f - r2;
    *value += weight * s * s * s;
    *gradient += weight * -6.0f * s * s * d;
  }
}

// The unit-variance sum over the 3^N cells around the point (planar: the 3 x 3 of plane 0).
NF_INLINE float sparse_convolution(int3 cell, float3 frac, uint seed, int3 period, float density,
                                   int planar, float3* gradient) {
  float value = 0.0f;
  float3 g = (float3)(0.0f);
  int depth = planar ? 0 : 1;
  for (int k = -depth; k <= depth; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        sparse_cell(cell, (int3)(i, j, k), period, frac, seed, density, planar, &value, &g);
      }
    }
  }
  float scale = rsqrt(density / 3.0f * (planar ? M_PI_F / 7.0f : 0.285669f));
  *gradient = g * scale;
  return value * scale;
}

NF_INLINE float sparse_convolution3(int3 cell, float3 frac, uint seed, int3 period, float density,
                                    float3* gradient) {
  return sparse_convolution(cell, frac, seed, period, density, 0, gradient);
}

NF_INLINE float sparse_convolution2(int2 cell, float2 frac, uint seed, int2 period, float density,
                                    float2* gradient) {
  float3 g;
  float value = sparse_convolution((int3)(cell, 0), (float3)(frac, 0.0f), seed, (int3)(period, 0),
                                   density, 1, &g);
  *gradient = g.xy;
  return value;
}
