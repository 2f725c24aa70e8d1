// SPDX-License-Identifier: Apache-2.0
// The modulating form f(alpha p + beta t(gamma p)) of an explicit function f and a turbulence
// node t; its gradient is alpha grad f + (grad f . beta) gamma grad t.
#ifndef NF_PATTERN_MODULATE_H
#define NF_PATTERN_MODULATE_H

#include "common/context.h"
#include "common/point.h"

// The modulate node's function `name`; `whole`, `low` and `gamma` the turbulence's scale per
// axis as nf_scale_point takes it, alpha and beta per axis.
#define NF_MODULATE_NODE(name, function, turbulence, whole, low, gamma, alpha, beta)           \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) {             \
    int4 sc;                                                                                   \
    float4 sf = nf_scale_point(cell, frac, whole, low, gamma, (int4)(0), (float4)(0.0f), &sc); \
    float4 gt, gf;                                                                             \
    float t = turbulence(sc, sf, &gt, ctx);                                                    \
    float v = function(alpha * nf_point_float(cell, frac) + beta * t, &gf);                    \
    *gradient = alpha * gf + dot(gf, beta) * (gamma * gt);                                     \
    return v;                                                                                  \
  }

#endif  // NF_PATTERN_MODULATE_H
