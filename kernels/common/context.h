// SPDX-License-Identifier: Apache-2.0
// What every node of a generated pattern reads besides its point: the frame (for nodes that
// animate their children themselves) and the pattern's input images.
#ifndef NF_COMMON_CONTEXT_H
#define NF_COMMON_CONTEXT_H

typedef struct {
  __global const float* images;  // every input image's texels, one after another
  float frame;                   // the frame number (exact up to 2^24): loops count frames
  float fps;                     // frames a second
} nf_context;

// Seconds since frame 0.
NF_INLINE float nf_time(nf_context context) { return context.frame / context.fps; }

#endif  // NF_COMMON_CONTEXT_H
