// Worley (cellular, Voronoi) noise (S. Worley, "A Cellular Texture Basis Function", SIGGRAPH
// 1996), 2D and 3D, with its gradient.
//
// One feature point per lattice cell, at cell + 0.5 + jitter (u - 0.5), u uniform in [0, 1)^N
// from the cell's hash. Outputs (the registry's order): f1 and f2, the distances to the nearest
// and second-nearest feature; f2-f1; cell-id, a stable random value in [-1, 1] of the nearest
// feature's cell; edge, the distance to the nearest Voronoi border (the bisector of the nearest
// feature and another, exact for the euclidean metric; (f2 - f1) / 2 for the others);
// smooth-f1 = -s log sum exp(-d_i / s), a smooth minimum. Metrics: euclidean,
// euclidean-squared, manhattan, chebyshev, minkowski with exponent p.
// Exact at any jitter: cells are visited ring by ring around the point's cell, and a ring is
// skipped once its nearest possible distance (ring - 1, as every metric is at least the
// Chebyshev distance) exceeds the second-nearest distance found. Tileable (cells wrap; feature
// positions do not, so the pattern stays continuous).
#include "common/hash.h"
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

// A distance between two points that differ by d, and its gradient with respect to the point.
NF_INLINE float worley_distance3(float3 d, int metric, float p, float3* gradient) {
  float3 a = fabs(d), s = sign(d);
  if (metric == WORLEY_EUCLIDEAN_SQUARED) {
    *gradient = 2.0f * d;
    return dot(d, d);
  }
  if (metric == WORLEY_MANHATTAN) {
    *gradient = s;
    return a.x + a.y + a.z;
  }
  if (metric == WORLEY_CHEBYSHEV) {
    float m = fmax(a.x, fmax(a.y, a.z));
    *gradient = a.x == m   ? (float3)(s.x, 0.0f, 0.0f)
                : a.y == m ? (float3)(0.0f, s.y, 0.0f)
                           : (float3)(0.0f, 0.0f, s.z);
    return m;
  }
  if (metric == WORLEY_MINKOWSKI) {
    float3 ap = pow(a, (float3)(p));
    float sum = ap.x + ap.y + ap.z;
    if (sum <= 0.0f) {
      *gradient = (float3)(0.0f);
      return 0.0f;
    }
    float r = pow(sum, 1.0f / p);
    // d/dx (sum)^(1/p) = (sum)^(1/p - 1) |x|^(p - 1) sign(x)
    *gradient = r / sum * ap / fmax(a, (float3)(1e-30f)) * s;
    return r;
  }
  float r = length(d);
  *gradient = r > 0.0f ? d / r : (float3)(0.0f);
  return r;
}

// The feature point of the cell at `offset` from the point's cell, relative to the point's
// cell corner, and the cell's hash. In the plane (2D noise) its z is the cell's middle, as is
// the point's.
NF_INLINE float3 worley_feature(int3 cell, int3 offset, int3 period, uint seed, float jitter,
                                int planar, uint* hash) {
  uint h = nf_hash3(nf_wrap3(cell + offset, period), seed);
  *hash = h;
  uint last;
  float3 u = nf_hash_to_unit3(h, &last);
  if (planar) u.z = 0.5f;
  return convert_float3(offset) + 0.5f + jitter * (u - 0.5f);
}

// The 3D noise, or with `planar` the 2D one computed on the lattice plane z = 0.
NF_INLINE float worley(int3 cell, float3 frac, uint seed, int3 period, int output, int metric,
                       float exponent, float jitter, float smoothness, int planar,
                       float3* gradient) {
  float f1 = INFINITY, f2 = INFINITY, smooth = 0.0f;
  float3 g1 = (float3)(0.0f), g2 = (float3)(0.0f), x1 = (float3)(0.0f), x2 = (float3)(0.0f);
  float3 smooth_gradient = (float3)(0.0f);
  uint h1 = 0u;
  // Rings 0..4 reach every feature that can be nearest or second nearest at jitter 1 for every
  // metric (the farthest: manhattan f2 <= 4 in 3D, and ring 4 lies at least 3 away).
  for (int ring = 0; ring <= 4; ++ring) {
    float bound = (float)(ring - 1);
    if (metric == WORLEY_EUCLIDEAN_SQUARED) bound *= bound;
    if (ring > 1 && bound > f2 && (output != WORLEY_SMOOTH_F1 || bound > f1 + 20.0f * smoothness))
      break;
    int depth = planar ? 0 : ring;
    for (int k = -depth; k <= depth; ++k) {
      for (int j = -ring; j <= ring; ++j) {
        for (int i = -ring; i <= ring; ++i) {
          if (max(abs(i), max(abs(j), abs(k))) != ring) continue;
          uint h;
          float3 x = worley_feature(cell, (int3)(i, j, k), period, seed, jitter, planar, &h);
          float3 g;
          float d = worley_distance3(frac - x, metric, exponent, &g);
          if (output == WORLEY_SMOOTH_F1) {
            float w = exp(-d / smoothness);
            smooth += w;
            smooth_gradient += w * g;
          }
          if (d < f1) {
            f2 = f1, g2 = g1, x2 = x1;
            f1 = d, g1 = g, x1 = x, h1 = h;
          } else if (d < f2) {
            f2 = d, g2 = g, x2 = x;
          }
        }
      }
    }
  }
  if (output == WORLEY_F1) {
    *gradient = g1;
    return f1;
  }
  if (output == WORLEY_F2) {
    *gradient = g2;
    return f2;
  }
  if (output == WORLEY_F2_MINUS_F1) {
    *gradient = g2 - g1;
    return f2 - f1;
  }
  if (output == WORLEY_CELL_ID) {
    *gradient = (float3)(0.0f);
    return nf_hash_to_signed(nf_hash_u32(h1 ^ 0x9e3779b9u));
  }
  if (output == WORLEY_SMOOTH_F1) {
    *gradient = smooth_gradient / smooth;
    return -smoothness * log(smooth);
  }
  // edge
  if (metric != WORLEY_EUCLIDEAN) {
    *gradient = 0.5f * (g2 - g1);
    return 0.5f * (f2 - f1);
  }
  float edge = INFINITY;
  float3 edge_gradient = (float3)(0.0f);
  // The nearest border is a bisector of the nearest feature and one within 2 f1 + 2 of it.
  for (int k = planar ? 0 : -2; k <= (planar ? 0 : 2); ++k) {
    for (int j = -2; j <= 2; ++j) {
      for (int i = -2; i <= 2; ++i) {
        uint h;
        float3 x = worley_feature(cell, (int3)(i, j, k), period, seed, jitter, planar, &h);
        float3 ab = x - x1;
        float length2 = dot(ab, ab);
        if (length2 < 1e-12f) continue;  // the nearest feature itself
        float3 n = ab * rsqrt(length2);
        float distance = dot(0.5f * (x1 + x) - frac, n);
        if (distance < edge) {
          edge = distance;
          edge_gradient = -n;
        }
      }
    }
  }
  *gradient = edge_gradient;
  return edge;
}

NF_INLINE float worley2(int2 cell, float2 frac, uint seed, int2 period, int output, int metric,
                        float exponent, float jitter, float smoothness, float2* gradient) {
  float3 g;
  float value = worley((int3)(cell, 0), (float3)(frac, 0.5f), seed, (int3)(period, 0), output,
                       metric, exponent, jitter, smoothness, 1, &g);
  *gradient = g.xy;
  return value;
}

NF_INLINE float worley3(int3 cell, float3 frac, uint seed, int3 period, int output, int metric,
                        float exponent, float jitter, float smoothness, float3* gradient) {
  return worley(cell, frac, seed, period, output, metric, exponent, jitter, smoothness, 0,
                gradient);
}
