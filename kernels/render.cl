// The entry points of pointwise patterns. The program generator defines, before including this
// file, nf_value(cell, frac, gradient, context): the pattern at a split point and its
// noise-space gradient in frame `frame` (`fps` a second), reading its input images' texels from
// `images` (one buffer for all of them, a single unused float when there are none).
#include "common/domain.h"

// The split noise-space point of pixel (px, py): its centre is origin + (px + 0.5) step_x +
// (py + 0.5) step_y.
NF_INLINE float4 nf_pixel_point(nf_domain domain, int px, int py, int4* cell) {
  float4 offset =
      domain.origin_frac + ((float)px + 0.5f) * domain.step_x + ((float)py + 0.5f) * domain.step_y;
  float4 whole = floor(offset);
  *cell = domain.origin_cell + convert_int4(whole);
  return offset - whole;
}

// Evaluates the pattern at the pixels of a band of a frame, its rows from `first_row` on, into
// `values` (row pitch `pitch`). The global size is padded to the work-group size and the buffer
// with it: a per-item bounds check costs PoCL its vectorisation.
__kernel void nf_render(__global float* values, int pitch, nf_domain domain, int first_row,
                        __global const float* images, float frame, float fps) {
  int px = (int)get_global_id(0), row = (int)get_global_id(1);
  int4 cell;
  float4 frac = nf_pixel_point(domain, px, first_row + row, &cell);
  float4 unused;
  nf_context context = {images, frame, fps};
  values[row * pitch + px] = nf_value(cell, frac, &unused, context);
}

// The same, and the pattern's noise-space gradient of every pixel into `gradients`.
__kernel void nf_render_gradient(__global float* values, __global float4* gradients, int pitch,
                                 nf_domain domain, int first_row, __global const float* images,
                                 float frame, float fps) {
  int px = (int)get_global_id(0), row = (int)get_global_id(1);
  int4 cell;
  float4 frac = nf_pixel_point(domain, px, first_row + row, &cell);
  float4 gradient;
  nf_context context = {images, frame, fps};
  values[row * pitch + px] = nf_value(cell, frac, &gradient, context);
  gradients[row * pitch + px] = gradient;
}

// Evaluates the pattern at points already split on the host into cells and fractions.
__kernel void nf_sample(__global const int4* cells, __global const float4* fracs,
                        __global float* values, __global const float* images, float frame,
                        float fps) {
  size_t i = get_global_id(0);
  float4 unused;
  nf_context context = {images, frame, fps};
  values[i] = nf_value(cells[i], fracs[i], &unused, context);
}

// The same, with the gradient of every point.
__kernel void nf_sample_gradient(__global const int4* cells, __global const float4* fracs,
                                 __global float* values, __global float4* gradients,
                                 __global const float* images, float frame, float fps) {
  size_t i = get_global_id(0);
  float4 gradient;
  nf_context context = {images, frame, fps};
  values[i] = nf_value(cells[i], fracs[i], &gradient, context);
  gradients[i] = gradient;
}
