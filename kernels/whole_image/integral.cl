// SPDX-License-Identifier: Apache-2.0
// Integral noise: the n-th integral of white noise. In 1D (every row of the frame its own
// signal), with random(x) the uniform white noise at cell (x, row, frame):
//   f^(n)(x) = random(x),  f^(i)(x) = f^(i)(x - 1) + f^(i+1)(x),  f^(i)(0) = random(-1 - i)
// so each order is an inclusive prefix sum of the next one, its first element replaced by the
// seeded initial value. In 2D the rows and then the columns are summed (a summed-area table):
// the top row and left column are 1D integral noise, and each inner point composes its left and
// upper neighbours, p[x, y] = p[x - 1, y] + p[x, y - 1] - p[x - 1, y - 1] + p^(i+1)[x, y], the
// initial value seeded at (-1 - i, -1). With `detrend`, each signal (a row in 1D, the frame in
// 2D) then loses its least-squares line or plane and is divided by its RMS.
#include "noise/white.cl"

#define INTEGRAL_UNIFORM 0

// The white noise of frame `frame`: random(x, y) at every pixel.
__kernel void integral_white(__global float* values, int width, int frame, uint seed) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  float3 unused;
  values[y * width + x] =
      white3((int3)(x, y, frame), (float3)(0.0f), seed, (int3)(0), INTEGRAL_UNIFORM, &unused);
}

// Replaces the first element of every row (1D) or of the frame (2D) by the seeded initial value
// of order `order`; one work-item a row.
__kernel void integral_initial(__global float* values, int width, int frame, uint seed, int order,
                               int two_dimensional) {
  int row = (int)get_global_id(0);
  if (two_dimensional && row > 0) return;
  float3 unused;
  int3 cell = (int3)(-1 - order, two_dimensional ? -1 : row, frame);
  values[row * width] = white3(cell, (float3)(0.0f), seed, (int3)(0), INTEGRAL_UNIFORM, &unused);
}

// Inclusive prefix sum of each row, one work-group a row: each work-item sums a contiguous chunk
// serially, the chunk totals are scanned in local memory (Hillis-Steele), and each chunk is
// written again with the total of the chunks before it.
__kernel void integral_scan_rows(__global float* values, int width, __local float* totals) {
  int lid = (int)get_local_id(0), items = (int)get_local_size(0);
  __global float* row = values + (size_t)get_group_id(0) * width;
  int chunk = (width + items - 1) / items;
  int begin = min(lid * chunk, width), end = min(begin + chunk, width);
  float sum = 0.0f;
  for (int x = begin; x < end; ++x) sum += row[x];
  totals[lid] = sum;
  barrier(CLK_LOCAL_MEM_FENCE);
  for (int offset = 1; offset < items; offset *= 2) {
    float before = lid >= offset ? totals[lid - offset] : 0.0f;
    barrier(CLK_LOCAL_MEM_FENCE);
    totals[lid] += before;
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  float running = totals[lid] - sum;  // the chunks before this one
  for (int x = begin; x < end; ++x) {
    running += row[x];
    row[x] = running;
  }
}

// Inclusive prefix sum down each column: one work-item a column, neighbouring work-items reading
// neighbouring addresses.
__kernel void integral_scan_columns(__global float* values, int width, int height) {
  int x = (int)get_global_id(0);
  if (x >= width) return;
  float running = 0.0f;
  for (int y = 0; y < height; ++y) {
    running += values[y * width + x];
    values[y * width + x] = running;
  }
}

// Per row, (sum v, sum (x - xm) v, sum v^2) with xm the row's mean x: a tree reduction in local
// memory, one work-group a row.
__kernel void integral_row_sums(__global const float* values, int width, __global float4* sums,
                                __local float4* partial) {
  int lid = (int)get_local_id(0), items = (int)get_local_size(0);
  __global const float* row = values + (size_t)get_group_id(0) * width;
  float mean_x = 0.5f * (float)(width - 1);
  float4 s = (float4)(0.0f);
  for (int x = lid; x < width; x += items) {
    float v = row[x];
    s += (float4)(v, ((float)x - mean_x) * v, v * v, 0.0f);
  }
  partial[lid] = s;
  barrier(CLK_LOCAL_MEM_FENCE);
  for (int stride = items / 2; stride > 0; stride /= 2) {
    if (lid < stride) partial[lid] += partial[lid + stride];
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == 0) sums[get_group_id(0)] = partial[0];
}

// The frame's sums from the rows' (2D only), one work-item: (sum v, sum (x - xm) v,
// sum (y - ym) v, sum v^2) into sums[height].
__kernel void integral_frame_sums(__global float4* sums, int height) {
  float mean_y = 0.5f * (float)(height - 1);
  float4 total = (float4)(0.0f);
  for (int y = 0; y < height; ++y) {
    float4 s = sums[y];
    total += (float4)(s.x, s.y, ((float)y - mean_y) * s.x, s.z);
  }
  sums[height] = total;
}

// Subtracts the least-squares line of each row (1D) or plane of the frame (2D) from the sums of
// integral_row_sums / integral_frame_sums; on a full grid the centred x and y are orthogonal, so
// each slope is its own regression.
__kernel void integral_subtract_fit(__global float* values, int width, int height,
                                    __global const float4* sums, int two_dimensional) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  float xm = (float)x - 0.5f * (float)(width - 1), ym = (float)y - 0.5f * (float)(height - 1);
  // sum (x - xm)^2 over one row
  float sxx = (float)width * ((float)width * (float)width - 1.0f) / 12.0f;
  float fit;
  if (two_dimensional) {
    float4 s = sums[height];
    float syy = (float)height * ((float)height * (float)height - 1.0f) / 12.0f;
    float n = (float)width * (float)height;
    fit = s.x / n + (width > 1 ? xm * s.y / (sxx * (float)height) : 0.0f) +
          (height > 1 ? ym * s.z / (syy * (float)width) : 0.0f);
  } else {
    float4 s = sums[y];
    fit = s.x / (float)width + (width > 1 ? xm * s.y / sxx : 0.0f);
  }
  values[y * width + x] -= fit;
}

// Divides each row (1D) or the frame (2D) by its RMS, from the sums of v^2.
__kernel void integral_scale(__global float* values, int width, int height,
                             __global const float4* sums, int two_dimensional) {
  int x = (int)get_global_id(0), y = (int)get_global_id(1);
  float squares = two_dimensional ? sums[height].w : sums[y].z;
  float count = two_dimensional ? (float)width * (float)height : (float)width;
  float rms = sqrt(squares / count);
  if (rms > 0.0f) values[y * width + x] /= rms;
}
