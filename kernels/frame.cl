// SPDX-License-Identifier: Apache-2.0
// Whole-frame passes every pattern ends with: from a frame of values to shaded pixels. The
// program generator defines, before including this file:
//   float  nf_normalize(float value)  -- the noise's documented range onto [-1, 1], if asked
//   float  nf_ramp_place(float value, float lo, float inv_span)
//                                     -- where a value falls on the ramp, 0..1: its place in the
//                                        display range [lo, lo + 1 / inv_span], or its phase in
//                                        the ramp's period
//   float4 nf_shade(float t)          -- the ramp's linear RGBA at t, premultiplied
//   float4 nf_background(float v)     -- what it is composited over at v, 0 the frame's top row
//                                        and 1 its bottom row (0 where there is nothing)

// Shades `values` into `pixels` from `pixels_offset` on, both with row pitch `pitch`, the
// display range [lo, lo + 1 / inv_span] as black..white, over the background; one work-item a
// pixel. The band starts at frame row `first_row`; `row_step` is 1 / (the frame's rows - 1).
__kernel void nf_shade_frame(__global const float* values, __global float4* pixels,
                             int pixels_offset, int pitch, float lo, float inv_span, int first_row,
                             float row_step) {
  int i = (int)get_global_id(1) * pitch + (int)get_global_id(0);
  float4 c = nf_shade(nf_ramp_place(values[i], lo, inv_span));
  pixels[pixels_offset + i] =
      c + (1.0f - c.w) * nf_background((float)(first_row + (int)get_global_id(1)) * row_step);
}

// Normalises a frame of values in place (whole-image noises, whose stages write raw values).
__kernel void nf_normalize_frame(__global float* values, int pitch) {
  int i = (int)get_global_id(1) * pitch + (int)get_global_id(0);
  values[i] = nf_normalize(values[i]);
}

// The gradient of a frame computed on its pixel lattice (whole-image noises, where a pixel is a
// lattice cell): central differences inside, one-sided ones on the border; along y only for 2D
// noises (1D ones are independent rows). Noise-space y points up, rows run down.
__kernel void nf_difference_frame(__global const float* values, __global float4* gradients,
                                  int pitch, int width, int height, int two_dimensional) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  int left = max(x - 1, 0), right = min(x + 1, width - 1);
  float4 g = (float4)(0.0f);
  if (right > left) {
    g.x = (values[y * pitch + right] - values[y * pitch + left]) / (float)(right - left);
  }
  int up = max(y - 1, 0), down = min(y + 1, height - 1);
  if (two_dimensional && down > up) {
    g.y = (values[up * pitch + x] - values[down * pitch + x]) / (float)(down - up);
  }
  gradients[y * pitch + x] = g;
}
