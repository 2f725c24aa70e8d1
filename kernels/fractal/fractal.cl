// SPDX-License-Identifier: Apache-2.0
// Fractal sums: octave i of a basis noise n at the point s_i x + o_i (s_i = lacunarity^i, o_i a
// seeded offset, o_0 = 0), weighted by amplitude a_i = gain^i (the last octave scaled by the
// fraction of a fractional octave count), combined by one of the accumulators below. A fractal
// node's function (NF_FRACTAL_NODE, at the end) loops over the octaves' constants (tables the
// generated program defines in __constant memory), calling nf_scale_point and the accumulator
// once per octave. Each accumulator also carries the
// gradient, by the chain rule: octave i's gradient is s_i times the basis noise's. Over lanes
// (common/lanes.h), the gradient axis by axis; a program rendering values alone drops it.
#include "common/point.h"

// The running sum of a fractal: its value and gradient, and the ridged multifractal's weight
// for the next octave (with its gradient).
typedef struct {
  nf_lf value;
  nf_lf gradient[4];
  nf_lf weight;
  nf_lf weight_gradient[4];
} nf_fractal;

NF_INLINE nf_fractal nf_fractal_begin(void) {
  nf_fractal sum;
  sum.value = (nf_lf)(0.0f);
  sum.weight = (nf_lf)(1.0f);
#pragma unroll
  for (int a = 0; a < 4; ++a) {
    sum.gradient[a] = (nf_lf)(0.0f);
    sum.weight_gradient[a] = (nf_lf)(0.0f);
  }
  return sum;
}

// d|n| = sign(n) dn, with sign(0) = 1: the gradient of |n| a.e.
NF_INLINE nf_lf nf_sign(nf_lf n) { return NF_LANE_SELECT((nf_lf)(1.0f), (nf_lf)(-1.0f), n < 0.0f); }

// Adds a dn (dn the octave's gradient, four axes) to the sum's gradient.
NF_INLINE void nf_fractal_add_gradient(nf_fractal* sum, nf_lf a, const nf_lf* dn) {
#pragma unroll
  for (int axis = 0; axis < 4; ++axis) sum->gradient[axis] += a * dn[axis];
}

// fBm: sum a_i n_i.
NF_INLINE void fbm_octave(nf_fractal* sum, nf_lf n, const nf_lf* dn, float amplitude, float p0,
                          float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * n;
  nf_fractal_add_gradient(sum, (nf_lf)(amplitude), dn);
}

// Perlin's turbulence: sum a_i |n_i|.
NF_INLINE void turbulence_octave(nf_fractal* sum, nf_lf n, const nf_lf* dn, float amplitude,
                                 float p0, float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * fabs(n);
  nf_fractal_add_gradient(sum, amplitude * nf_sign(n), dn);
}

// Billow (libnoise): sum a_i (2 |n_i| - 1), round puffs.
NF_INLINE void billow_octave(nf_fractal* sum, nf_lf n, const nf_lf* dn, float amplitude, float p0,
                             float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * (2.0f * fabs(n) - 1.0f);
  nf_fractal_add_gradient(sum, amplitude * 2.0f * nf_sign(n), dn);
}

// Musgrave's ridged multifractal (Texturing & Modeling, 3rd ed., ch. 16): the signal
// (offset - |n_i|)^2 times a weight, the weight of octave i + 1 being clamp(signal_i * ridge
// gain, 0, 1), so ridges grow detail where earlier octaves were high. p0 = ridge_offset, p1 =
// ridge_gain.
NF_INLINE void ridged_octave(nf_fractal* sum, nf_lf n, const nf_lf* dn, float amplitude,
                             float offset, float ridge_gain) {
  nf_lf ridge = offset - fabs(n);
  nf_lf ridge_slope = -nf_sign(n);
  nf_lf signal = ridge * ridge * sum->weight;
  sum->value += amplitude * signal;
  nf_lf next = signal * ridge_gain;
  nf_li inside = (next > 0.0f) & (next < 1.0f);
#pragma unroll
  for (int axis = 0; axis < 4; ++axis) {
    nf_lf signal_gradient = 2.0f * ridge * ridge_slope * dn[axis] * sum->weight +
                            ridge * ridge * sum->weight_gradient[axis];
    sum->gradient[axis] += amplitude * signal_gradient;
    sum->weight_gradient[axis] =
        NF_LANE_SELECT((nf_lf)(0.0f), ridge_gain * signal_gradient, inside);
  }
  sum->weight = NF_CLAMP(next, 0.0f, 1.0f);
}

// A fractal node's function `name`: `octaves` octaves of the node `basis` at the point scaled
// and offset by the tables name##_whole, _low, _scale (nf_scale_point's), _offset_cell and
// _offset_frac, weighted by name##_amplitude, summed by `accumulate` (one of the *_octave above,
// with its parameters p0, p1), then normalised: (sum + shift) * scale. The octaves are a loop
// over the tables: unrolled by hand, the basis noise's code would be copied once per octave.
#define NF_FRACTAL_NODE(name, basis, octaves, accumulate, p0, p1, shift, scale)                 \
  NF_INLINE float name(int4 cell, float4 frac, float4* gradient, nf_context ctx) {              \
    nf_fractal sum = nf_fractal_begin();                                                        \
    _Pragma("unroll") for (int i = 0; i < (octaves); ++i) {                                     \
      int4 c;                                                                                   \
      float4 g;                                                                                 \
      float4 f = nf_scale_point(cell, frac, (uint4)(name##_whole[i]), (uint4)(name##_low[i]),   \
                                (float4)(name##_scale[i]), name##_offset_cell[i],               \
                                name##_offset_frac[i], &c);                                     \
      float n = basis(c, f, &g, ctx);                                                           \
      const float s = name##_scale[i];                                                          \
      const float dn[4] = {g.x * s, g.y * s, g.z * s, g.w * s};                                 \
      accumulate(&sum, n, dn, name##_amplitude[i], p0, p1);                                     \
    }                                                                                           \
    *gradient =                                                                                 \
        (float4)(sum.gradient[0], sum.gradient[1], sum.gradient[2], sum.gradient[3]) * (scale); \
    return (sum.value + (shift)) * (scale);                                                     \
  }

// The same over lanes, its value alone: x over lanes, the axes the lanes share in scalars
// (common/lanes.h's nf_lpoint).
#define NF_FRACTAL_LANES_NODE(name, basis, octaves, accumulate, p0, p1, shift, scale)          \
  NF_INLINE nf_lf name(nf_lpoint p, nf_context ctx) {                                          \
    nf_fractal sum = nf_fractal_begin();                                                       \
    const nf_lf no_gradient[4] = {(nf_lf)(0.0f), (nf_lf)(0.0f), (nf_lf)(0.0f), (nf_lf)(0.0f)}; \
    _Pragma("unroll") for (int i = 0; i < (octaves); ++i) {                                    \
      nf_lpoint q;                                                                             \
      q.frac_x =                                                                               \
          nf_scale_axis(p.cell_x, p.frac_x, name##_whole[i], name##_low[i], name##_scale[i],   \
                        name##_offset_cell[i].s0, name##_offset_frac[i].s0, &q.cell_x);        \
      q.frac_y = nf_scale_axis_uniform(p.cell_y, p.frac_y, name##_whole[i], name##_low[i],     \
                                       name##_scale[i], name##_offset_cell[i].s1,              \
                                       name##_offset_frac[i].s1, &q.cell_y);                   \
      q.frac_z = nf_scale_axis_uniform(p.cell_z, p.frac_z, name##_whole[i], name##_low[i],     \
                                       name##_scale[i], name##_offset_cell[i].s2,              \
                                       name##_offset_frac[i].s2, &q.cell_z);                   \
      q.frac_w = nf_scale_axis_uniform(p.cell_w, p.frac_w, name##_whole[i], name##_low[i],     \
                                       name##_scale[i], name##_offset_cell[i].s3,              \
                                       name##_offset_frac[i].s3, &q.cell_w);                   \
      accumulate(&sum, basis(q, ctx), no_gradient, name##_amplitude[i], p0, p1);               \
    }                                                                                          \
    return (sum.value + (shift)) * (scale);                                                    \
  }
