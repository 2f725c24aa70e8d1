// White noise: one independent uniform value in [-1, 1] per lattice cell, 1D to 4D.
//
// value(cell) = nf_hash_to_signed(nf_hashN(cell, seed)). Piecewise constant over each cell (so
// its gradient is 0), and at frequency f a frame shows f cells per frame width. Range [-1, 1],
// mean 0, variance 1/3. Tileable: the cell is wrapped by the period first.
#include "common/hash.h"
#include "common/lattice.h"

NF_INLINE float white1(int cell, float frac, uint seed, int period, float* gradient) {
  (void)frac;
  *gradient = 0.0f;
  return nf_hash_to_signed(nf_hash1(nf_wrap(cell, period), seed));
}

NF_INLINE float white2(int2 cell, float2 frac, uint seed, int2 period, float2* gradient) {
  (void)frac;
  *gradient = (float2)(0.0f);
  return nf_hash_to_signed(nf_hash2(nf_corner2(cell, 0, period), seed));
}

NF_INLINE float white3(int3 cell, float3 frac, uint seed, int3 period, float3* gradient) {
  (void)frac;
  *gradient = (float3)(0.0f);
  return nf_hash_to_signed(nf_hash3(nf_corner3(cell, 0, period), seed));
}

NF_INLINE float white4(int4 cell, float4 frac, uint seed, int4 period, float4* gradient) {
  (void)frac;
  *gradient = (float4)(0.0f);
  return nf_hash_to_signed(nf_hash4(nf_corner4(cell, 0, period), seed));
}
