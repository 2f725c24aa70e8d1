// SPDX-License-Identifier: Apache-2.0
// The affine map from a frame's pixels to noise space, which the host computes and the render
// kernels receive one component per argument (NF_DOMAIN_ARGS in render.cl).
//
// The host splits the frame origin, in double precision, into an integer lattice cell and a float
// fraction; the kernel adds only small per-pixel offsets in float. A float32 kernel therefore
// keeps full precision however far from the origin the frame lies.
#ifndef NF_COMMON_DOMAIN_H
#define NF_COMMON_DOMAIN_H

#include "common/compat.h"

typedef struct nf_domain {
  nf_int4 origin_cell;    // integer lattice part of the noise-space point at pixel (0, 0)
  nf_float4 origin_frac;  // fractional part, in [0, 1) per axis
  nf_float4 step_x;       // noise-space offset of one pixel to the right
  nf_float4 step_y;       // noise-space offset of one pixel down
} nf_domain;

#endif  // NF_COMMON_DOMAIN_H
