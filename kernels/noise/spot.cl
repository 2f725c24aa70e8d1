// SPDX-License-Identifier: Apache-2.0
// Spot noise (J. J. van Wijk, "Spot Noise: Texture Synthesis for Data Visualization", SIGGRAPH
// 1991), 1D and 2D: f(x) = sum a_i h(x - x_i), random intensities a_i in [-1, 1] at random
// positions x_i, drawn per lattice cell exactly as sparse-convolution's impulses (a Poisson
// number of them, mean `density`), so it is evaluated pointwise and unbounded in extent.
// Spot functions h (support within `size` <= 1 cell): disk (1 inside radius `size`), gaussian
// (exp(-r^2 / 2 sigma^2) - exp(-4.5), sigma = size / 3, 0 beyond 3 sigma), ellipse (1 inside
// the ellipse of semi-axes size and size * aspect turned by the orientation; in 1D a disk).
// Orientation: `orientation` degrees, plus `flow` * pi * (value noise of the spot's position,
// seed + 1): with flow > 0 the spots follow a smooth random field, a flow-like texture.
// Range: bounded by the spots in reach (24 per cell); shading shows +-3 standard deviations.
// Gradient: the gaussian's; disks and ellipses are piecewise constant (gradient 0). Tileable.
#include "noise/sparse_convolution.cl"
#include "noise/value.cl"

#define SPOT_DISK 0
#define SPOT_GAUSSIAN 1
#define SPOT_ELLIPSE 2

NF_INLINE float spot_shape(float2 d, int shape, float size, float aspect, float angle,
                           float2* gradient) {
  *gradient = (float2)(0.0f);
  float r2 = dot(d, d);
  if (r2 >= size * size) return 0.0f;
  if (shape == SPOT_GAUSSIAN) {
    float inverse_variance = 9.0f / (size * size);
    float e = exp(-0.5f * r2 * inverse_variance);
    *gradient = -e * inverse_variance * d;
    return e - exp(-4.5f);
  }
  if (shape == SPOT_ELLIPSE) {
    float c = cos(angle), s = sin(angle);
    float2 u = (float2)(c * d.x + s * d.y, c * d.y - s * d.x) / (float2)(size, size * aspect);
    return dot(u, u) < 1.0f ? 1.0f : 0.0f;
  }
  return 1.0f;
}

NF_INLINE float spot2(int2 cell, float2 frac, uint seed, int2 period, float density, int shape,
                      float size, float aspect, float orientation, float flow, float2* gradient) {
  float value = 0.0f;
  float2 g = (float2)(0.0f);
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      int2 offset = (int2)(i, j);
      int2 c = (int2)(nf_wrap(cell.x + i, period.x), nf_wrap(cell.y + j, period.y));
      uint h = nf_hash2(c, seed);
      int count = sparse_impulse_count(h, density);
      for (int n = 0; n < count; ++n) {
        float3 x;
        float a = sparse_impulse(h, n, 1, &x);
        float angle = orientation * (M_PI_F / 180.0f);
        if (flow > 0.0f) {
          float2 unused;
          angle += flow * M_PI_F *
                   value2(cell + offset, x.xy, seed + 1u, period, NF_FADE_HERMITE, &unused);
        }
        float2 spot_gradient;
        value += a * spot_shape(frac - (convert_float2(offset) + x.xy), shape, size, aspect, angle,
                                &spot_gradient);
        g += a * spot_gradient;
      }
    }
  }
  *gradient = g;
  return value;
}

NF_INLINE float spot1(int cell, float frac, uint seed, int period, float density, int shape,
                      float size, float aspect, float orientation, float flow, float* gradient) {
  (void)aspect, (void)orientation, (void)flow;  // a 1D spot has no direction
  float value = 0.0f, g = 0.0f;
  for (int i = -1; i <= 1; ++i) {
    uint h = nf_hash1(nf_wrap(cell + i, period), seed);
    int count = sparse_impulse_count(h, density);
    for (int n = 0; n < count; ++n) {
      float3 x;
      float a = sparse_impulse(h, n, 1, &x);
      float2 spot_gradient;
      int kind = shape == SPOT_ELLIPSE ? SPOT_DISK : shape;
      value += a * spot_shape((float2)(frac - ((float)i + x.x), 0.0f), kind, size, 1.0f, 0.0f,
                              &spot_gradient);
      g += a * spot_gradient.x;
    }
  }
  *gradient = g;
  return value;
}
