// Ken Perlin's improved noise (SIGGRAPH 2002, "Improving Noise"), 3D, exactly as his reference
// ImprovedNoise.java with the 2003 fix of grad(): quintic fade, the 12 cube-edge gradients picked
// by h & 15, and a 512-entry permutation (his published table for seed 0; a seeded shuffle of it
// otherwise). Range about [-1.04, 1.04]; exactly 0 at lattice points.
#include "common/interp.h"

NF_INLINE float perlin_improved_grad(uint h, float x, float y, float z) {
  h &= 15u;
  float u = h < 8u ? x : y;
  float v = h < 4u ? y : (h == 12u || h == 14u) ? x : z;
  return ((h & 1u) == 0u ? u : -u) + ((h & 2u) == 0u ? v : -v);
}

NF_INLINE float perlin_improved3(int3 cell, float3 frac, uint seed, __constant uchar* perm) {
  (void)seed;  // the seed selects `perm`
  uint X = (uint)cell.x & 255u, Y = (uint)cell.y & 255u, Z = (uint)cell.z & 255u;
  float x = frac.x, y = frac.y, z = frac.z;
  float u = nf_fade_quintic(x), v = nf_fade_quintic(y), w = nf_fade_quintic(z);
  uint A = perm[X] + Y, AA = perm[A] + Z, AB = perm[A + 1u] + Z;
  uint B = perm[X + 1u] + Y, BA = perm[B] + Z, BB = perm[B + 1u] + Z;
  return nf_lerp(
      w,
      nf_lerp(v,
              nf_lerp(u, perlin_improved_grad(perm[AA], x, y, z),
                      perlin_improved_grad(perm[BA], x - 1.0f, y, z)),
              nf_lerp(u, perlin_improved_grad(perm[AB], x, y - 1.0f, z),
                      perlin_improved_grad(perm[BB], x - 1.0f, y - 1.0f, z))),
      nf_lerp(v,
              nf_lerp(u, perlin_improved_grad(perm[AA + 1u], x, y, z - 1.0f),
                      perlin_improved_grad(perm[BA + 1u], x - 1.0f, y, z - 1.0f)),
              nf_lerp(u, perlin_improved_grad(perm[AB + 1u], x, y - 1.0f, z - 1.0f),
                      perlin_improved_grad(perm[BB + 1u], x - 1.0f, y - 1.0f, z - 1.0f))));
}
