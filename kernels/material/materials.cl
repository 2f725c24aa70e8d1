// Named materials: a formula of the position p and of their child field t (value and gradient),
// with their own parameters; each returns the material's value and stores its gradient.
#include "common/compat.h"

// Marble (the lecture's: the source sin(y) plus turbulence): sin(2 pi bands y + strength t).
NF_INLINE float nf_material_marble(float4 p, float t, float4 dt, float bands, float strength,
                                   float unused, float4* gradient) {
  (void)unused;
  float a = 2.0f * M_PI_F * bands * p.y + strength * t;
  *gradient = cos(a) * ((float4)(0.0f, 2.0f * M_PI_F * bands, 0.0f, 0.0f) + strength * dt);
  return sin(a);
}

// Wood (the lecture's rotational sine [u cos v, u sin v, sin u]: rings about the trunk, the y
// axis, with Brownian-motion grain): sin(2 pi rings r + grain t), r = sqrt(x^2 + z^2).
NF_INLINE float nf_material_wood(float4 p, float t, float4 dt, float rings, float grain,
                                 float unused, float4* gradient) {
  (void)unused;
  float r = length(p.xz);
  float inverse = 1.0f / fmax(r, 1e-20f);
  float a = 2.0f * M_PI_F * rings * r + grain * t;
  float4 dr = (float4)(p.x * inverse, 0.0f, p.z * inverse, 0.0f);
  *gradient = cos(a) * (2.0f * M_PI_F * rings * dr + grain * dt);
  return sin(a);
}

// Clouds: the fractal above a threshold set by coverage, sharpened by density, in [0, 1]:
// clamp((t - (1 - 2 coverage)) density, 0, 1).
NF_INLINE float nf_material_clouds(float4 p, float t, float4 dt, float coverage, float density,
                                   float unused, float4* gradient) {
  (void)p;
  (void)unused;
  float v = (t - (1.0f - 2.0f * coverage)) * density;
  bool inside = v > 0.0f && v < 1.0f;
  *gradient = inside ? density * dt : (float4)(0.0f);
  return clamp(v, 0.0f, 1.0f);
}
