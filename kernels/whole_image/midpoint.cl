// SPDX-License-Identifier: Apache-2.0
// Midpoint displacement (diamond-square) fBm, by successive random additions (R. Voss, "Random
// fractal forgeries", 1985). The frame is cropped from a grid of cells of 2^k pixels (the next
// power of two at least the frame's shorter side) whose corners are gaussian white noise. Each
// level halves the step s: the diamond step sets the squares' centres to the mean of their
// corners, then every point of the finer (diagonal) lattice, old and new, gets gaussian noise of
// deviation k (h sqrt2 / cell)^H, h = s / 2; the square step sets the edges' midpoints to the
// mean of their neighbours, then every point of the lattice of spacing h gets k (h / cell)^H.
// Each sub-step shrinks the spacing by sqrt2, so k = sqrt(1 - 2^(H - 1)) keeps the variance of
// increments growing as distance^(2H), the scaling of fBm with Hurst exponent H; displacing
// only the new points (the classic scheme) leaves them too rough at high H (structure-function
// slope 1.4 at H = 0.8, against 2H = 1.6). 1D (every row its own signal) halves the spacing a
// step: its midpoint step, then k = sqrt(1 - 2^(2H - 2)) for every point. The noise of grid
// point (x, y) in frame t is white noise at cell (x, y, t) for the corners and (x, y, t, step)
// for each step's addition, so a result depends only on the seed.
#include "noise/white.cl"

#define MIDPOINT_GAUSSIAN 1

NF_INLINE float midpoint_random(int x, int y, int frame, uint seed) {
  float3 unused;
  return white3((int3)(x, y, frame), (float3)(0.0f), seed, (int3)(0), MIDPOINT_GAUSSIAN, &unused);
}

// The corners of the grid's cells (cell_x x cell_y pixels; 1D rows have cell_y 1): unit
// gaussians. One work-item a corner.
__kernel void midpoint_corners(__global float* grid, int grid_width, int cell_x, int cell_y,
                               int frame, uint seed) {
  int x = (int)get_global_id(0) * cell_x, y = (int)get_global_id(1) * cell_y;
  grid[y * grid_width + x] = midpoint_random(x, y, frame, seed);
}

// The diamond step at `step`: the centre of each square of corners. One work-item a centre.
__kernel void midpoint_diamond(__global float* grid, int grid_width, int step) {
  int reach = step / 2;
  int x = (int)get_global_id(0) * step + reach, y = (int)get_global_id(1) * step + reach;
  grid[y * grid_width + x] =
      0.25f *
      (grid[(y - reach) * grid_width + x - reach] + grid[(y - reach) * grid_width + x + reach] +
       grid[(y + reach) * grid_width + x - reach] + grid[(y + reach) * grid_width + x + reach]);
}

// The square step at `step`: the midpoints of the squares' edges, from the up to four points at
// distance step/2 along the axes (three on the grid's border). Work-item (i, j) covers the
// points (i reach, j reach) with i + j odd, in a grid of (2n + 1) x (2m + 1) reach steps.
__kernel void midpoint_square(__global float* grid, int grid_width, int grid_height, int step) {
  int reach = step / 2;
  int j = (int)get_global_id(1);
  int i = 2 * (int)get_global_id(0) + 1 - (j & 1);
  int x = i * reach, y = j * reach;
  if (x >= grid_width || y >= grid_height) return;
  float sum = 0.0f;
  int count = 0;
  if (x >= reach) {
    sum += grid[y * grid_width + x - reach];
    ++count;
  }
  if (x + reach < grid_width) {
    sum += grid[y * grid_width + x + reach];
    ++count;
  }
  if (y >= reach) {
    sum += grid[(y - reach) * grid_width + x];
    ++count;
  }
  if (y + reach < grid_height) {
    sum += grid[(y + reach) * grid_width + x];
    ++count;
  }
  grid[y * grid_width + x] = sum / (float)count;
}

// 1D: every row's midpoints at `step`. Row y of the grid is the frame's row y.
__kernel void midpoint_line(__global float* grid, int grid_width, int step) {
  int reach = step / 2;
  int x = (int)get_global_id(0) * step + reach, y = (int)get_global_id(1);
  grid[y * grid_width + x] =
      0.5f * (grid[y * grid_width + x - reach] + grid[y * grid_width + x + reach]);
}

// The random addition of sub-step `substep` to every point (i spacing_x, j spacing_y) of the
// lattice, or with `diagonal` to those with i + j even. One work-item a point of the lattice.
__kernel void midpoint_add(__global float* grid, int grid_width, int spacing_x, int spacing_y,
                           int diagonal, float deviation, int substep, int frame, uint seed) {
  int i = (int)get_global_id(0), j = (int)get_global_id(1);
  if (diagonal && ((i + j) & 1)) return;
  int x = i * spacing_x, y = j * spacing_y;
  float4 unused;
  grid[y * grid_width + x] += deviation * white4((int4)(x, y, frame, substep), (float4)(0.0f), seed,
                                                 (int4)(0), MIDPOINT_GAUSSIAN, &unused);
}

// The frame: the grid's top-left width x height pixels.
__kernel void midpoint_crop(__global const float* grid, int grid_width, __global float* values,
                            int width) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  values[y * width + x] = grid[y * grid_width + x];
}
