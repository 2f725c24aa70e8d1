// SPDX-License-Identifier: Apache-2.0
// Fade curves, their derivatives, and the multilinear blend of lattice-corner contributions
// with exact gradients, shared by the lattice noises.
#ifndef NF_COMMON_INTERP_H
#define NF_COMMON_INTERP_H

#include "common/compat.h"
#include "common/lanes.h"

// Fade curves s(t) on [0, 1], s(0) = 0, s(1) = 1, in the order of the registry's `interp`
// choices (runtime/registries/noise_registry.cpp): the generated code passes these numbers as
// literals.
#define NF_FADE_LINEAR 0
#define NF_FADE_COSINE 1
#define NF_FADE_HERMITE 2  // cubic Hermite H1(t) = 3t^2 - 2t^3 (smoothstep)
#define NF_FADE_QUINTIC 3  // Perlin 2002: 6t^5 - 15t^4 + 10t^3

// Over lanes (common/lanes.h), for the lane-capable noises, and nf_fade_uniform for an axis
// the lanes share; `kind` is a literal, so all but one branch fold away.
#define NF_DEFINE_FADE(name, W)                                                \
  NF_INLINE NF_LANE_CAT(float, W)                                              \
      name(int kind, NF_LANE_CAT(float, W) t, NF_LANE_CAT(float, W) * slope) { \
    if (kind == NF_FADE_LINEAR) {                                              \
      *slope = NF_LANE_SPLAT(float, W, 1.0f);                                  \
      return t;                                                                \
    }                                                                          \
    if (kind == NF_FADE_COSINE) {                                              \
      *slope = 0.5f * M_PI_F * sinpi(t);                                       \
      return 0.5f - 0.5f * cospi(t);                                           \
    }                                                                          \
    if (kind == NF_FADE_HERMITE) {                                             \
      *slope = 6.0f * t * (1.0f - t);                                          \
      return t * t * (3.0f - 2.0f * t);                                        \
    }                                                                          \
    *slope = 30.0f * t * t * (t * (t - 2.0f) + 1.0f);                          \
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);                       \
  }
NF_DEFINE_LANE_AND_UNIFORM(NF_DEFINE_FADE, nf_fade)

// a + s (b - a) for two (value, gradient) pairs over lanes, s the fade of the coordinate on
// `axis` (0, 1, 2, a literal) with slope ds; the result's gradient into (a_x, a_y, a_z). Nested,
// it blends the corners of a cell axis by axis (perlin, value).
NF_INLINE nf_lf nf_lerp_gradient(nf_lf a, nf_lf b, nf_lf s, nf_lf ds, int axis, nf_lf* ax,
                                 nf_lf* ay, nf_lf* az, nf_lf bx, nf_lf by, nf_lf bz) {
  const nf_lf zero = (nf_lf)(0.0f);
  *ax += s * (bx - *ax) + (axis == 0 ? ds * (b - a) : zero);
  *ay += s * (by - *ay) + (axis == 1 ? ds * (b - a) : zero);
  *az += s * (bz - *az) + (axis == 2 ? ds * (b - a) : zero);
  return a + s * (b - a);
}

#if NF_LANES == 1
NF_INLINE float2 nf_fade2(int kind, float2 t, float2* slope) {
  float sx, sy;
  float2 s = (float2)(nf_fade(kind, t.x, &sx), nf_fade(kind, t.y, &sy));
  *slope = (float2)(sx, sy);
  return s;
}

NF_INLINE float3 nf_fade3(int kind, float3 t, float3* slope) {
  float sx, sy, sz;
  float3 s = (float3)(nf_fade(kind, t.x, &sx), nf_fade(kind, t.y, &sy), nf_fade(kind, t.z, &sz));
  *slope = (float3)(sx, sy, sz);
  return s;
}

NF_INLINE float4 nf_fade4(int kind, float4 t, float4* slope) {
  float sx, sy, sz, sw;
  float4 s = (float4)(nf_fade(kind, t.x, &sx), nf_fade(kind, t.y, &sy), nf_fade(kind, t.z, &sz),
                      nf_fade(kind, t.w, &sw));
  *slope = (float4)(sx, sy, sz, sw);
  return s;
}
#endif  // NF_LANES == 1

// The blend of the 2^N corner contributions n[c] of a cell, corner c lying on the far side of
// axis a when bit a of c is set, with weights prod_a (bit ? s_a : 1 - s_a). Also its exact
// gradient, from each contribution's own gradient dn[c] and the fades' slopes ds. Unused
// gradients cost nothing: the compiler removes what is never stored.
NF_INLINE float nf_blend1(const float* n, const float* dn, float s, float ds, float* gradient) {
  *gradient = (1.0f - s) * dn[0] + s * dn[1] + ds * (n[1] - n[0]);
  return n[0] + s * (n[1] - n[0]);
}

NF_INLINE float nf_blend2(const float* n, const float2* dn, float2 s, float2 ds, float2* gradient) {
  float value = 0.0f;
  float2 g = (float2)(0.0f);
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    float wx = (c & 1) ? s.x : 1.0f - s.x, dx = (c & 1) ? ds.x : -ds.x;
    float wy = (c & 2) ? s.y : 1.0f - s.y, dy = (c & 2) ? ds.y : -ds.y;
    value += wx * wy * n[c];
    g += wx * wy * dn[c] + n[c] * (float2)(dx * wy, wx * dy);
  }
  *gradient = g;
  return value;
}

NF_INLINE float nf_blend3(const float* n, const float3* dn, float3 s, float3 ds, float3* gradient) {
  float value = 0.0f;
  float3 g = (float3)(0.0f);
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    float wx = (c & 1) ? s.x : 1.0f - s.x, dx = (c & 1) ? ds.x : -ds.x;
    float wy = (c & 2) ? s.y : 1.0f - s.y, dy = (c & 2) ? ds.y : -ds.y;
    float wz = (c & 4) ? s.z : 1.0f - s.z, dz = (c & 4) ? ds.z : -ds.z;
    value += wx * wy * wz * n[c];
    g += wx * wy * wz * dn[c] + n[c] * (float3)(dx * wy * wz, wx * dy * wz, wx * wy * dz);
  }
  *gradient = g;
  return value;
}

NF_INLINE float nf_blend4(const float* n, const float4* dn, float4 s, float4 ds, float4* gradient) {
  float value = 0.0f;
  float4 g = (float4)(0.0f);
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    float wx = (c & 1) ? s.x : 1.0f - s.x, dx = (c & 1) ? ds.x : -ds.x;
    float wy = (c & 2) ? s.y : 1.0f - s.y, dy = (c & 2) ? ds.y : -ds.y;
    float wz = (c & 4) ? s.z : 1.0f - s.z, dz = (c & 4) ? ds.z : -ds.z;
    float ww = (c & 8) ? s.w : 1.0f - s.w, dw = (c & 8) ? ds.w : -ds.w;
    float w = wx * wy * wz * ww;
    value += w * n[c];
    g += w * dn[c] + n[c] * (float4)(dx * wy * wz * ww, wx * dy * wz * ww, wx * wy * dz * ww,
                                     wx * wy * wz * dw);
  }
  *gradient = g;
  return value;
}

#endif  // NF_COMMON_INTERP_H
