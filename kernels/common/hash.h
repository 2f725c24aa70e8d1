// SPDX-License-Identifier: Apache-2.0
// Stateless integer hashes of (lattice coordinate, seed): the only source of randomness in every
// kernel, so a result depends on neither the device nor the launch shape.
#ifndef NF_COMMON_HASH_H
#define NF_COMMON_HASH_H

#include "common/compat.h"

// Chris Wellons' "lowbias32" (hash-prospector, 2020): a 32-bit bijection whose output bits each
// flip with probability 0.5 +- 0.0025 when one input bit flips. Plain C, so the host uses it too
// (seeded permutation tables).
#define NF_LOWBIAS32(x) \
  x ^= x >> 16;         \
  x *= 0x7feb352du;     \
  x ^= x >> 15;         \
  x *= 0x846ca68bu;     \
  x ^= x >> 16

NF_INLINE unsigned int nf_hash_u32(unsigned int x) {
  NF_LOWBIAS32(x);
  return x;
}

#ifdef __OPENCL_C_VERSION__
#include "common/lanes.h"

// nf_hash_u32 over lanes (common/lanes.h), for the lane-capable noises.
NF_INLINE nf_lu nf_lane_hash_u32(nf_lu x) {
  NF_LOWBIAS32(x);
  return x;
}

// nf_hash_to_signed (below) over lanes.
NF_INLINE nf_lf nf_lane_hash_to_signed(nf_lu h) {
  return NF_LANE_FLOAT(h >> 8) * (2.0f / 16777215.0f) - 1.0f;
}

// The corner hash of `perlin` and of `simplex` at seeds other than 0 (no chain of lowbias32s:
// a multiply a corner and axis, which vectorises):
//   h = ((X * 0x1DDE90C9) ^ (Y * 0x43C42E4D) ^ (Z * 0x668B6E2F) ^ (W * 0x3F8A6FC7) ^ H(seed))
//       * 0x27D4EB2D   (mod 2^32, coordinates as two's-complement uint, H = nf_hash_u32)
// with the axes a dimension lacks left out; its top bits pick a gradient. The axis terms are
// each computed once and shared between the corners of a cell.
#define NF_CORNER_X 0x1DDE90C9u
#define NF_CORNER_Y 0x43C42E4Du
#define NF_CORNER_Z 0x668B6E2Fu
#define NF_CORNER_W 0x3F8A6FC7u
#define NF_CORNER_MIX 0x27D4EB2Du

// The corner hash of corner (x, y, z, w), given H(seed), over lanes and in scalars
// (common/lanes.h's NF_DEFINE_LANE_AND_UNIFORM); a dimension lacking an axis passes 0 for it,
// whose term the compiler folds away.
#define NF_DEFINE_CORNER_HASH(name, W)                                                      \
  NF_INLINE NF_LANE_CAT(uint, W)                                                            \
      name(NF_LANE_CAT(uint, W) x, NF_LANE_CAT(uint, W) y, NF_LANE_CAT(uint, W) z,          \
           NF_LANE_CAT(uint, W) w, uint seed_hash) {                                        \
    return ((x * NF_CORNER_X) ^ (y * NF_CORNER_Y) ^ (z * NF_CORNER_Z) ^ (w * NF_CORNER_W) ^ \
            seed_hash) *                                                                    \
           NF_CORNER_MIX;                                                                   \
  }
NF_DEFINE_LANE_AND_UNIFORM(NF_DEFINE_CORNER_HASH, nf_corner_hash)

// The corner hash of 4D corner k, given H(seed).
NF_INLINE uint nf_corner_hash4(uint4 k, uint seed_hash) {
  return nf_corner_hash_uniform(k.x, k.y, k.z, k.w, seed_hash);
}

// Coordinates are chained from the last axis to the first, the seed innermost; with a literal
// seed the compiler folds the innermost hash away.
NF_INLINE uint nf_hash1(int x, uint seed) { return nf_hash_u32((uint)x + nf_hash_u32(seed)); }

NF_INLINE uint nf_hash2(int2 c, uint seed) {
  return nf_hash_u32((uint)c.x + nf_hash_u32((uint)c.y + nf_hash_u32(seed)));
}

NF_INLINE uint nf_hash3(int3 c, uint seed) {
  return nf_hash_u32((uint)c.x +
                     nf_hash_u32((uint)c.y + nf_hash_u32((uint)c.z + nf_hash_u32(seed))));
}

NF_INLINE uint nf_hash4(int4 c, uint seed) {
  return nf_hash_u32(
      (uint)c.x +
      nf_hash_u32((uint)c.y + nf_hash_u32((uint)c.z + nf_hash_u32((uint)c.w + nf_hash_u32(seed)))));
}

// Three uniform values in [0, 1) from h, H(h) and H(H(h)), the last hash left in *last: the
// position of a feature point or an impulse within its cell.
NF_INLINE float3 nf_hash_to_unit3(uint h, uint* last) {
  float3 u;
  u.x = (float)(h >> 8) * 0x1p-24f;
  h = nf_hash_u32(h);
  u.y = (float)(h >> 8) * 0x1p-24f;
  h = nf_hash_u32(h);
  u.z = (float)(h >> 8) * 0x1p-24f;
  *last = h;
  return u;
}

#endif  // __OPENCL_C_VERSION__

// Maps the top 24 bits of a hash evenly onto [-1, 1], both ends included. 24 bits convert to
// float exactly, so the only error is the rounding of one multiply-add (< 2.5e-7).
NF_INLINE float nf_hash_to_signed(unsigned int h) {
  return (float)(h >> 8) * (2.0f / 16777215.0f) - 1.0f;
}

#endif  // NF_COMMON_HASH_H
