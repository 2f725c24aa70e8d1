// Interpolation and fade curves shared by the lattice noises.
#ifndef NF_COMMON_INTERP_H
#define NF_COMMON_INTERP_H

#include "common/compat.h"

// Perlin 2002: 6t^5 - 15t^4 + 10t^3, zero first and second derivatives at t = 0 and t = 1.
NF_INLINE float nf_fade_quintic(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

NF_INLINE float nf_lerp(float t, float a, float b) { return a + t * (b - a); }

#endif  // NF_COMMON_INTERP_H
