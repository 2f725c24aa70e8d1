// SPDX-License-Identifier: Apache-2.0
// An animated material's field, moving: the child node at q = scale (p - drift t). Looping
// every N frames, three phases of the drift, a third of a loop apart and at decorrelated places,
// are blended: phase u = frac(frame / N + k / 3) moves its copy by drift u N / fps with weight
// (2/3) sin^2(pi u), so each copy restarts where its weight is 0. The weights sum to 1 and their
// squares to 1/2 at every phase, so the field's mean and its spread (and its detail) are the
// same in every frame: two copies crossfaded with sin^2 sum to 1 too, but their squares swing
// from 1 to 1/2, and the detail with them (the flames softened and sharpened twice a loop, by
// 1.5x). The phase comes from fmod(frame, N), exact, so frame N + k is frame k bit for bit.
#ifndef NF_PATTERN_FLOW_H
#define NF_PATTERN_FLOW_H

#include "common/context.h"
#include "common/point.h"

// The function `name` of `field` drifting: `whole`, `low`, `scale` nf_scale_point's fixed-point
// scale per axis, `drift` the noise-space drift a second (already scaled), without a loop.
#define NF_DRIFT_NODE(name, field, whole, low, scale, drift)                                   \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) {             \
    int4 sc;                                                                                   \
    float4 sf = nf_scale_point(cell, frac, whole, low, scale, (int4)(0), (float4)(0.0f), &sc); \
    int4 c;                                                                                    \
    float4 f = nf_displace_point(sc, sf, nf_scaled(drift, -nf_time(ctx)), &c);                 \
    float4 g;                                                                                  \
    float v = field(c, f, &g, ctx);                                                            \
    *gradient = g * (scale);                                                                   \
    return v;                                                                                  \
  }

// The same looping every `loop` frames, three copies blended.
#define NF_FLOW_NODE(name, field, whole, low, scale, drift, loop)                              \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) {             \
    int4 sc;                                                                                   \
    float4 sf = nf_scale_point(cell, frac, whole, low, scale, (int4)(0), (float4)(0.0f), &sc); \
    float phase = fmod(ctx.frame, (loop)) / (loop);                                            \
    float v = 0.0f;                                                                            \
    float4 g = (float4)(0.0f);                                                                 \
    _Pragma("unroll") for (int copy = 0; copy < 3; ++copy) {                                   \
      float u = phase + (float)copy / 3.0f;                                                    \
      u -= NF_FLOOR(u);                                                                        \
      float s = sinpi(u);                                                                      \
      float weight = (2.0f / 3.0f) * s * s;                                                    \
      int4 c;                                                                                  \
      float4 f = nf_displace_point(nf_cell_sum(sc, (int4)(7919, 6007, 5003, 4001) * copy), sf, \
                                   nf_scaled(drift, -(u * ((loop) / ctx.fps))), &c);           \
      float4 gc;                                                                               \
      v += weight * field(c, f, &gc, ctx);                                                     \
      g += weight * gc;                                                                        \
    }                                                                                          \
    *gradient = g * (scale);                                                                   \
    return v;                                                                                  \
  }

#endif  // NF_PATTERN_FLOW_H
