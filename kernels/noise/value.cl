// Value noise: the white-noise value of each lattice cell's corner, nf_hash_to_signed(
// nf_hashN(corner, seed)), interpolated across the cell, 1D to 4D, with its gradient.
//
// interp (the registry's order): linear, cosine ((1 - cos pi t) / 2), hermite (3t^2 - 2t^3),
// quintic (6t^5 - 15t^4 + 10t^3), blended over the 2^N corners; catmull-rom (the C1 cubic
// through 4 values per axis) and composed (the lecture's (1 - t) q0(t) + t q1(t) of the
// quadratics q0 through values -1, 0, 1 and q1 through 0, 1, 2: algebraically Catmull-Rom
// again, evaluated from its own construction), over 4^N values.
// Range: [-1, 1] for the 2^N-corner blends; [-1.25^N, 1.25^N] for the two cubics (their
// weights' absolute sum peaks at 1.25 per axis at t = 0.5).
#include "common/hash.h"
#include "common/interp.h"
#include "common/lattice.h"

#define VALUE_CATMULL_ROM 4
#define VALUE_COMPOSED 5

// The weights of the values at lattice offsets -1, 0, 1, 2 and their derivatives.
NF_INLINE void value_cubic_weights(int interp, float t, float* w, float* dw) {
  if (interp == VALUE_CATMULL_ROM) {
    w[0] = 0.5f * t * (-1.0f + t * (2.0f - t));
    w[1] = 0.5f * (2.0f + t * t * (-5.0f + 3.0f * t));
    w[2] = 0.5f * t * (1.0f + t * (4.0f - 3.0f * t));
    w[3] = 0.5f * t * t * (t - 1.0f);
    dw[0] = 0.5f * (-1.0f + t * (4.0f - 3.0f * t));
    dw[1] = 0.5f * t * (-10.0f + 9.0f * t);
    dw[2] = 0.5f * (1.0f + t * (8.0f - 9.0f * t));
    dw[3] = 0.5f * t * (3.0f * t - 2.0f);
    return;
  }
  // Lagrange weights of q0 (nodes -1, 0, 1) and q1 (nodes 0, 1, 2), blended by 1 - t and t.
  float l0 = 0.5f * t * (t - 1.0f), l1 = 1.0f - t * t, l2 = 0.5f * t * (t + 1.0f);
  float m1 = 0.5f * (t - 1.0f) * (t - 2.0f), m2 = -t * (t - 2.0f), m3 = 0.5f * t * (t - 1.0f);
  float dl0 = t - 0.5f, dl1 = -2.0f * t, dl2 = t + 0.5f;
  float dm1 = t - 1.5f, dm2 = 2.0f - 2.0f * t, dm3 = t - 0.5f;
  float u = 1.0f - t;
  w[0] = u * l0;
  w[1] = u * l1 + t * m1;
  w[2] = u * l2 + t * m2;
  w[3] = t * m3;
  dw[0] = u * dl0 - l0;
  dw[1] = u * dl1 - l1 + m1 + t * dm1;
  dw[2] = u * dl2 - l2 + m2 + t * dm2;
  dw[3] = m3 + t * dm3;
}

NF_INLINE float value1(int cell, float frac, uint seed, int period, int interp, float* gradient) {
  if (interp >= VALUE_CATMULL_ROM) {
    float w[4], dw[4], v = 0.0f, g = 0.0f;
    value_cubic_weights(interp, frac, w, dw);
#pragma unroll
    for (int i = 0; i < 4; ++i) {
      float value = nf_hash_to_signed(nf_hash1(nf_wrap(cell + i - 1, period), seed));
      v += w[i] * value;
      g += dw[i] * value;
    }
    *gradient = g;
    return v;
  }
  float n[2], dn[2] = {0.0f, 0.0f};
#pragma unroll
  for (int c = 0; c < 2; ++c) n[c] = nf_hash_to_signed(nf_hash1(nf_wrap(cell + c, period), seed));
  float ds;
  float s = nf_fade(interp, frac, &ds);
  return nf_blend1(n, dn, s, ds, gradient);
}

NF_INLINE float value2(int2 cell, float2 frac, uint seed, int2 period, int interp,
                       float2* gradient) {
  if (interp >= VALUE_CATMULL_ROM) {
    float wx[4], wy[4], dwx[4], dwy[4], v = 0.0f;
    float2 g = (float2)(0.0f);
    value_cubic_weights(interp, frac.x, wx, dwx);
    value_cubic_weights(interp, frac.y, wy, dwy);
#pragma unroll
    for (int j = 0; j < 4; ++j) {
#pragma unroll
      for (int i = 0; i < 4; ++i) {
        int2 corner = (int2)(nf_wrap(cell.x + i - 1, period.x), nf_wrap(cell.y + j - 1, period.y));
        float value = nf_hash_to_signed(nf_hash2(corner, seed));
        v += wx[i] * wy[j] * value;
        g += (float2)(dwx[i] * wy[j], wx[i] * dwy[j]) * value;
      }
    }
    *gradient = g;
    return v;
  }
  float n[4];
  float2 dn[4];
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    n[c] = nf_hash_to_signed(nf_hash2(nf_corner2(cell, c, period), seed));
    dn[c] = (float2)(0.0f);
  }
  float2 ds;
  float2 s = nf_fade2(interp, frac, &ds);
  return nf_blend2(n, dn, s, ds, gradient);
}

NF_INLINE float value3(int3 cell, float3 frac, uint seed, int3 period, int interp,
                       float3* gradient) {
  if (interp >= VALUE_CATMULL_ROM) {
    float wx[4], wy[4], wz[4], dwx[4], dwy[4], dwz[4], v = 0.0f;
    float3 g = (float3)(0.0f);
    value_cubic_weights(interp, frac.x, wx, dwx);
    value_cubic_weights(interp, frac.y, wy, dwy);
    value_cubic_weights(interp, frac.z, wz, dwz);
    for (int k = 0; k < 4; ++k) {
      for (int j = 0; j < 4; ++j) {
#pragma unroll
        for (int i = 0; i < 4; ++i) {
          int3 corner = (int3)(nf_wrap(cell.x + i - 1, period.x), nf_wrap(cell.y + j - 1, period.y),
                               nf_wrap(cell.z + k - 1, period.z));
          float value = nf_hash_to_signed(nf_hash3(corner, seed));
          v += wx[i] * wy[j] * wz[k] * value;
          g += (float3)(dwx[i] * wy[j] * wz[k], wx[i] * dwy[j] * wz[k], wx[i] * wy[j] * dwz[k]) *
               value;
        }
      }
    }
    *gradient = g;
    return v;
  }
  float n[8];
  float3 dn[8];
#pragma unroll
  for (int c = 0; c < 8; ++c) {
    n[c] = nf_hash_to_signed(nf_hash3(nf_corner3(cell, c, period), seed));
    dn[c] = (float3)(0.0f);
  }
  float3 ds;
  float3 s = nf_fade3(interp, frac, &ds);
  return nf_blend3(n, dn, s, ds, gradient);
}

NF_INLINE float value4(int4 cell, float4 frac, uint seed, int4 period, int interp,
                       float4* gradient) {
  if (interp >= VALUE_CATMULL_ROM) {
    float wx[4], wy[4], wz[4], ww[4], dwx[4], dwy[4], dwz[4], dww[4], v = 0.0f;
    float4 g = (float4)(0.0f);
    value_cubic_weights(interp, frac.x, wx, dwx);
    value_cubic_weights(interp, frac.y, wy, dwy);
    value_cubic_weights(interp, frac.z, wz, dwz);
    value_cubic_weights(interp, frac.w, ww, dww);
    for (int l = 0; l < 4; ++l) {
      for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 4; ++j) {
#pragma unroll
          for (int i = 0; i < 4; ++i) {
            int4 corner =
                (int4)(nf_wrap(cell.x + i - 1, period.x), nf_wrap(cell.y + j - 1, period.y),
                       nf_wrap(cell.z + k - 1, period.z), nf_wrap(cell.w + l - 1, period.w));
            float value = nf_hash_to_signed(nf_hash4(corner, seed));
            float a = wx[i] * wy[j], b = wz[k] * ww[l];
            v += a * b * value;
            g += (float4)(dwx[i] * wy[j] * b, wx[i] * dwy[j] * b, a * dwz[k] * ww[l],
                          a * wz[k] * dww[l]) *
                 value;
          }
        }
      }
    }
    *gradient = g;
    return v;
  }
  float n[16];
  float4 dn[16];
#pragma unroll
  for (int c = 0; c < 16; ++c) {
    n[c] = nf_hash_to_signed(nf_hash4(nf_corner4(cell, c, period), seed));
    dn[c] = (float4)(0.0f);
  }
  float4 ds;
  float4 s = nf_fade4(interp, frac, &ds);
  return nf_blend4(n, dn, s, ds, gradient);
}
