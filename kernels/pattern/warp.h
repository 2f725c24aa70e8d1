// SPDX-License-Identifier: Apache-2.0
// Domain warping: the source node at p_depth, p_0 = p, p_(k+1) = p + strength t(scale p_k), each
// axis of the displacement t the displacement node at its own offset. The Jacobian J of p_depth
// is carried as rows r0..r3 (row a of J_(k+1) = e_a + strength_a scale (grad t_a . J_k)), so the
// gradient is J^T grad source.
#ifndef NF_PATTERN_WARP_H
#define NF_PATTERN_WARP_H

#include "common/context.h"
#include "common/point.h"

// One row of J_(k+1): e the row's unit vector, b its axis's strength times the scale, g that
// axis's displacement gradient, r0..r3 the rows of J_k.
NF_INLINE float4 nf_warp_row(float4 e, float b, float4 g, float4 r0, float4 r1, float4 r2,
                             float4 r3) {
  return e + b * (g.x * r0 + g.y * r1 + g.z * r2 + g.w * r3);
}

// The warp node's function `name` of `source` displaced by `displacement`, `depth` times, in
// `dims` dimensions; `whole`, `low`, `scale` the displacement's fixed-point scale (as
// nf_scale_point takes one axis's), b0..b3 the strength per axis.
#define NF_WARP_NODE(name, source, displacement, depth, dims, whole, low, scale, b0, b1, b2, b3)   \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) {                 \
    int4 c = cell;                                                                                 \
    float4 f = frac;                                                                               \
    float4 r0 = (float4)(1.0f, 0.0f, 0.0f, 0.0f), r1 = (float4)(0.0f, 1.0f, 0.0f, 0.0f),           \
           r2 = (float4)(0.0f, 0.0f, 1.0f, 0.0f), r3 = (float4)(0.0f, 0.0f, 0.0f, 1.0f);           \
    _Pragma("unroll") for (int k = 0; k < (depth); ++k) {                                          \
      int4 sc;                                                                                     \
      float4 sf = nf_scale_point(c, f, (uint4)(whole), (uint4)(low), (float4)(scale), (int4)(0),   \
                                 (float4)(0.0f), &sc);                                             \
      float4 t = (float4)(0.0f), g0 = (float4)(0.0f), g1 = (float4)(0.0f), g2 = (float4)(0.0f),    \
             g3 = (float4)(0.0f);                                                                  \
      if ((dims) > 0) t.s0 = displacement(sc + (int4)(1000), sf, &g0, ctx);                        \
      if ((dims) > 1) t.s1 = displacement(sc + (int4)(2000), sf, &g1, ctx);                        \
      if ((dims) > 2) t.s2 = displacement(sc + (int4)(3000), sf, &g2, ctx);                        \
      if ((dims) > 3) t.s3 = displacement(sc + (int4)(4000), sf, &g3, ctx);                        \
      float4 n0 = nf_warp_row((float4)(1.0f, 0.0f, 0.0f, 0.0f), b0 * (scale), g0, r0, r1, r2, r3); \
      float4 n1 = nf_warp_row((float4)(0.0f, 1.0f, 0.0f, 0.0f), b1 * (scale), g1, r0, r1, r2, r3); \
      float4 n2 = nf_warp_row((float4)(0.0f, 0.0f, 1.0f, 0.0f), b2 * (scale), g2, r0, r1, r2, r3); \
      float4 n3 = nf_warp_row((float4)(0.0f, 0.0f, 0.0f, 1.0f), b3 * (scale), g3, r0, r1, r2, r3); \
      r0 = n0;                                                                                     \
      r1 = n1;                                                                                     \
      r2 = n2;                                                                                     \
      r3 = n3;                                                                                     \
      f = nf_displace_point(cell, frac, (float4)(b0, b1, b2, b3) * t, &c);                         \
    }                                                                                              \
    float4 gs;                                                                                     \
    float v = source(c, f, &gs, ctx);                                                              \
    *gradient = gs.x * r0 + gs.y * r1 + gs.z * r2 + gs.w * r3;                                     \
    return v;                                                                                      \
  }

#endif  // NF_PATTERN_WARP_H
