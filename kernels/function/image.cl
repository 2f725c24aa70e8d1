// SPDX-License-Identifier: Apache-2.0
// Input images sampled at noise-space points: bilinear between texel centres, with the
// gradient, and beyond the image's edges by an edge rule the generated program fixes (so the
// compiler folds the choice away).
#include "common/compat.h"

#define NF_EDGE_CLAMP 0
#define NF_EDGE_REPEAT 1
#define NF_EDGE_MIRROR 2

// The texel of an axis of n that index i reads.
NF_INLINE int nf_edge_index(int i, int n, int edge) {
  if (edge == NF_EDGE_CLAMP) return clamp(i, 0, n - 1);
  if (edge == NF_EDGE_REPEAT) {
    int m = i % n;
    return m < 0 ? m + n : m;
  }
  int period = 2 * n;
  int m = i % period;
  m = m < 0 ? m + period : m;
  return m < n ? m : period - 1 - m;
}

// The image at texel coordinates (u, v) (texel centres at whole numbers, v downwards) and its
// derivatives along u and v. Coordinates are clamped far outside, where every rule repeats.
NF_INLINE float nf_image_bilinear(__global const float* texels, int width, int height, int edge,
                                  float u, float v, float2* slope) {
  u = clamp(u, -0x1p30f, 0x1p30f);
  v = clamp(v, -0x1p30f, 0x1p30f);
  float u0 = NF_FLOOR(u), v0 = NF_FLOOR(v);
  float fu = u - u0, fv = v - v0;
  int i = (int)u0, j = (int)v0;
  int x0 = nf_edge_index(i, width, edge), x1 = nf_edge_index(i + 1, width, edge);
  __global const float* row0 = texels + nf_edge_index(j, height, edge) * width;
  __global const float* row1 = texels + nf_edge_index(j + 1, height, edge) * width;
  float top = mix(row0[x0], row0[x1], fu);
  float bottom = mix(row1[x0], row1[x1], fu);
  *slope = (float2)(mix(row0[x1] - row0[x0], row1[x1] - row1[x0], fv), bottom - top);
  return mix(top, bottom, fv);
}
