// SPDX-License-Identifier: Apache-2.0
// Lattice cells: the corners of a cell, wrapped by an optional period per axis (tileable
// noise: f(x + period) = f(x), as RenderMan's pnoise), and their offsets from a point.
#ifndef NF_COMMON_LATTICE_H
#define NF_COMMON_LATTICE_H

#include "common/compat.h"

// c modulo period, in [0, period); a period of 0 leaves c as it is.
NF_INLINE int nf_wrap(int c, int period) {
  if (period <= 0) return c;
  int m = c % period;
  return m < 0 ? m + period : m;
}

NF_INLINE int3 nf_wrap3(int3 c, int3 period) {
  return (int3)(nf_wrap(c.x, period.x), nf_wrap(c.y, period.y), nf_wrap(c.z, period.z));
}

NF_INLINE int2 nf_corner2(int2 cell, int c, int2 period) {
  return (int2)(nf_wrap(cell.x + (c & 1), period.x), nf_wrap(cell.y + ((c >> 1) & 1), period.y));
}

NF_INLINE int3 nf_corner3(int3 cell, int c, int3 period) {
  return (int3)(nf_wrap(cell.x + (c & 1), period.x), nf_wrap(cell.y + ((c >> 1) & 1), period.y),
                nf_wrap(cell.z + ((c >> 2) & 1), period.z));
}

NF_INLINE int4 nf_corner4(int4 cell, int c, int4 period) {
  return (int4)(nf_wrap(cell.x + (c & 1), period.x), nf_wrap(cell.y + ((c >> 1) & 1), period.y),
                nf_wrap(cell.z + ((c >> 2) & 1), period.z),
                nf_wrap(cell.w + ((c >> 3) & 1), period.w));
}

// The point's offset from corner c of its cell.
NF_INLINE float2 nf_offset2(float2 frac, int c) {
  return frac - (float2)((float)(c & 1), (float)((c >> 1) & 1));
}

NF_INLINE float3 nf_offset3(float3 frac, int c) {
  return frac - (float3)((float)(c & 1), (float)((c >> 1) & 1), (float)((c >> 2) & 1));
}

NF_INLINE float4 nf_offset4(float4 frac, int c) {
  return frac - (float4)((float)(c & 1), (float)((c >> 1) & 1), (float)((c >> 2) & 1),
                         (float)((c >> 3) & 1));
}

#endif  // NF_COMMON_LATTICE_H
