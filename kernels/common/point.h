// SPDX-License-Identifier: Apache-2.0
// Split points (an integer lattice cell and a float fraction) scaled and displaced exactly, so
// fractal octaves and warps stay as precise far from the origin as near it.
#ifndef NF_COMMON_POINT_H
#define NF_COMMON_POINT_H

#include "common/compat.h"
#include "common/lanes.h"

// Scalar programs floor with OpenCL's floor() here: NF_FLOOR made 8-octave fBm 6x slower.
#if NF_LANES == 1
#define NF_SCALE_FLOOR(x) floor(x)
#else
#define NF_SCALE_FLOOR(x) NF_LANE_FLOOR(x)
#endif

// Each function below works axis by axis in scalars and builds its vectors from them only at
// the end: vector arithmetic here (long4 products, float4 floors) stops PoCL vectorising every
// kernel that scales or displaces points (docs/performance.md, "What stops PoCL vectorising").

// One axis of the split point s x + o for x = cell + frac: s as a 32.32 fixed-point number,
// whole + low / 2^32 (and as the float `scale` for the fraction), o as offset_cell +
// offset_frac. cell * low is an exact 64-bit product whose high word is whole cells and low word
// a fraction, so the result's cell is exact: integer cells wrap modulo 2^32 like the hashed
// lattice itself. The high word comes from mul_hi in 32-bit lanes (a long product would halve
// the vectors), corrected for a negative cell. Over lanes and, as nf_scale_axis_uniform, for an
// axis they share (common/lanes.h).
#define NF_DEFINE_SCALE_AXIS(name, W)                                                            \
  NF_INLINE NF_LANE_CAT(float, W)                                                                \
      name(NF_LANE_CAT(int, W) cell, NF_LANE_CAT(float, W) frac, uint whole, uint low,           \
           float scale, int offset_cell, float offset_frac, NF_LANE_CAT(int, W) * out_cell) {    \
    NF_LANE_CAT(uint, W) bits = NF_LANE_CAT(as_uint, W)(cell);                                   \
    const NF_LANE_CAT(uint, W) zero = NF_LANE_SPLAT(uint, W, 0u);                                \
    NF_LANE_CAT(uint, W) carried = mul_hi(bits, low) - select(zero, zero + low, cell < 0);       \
    NF_LANE_CAT(float, W) carried_frac = NF_LANE_CAT(convert_float, W)(bits * low) * 0x1p-32f;   \
    NF_LANE_CAT(float, W) f = frac * scale + carried_frac + offset_frac;                         \
    NF_LANE_CAT(float, W) w = NF_SCALE_FLOOR(f);                                                 \
    *out_cell = NF_LANE_CAT(as_int, W)(bits * whole + carried + (uint)offset_cell +              \
                                       NF_LANE_CAT(as_uint, W)(NF_LANE_CAT(convert_int, W)(w))); \
    return f - w;                                                                                \
  }
NF_DEFINE_LANE_AND_UNIFORM(NF_DEFINE_SCALE_AXIS, nf_scale_axis)

#if NF_LANES == 1
// The split point s x + o, per axis as nf_scale_axis.
NF_INLINE float4 nf_scale_point(int4 cell, float4 frac, uint4 whole, uint4 low, float4 scale,
                                int4 offset_cell, float4 offset_frac, int4* out_cell) {
  int cx, cy, cz, cw;
  float fx =
      nf_scale_axis(cell.x, frac.x, whole.x, low.x, scale.x, offset_cell.x, offset_frac.x, &cx);
  float fy =
      nf_scale_axis(cell.y, frac.y, whole.y, low.y, scale.y, offset_cell.y, offset_frac.y, &cy);
  float fz =
      nf_scale_axis(cell.z, frac.z, whole.z, low.z, scale.z, offset_cell.z, offset_frac.z, &cz);
  float fw =
      nf_scale_axis(cell.w, frac.w, whole.w, low.w, scale.w, offset_cell.w, offset_frac.w, &cw);
  *out_cell = (int4)(cx, cy, cz, cw);
  return (float4)(fx, fy, fz, fw);
}

// One axis of the split point x + d for a displacement d small against 2^24 cells.
NF_INLINE float nf_displace_axis(int cell, float frac, float d, int* out_cell) {
  float f = frac + d;
  float w = floor(f);
  *out_cell = (int)((uint)cell + (uint)(int)w);
  return f - w;
}

NF_INLINE float4 nf_displace_point(int4 cell, float4 frac, float4 d, int4* out_cell) {
  int cx, cy, cz, cw;
  float fx = nf_displace_axis(cell.x, frac.x, d.x, &cx);
  float fy = nf_displace_axis(cell.y, frac.y, d.y, &cy);
  float fz = nf_displace_axis(cell.z, frac.z, d.z, &cz);
  float fw = nf_displace_axis(cell.w, frac.w, d.w, &cw);
  *out_cell = (int4)(cx, cy, cz, cw);
  return (float4)(fx, fy, fz, fw);
}

// d t and a + b, axis by axis (as one vector instruction each they would stop the vectoriser).
NF_INLINE float4 nf_scaled(float4 d, float t) {
  return (float4)(d.x * t, d.y * t, d.z * t, d.w * t);
}

NF_INLINE int4 nf_cell_sum(int4 a, int4 b) {
  return (int4)(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w);
}

// The point as floats, for explicit functions of position: exact up to 2^24 cells.
NF_INLINE float4 nf_point_float(int4 cell, float4 frac) {
  return (float4)((float)cell.x + frac.x, (float)cell.y + frac.y, (float)cell.z + frac.z,
                  (float)cell.w + frac.w);
}
#endif  // NF_LANES == 1

#endif  // NF_COMMON_POINT_H
