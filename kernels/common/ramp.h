// SPDX-License-Identifier: Apache-2.0
// Colour ramps: what the generated nf_ramp_place and nf_shade (kernels/frame.cl says what they
// are) call, with a job's ramp as literals.
#ifndef NF_COMMON_RAMP_H
#define NF_COMMON_RAMP_H

#include "common/compat.h"

// A value's place on a ramp spanning [lo, lo + 1 / inv_span].
NF_INLINE float nf_ramp_linear_place(float value, float lo, float inv_span) {
  return (value - lo) * inv_span;
}

// A periodic ramp's place: a triangle wave of value * frequency (frequency = 1 / the period),
// 0 at whole periods and 1 half-way, so the ramp runs there and back.
NF_INLINE float nf_ramp_periodic_place(float value, float frequency) {
  float phase = value * frequency;
  return 1.0f - fabs(2.0f * (phase - floor(phase)) - 1.0f);
}

// The colour c blended towards the next stop's colour by how far t is through the segment that
// starts at `start` and is 1 / inverse_width long (0 before it, 1 after), smoothstepped when
// `smooth`: with the segments in order, only t's own is partial, and no branch is taken.
NF_INLINE float4 nf_ramp_segment(float4 c, float4 next, float t, float start, float inverse_width,
                                 int smooth) {
  float s = clamp((t - start) * inverse_width, 0.0f, 1.0f);
  if (smooth) s = s * s * (3.0f - 2.0f * s);
  return mix(c, next, s);
}

// The same for a segment of width 0: the next colour from `start` on.
NF_INLINE float4 nf_ramp_step(float4 c, float4 next, float t, float start, int smooth) {
  float s = t >= start ? 1.0f : 0.0f;
  if (smooth) s = s * s * (3.0f - 2.0f * s);
  return mix(c, next, s);
}

#endif  // NF_COMMON_RAMP_H
