// SPDX-License-Identifier: Apache-2.0
// Explicit functions of position, with their gradients: the sources warps distort and the f of
// the modulating form f(alpha x + beta t(gamma x)). Position is taken as floats (exact up to
// 2^24 cells); each returns f(p) and stores df/dp.
#include "common/compat.h"

// x: a linear ramp along x (the lecture's identity).
NF_INLINE float nf_function_identity(float4 p, float4* gradient) {
  *gradient = (float4)(1.0f, 0.0f, 0.0f, 0.0f);
  return p.x;
}

// x - floor(x): a sawtooth rising from 0 to 1 in every unit of x.
NF_INLINE float nf_function_ramp(float4 p, float4* gradient) {
  *gradient = (float4)(1.0f, 0.0f, 0.0f, 0.0f);
  return p.x - NF_FLOOR(p.x);
}

// sin(2 pi x): one wave a unit.
NF_INLINE float nf_function_sine(float4 p, float4* gradient) {
  *gradient = (float4)(2.0f * M_PI_F * cospi(2.0f * p.x), 0.0f, 0.0f, 0.0f);
  return sinpi(2.0f * p.x);
}

// sin(2 pi r), r = sqrt(x^2 + y^2): rings about the origin, one a unit.
NF_INLINE float nf_function_rings(float4 p, float4* gradient) {
  float r = sqrt(p.x * p.x + p.y * p.y);  // not length(p.xy): vector code stays scalar on PoCL
  float slope = 2.0f * M_PI_F * cospi(2.0f * r) / fmax(r, 1e-20f);
  *gradient = (float4)(slope * p.x, slope * p.y, 0.0f, 0.0f);
  return sinpi(2.0f * r);
}

// sqrt(x^2 + z^2): the distance from the y axis, wood's rings.
NF_INLINE float nf_function_radial_xz(float4 p, float4* gradient) {
  float r = sqrt(p.x * p.x + p.z * p.z);
  float inverse = 1.0f / fmax(r, 1e-20f);
  *gradient = (float4)(p.x * inverse, 0.0f, p.z * inverse, 0.0f);
  return r;
}

// sin(x): wood's grain and marble's bands (the lecture's sin-x).
NF_INLINE float nf_function_sin_x(float4 p, float4* gradient) {
  *gradient = (float4)(NF_COS(p.x), 0.0f, 0.0f, 0.0f);
  return NF_SIN(p.x);
}

// |sin(x)|: marble's veins.
NF_INLINE float nf_function_abs_sin_x(float4 p, float4* gradient) {
  float s = NF_SIN(p.x);
  *gradient = (float4)((s < 0.0f ? -1.0f : 1.0f) * NF_COS(p.x), 0.0f, 0.0f, 0.0f);
  return fabs(s);
}
