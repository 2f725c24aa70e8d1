// SPDX-License-Identifier: Apache-2.0
// The entry points of pointwise patterns. The program generator defines, before including this
// file, nf_value(cell, frac, gradient, context): the pattern at a split point and its
// noise-space gradient in frame `frame` (`fps` a second), reading its input images' texels from
// `images` (one buffer for all of them, a single unused float when there are none).

// The frame's nf_domain, one scalar argument per component: PoCL does not vectorise the work-item
// loop of a kernel that reads a struct argument, by value or through a pointer (6.5x on value
// noise's kernel; docs/performance.md, "What stops PoCL vectorising").
#define NF_DOMAIN_ARGS                                                                      \
  int cell_x, int cell_y, int cell_z, int cell_w, float frac_x, float frac_y, float frac_z, \
      float frac_w, float step_x_x, float step_x_y, float step_x_z, float step_x_w,         \
      float step_y_x, float step_y_y, float step_y_z, float step_y_w

#include "common/lanes.h"

// One axis of the split noise-space point of pixel (qx - 0.5, qy - 0.5): the centre is
// origin + qx step_x + qy step_y. Over lanes: a row's pixels side by side, qy in every lane as
// well, so that qy step_y rounds as in scalars (fused into the sum, not before a splat); and as
// nf_pixel_axis_uniform for the axes a row's pixels share (common/lanes.h).
#define NF_DEFINE_PIXEL_AXIS(name, W)                                                        \
  NF_INLINE NF_LANE_CAT(float, W)                                                            \
      name(int origin_cell, float origin_frac, float step_x, float step_y,                   \
           NF_LANE_CAT(float, W) qx, NF_LANE_CAT(float, W) qy, NF_LANE_CAT(int, W) * cell) { \
    NF_LANE_CAT(float, W) offset = origin_frac + qx * step_x + qy * step_y;                  \
    NF_LANE_CAT(float, W) whole = NF_LANE_FLOOR(offset);                                     \
    *cell = origin_cell + NF_LANE_CAT(convert_int, W)(whole);                                \
    return offset - whole;                                                                   \
  }
NF_DEFINE_LANE_AND_UNIFORM(NF_DEFINE_PIXEL_AXIS, nf_pixel_axis)

// The split point of pixel (px, py), in scalars (see NF_DOMAIN_ARGS).
#define NF_PIXEL_POINT(px, py, cell, frac)                                         \
  do {                                                                             \
    float qx_ = (float)(px) + 0.5f, qy_ = (float)(py) + 0.5f;                      \
    int cx_, cy_, cz_, cw_;                                                        \
    float fx_ = nf_pixel_axis(cell_x, frac_x, step_x_x, step_y_x, qx_, qy_, &cx_); \
    float fy_ = nf_pixel_axis(cell_y, frac_y, step_x_y, step_y_y, qx_, qy_, &cy_); \
    float fz_ = nf_pixel_axis(cell_z, frac_z, step_x_z, step_y_z, qx_, qy_, &cz_); \
    float fw_ = nf_pixel_axis(cell_w, frac_w, step_x_w, step_y_w, qx_, qy_, &cw_); \
    cell = (int4)(cx_, cy_, cz_, cw_);                                             \
    frac = (float4)(fx_, fy_, fz_, fw_);                                           \
  } while (0)

// A program holds one entry point when built with -D NF_ENTRY=NF_RENDER (or another below), all
// of them without: each is a copy of the inlined pattern, and PoCL parses the whole program at
// every build, from its cache too (the default fire's warm start-up; docs/performance.md).
#define NF_RENDER 1
#define NF_RENDER_GRADIENT 2
#define NF_SAMPLE 3
#define NF_SAMPLE_GRADIENT 4

#if NF_LANES > 1
// The value pass over lanes (common/lanes.h): NF_LANE_VECTORS vectors of NF_LANES pixels of a
// row a work-item, so the global size's first axis is the padded row's pixels / (NF_LANES
// NF_LANE_VECTORS). The only entry point of such a program. A frame's rows run along
// noise-space x (step_x has no other component, as frameDomain() on the host makes it), so the
// lanes share the point's y, z and w: those take qx = 0, which adds the same exact 0 as
// qx step_x does in the scalar kernel, and are computed once for the item's vectors.
__kernel void nf_render(__global float* values, int pitch, NF_DOMAIN_ARGS, int first_row,
                        __global const float* images, float frame, float fps) {
  int first_px = (int)get_global_id(0) * NF_LANES * NF_LANE_VECTORS, row = (int)get_global_id(1);
  float qy = (float)(first_row + row) + 0.5f;
  nf_lpoint p;
  p.frac_y = nf_pixel_axis_uniform(cell_y, frac_y, 0.0f, step_y_y, 0.0f, qy, &p.cell_y);
  p.frac_z = nf_pixel_axis_uniform(cell_z, frac_z, 0.0f, step_y_z, 0.0f, qy, &p.cell_z);
  p.frac_w = nf_pixel_axis_uniform(cell_w, frac_w, 0.0f, step_y_w, 0.0f, qy, &p.cell_w);
  nf_context context = {images, frame, fps};
#pragma unroll
  for (int vector = 0; vector < NF_LANE_VECTORS; ++vector) {
    int px = first_px + vector * NF_LANES;
    nf_lf qx = NF_LANE_FLOAT(px + NF_LANE_INDEX) + 0.5f;
    p.frac_x = nf_pixel_axis(cell_x, frac_x, step_x_x, step_y_x, qx, (nf_lf)(qy), &p.cell_x);
    NF_LANE_STORE(nf_value_lanes(p, context), values + row * pitch + px);
  }
}
#else

#if !defined(NF_ENTRY) || NF_ENTRY == NF_RENDER
// Evaluates the pattern at the pixels of a band of a frame, its rows from `first_row` on, into
// `values` (row pitch `pitch`). The global size is padded to the work-group size and the buffer
// with it: a per-item bounds check costs PoCL its vectorisation.
__kernel void nf_render(__global float* values, int pitch, NF_DOMAIN_ARGS, int first_row,
                        __global const float* images, float frame, float fps) {
  int px = (int)get_global_id(0), row = (int)get_global_id(1);
  int4 cell;
  float4 frac;
  NF_PIXEL_POINT(px, first_row + row, cell, frac);
  float4 unused;
  nf_context context = {images, frame, fps};
  values[row * pitch + px] = nf_value(cell, frac, &unused, context);
}
#endif

#if !defined(NF_ENTRY) || NF_ENTRY == NF_RENDER_GRADIENT
// The same, and the pattern's noise-space gradient of every pixel into `gradients`.
__kernel void nf_render_gradient(__global float* values, __global float4* gradients, int pitch,
                                 NF_DOMAIN_ARGS, int first_row, __global const float* images,
                                 float frame, float fps) {
  int px = (int)get_global_id(0), row = (int)get_global_id(1);
  int4 cell;
  float4 frac;
  NF_PIXEL_POINT(px, first_row + row, cell, frac);
  float4 gradient;
  nf_context context = {images, frame, fps};
  values[row * pitch + px] = nf_value(cell, frac, &gradient, context);
  gradients[row * pitch + px] = gradient;
}
#endif

#if !defined(NF_ENTRY) || NF_ENTRY == NF_SAMPLE
// Evaluates the pattern at points already split on the host into cells and fractions.
__kernel void nf_sample(__global const int4* cells, __global const float4* fracs,
                        __global float* values, __global const float* images, float frame,
                        float fps) {
  size_t i = get_global_id(0);
  float4 unused;
  nf_context context = {images, frame, fps};
  values[i] = nf_value(cells[i], fracs[i], &unused, context);
}
#endif

#if !defined(NF_ENTRY) || NF_ENTRY == NF_SAMPLE_GRADIENT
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
#endif
#endif  // NF_LANES > 1
