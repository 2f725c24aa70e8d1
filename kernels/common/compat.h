// SPDX-License-Identifier: Apache-2.0
// Lets the plain-C headers under kernels/common compile both as OpenCL C and as host C++.
#ifndef NF_COMMON_COMPAT_H
#define NF_COMMON_COMPAT_H

#ifdef __OPENCL_C_VERSION__
// PoCL 3.1 keeps plain `inline` helpers as calls, which stops it vectorising the work-item loop.
#define NF_INLINE inline __attribute__((always_inline))
typedef int4 nf_int4;
typedef float4 nf_float4;
// Scalar floor for the hot paths: PoCL's library floor() is a branchy call, clang's builtin
// one rounding instruction (value and perlin noise 13-20% faster; docs/performance.md). Measure
// before using it elsewhere: in common/point.h it made 8-octave fBm 6x slower.
// fmax and clamp where a noise's value passes through them: a comparison of that value (fmax,
// clamp or a select) kept the whole kernel scalar (the fire material: 3x slower); clang's
// builtins are IEEE maxNum/minNum as intrinsics, without a comparison, which PoCL widens.
// Programs over vector lanes (common/lanes.h) take OpenCL's own, which are vector functions.
#if defined(__clang__) && (!defined(NF_LANES) || NF_LANES == 1)
#define NF_FLOOR(x) __builtin_floorf(x)
#define NF_FMAX(a, b) __builtin_fmaxf(a, b)
#define NF_CLAMP(x, lo, hi) __builtin_fminf(__builtin_fmaxf(x, lo), hi)
#else
#define NF_FLOOR(x) floor(x)
#define NF_FMAX(a, b) fmax(a, b)
#define NF_CLAMP(x, lo, hi) clamp(x, lo, hi)
#endif
// sin and cos on CPUs: PoCL's library sin keeps the kernel scalar, while clang's builtin widens
// to one call of the C library's sinf per lane (as accurate: marble 3.6-3.9x faster). Not on GPUs,
// where the builtin may lower to a fast hardware sine of lesser accuracy.
#if defined(__clang__) && (defined(__x86_64__) || defined(__aarch64__))
#define NF_SIN(x) __builtin_sinf(x)
#define NF_COS(x) __builtin_cosf(x)
#else
#define NF_SIN(x) sin(x)
#define NF_COS(x) cos(x)
#endif
#else
#include <CL/cl_platform.h>
#define NF_INLINE inline
typedef cl_int4 nf_int4;
typedef cl_float4 nf_float4;
#endif

#endif  // NF_COMMON_COMPAT_H
