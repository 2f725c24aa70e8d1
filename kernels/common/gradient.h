// SPDX-License-Identifier: Apache-2.0
// Gradient sets shared by the gradient noises, chosen by a hash.
#ifndef NF_COMMON_GRADIENT_H
#define NF_COMMON_GRADIENT_H

#include "common/compat.h"
#include "common/lanes.h"

// Ken Perlin's 2002 gradients, the 12 edges of the cube (1, 1, 0) ... by h & 15, 12..15
// repeating four of them: the vector his grad(h, x, y, z) takes the dot product with. Indices
// 0..11 are also Gustavson's grad3 table, in the same order.
#if NF_LANES == 16
// Over 16 lanes, each component is a register permute of its column of the table
// (NF_LANE_PICK): perlin 3D 1300 against 950 Msamples/s with the selects below.
#define NF_CUBE_EDGE_X ((float16)(1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0))
#define NF_CUBE_EDGE_Y ((float16)(1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1))
#define NF_CUBE_EDGE_Z ((float16)(0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1))

NF_INLINE void nf_cube_edge_components(nf_lu h, nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  const float16 x = NF_CUBE_EDGE_X, y = NF_CUBE_EDGE_Y, z = NF_CUBE_EDGE_Z;
  const nf_lu i = h & 15u;
  *gx = NF_LANE_PICK(float, x, i);
  *gy = NF_LANE_PICK(float, y, i);
  *gz = NF_LANE_PICK(float, z, i);
}

// The gradient's dot product with (x, y, z): the products by 0 and +-1 are exact, so the sum
// equals his grad()'s (and the selects' below) bit for bit.
NF_INLINE nf_lf nf_cube_edge_dot(nf_lu h, nf_lf x, nf_lf y, nf_lf z) {
  nf_lf gx, gy, gz;
  nf_cube_edge_components(h, &gx, &gy, &gz);
  return gx * x + gy * y + gz * z;
}
#else
// From per-component selects: in a scalar program, a select between vectors would stop PoCL
// vectorising the kernel.
NF_INLINE void nf_cube_edge_components(nf_lu h, nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  h &= 15u;
  const nf_lf zero = (nf_lf)(0.0f);
  nf_lf su = NF_LANE_SELECT((nf_lf)(1.0f), (nf_lf)(-1.0f), (h & 1u) != 0u);
  nf_lf sv = NF_LANE_SELECT((nf_lf)(1.0f), (nf_lf)(-1.0f), (h & 2u) != 0u);
  nf_li v_is_x = (h == 12u) | (h == 14u);
  *gx = NF_LANE_SELECT(zero, su, h < 8u) + NF_LANE_SELECT(zero, sv, v_is_x);
  *gy = NF_LANE_SELECT(zero, su, h >= 8u) + NF_LANE_SELECT(zero, sv, h < 4u);
  *gz = NF_LANE_SELECT(zero, sv, (h >= 4u) & (v_is_x == 0));
}

// The same gradient's dot product with (x, y, z), as his grad() forms it: the two axes its
// non-zero components lie on, each signed by one bit (h < 8: x, else y; h < 4: y, 12 and 14:
// x, else z). The same bits as nf_cube_edge_components' dot product (the third term is a
// zero), for a third of the instructions where the gradient itself is not wanted.
NF_INLINE nf_lf nf_cube_edge_dot(nf_lu h, nf_lf x, nf_lf y, nf_lf z) {
  h &= 15u;
  nf_lf u = NF_LANE_SELECT(y, x, h < 8u);
  nf_lf v = NF_LANE_SELECT(NF_LANE_SELECT(z, x, (h == 12u) | (h == 14u)), y, h < 4u);
  return NF_LANE_SELECT(u, -u, (h & 1u) != 0u) + NF_LANE_SELECT(v, -v, (h & 2u) != 0u);
}
#endif

// The same dot products along a line of corners, the lanes differing in x alone (common/lanes.h):
// the line's y and z parts are computed once. Over 16 lanes, the line is the table of the 16
// gradients' gy y + gz z, from which a corner picks its entry: an exact +-y or +-z where gx is
// not 0, the rounded sum where it is, so the dot products are nf_cube_edge_dot's bit for bit.
#if NF_LANES == 16
typedef float16 nf_cube_edge_line;

NF_INLINE nf_cube_edge_line nf_cube_edge_line_at(float y, float z) {
  return NF_CUBE_EDGE_Y * y + NF_CUBE_EDGE_Z * z;
}

NF_INLINE nf_lf nf_cube_edge_line_dot(nf_lu h, nf_lf x, nf_cube_edge_line line) {
  const float16 gx = NF_CUBE_EDGE_X;
  const nf_lu i = h & 15u;
  return NF_LANE_PICK(float, gx, i) * x + NF_LANE_PICK(float, line, i);
}
#else
typedef float2 nf_cube_edge_line;

NF_INLINE nf_cube_edge_line nf_cube_edge_line_at(float y, float z) { return (float2)(y, z); }

NF_INLINE nf_lf nf_cube_edge_line_dot(nf_lu h, nf_lf x, nf_cube_edge_line line) {
  return nf_cube_edge_dot(h, x, (nf_lf)(line.x), (nf_lf)(line.y));
}
#endif

// Eight unit gradients in the plane at multiples of 45 degrees, by (h >> 28) & 7: the axes and
// the diagonals alike long and alike often, where the cube edges on z = 0 (what 3D noise shows
// on a slice) are four axis vectors each twice and four diagonals sqrt(2) long, whose
// axis-aligned streaks 2D noise showed (axis/diagonal power 1.25).
#if NF_LANES == 16
#define NF_OCTAGON_S 0.70710678f
#define NF_OCTAGON_X                                                                   \
  ((float16)(1, NF_OCTAGON_S, 0, -NF_OCTAGON_S, -1, -NF_OCTAGON_S, 0, NF_OCTAGON_S, 1, \
             NF_OCTAGON_S, 0, -NF_OCTAGON_S, -1, -NF_OCTAGON_S, 0, NF_OCTAGON_S))
#define NF_OCTAGON_Y                                                                   \
  ((float16)(0, NF_OCTAGON_S, 1, NF_OCTAGON_S, 0, -NF_OCTAGON_S, -1, -NF_OCTAGON_S, 0, \
             NF_OCTAGON_S, 1, NF_OCTAGON_S, 0, -NF_OCTAGON_S, -1, -NF_OCTAGON_S))

NF_INLINE void nf_octagon_components(nf_lu h, nf_lf* gx, nf_lf* gy) {
  const float16 x = NF_OCTAGON_X, y = NF_OCTAGON_Y;
  const nf_lu i = h >> 28;
  *gx = NF_LANE_PICK(float, x, i);
  *gy = NF_LANE_PICK(float, y, i);
}
#else
NF_INLINE void nf_octagon_components(nf_lu h, nf_lf* gx, nf_lf* gy) {
  const nf_lu k = (h >> 28) & 7u;  // direction k: angle k * 45 degrees
  const nf_lu quarter = k >> 1;
  const nf_lf zero = (nf_lf)(0.0f), s = (nf_lf)(0.70710678f);
  // Diagonals (odd k): x positive in quarters 0 and 3, y in 0 and 1.
  nf_lf dx = NF_LANE_SELECT(-s, s, (quarter == 0u) | (quarter == 3u));
  nf_lf dy = NF_LANE_SELECT(-s, s, quarter < 2u);
  // Axes (even k): +x, +y, -x, -y.
  nf_lf ax = NF_LANE_SELECT(NF_LANE_SELECT(zero, (nf_lf)(-1.0f), quarter == 2u), (nf_lf)(1.0f),
                            quarter == 0u);
  nf_lf ay = NF_LANE_SELECT(NF_LANE_SELECT(zero, (nf_lf)(-1.0f), quarter == 3u), (nf_lf)(1.0f),
                            quarter == 1u);
  const nf_li diagonal = (k & 1u) != 0u;
  *gx = NF_LANE_SELECT(ax, dx, diagonal);
  *gy = NF_LANE_SELECT(ay, dy, diagonal);
}
#endif

#if NF_LANES == 1
NF_INLINE float3 nf_cube_edge_gradient(uint h) {
  float gx, gy, gz;
  nf_cube_edge_components(h, &gx, &gy, &gz);
  return (float3)(gx, gy, gz);
}
#endif

// The 32 edges of the tesseract, one zero component and three of +-1, in the order of
// Gustavson's grad4 table: the zero is component h >> 3, bits 2, 1, 0 negate the other three.
NF_INLINE float4 nf_tesseract_edge_gradient(uint h) {
  h &= 31u;
  float a = (h & 4u) ? -1.0f : 1.0f, b = (h & 2u) ? -1.0f : 1.0f, c = (h & 1u) ? -1.0f : 1.0f;
  uint zero_axis = h >> 3;
  return zero_axis == 0u   ? (float4)(0.0f, a, b, c)
         : zero_axis == 1u ? (float4)(a, 0.0f, b, c)
         : zero_axis == 2u ? (float4)(a, b, 0.0f, c)
                           : (float4)(a, b, c, 0.0f);
}

// The same edges over lanes, a component each (simplex 4D's lane form). The float4 form above
// stays for the scalar 4D noises, which run 2x faster with it than through these selects
// (perlin 4D 40 against 20 Msamples/s; docs/performance.md).
NF_INLINE void nf_tesseract_edge_components(nf_lu h, nf_lf* gx, nf_lf* gy, nf_lf* gz, nf_lf* gw) {
  const nf_lf one = (nf_lf)(1.0f), zero = (nf_lf)(0.0f);
  const nf_lu zero_axis = (h & 31u) >> 3;
  const nf_lf a = NF_LANE_SELECT(one, -one, (h & 4u) != 0u);
  const nf_lf b = NF_LANE_SELECT(one, -one, (h & 2u) != 0u);
  const nf_lf c = NF_LANE_SELECT(one, -one, (h & 1u) != 0u);
  *gx = NF_LANE_SELECT(a, zero, zero_axis == 0u);
  *gy = NF_LANE_SELECT(NF_LANE_SELECT(b, zero, zero_axis == 1u), a, zero_axis == 0u);
  *gz = NF_LANE_SELECT(NF_LANE_SELECT(c, zero, zero_axis == 2u), b, zero_axis <= 1u);
  *gw = NF_LANE_SELECT(c, zero, zero_axis == 3u);
}

#endif  // NF_COMMON_GRADIENT_H
