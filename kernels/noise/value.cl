// SPDX-License-Identifier: Apache-2.0
// Value noise: the white-noise value of each lattice cell's corner, nf_hash_to_signed(
// nf_hashN(corner, seed)), interpolated across the cell, 1D to 4D, with its gradient.
//
// interp (the registry's order): linear, cosine ((1 - cos pi t) / 2), hermite (3t^2 - 2t^3),
// quintic (6t^5 - 15t^4 + 10t^3), blended over the 2^N corners; catmull-rom (the C1 cubic
// through 4 values per axis) and composed (the lecture's (1 - t) q0(t) + t q1(t) of the
// quadratics q0 through values -1, 0, 1 and q1 through 0, 1, 2: algebraically Catmull-Rom
// again, evaluated from its own construction) and wiener (the cubic Hermite spline whose slope
// at each lattice point is the Wiener, least-squares, estimate from its neighbours' values for a
// process of autocorrelation exp(-d^2 / 2): a (p1 - p-1), a = e^-1/2 / (1 - e^-2) = 0.7015,
// where Catmull-Rom's is 1/2), over 4^N values.
// Range: [-1, 1] for the 2^N-corner blends; [-(1 + a/2)^N, (1 + a/2)^N] for the cubics, a = 1/2
// for the first two (their weights' absolute sum peaks at 1 + a/2 per axis at t = 0.5).
#include "common/hash.h"
#include "common/interp.h"
#include "common/lattice.h"

#define VALUE_CATMULL_ROM 4
#define VALUE_COMPOSED 5
#define VALUE_WIENER 6

// The weights of the values at lattice offsets -1, 0, 1, 2 and their derivatives.
NF_INLINE void value_cubic_weights(int interp, nf_lf t, nf_lf* w, nf_lf* dw) {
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
  if (interp == VALUE_WIENER) {
    // Slopes m0 = a (p1 - p-1), m1 = a (p2 - p0) in h00 p0 + h10 m0 + h01 p1 + h11 m1. The
    // estimate of f'(0) from f(-1), f(0), f(1) with autocorrelation R(d) = exp(-d^2 / 2) solves
    // R a = cov(f'(0), f(k)) = k R(1): by symmetry (p1 - p-1) a, a = R(1) / (1 - R(2)).
    const float a = exp(-0.5f) / (1.0f - exp(-2.0f));
    nf_lf h00 = 1.0f + t * t * (2.0f * t - 3.0f), h10 = t * (1.0f + t * (t - 2.0f));
    nf_lf h01 = t * t * (3.0f - 2.0f * t), h11 = t * t * (t - 1.0f);
    nf_lf d00 = 6.0f * t * (t - 1.0f), d10 = 1.0f + t * (3.0f * t - 4.0f);
    nf_lf d01 = 6.0f * t * (1.0f - t), d11 = t * (3.0f * t - 2.0f);
    w[0] = -a * h10;
    w[1] = h00 - a * h11;
    w[2] = h01 + a * h10;
    w[3] = a * h11;
    dw[0] = -a * d10;
    dw[1] = d00 - a * d11;
    dw[2] = d01 + a * d10;
    dw[3] = a * d11;
    return;
  }
  // Lagrange weights of q0 (nodes -1, 0, 1) and q1 (nodes 0, 1, 2), blended by 1 - t and t.
  nf_lf l0 = 0.5f * t * (t - 1.0f), l1 = 1.0f - t * t, l2 = 0.5f * t * (t + 1.0f);
  nf_lf m1 = 0.5f * (t - 1.0f) * (t - 2.0f), m2 = -t * (t - 2.0f), m3 = 0.5f * t * (t - 1.0f);
  nf_lf dl0 = t - 0.5f, dl1 = -2.0f * t, dl2 = t + 0.5f;
  nf_lf dm1 = t - 1.5f, dm2 = 2.0f - 2.0f * t, dm3 = t - 0.5f;
  nf_lf u = 1.0f - t;
  w[0] = u * l0;
  w[1] = u * l1 + t * m1;
  w[2] = u * l2 + t * m2;
  w[3] = t * m3;
  dw[0] = u * dl0 - l0;
  dw[1] = u * dl1 - l1 + m1 + t * dm1;
  dw[2] = u * dl2 - l2 + m2 + t * dm2;
  dw[3] = m3 + t * dm3;
}

// The values of corners x0 and x0 + 1 (cell_x and the next) on `lines` lines along x (2 or 4),
// line l's part of the hash in line_hash[l], into n0[l] and n1[l]. Over 16 lanes, where every
// lane's two corners lie among 16 / lines consecutive ones from the first lane's (cells of more
// than 8 pixels in 3D, 3 in 2D), one vector hashes them all, line l's in lanes l * 16 / lines
// on, and each lane picks its corners from it (NF_LANE_PICK): one hash a work-item where a vector
// a line took one a line (value 3D: 4 hashes of 12 instructions to 1; docs/performance.md);
// where they lie among 16 corners, a vector a line (common/lanes.h's nf_lane_table); else a hash
// a lane and corner.
NF_INLINE void value_lines(nf_li cell_x, int period_x, const uint* line_hash, int lines, nf_lf* n0,
                           nf_lf* n1) {
#if NF_LANES == 16
  const int per_line = NF_LANES / lines;
  const int first = cell_x.s0;
  const nf_li index = cell_x - first;
  // One unsigned comparison: a lane before the first corner wraps to a large index.
  if (!NF_LANE_ANY(NF_LANE_AS_UINT(index) > (uint)(per_line - 2))) {
    const nf_li line_of = NF_LANE_INDEX / per_line;
    nf_lu hashes = (nf_lu)(line_hash[0]);
#pragma unroll
    for (int l = 1; l < lines; ++l)
      hashes = NF_LANE_SELECT(hashes, (nf_lu)(line_hash[l]), line_of == l);
    const nf_lu corners = NF_LANE_AS_UINT(nf_lane_wrap(first + NF_LANE_INDEX % per_line, period_x));
    const nf_lf values = nf_lane_hash_to_signed(nf_lane_hash_u32(corners + hashes));
#pragma unroll
    for (int l = 0; l < lines; ++l) {
      const nf_lu at0 = NF_LANE_AS_UINT(index + l * per_line), at1 = at0 + 1u;
      n0[l] = NF_LANE_PICK(float, values, at0);
      n1[l] = NF_LANE_PICK(float, values, at1);
    }
    return;
  }
  const nf_lane_table table = nf_lane_table_for(cell_x, 0, 1);
  if (table.fits) {
    const nf_lu corners = NF_LANE_AS_UINT(nf_lane_wrap(table.first + NF_LANE_INDEX, period_x));
    const nf_lu at0 = NF_LANE_AS_UINT(table.index), at1 = at0 + 1u;
#pragma unroll
    for (int l = 0; l < lines; ++l) {
      const nf_lf values = nf_lane_hash_to_signed(nf_lane_hash_u32(corners + line_hash[l]));
      n0[l] = NF_LANE_PICK(float, values, at0);
      n1[l] = NF_LANE_PICK(float, values, at1);
    }
    return;
  }
#endif
  const nf_lu hx0 = NF_LANE_AS_UINT(nf_lane_wrap(cell_x, period_x));
  const nf_lu hx1 = NF_LANE_AS_UINT(nf_lane_wrap(cell_x + 1, period_x));
#pragma unroll
  for (int l = 0; l < lines; ++l) {
    n0[l] = nf_lane_hash_to_signed(nf_lane_hash_u32(hx0 + line_hash[l]));
    n1[l] = nf_lane_hash_to_signed(nf_lane_hash_u32(hx1 + line_hash[l]));
  }
}

// 2D and 3D over lanes (common/lanes.h). A corner's value is H(x + H(y [+ H(z)] + H(seed))), as
// nf_hashN chains the axes; the corners share their inner hashes, and as the lanes differ in x
// alone, those are scalars.
NF_INLINE nf_lf value2_lanes(nf_li cell_x, int cell_y, nf_lf x, float y, uint seed, int period_x,
                             int period_y, int interp, nf_lf* gx, nf_lf* gy) {
  const uint seed_hash = nf_hash_u32(seed);
  if (interp >= VALUE_CATMULL_ROM) {
    nf_lf wx[4], wy[4], dwx[4], dwy[4], v = (nf_lf)(0.0f);
    *gx = *gy = (nf_lf)(0.0f);
    value_cubic_weights(interp, x, wx, dwx);
    value_cubic_weights(interp, (nf_lf)(y), wy, dwy);
#pragma unroll
    for (int j = 0; j < 4; ++j) {
      uint hy = nf_hash_u32((uint)nf_wrap(cell_y + (j - 1), period_y) + seed_hash);
#pragma unroll
      for (int i = 0; i < 4; ++i) {
        nf_lf value = nf_lane_hash_to_signed(
            nf_lane_hash_u32(NF_LANE_AS_UINT(nf_lane_wrap(cell_x + (i - 1), period_x)) + hy));
        v += wx[i] * wy[j] * value;
        *gx += dwx[i] * wy[j] * value;
        *gy += wx[i] * dwy[j] * value;
      }
    }
    return v;
  }
  const uint hy[2] = {nf_hash_u32((uint)nf_wrap(cell_y, period_y) + seed_hash),
                      nf_hash_u32((uint)nf_wrap(cell_y + 1, period_y) + seed_hash)};
  nf_lf dsx;
  float dsy;
  nf_lf sx = nf_fade(interp, x, &dsx);
  float sy = nf_fade_uniform(interp, y, &dsy);
  const nf_lf zero = (nf_lf)(0.0f);
  nf_lf gz = zero, bx = zero, by = zero, bz = zero, cx = zero, cy = zero, cz = zero;
  *gx = *gy = zero;
  nf_lf n0[2], n1[2];
  value_lines(cell_x, period_x, hy, 2, n0, n1);
  nf_lf ab = nf_lerp_gradient(n0[0], n1[0], sx, dsx, 0, gx, gy, &gz, bx, by, bz);
  nf_lf cd = nf_lerp_gradient(n0[1], n1[1], sx, dsx, 0, &cx, &cy, &cz, bx, by, bz);
  return nf_lerp_gradient(ab, cd, (nf_lf)(sy), (nf_lf)(dsy), 1, gx, gy, &gz, cx, cy, cz);
}

NF_INLINE nf_lf value3_lanes(nf_li cell_x, int cell_y, int cell_z, nf_lf x, float y, float z,
                             uint seed, int period_x, int period_y, int period_z, int interp,
                             nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  const uint seed_hash = nf_hash_u32(seed);
  const nf_lf zero = (nf_lf)(0.0f);
  *gx = *gy = *gz = zero;
  if (interp >= VALUE_CATMULL_ROM) {
    nf_lf wx[4], wy[4], wz[4], dwx[4], dwy[4], dwz[4], v = zero;
    value_cubic_weights(interp, x, wx, dwx);
    value_cubic_weights(interp, (nf_lf)(y), wy, dwy);
    value_cubic_weights(interp, (nf_lf)(z), wz, dwz);
    for (int k = 0; k < 4; ++k) {
      uint hz = nf_hash_u32((uint)nf_wrap(cell_z + (k - 1), period_z) + seed_hash);
      for (int j = 0; j < 4; ++j) {
        uint hy = nf_hash_u32((uint)nf_wrap(cell_y + (j - 1), period_y) + hz);
#pragma unroll
        for (int i = 0; i < 4; ++i) {
          nf_lf value = nf_lane_hash_to_signed(
              nf_lane_hash_u32(NF_LANE_AS_UINT(nf_lane_wrap(cell_x + (i - 1), period_x)) + hy));
          v += wx[i] * wy[j] * wz[k] * value;
          *gx += dwx[i] * wy[j] * wz[k] * value;
          *gy += wx[i] * dwy[j] * wz[k] * value;
          *gz += wx[i] * wy[j] * dwz[k] * value;
        }
      }
    }
    return v;
  }
  uint hyz[4];  // line j + 2 k's: corners y0 + j, z0 + k
  nf_lf sx, dsx;
  float sy, dsy, sz, dsz;
  sx = nf_fade(interp, x, &dsx);
  sy = nf_fade_uniform(interp, y, &dsy);
  sz = nf_fade_uniform(interp, z, &dsz);
#pragma unroll
  for (int k = 0; k < 2; ++k) {
    uint hz = nf_hash_u32((uint)nf_wrap(cell_z + k, period_z) + seed_hash);
#pragma unroll
    for (int j = 0; j < 2; ++j)
      hyz[j + 2 * k] = nf_hash_u32((uint)nf_wrap(cell_y + j, period_y) + hz);
  }
  nf_lf n0[4], n1[4];
  value_lines(cell_x, period_x, hyz, 4, n0, n1);
  // Corners blended along x, then y, then z; each face's gradient in g*[k][j].
  nf_lf face[2], fx[2], fy[2], fz[2];
#pragma unroll
  for (int k = 0; k < 2; ++k) {
    nf_lf edge[2], ex[2], ey[2], ez[2];
#pragma unroll
    for (int j = 0; j < 2; ++j) {
      ex[j] = ey[j] = ez[j] = zero;
      edge[j] = nf_lerp_gradient(n0[j + 2 * k], n1[j + 2 * k], sx, dsx, 0, &ex[j], &ey[j], &ez[j],
                                 zero, zero, zero);
    }
    face[k] = nf_lerp_gradient(edge[0], edge[1], (nf_lf)(sy), (nf_lf)(dsy), 1, &ex[0], &ey[0],
                               &ez[0], ex[1], ey[1], ez[1]);
    fx[k] = ex[0];
    fy[k] = ey[0];
    fz[k] = ez[0];
  }
  *gx = fx[0];
  *gy = fy[0];
  *gz = fz[0];
  return nf_lerp_gradient(face[0], face[1], (nf_lf)(sz), (nf_lf)(dsz), 2, gx, gy, gz, fx[1], fy[1],
                          fz[1]);
}

#if NF_LANES == 1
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
  float gx, gy;
  float v =
      value2_lanes(cell.x, cell.y, frac.x, frac.y, seed, period.x, period.y, interp, &gx, &gy);
  *gradient = (float2)(gx, gy);
  return v;
}

NF_INLINE float value3(int3 cell, float3 frac, uint seed, int3 period, int interp,
                       float3* gradient) {
  float gx, gy, gz;
  float v = value3_lanes(cell.x, cell.y, cell.z, frac.x, frac.y, frac.z, seed, period.x, period.y,
                         period.z, interp, &gx, &gy, &gz);
  *gradient = (float3)(gx, gy, gz);
  return v;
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
#endif  // NF_LANES == 1
