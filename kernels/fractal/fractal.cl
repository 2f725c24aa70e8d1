// Fractal sums: octave i of a basis noise n at the point s_i x + o_i (s_i = lacunarity^i, o_i a
// seeded offset, o_0 = 0), weighted by amplitude a_i = gain^i (the last octave scaled by the
// fraction of a fractional octave count), combined by one of the accumulators below. The
// generated program loops over the octaves' constants (tables in __constant memory), calling
// nf_scale_point and the accumulator once per octave. Each accumulator also carries the
// gradient, by the chain rule: octave i's gradient is s_i times the basis noise's.
#include "common/point.h"

// The running sum of a fractal: its value and gradient, and the ridged multifractal's weight
// for the next octave (with its gradient).
typedef struct {
  float value;
  float4 gradient;
  float weight;
  float4 weight_gradient;
} nf_fractal;

NF_INLINE nf_fractal nf_fractal_begin(void) {
  nf_fractal sum;
  sum.value = 0.0f;
  sum.gradient = (float4)(0.0f);
  sum.weight = 1.0f;
  sum.weight_gradient = (float4)(0.0f);
  return sum;
}

// d|n| = sign(n) dn, with sign(0) = 1: the gradient of |n| a.e.
NF_INLINE float nf_sign(float n) { return n < 0.0f ? -1.0f : 1.0f; }

// fBm: sum a_i n_i.
NF_INLINE void fbm_octave(nf_fractal* sum, float n, float4 dn, float amplitude, float p0,
                          float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * n;
  sum->gradient += amplitude * dn;
}

// Perlin's turbulence: sum a_i |n_i|.
NF_INLINE void turbulence_octave(nf_fractal* sum, float n, float4 dn, float amplitude, float p0,
                                 float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * fabs(n);
  sum->gradient += amplitude * nf_sign(n) * dn;
}

// Billow (libnoise): sum a_i (2 |n_i| - 1), round puffs.
NF_INLINE void billow_octave(nf_fractal* sum, float n, float4 dn, float amplitude, float p0,
                             float p1) {
  (void)p0;
  (void)p1;
  sum->value += amplitude * (2.0f * fabs(n) - 1.0f);
  sum->gradient += amplitude * 2.0f * nf_sign(n) * dn;
}

// Musgrave's ridged multifractal (Texturing & Modeling, 3rd ed., ch. 16): the signal
// (offset - |n_i|)^2 times a weight, the weight of octave i + 1 being clamp(signal_i * ridge
// gain, 0, 1), so ridges grow detail where earlier octaves were high. p0 = ridge_offset, p1 =
// ridge_gain.
NF_INLINE void ridged_octave(nf_fractal* sum, float n, float4 dn, float amplitude, float offset,
                             float ridge_gain) {
  float ridge = offset - fabs(n);
  float4 ridge_gradient = -nf_sign(n) * dn;
  float signal = ridge * ridge * sum->weight;
  float4 signal_gradient =
      2.0f * ridge * ridge_gradient * sum->weight + ridge * ridge * sum->weight_gradient;
  sum->value += amplitude * signal;
  sum->gradient += amplitude * signal_gradient;
  float next = signal * ridge_gain;
  bool inside = next > 0.0f && next < 1.0f;
  sum->weight = NF_CLAMP(next, 0.0f, 1.0f);
  sum->weight_gradient = inside ? ridge_gain * signal_gradient : (float4)(0.0f);
}
