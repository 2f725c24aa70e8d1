// SPDX-License-Identifier: Apache-2.0
// Named materials: a formula of the position p and of their child field t (value and gradient),
// with their own parameters; each returns the material's value and stores its gradient.
#include "common/compat.h"
#include "function/image.cl"

// Marble (the lecture's: the source sin(y) plus turbulence): sin(2 pi bands y + strength t).
NF_INLINE float nf_material_marble(float4 p, float t, float4 dt, float bands, float strength,
                                   float4* gradient) {
  float a = 2.0f * M_PI_F * bands * p.y + strength * t;
  *gradient = NF_COS(a) * ((float4)(0.0f, 2.0f * M_PI_F * bands, 0.0f, 0.0f) + strength * dt);
  return NF_SIN(a);
}

// Wood (the lecture's rotational sine [u cos v, u sin v, sin u]: rings about the trunk, the y
// axis, with Brownian-motion grain): sin(2 pi rings r + grain t), r = sqrt(x^2 + z^2).
NF_INLINE float nf_material_wood(float4 p, float t, float4 dt, float rings, float grain,
                                 float4* gradient) {
  float r = sqrt(p.x * p.x + p.z * p.z);  // not length(p.xz): vector code stays scalar on PoCL
  float inverse = 1.0f / fmax(r, 1e-20f);
  float a = 2.0f * M_PI_F * rings * r + grain * t;
  float4 dr = (float4)(p.x * inverse, 0.0f, p.z * inverse, 0.0f);
  *gradient = NF_COS(a) * (2.0f * M_PI_F * rings * dr + grain * dt);
  return NF_SIN(a);
}

// Clouds: the fractal above a threshold set by coverage, from clear to opaque over softness,
// in [0, 1]: clamp((t - (1 - 2 coverage)) / softness, 0, 1).
NF_INLINE float nf_material_clouds(float4 p, float t, float4 dt, float coverage, float softness,
                                   float4* gradient) {
  (void)p;
  float v = (t - (1.0f - 2.0f * coverage)) / softness;
  bool inside = v > 0.0f && v < 1.0f;
  *gradient = inside ? dt / softness : (float4)(0.0f);
  return NF_CLAMP(v, 0.0f, 1.0f);
}

// Fire's burning: the profile s (1 at the fire's heart, falling to 0 where it ends) carved by
// the rising turbulence t more deeply the higher h (in flame heights) it is:
// max(s - strength t (1/4 + h), 0).
NF_INLINE float nf_fire_burn(float s, float4 ds, float h, float4 dh, float t, float4 dt,
                             float strength, float4* gradient) {
  float carve = strength * (0.25f + h);
  float v = s - carve * t;
  *gradient = v > 0.0f ? ds - carve * dt - strength * t * dh : (float4)(0.0f);
  return NF_FMAX(v, 0.0f);
}

// Fire from a line or point base: s = 1 - rise(h) - side(x), h = (y - origin y) / height and x
// from the base's centre; rise is h above the base and 10 |h| below it (the flame ends a tenth
// of its height under the base). A line burns along `width`, its ends rounded over a quarter
// height, side = (distance beyond the ends / (height / 4))^2; a point base is one flame,
// side = (2x / width)^2, narrowing as it rises.
NF_INLINE float nf_material_fire(float4 p, float t, float4 dt, int base, float2 origin, float width,
                                 float height, float strength, float4* gradient) {
  float dx = p.x - origin.x, dy = p.y - origin.y;  // scalars: see kernels/common/point.h
  float h = dy / height;
  float rise = h >= 0.0f ? h : -10.0f * h;
  float4 drise = (float4)(0.0f, (h >= 0.0f ? 1.0f : -10.0f) / height, 0.0f, 0.0f);
  float side, dside;
  if (base == 0) {
    float outside = fmax(fabs(dx) - 0.5f * width, 0.0f) / (0.25f * height);
    side = outside * outside;
    dside = 2.0f * outside / (0.25f * height) * (dx < 0.0f ? -1.0f : 1.0f);
  } else {
    float across = 2.0f * dx / width;
    side = across * across;
    dside = 4.0f * across / width;
  }
  float above = fmax(h, 0.0f);
  float4 dabove = (float4)(0.0f, h > 0.0f ? 1.0f / height : 0.0f, 0.0f, 0.0f);
  return nf_fire_burn(1.0f - rise - side, -drise - (float4)(dside, 0.0f, 0.0f, 0.0f), above, dabove,
                      t, dt, strength, gradient);
}

// Fire rising from a mask: its profile s at p, the greatest of the mask's light at taps + 1
// points from p down to a flame height (taps * step) below it, each less the part of the flame
// height it lies below (so light burns where it is and fades by 1 a flame height above it);
// none (-1) outside the mask. p is the point from the mask's top-left corner, su and sv its
// texels a noise-space unit (the generated program's placement); ds is s's gradient.
NF_INLINE float nf_fire_mask_profile(__global const float* texels, int width, int height, int edge,
                                     float2 p, float su, float sv, int taps, float step,
                                     float4* ds) {
  float s = -1.0f;
  *ds = (float4)(0.0f);
  for (int k = 0; k <= taps; ++k) {
    float u = p.x * su - 0.5f, v = (p.y - (float)k * step) * sv - 0.5f;
    float2 slope = (float2)(0.0f);
    float light = u > -0.5f && u < (float)width - 0.5f && v > -0.5f && v < (float)height - 0.5f
                      ? nf_image_bilinear(texels, width, height, edge, u, v, &slope)
                      : 0.0f;
    float c = light - (float)k / (float)taps;
    if (c > s) {
      s = c;
      *ds = (float4)(slope.x * su, slope.y * sv, 0.0f, 0.0f);
    }
  }
  return s;
}

// Fire from a mask's profile s (nf_fire_mask_profile): the height carved by is 1 - s.
NF_INLINE float nf_material_fire_mask(float s, float4 ds, float t, float4 dt, float strength,
                                      float4* gradient) {
  return nf_fire_burn(s, ds, 1.0f - s, -ds, t, dt, strength, gradient);
}
