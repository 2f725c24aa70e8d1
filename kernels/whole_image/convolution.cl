// SPDX-License-Identifier: Apache-2.0
// Convolution ("averaged") noise: white noise on the pixel lattice, filtered by a kernel K
// `iterations` times. Pixel (x, y) of frame t starts as white noise at lattice cell (x, y, t) of
// the 3D white noise with the pattern's seed, so a frame is a window onto one infinite filtered
// plane: the first pass reads a halo of iterations * radius pixels around the frame, and each
// pass shrinks the window by one radius, ending exactly on the frame.
#include "noise/white.cl"

#define CONVOLUTION_TILE 16

// White noise of frame `frame` over a width x height window whose first pixel is (x0, y0),
// repeating every `period` pixels along an axis where that is not 0 (a field that tiles: its
// halo wraps, so the filtered field is periodic too).
__kernel void convolution_white(__global float* out, int width, int height, int x0, int y0,
                                int frame, uint seed, int distribution, int period_x,
                                int period_y) {
  int i = (int)get_global_id(0), j = (int)get_global_id(1);
  if (i >= width || j >= height) return;
  float3 unused;
  out[j * width + i] = white3((int3)(x0 + i, y0 + j, frame), (float3)(0.0f), seed,
                              (int3)(period_x, period_y, 0), distribution, &unused);
}

// One pass: dst (dst_width x dst_height) from src ((dst_width + 2 rx) x (dst_height + 2 ry)):
// dst(x, y) = sum over (i, j) of weights[j][i] src(x + i, y + j), the weights flipped on the host
// so that this is a convolution with K. Each work-group stages its tile and halo in local memory
// once, instead of every work-item reading (2 rx + 1)(2 ry + 1) values from global memory.
__kernel __attribute__((reqd_work_group_size(CONVOLUTION_TILE, CONVOLUTION_TILE, 1))) void
convolution_pass(__global const float* src, __global float* dst, int dst_width, int dst_height,
                 __constant float* weights, int rx, int ry, __local float* tile) {
  int lx = (int)get_local_id(0), ly = (int)get_local_id(1);
  int x0 = (int)get_group_id(0) * CONVOLUTION_TILE, y0 = (int)get_group_id(1) * CONVOLUTION_TILE;
  int src_width = dst_width + 2 * rx, src_height = dst_height + 2 * ry;
  int tile_width = CONVOLUTION_TILE + 2 * rx, tile_height = CONVOLUTION_TILE + 2 * ry;
  for (int ty = ly; ty < tile_height; ty += CONVOLUTION_TILE) {
    for (int tx = lx; tx < tile_width; tx += CONVOLUTION_TILE) {
      int sx = x0 + tx, sy = y0 + ty;
      tile[ty * tile_width + tx] =
          sx < src_width && sy < src_height ? src[sy * src_width + sx] : 0.0f;
    }
  }
  barrier(CLK_LOCAL_MEM_FENCE);
  int x = x0 + lx, y = y0 + ly;
  if (x >= dst_width || y >= dst_height) return;
  int kernel_width = 2 * rx + 1;
  float sum = 0.0f;
  for (int j = 0; j <= 2 * ry; ++j) {
    for (int i = 0; i < kernel_width; ++i) {
      sum += weights[j * kernel_width + i] * tile[(ly + j) * tile_width + lx + i];
    }
  }
  dst[y * dst_width + x] = sum;
}
