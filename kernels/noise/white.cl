// White noise: one independent uniform value in [-1, 1] per lattice cell, 1D to 4D.
//
// value(cell) = nf_hash_to_signed(nf_hashN(cell, seed)). Piecewise constant over each cell, so
// at frequency f a frame shows f cells per frame width. Range [-1, 1], mean 0, variance 1/3.
#include "common/hash.h"

NF_INLINE float white1(int cell, float frac, uint seed) {
  (void)frac;
  return nf_hash_to_signed(nf_hash1(cell, seed));
}

NF_INLINE float white2(int2 cell, float2 frac, uint seed) {
  (void)frac;
  return nf_hash_to_signed(nf_hash2(cell, seed));
}

NF_INLINE float white3(int3 cell, float3 frac, uint seed) {
  (void)frac;
  return nf_hash_to_signed(nf_hash3(cell, seed));
}

NF_INLINE float white4(int4 cell, float4 frac, uint seed) {
  (void)frac;
  return nf_hash_to_signed(nf_hash4(cell, seed));
}
