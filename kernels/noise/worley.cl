// SPDX-License-Identifier: Apache-2.0
// Worley (cellular, Voronoi) noise (S. Worley, "A Cellular Texture Basis Function", SIGGRAPH
// 1996), 2D and 3D, with its gradient.
//
// One feature point per lattice cell, at cell + 0.5 + jitter (u - 0.5), u uniform in [0, 1)^N
// from the cell's hash. Outputs (the registry's order): f1 and f2, the distances to the nearest
// and second-nearest feature; f2-f1; cell-id, a stable random value in [-1, 1] of the nearest
// feature's cell; edge, the distance to the nearest Voronoi border (the bisector of the nearest
// feature and another, exact for the euclidean metric; (f2 - f1) / 2 for the others);
// smooth-f1 = -s log sum exp(-d_i / s), a smooth minimum (summed relative to f1, so finite at
// every smoothness). Metrics: euclidean,
// euclidean-squared, manhattan, chebyshev, minkowski with exponent p.
// Exact at any jitter: cells are visited ring by ring around the point's cell, and a ring is
// skipped once its nearest possible distance (ring - 1, as every metric is at least the
// Chebyshev distance) exceeds the largest distance the output needs (f1 for f1, cell-id and the
// euclidean edge; f2 for the others; f1 + 20 s for smooth-f1), and in 3D a row of cells along x
// once its least distance in y and z does. Tileable (cells wrap; feature positions do not, so
// the pattern stays continuous).
//
// Over lanes (common/lanes.h), the scalar worley2/worley3 its wrappers: the rings' loops are the
// same in every lane, a ring is visited while any lane needs it, and a lane that needs it no
// more takes nothing from it, so that every lane's value is its scalar's.
#include "common/hash.h"
#include "common/lanes.h"
#include "common/lattice.h"

#define WORLEY_F1 0
#define WORLEY_F2 1
#define WORLEY_F2_MINUS_F1 2
#define WORLEY_CELL_ID 3
#define WORLEY_EDGE 4
#define WORLEY_SMOOTH_F1 5

#define WORLEY_EUCLIDEAN 0
#define WORLEY_EUCLIDEAN_SQUARED 1
#define WORLEY_MANHATTAN 2
#define WORLEY_CHEBYSHEV 3
#define WORLEY_MINKOWSKI 4

// A distance between two points that differ by (dx, dy, dz), and its gradient with respect to
// the point.
NF_INLINE nf_lf worley_distance(nf_lf dx, nf_lf dy, nf_lf dz, int metric, float p, nf_lf* gx,
                                nf_lf* gy, nf_lf* gz) {
  const nf_lf zero = (nf_lf)(0.0f);
  nf_lf ax = fabs(dx), ay = fabs(dy), az = fabs(dz);
  nf_lf sx = sign(dx), sy = sign(dy), sz = sign(dz);
  if (metric == WORLEY_EUCLIDEAN_SQUARED) {
    *gx = 2.0f * dx;
    *gy = 2.0f * dy;
    *gz = 2.0f * dz;
    return dx * dx + dy * dy + dz * dz;
  }
  if (metric == WORLEY_MANHATTAN) {
    *gx = sx;
    *gy = sy;
    *gz = sz;
    return ax + ay + az;
  }
  if (metric == WORLEY_CHEBYSHEV) {
    nf_lf m = NF_FMAX(ax, NF_FMAX(ay, az));
    nf_li on_x = ax == m, on_y = (on_x == 0) & (ay == m);
    *gx = NF_LANE_SELECT(zero, sx, on_x);
    *gy = NF_LANE_SELECT(zero, sy, on_y);
    *gz = NF_LANE_SELECT(zero, sz, (on_x == 0) & (on_y == 0));
    return m;
  }
  if (metric == WORLEY_MINKOWSKI) {
    // Relative to the largest component m: r = m t^(1/p) with t = sum (a / m)^p in [1, 3], and
    // dr/dx = sign(x) (|x| / r)^(p - 1), both bounded, where |x|^p itself under- or overflows
    // for large p (NaN gradients near feature points at p = 32).
    nf_lf m = NF_FMAX(ax, NF_FMAX(ay, az));
    nf_li empty = m <= 0.0f;
    nf_lf safe = NF_LANE_SELECT(m, (nf_lf)(1.0f), empty);
    nf_lf qx = ax / safe, qy = ay / safe, qz = az / safe;
    nf_lf root =
        pow(pow(qx, (nf_lf)(p)) + pow(qy, (nf_lf)(p)) + pow(qz, (nf_lf)(p)), (nf_lf)(1.0f / p));
    *gx = NF_LANE_SELECT(sx * pow(qx / root, (nf_lf)(p - 1.0f)), zero, empty);
    *gy = NF_LANE_SELECT(sy * pow(qy / root, (nf_lf)(p - 1.0f)), zero, empty);
    *gz = NF_LANE_SELECT(sz * pow(qz / root, (nf_lf)(p - 1.0f)), zero, empty);
    return NF_LANE_SELECT(m * root, zero, empty);
  }
  nf_lf r = sqrt(dx * dx + dy * dy + dz * dz);
  nf_li positive = r > 0.0f;
  *gx = NF_LANE_SELECT(zero, dx / r, positive);
  *gy = NF_LANE_SELECT(zero, dy / r, positive);
  *gz = NF_LANE_SELECT(zero, dz / r, positive);
  return r;
}

// The least distance along one axis from a point at `frac` within its cell to the cells
// `offset` away on that axis, and a lower bound of the cell metric's distance built from such
// gaps, one axis added to `bound` at a time: their sum of squares (euclidean squared), their sum
// (manhattan) or the largest (every metric is at least the Chebyshev distance).
NF_INLINE float worley_axis_gap(int offset, float frac) {
  if (offset > 0) return (float)offset - frac;
  if (offset < 0) return frac - (float)(offset + 1);
  return 0.0f;
}

NF_INLINE float worley_bound_with(float bound, float gap, int metric) {
  if (metric == WORLEY_EUCLIDEAN_SQUARED) return bound + gap * gap;
  if (metric == WORLEY_MANHATTAN) return bound + gap;
  return NF_FMAX(bound, gap);
}

// The largest distance whose features the output needs, as the search stands.
NF_INLINE nf_lf worley_needed(int output, int needs_f2, nf_lf f1, nf_lf f2, float smoothness) {
  if (output == WORLEY_SMOOTH_F1) return f1 + 20.0f * smoothness;
  return needs_f2 ? f2 : f1;
}

// The hash of the row of cells (j, k) from the point's cell, wrapped: the feature hash of cell
// (X, Y, Z) is H(X + H(Y + H(Z + H(seed)))) (common/hash.h's nf_hash3), so a row shares all but
// its last step.
NF_INLINE uint worley_row_hash(int cell_y, int cell_z, int j, int k, int period_y, int period_z,
                               uint seed_hash) {
  uint hz = nf_hash_u32((uint)nf_wrap(cell_z + k, period_z) + seed_hash);
  return nf_hash_u32((uint)nf_wrap(cell_y + j, period_y) + hz);
}

// A feature point's place within its cell, 0.5 + jitter (u - 0.5), u uniform in [0, 1)^3 from
// the cell's hash h, H of it and H of that; in the plane (2D noise) its z is the cell's middle,
// as is the point's.
NF_INLINE void worley_place(nf_lu h, float jitter, int planar, nf_lf* x, nf_lf* y, nf_lf* z) {
  nf_lu h2 = nf_lane_hash_u32(h);
  nf_lf uz = planar ? (nf_lf)(0.5f) : NF_LANE_FLOAT(nf_lane_hash_u32(h2) >> 8) * 0x1p-24f;
  *x = 0.5f + jitter * (NF_LANE_FLOAT(h >> 8) * 0x1p-24f - 0.5f);
  *y = 0.5f + jitter * (NF_LANE_FLOAT(h2 >> 8) * 0x1p-24f - 0.5f);
  *z = 0.5f + jitter * (uz - 0.5f);
}

// The feature points of a row of cells along x for a table of the lanes' corners
// (common/lanes.h's nf_lane_table): lane l holds corner first + l's hash and place.
typedef struct {
  nf_lu h;
  nf_lf x, y, z;
} worley_row;

NF_INLINE worley_row worley_row_table(uint row_hash, nf_lane_table table, int period_x,
                                      float jitter, int planar) {
  worley_row row;
  row.h = nf_lane_hash_u32(NF_LANE_AS_UINT(nf_lane_wrap(table.first + NF_LANE_INDEX, period_x)) +
                           row_hash);
  worley_place(row.h, jitter, planar, &row.x, &row.y, &row.z);
  return row;
}

// The feature point of the cell at (i, j, k) from the point's cell, relative to the point's cell
// corner, and the cell's hash: from the row's table where the lanes' corners fit it, else hashed
// a lane.
NF_INLINE nf_lu worley_feature(uint row_hash, nf_lane_table table, const worley_row* row,
                               nf_li cell_x, int i, int j, int k, int period_x, float jitter,
                               int planar, nf_lf* x, nf_lf* y, nf_lf* z) {
  nf_lu h;
  nf_lf px, py, pz;
#if NF_LANES == 16
  if (table.fits) {
    nf_lu at = NF_LANE_AS_UINT(table.index + i);
    h = NF_LANE_PICK(uint, row->h, at);
    px = NF_LANE_PICK(float, row->x, at);
    py = NF_LANE_PICK(float, row->y, at);
    pz = NF_LANE_PICK(float, row->z, at);
  } else
#endif
  {
    h = nf_lane_hash_u32(NF_LANE_AS_UINT(nf_lane_wrap(cell_x + i, period_x)) + row_hash);
    worley_place(h, jitter, planar, &px, &py, &pz);
  }
  *x = (float)i + px;
  *y = (float)j + py;
  *z = (float)k + pz;
  return h;
}

// The 3D noise, or with `planar` the 2D one computed on the lattice plane z = 0.
NF_INLINE nf_lf worley_lanes(nf_li cell_x, int cell_y, int cell_z, nf_lf fx, float fy, float fz,
                             uint seed, int period_x, int period_y, int period_z, int output,
                             int metric, float exponent, float jitter, float smoothness, int planar,
                             nf_lf* gx, nf_lf* gy, nf_lf* gz) {
  const nf_lf zero = (nf_lf)(0.0f);
  const uint seed_hash = nf_hash_u32(seed);
  nf_lf f1 = (nf_lf)(INFINITY), f2 = f1, smooth = zero;
  nf_lf g1x = zero, g1y = zero, g1z = zero, g2x = zero, g2y = zero, g2z = zero;
  nf_lf near_x = zero, near_y = zero, near_z = zero, sgx = zero, sgy = zero, sgz = zero;
  nf_lu h1 = (nf_lu)(0u);
  const int needs_f2 = output == WORLEY_F2 || output == WORLEY_F2_MINUS_F1 ||
                       (output == WORLEY_EDGE && metric != WORLEY_EUCLIDEAN);
  nf_li active = (nf_li)(NF_LANE_TRUE);
  // Euclidean distances are compared squared and rooted once at the end (a root a cell cost
  // 6-12%): the root is monotonic, so the same features win, and (2 dx) / (2 r) is dx / r
  // exactly. Not for smooth-f1, which sums a function of every distance.
  const int rooted_late = metric == WORLEY_EUCLIDEAN && output != WORLEY_SMOOTH_F1;
  const int cell_metric = rooted_late ? WORLEY_EUCLIDEAN_SQUARED : metric;
  // Rings 0..4 reach every feature that can be nearest or second nearest at jitter 1 for every
  // metric (the farthest: manhattan f2 <= 4 in 3D, and ring 4 lies at least 3 away).
  for (int ring = 0; ring <= 4; ++ring) {
    if (ring > 1) {
      float bound = (float)(ring - 1);
      if (cell_metric == WORLEY_EUCLIDEAN_SQUARED) bound *= bound;
      active &= (bound > worley_needed(output, needs_f2, f1, f2, smoothness)) == 0;
      if (!NF_LANE_ANY(active)) break;
    }
    int depth = planar ? 0 : ring;
    const nf_lane_table table = nf_lane_table_for(cell_x, ring, ring);
    for (int k = -depth; k <= depth; ++k) {
      for (int j = -ring; j <= ring; ++j) {
        // A lane takes nothing from a row of cells whose features all lie beyond what it
        // needs, and the row is skipped when no lane takes from it: the lanes share y and z,
        // so the row's bound is one scalar. Not in the plane, where rows are 3 cells and the
        // test cost more than it saved (docs/performance.md).
        nf_li takes = active;
        if (!planar) {
          const float row_bound =
              worley_bound_with(worley_bound_with(0.0f, worley_axis_gap(j, fy), cell_metric),
                                worley_axis_gap(k, fz), cell_metric);
          takes &= row_bound < worley_needed(output, needs_f2, f1, f2, smoothness);
          if (!NF_LANE_ANY(takes)) continue;
        }
        uint row_hash = worley_row_hash(cell_y, cell_z, j, k, period_y, period_z, seed_hash);
        worley_row row;
        if (table.fits) row = worley_row_table(row_hash, table, period_x, jitter, planar);
        for (int i = -ring; i <= ring; ++i) {
          if (max(abs(i), max(abs(j), abs(k))) != ring) continue;
          nf_lf x, y, z, dgx, dgy, dgz;
          nf_lu h = worley_feature(row_hash, table, &row, cell_x, i, j, k, period_x, jitter, planar,
                                   &x, &y, &z);
          nf_lf d =
              worley_distance(fx - x, fy - y, fz - z, cell_metric, exponent, &dgx, &dgy, &dgz);
          if (output == WORLEY_SMOOTH_F1) {
            // Log-sum-exp relative to the nearest distance so far: each weight is at most 1 and
            // the nearest's is 1, so the sum neither underflows to 0 (+inf at s = 0.005) nor
            // overflows; the sums so far are rescaled when a nearer feature comes.
            nf_li nearer = takes & (d < f1);
            nf_lf reference = NF_LANE_SELECT(f1, d, nearer);
            nf_lf rescale =
                NF_LANE_SELECT((nf_lf)(1.0f), exp((reference - f1) / smoothness), nearer);
            nf_lf w = NF_LANE_SELECT(zero, exp((reference - d) / smoothness), takes);
            smooth = smooth * rescale + w;
            sgx = sgx * rescale + w * dgx;
            sgy = sgy * rescale + w * dgy;
            sgz = sgz * rescale + w * dgz;
          }
          nf_li nearest = takes & (d < f1);
          nf_li second = takes & (nearest == 0) & (d < f2);
          f2 = NF_LANE_SELECT(NF_LANE_SELECT(f2, d, second), f1, nearest);
          g2x = NF_LANE_SELECT(NF_LANE_SELECT(g2x, dgx, second), g1x, nearest);
          g2y = NF_LANE_SELECT(NF_LANE_SELECT(g2y, dgy, second), g1y, nearest);
          g2z = NF_LANE_SELECT(NF_LANE_SELECT(g2z, dgz, second), g1z, nearest);
          f1 = NF_LANE_SELECT(f1, d, nearest);
          g1x = NF_LANE_SELECT(g1x, dgx, nearest);
          g1y = NF_LANE_SELECT(g1y, dgy, nearest);
          g1z = NF_LANE_SELECT(g1z, dgz, nearest);
          near_x = NF_LANE_SELECT(near_x, x, nearest);
          near_y = NF_LANE_SELECT(near_y, y, nearest);
          near_z = NF_LANE_SELECT(near_z, z, nearest);
          h1 = NF_LANE_SELECT(h1, h, nearest);
        }
      }
    }
  }
  if (rooted_late) {
    f1 = sqrt(f1);
    f2 = sqrt(f2);
    nf_li positive1 = f1 > 0.0f, positive2 = f2 > 0.0f;
    g1x = NF_LANE_SELECT(zero, g1x / (2.0f * f1), positive1);
    g1y = NF_LANE_SELECT(zero, g1y / (2.0f * f1), positive1);
    g1z = NF_LANE_SELECT(zero, g1z / (2.0f * f1), positive1);
    g2x = NF_LANE_SELECT(zero, g2x / (2.0f * f2), positive2);
    g2y = NF_LANE_SELECT(zero, g2y / (2.0f * f2), positive2);
    g2z = NF_LANE_SELECT(zero, g2z / (2.0f * f2), positive2);
  }
  if (output == WORLEY_F1) {
    *gx = g1x;
    *gy = g1y;
    *gz = g1z;
    return f1;
  }
  if (output == WORLEY_F2) {
    *gx = g2x;
    *gy = g2y;
    *gz = g2z;
    return f2;
  }
  if (output == WORLEY_F2_MINUS_F1) {
    *gx = g2x - g1x;
    *gy = g2y - g1y;
    *gz = g2z - g1z;
    return f2 - f1;
  }
  if (output == WORLEY_CELL_ID) {
    *gx = *gy = *gz = zero;
    return nf_lane_hash_to_signed(nf_lane_hash_u32(h1 ^ 0x9e3779b9u));
  }
  if (output == WORLEY_SMOOTH_F1) {
    *gx = sgx / smooth;  // smooth >= 1: the nearest feature's weight
    *gy = sgy / smooth;
    *gz = sgz / smooth;
    return f1 - smoothness * log(smooth);
  }
  // edge
  if (metric != WORLEY_EUCLIDEAN) {
    *gx = 0.5f * (g2x - g1x);
    *gy = 0.5f * (g2y - g1y);
    *gz = 0.5f * (g2z - g1z);
    return 0.5f * (f2 - f1);
  }
  nf_lf edge = (nf_lf)(INFINITY);
  *gx = *gy = *gz = zero;
  // The nearest border is a bisector of the nearest feature and one within 2 f1 + 2 of it.
  const nf_lane_table table = nf_lane_table_for(cell_x, 2, 2);
  for (int k = planar ? 0 : -2; k <= (planar ? 0 : 2); ++k) {
    for (int j = -2; j <= 2; ++j) {
      uint row_hash = worley_row_hash(cell_y, cell_z, j, k, period_y, period_z, seed_hash);
      worley_row row;
      if (table.fits) row = worley_row_table(row_hash, table, period_x, jitter, planar);
      for (int i = -2; i <= 2; ++i) {
        nf_lf x, y, z;
        worley_feature(row_hash, table, &row, cell_x, i, j, k, period_x, jitter, planar, &x, &y,
                       &z);
        nf_lf abx = x - near_x, aby = y - near_y, abz = z - near_z;
        nf_lf length2 = abx * abx + aby * aby + abz * abz;
        nf_lf inverse = rsqrt(length2);
        nf_lf nx = abx * inverse, ny = aby * inverse, nz = abz * inverse;
        nf_lf distance = (0.5f * (near_x + x) - fx) * nx + (0.5f * (near_y + y) - fy) * ny +
                         (0.5f * (near_z + z) - fz) * nz;
        // length2 ~ 0: the nearest feature itself
        nf_li nearer = (length2 >= 1e-12f) & (distance < edge);
        edge = NF_LANE_SELECT(edge, distance, nearer);
        *gx = NF_LANE_SELECT(*gx, -nx, nearer);
        *gy = NF_LANE_SELECT(*gy, -ny, nearer);
        *gz = NF_LANE_SELECT(*gz, -nz, nearer);
      }
    }
  }
  return edge;
}

NF_INLINE nf_lf worley2_lanes(nf_li cell_x, int cell_y, nf_lf x, float y, uint seed, int period_x,
                              int period_y, int output, int metric, float exponent, float jitter,
                              float smoothness, nf_lf* gx, nf_lf* gy) {
  nf_lf gz;
  return worley_lanes(cell_x, cell_y, 0, x, y, 0.5f, seed, period_x, period_y, 0, output, metric,
                      exponent, jitter, smoothness, 1, gx, gy, &gz);
}

NF_INLINE nf_lf worley3_lanes(nf_li cell_x, int cell_y, int cell_z, nf_lf x, float y, float z,
                              uint seed, int period_x, int period_y, int period_z, int output,
                              int metric, float exponent, float jitter, float smoothness, nf_lf* gx,
                              nf_lf* gy, nf_lf* gz) {
  return worley_lanes(cell_x, cell_y, cell_z, x, y, z, seed, period_x, period_y, period_z, output,
                      metric, exponent, jitter, smoothness, 0, gx, gy, gz);
}

#if NF_LANES == 1
NF_INLINE float worley2(int2 cell, float2 frac, uint seed, int2 period, int output, int metric,
                        float exponent, float jitter, float smoothness, float2* gradient) {
  float gx, gy;
  float value = worley2_lanes(cell.x, cell.y, frac.x, frac.y, seed, period.x, period.y, output,
                              metric, exponent, jitter, smoothness, &gx, &gy);
  *gradient = (float2)(gx, gy);
  return value;
}

NF_INLINE float worley3(int3 cell, float3 frac, uint seed, int3 period, int output, int metric,
                        float exponent, float jitter, float smoothness, float3* gradient) {
  float gx, gy, gz;
  float value =
      worley3_lanes(cell.x, cell.y, cell.z, frac.x, frac.y, frac.z, seed, period.x, period.y,
                    period.z, output, metric, exponent, jitter, smoothness, &gx, &gy, &gz);
  *gradient = (float3)(gx, gy, gz);
  return value;
}
#endif  // NF_LANES == 1
