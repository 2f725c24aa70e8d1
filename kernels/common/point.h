// Split points (an integer lattice cell and a float fraction) scaled and displaced exactly, so
// fractal octaves and warps stay as precise far from the origin as near it.
#ifndef NF_COMMON_POINT_H
#define NF_COMMON_POINT_H

#include "common/compat.h"

// The split point s x + o for x = cell + frac, per axis: s as a 32.32 fixed-point number,
// whole + low / 2^32 (and as the float `scale` for the fraction), o as o_cell + o_frac. cell *
// low is an exact 64-bit product whose high word is whole cells and low word a fraction, so the
// result's cell is exact: integer cells wrap modulo 2^32 like the hashed lattice itself.
NF_INLINE float4 nf_scale_point(int4 cell, float4 frac, uint4 whole, uint4 low, float4 scale,
                                int4 offset_cell, float4 offset_frac, int4* out_cell) {
  long4 product = convert_long4(cell) * convert_long4(low);
  uint4 carried = as_uint4(convert_int4(product >> 32));
  float4 carried_frac = convert_float4(convert_uint4(product & 0xffffffffL)) * 0x1p-32f;
  float4 f = frac * scale + carried_frac + offset_frac;
  float4 w = floor(f);
  *out_cell =
      as_int4(as_uint4(cell) * whole + carried + as_uint4(offset_cell) + as_uint4(convert_int4(w)));
  return f - w;
}

// The split point x + d for a displacement d small against 2^24 cells.
NF_INLINE float4 nf_displace_point(int4 cell, float4 frac, float4 d, int4* out_cell) {
  float4 f = frac + d;
  float4 w = floor(f);
  *out_cell = as_int4(as_uint4(cell) + as_uint4(convert_int4(w)));
  return f - w;
}

// The point as floats, for explicit functions of position: exact up to 2^24 cells.
NF_INLINE float4 nf_point_float(int4 cell, float4 frac) { return convert_float4(cell) + frac; }

#endif  // NF_COMMON_POINT_H
