// SPDX-License-Identifier: Apache-2.0
// Blending two nodes: (1 - w) a + w b, and its gradient likewise, for a constant weight w.
#ifndef NF_PATTERN_BLEND_H
#define NF_PATTERN_BLEND_H

#include "common/context.h"

// The blend node's function `name` of the nodes `a` and `b`.
#define NF_BLEND_NODE(name, a, b, weight)                                          \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) { \
    float4 ga, gb;                                                                 \
    float va = a(cell, frac, &ga, ctx);                                            \
    float vb = b(cell, frac, &gb, ctx);                                            \
    *gradient = mix(ga, gb, (weight));                                             \
    return mix(va, vb, (weight));                                                  \
  }

#endif  // NF_PATTERN_BLEND_H
