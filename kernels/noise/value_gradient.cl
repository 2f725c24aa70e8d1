// SPDX-License-Identifier: Apache-2.0
// Value-gradient noise (Ebert et al., "Texturing and Modeling", ch. 2): the lattice carries both
// a random value (value noise's) and a random gradient (perlin-classic's), 1D to 3D.
//
// mode blend:   (1 - w) value + w gradient, i.e. each corner contributes
//               (1 - w) v_c + w G_c . (p - c), blended with the cubic smoothstep; w = 0 is value
//               noise (interp = hermite), w = 1 perlin-classic, with the same seed.
// mode hermite: the tensor-product cubic Hermite spline whose lattice values are (1 - w) v_c and
//               whose tangents are w G_c: f(c) = (1 - w) v_c and grad f(c) = w G_c exactly.
// Range: within [-1, 1] for both modes and every w in [0, 1]. Tileable.
#include "common/hash.h"
#include "noise/perlin_classic.cl"

#define VALUE_GRADIENT_HERMITE 1

// The Hermite basis on [0, 1] and its derivatives: h[0] = H00 = 2t^3 - 3t^2 + 1 (value at 0),
// h[1] = H01 = -2t^3 + 3t^2 (value at 1), h[2] = H10 = t^3 - 2t^2 + t (tangent at 0),
// h[3] = H11 = t^3 - t^2 (tangent at 1).
NF_INLINE void value_gradient_basis(float t, float* h, float* dh) {
  h[0] = t * t * (2.0f * t - 3.0f) + 1.0f;
  h[1] = t * t * (3.0f - 2.0f * t);
  h[2] = t * (t * (t - 2.0f) + 1.0f);
  h[3] = t * t * (t - 1.0f);
  dh[0] = 6.0f * t * (t - 1.0f);
  dh[1] = -dh[0];
  dh[2] = t * (3.0f * t - 4.0f) + 1.0f;
  dh[3] = t * (3.0f * t - 2.0f);
}

NF_INLINE float value_gradient1(int cell, float frac, uint seed, __constant uchar* perm,
                                __constant float* gradients, int period, float weight, int mode,
                                float* gradient) {
  float v[2], G[2];
#pragma unroll
  for (int c = 0; c < 2; ++c) {
    int corner = nf_wrap(cell + c, period);
    v[c] = (1.0f - weight) * nf_hash_to_signed(nf_hash1(corner, seed));
    G[c] = weight * gradients[perlin_classic_index1(corner, perm)];
  }
  if (mode == VALUE_GRADIENT_HERMITE) {
    float h[4], dh[4];
    value_gradient_basis(frac, h, dh);
    *gradient = dh[0] * v[0] + dh[1] * v[1] + dh[2] * G[0] + dh[3] * G[1];
    return h[0] * v[0] + h[1] * v[1] + h[2] * G[0] + h[3] * G[1];
  }
  float n[2], ds;
#pragma unroll
  for (int c = 0; c < 2; ++c) n[c] = v[c] + G[c] * (frac - (float)c);
  float s = nf_fade(NF_FADE_HERMITE, frac, &ds);
  return nf_blend1(n, G, s, ds, gradient);
}

NF_INLINE float value_gradient2(int2 cell, float2 frac, uint seed, __constant uchar* perm,
                                __constant float2* gradients, int2 period, float weight, int mode,
                                float2* gradient) {
  float v[4];
  float2 G[4];
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    int2 corner = nf_corner2(cell, c, period);
    v[c] = (1.0f - weight) * nf_hash_to_signed(nf_hash2(corner, seed));
    G[c] = weight * gradients[perlin_classic_index2(corner, perm)];
  }
  if (mode == VALUE_GRADIENT_HERMITE) {
    float hx[4], hy[4], dhx[4], dhy[4], value = 0.0f;
    float2 g = (float2)(0.0f);
    value_gradient_basis(frac.x, hx, dhx);
    value_gradient_basis(frac.y, hy, dhy);
#pragma unroll
    for (int c = 0; c < 4; ++c) {
      int bx = c & 1, by = (c >> 1) & 1;
      // Value weight, x-tangent weight, y-tangent weight, and their x and y derivatives.
      value += hx[bx] * hy[by] * v[c] + hx[2 + bx] * hy[by] * G[c].x + hx[bx] * hy[2 + by] * G[c].y;
      g += (float2)(dhx[bx] * hy[by], hx[bx] * dhy[by]) * v[c] +
           (float2)(dhx[2 + bx] * hy[by], hx[2 + bx] * dhy[by]) * G[c].x +
           (float2)(dhx[bx] * hy[2 + by], hx[bx] * dhy[2 + by]) * G[c].y;
    }
    *gradient = g;
    return value;
  }
  float n[4];
#pragma unroll
  for (int c = 0; c < 4; ++c) n[c] = v[c] + dot(G[c], nf_offset2(frac, c));
  float2 ds;
  float2 s = nf_fade2(NF_FADE_HERMITE, frac, &ds);
  return nf_blend2(n, G, s, ds, gradient);
}

NF_INLINE float value_gradient3(int3 cell, float3 frac, uint seed, __constant uchar* perm,
                                __constant float3* gradients, int3 period, float weight, int mode,
                                float3* gradient) {
  float v[8];
  float3 G[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    int3 corner = nf_corner3(cell, c, period);
    v[c] = (1.0f - weight) * nf_hash_to_signed(nf_hash3(corner, seed));
    G[c] = weight * gradients[perlin_classic_index3(corner, perm)];
  }
  if (mode == VALUE_GRADIENT_HERMITE) {
    float hx[4], hy[4], hz[4], dhx[4], dhy[4], dhz[4], value = 0.0f;
    float3 g = (float3)(0.0f);
    value_gradient_basis(frac.x, hx, dhx);
    value_gradient_basis(frac.y, hy, dhy);
    value_gradient_basis(frac.z, hz, dhz);
#pragma unroll
    for (int c = 0; c < 8; ++c) {
      int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
      float x = hx[bx], y = hy[by], z = hz[bz], tx = hx[2 + bx], ty = hy[2 + by], tz = hz[2 + bz];
      float dx = dhx[bx], dy = dhy[by], dz = dhz[bz];
      float dtx = dhx[2 + bx], dty = dhy[2 + by], dtz = dhz[2 + bz];
      value += x * y * z * v[c] + tx * y * z * G[c].x + x * ty * z * G[c].y + x * y * tz * G[c].z;
      g += (float3)(dx * y * z, x * dy * z, x * y * dz) * v[c] +
           (float3)(dtx * y * z, tx * dy * z, tx * y * dz) * G[c].x +
           (float3)(dx * ty * z, x * dty * z, x * ty * dz) * G[c].y +
           (float3)(dx * y * tz, x * dy * tz, x * y * dtz) * G[c].z;
    }
    *gradient = g;
    return value;
  }
  float n[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) n[c] = v[c] + dot(G[c], nf_offset3(frac, c));
  float3 ds;
  float3 s = nf_fade3(NF_FADE_HERMITE, frac, &ds);
  return nf_blend3(n, G, s, ds, gradient);
}
