// SPDX-License-Identifier: Apache-2.0
// Lane types: the code of a lane-capable noise is written once over nf_lf/nf_li/nf_lu (nf_ll for
// 64-bit integers), which a program built with -D NF_LANES=W (W = 2, 4, 8 or 16) makes W-wide
// vectors, one pixel a lane, and any other program plain scalars. PoCL's implicit
// vectorisation packs at most 8 work-items into a vector; explicit 16-lane vectors use all of
// AVX-512 (docs/performance.md, "Explicit lanes"). GPUs get W = 1: one pixel a work-item is
// what they want.
//
// The few places where scalar and vector OpenCL C differ are macros here: a comparison is 1 or 0
// on scalars and -1 or 0 on vectors, so conditions go through select() with a comparison, never
// through ?: or ~.
#ifndef NF_COMMON_LANES_H
#define NF_COMMON_LANES_H

#include "common/compat.h"

#ifndef NF_LANES
#define NF_LANES 1
#endif

#define NF_LANE_CAT_(a, b) a##b
#define NF_LANE_CAT(a, b) NF_LANE_CAT_(a, b)

#if NF_LANES == 1
typedef float nf_lf;
typedef int nf_li;
typedef uint nf_lu;
#define NF_LANE_FLOAT(x) ((float)(x))
#define NF_LANE_INT(x) ((int)(x))
#define NF_LANE_AS_UINT(x) ((uint)(x))
#define NF_LANE_AS_INT(x) ((int)(x))
#define NF_LANE_FLOOR(x) NF_FLOOR(x)
typedef long nf_ll;
#define NF_LANE_LONG(x) ((long)(x))
#else
typedef NF_LANE_CAT(float, NF_LANES) nf_lf;
typedef NF_LANE_CAT(int, NF_LANES) nf_li;
typedef NF_LANE_CAT(uint, NF_LANES) nf_lu;
typedef NF_LANE_CAT(long, NF_LANES) nf_ll;
#define NF_LANE_LONG(x) NF_LANE_CAT(convert_long, NF_LANES)(x)
#define NF_LANE_FLOAT(x) NF_LANE_CAT(convert_float, NF_LANES)(x)
#define NF_LANE_INT(x) NF_LANE_CAT(convert_int, NF_LANES)(x)
#define NF_LANE_AS_UINT(x) NF_LANE_CAT(as_uint, NF_LANES)(x)
#define NF_LANE_AS_INT(x) NF_LANE_CAT(as_int, NF_LANES)(x)
// PoCL's vector floor() is a call a lane; clang's elementwise builtin one rounding instruction.
#ifdef __clang__
#define NF_LANE_FLOOR(x) __builtin_elementwise_floor(x)
#else
#define NF_LANE_FLOOR(x) floor(x)
#endif
#endif

// Lane i's index i, and storing lanes to W consecutive floats.
#if NF_LANES == 1
#define NF_LANE_INDEX 0
#define NF_LANE_STORE(v, p) (*(p) = (v))
#else
#if NF_LANES == 2
#define NF_LANE_INDEX ((int2)(0, 1))
#elif NF_LANES == 4
#define NF_LANE_INDEX ((int4)(0, 1, 2, 3))
#elif NF_LANES == 8
#define NF_LANE_INDEX ((int8)(0, 1, 2, 3, 4, 5, 6, 7))
#elif NF_LANES == 16
#define NF_LANE_INDEX ((int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#else
#error "NF_LANES must be 1, 2, 4, 8 or 16"
#endif
// A vector store, which p must be aligned for: the renderer pads rows to whole work-groups of
// lanes, so every work-item's pixels start on a vector boundary (vstoreN, for any alignment, is
// split into 128-bit stores by PoCL: value 3D 5-15% slower).
#define NF_LANE_STORE(v, p) (*(__global nf_lf*)(p) = (v))
#endif

// Whether the comparison `mask` holds in any lane (a uniform branch), and a mask holding in all.
#if NF_LANES == 1
#define NF_LANE_ANY(mask) ((mask) != 0)
#define NF_LANE_TRUE 1
#else
// PoCL's any() reduces a lane at a time, with a branch each (about 45 instructions over 16
// lanes); clang's reduction is a compare into a mask register and one test.
#if defined(__has_builtin)
#if __has_builtin(__builtin_reduce_or)
#define NF_LANE_ANY(mask) (__builtin_reduce_or(mask) != 0)
#endif
#endif
#ifndef NF_LANE_ANY
#define NF_LANE_ANY(mask) any(mask)
#endif
#define NF_LANE_TRUE (-1)
#endif

// table[i] a lane, as `type` (a scalar type's name), built lane by lane. From memory that is W
// scalar loads (OpenCL C has no gather), which cost more than the rest of a noise (simplex 3D:
// 211 against 500 Msamples/s hashed): for the reference-exact tables alone (simplex at seed 0);
// the fast noises hash instead. From a 16-entry vector in registers, with 16 lanes, LLVM
// recognises this form as one permute (vpermps on AVX-512), where OpenCL's shuffle() compiles
// under PoCL 3.1 to code 5x slower than selects. `i` is evaluated once a lane: pass a variable.
#if NF_LANES == 1
#define NF_LANE_PICK(type, table, i) ((type)(table)[i])
#elif NF_LANES == 2
#define NF_LANE_PICK(type, table, i) ((type##2)((table)[(i).s0], (table)[(i).s1]))
#elif NF_LANES == 4
#define NF_LANE_PICK(type, table, i) \
  ((type##4)((table)[(i).s0], (table)[(i).s1], (table)[(i).s2], (table)[(i).s3]))
#elif NF_LANES == 8
#define NF_LANE_PICK(type, table, i)                                                              \
  ((type##8)((table)[(i).s0], (table)[(i).s1], (table)[(i).s2], (table)[(i).s3], (table)[(i).s4], \
             (table)[(i).s5], (table)[(i).s6], (table)[(i).s7]))
#else
#define NF_LANE_PICK(type, table, i)                                                               \
  ((type##16)((table)[(i).s0], (table)[(i).s1], (table)[(i).s2], (table)[(i).s3], (table)[(i).s4], \
              (table)[(i).s5], (table)[(i).s6], (table)[(i).s7], (table)[(i).s8], (table)[(i).s9], \
              (table)[(i).sa], (table)[(i).sb], (table)[(i).sc], (table)[(i).sd], (table)[(i).se], \
              (table)[(i).sf]))
#endif
#define NF_LANE_GATHER(table, i) NF_LANE_PICK(uint, table, i)

// A split point over lanes: the lattice cell and the fraction within it, axis by axis. The lanes
// are pixels of one row, which runs along noise-space x, and the nodes with a lane form scale
// each axis on its own: the lanes differ in x alone, and the other axes are scalars they share
// (their hashes, fades and dot products then cost one scalar per work-item, not one a lane).
typedef struct {
  nf_li cell_x;
  nf_lf frac_x;
  int cell_y, cell_z, cell_w;
  float frac_y, frac_z, frac_w;
} nf_lpoint;

// A helper that both the lanes and their shared axes use is written once, as define(name, W)
// with its types spelled NF_LANE_CAT(float, W) and so on (a constant as NF_LANE_SPLAT(float, W,
// x)), and made twice: `name` over lanes and `name##_uniform` in scalars (W empty: float, and
// OpenCL C's scalar convert_float, as_uint, select...). In a scalar program both are scalar.
#define NF_LANE_SPLAT(type, W, x) ((NF_LANE_CAT(type, W))(x))
#if NF_LANES == 1
#define NF_DEFINE_LANE_AND_UNIFORM(define, name) define(name, ) define(name##_uniform, )
#else
#define NF_DEFINE_LANE_AND_UNIFORM(define, name) define(name, NF_LANES) define(name##_uniform, )
#endif

// A table of lattice corners along x for the lanes, for noises whose corner values along a line
// of x are a hash of the corner's x and a scalar for the rest: where the lanes' cells, `before`
// corners below them and `after` above, all lie among the NF_LANES consecutive corners from
// `first` (at frequencies below about a cell a pixel), a line's values are computed once for
// those corners, lane l computing corner first + l, and each lane picks its corners' values from
// them (NF_LANE_PICK), instead of every lane computing each of its corners. Over 16 lanes alone,
// where a pick is one permute; `fits` is 0 elsewhere, and the same in every lane.
typedef struct {
  int fits;
  int first;
  nf_li index;  // cell - first: each lane's cell's place in the table
} nf_lane_table;

NF_INLINE nf_lane_table nf_lane_table_for(nf_li cell, int before, int after) {
  nf_lane_table table;
#if NF_LANES == 16
  table.first = cell.s0 - before;
  table.index = cell - table.first;
  table.fits = !NF_LANE_ANY((table.index < before) | (table.index > NF_LANES - 1 - after));
#else
  table.fits = 0;
  table.first = 0;
  table.index = cell;
#endif
  return table;
}

// b where the comparison `mask` holds, else a (OpenCL's select, named for the reader).
#define NF_LANE_SELECT(a, b, mask) select(a, b, mask)

// c modulo period, in [0, period); a period of 0 leaves c as it is (common/lattice.h's nf_wrap
// over lanes: the period is the same in every lane, and usually a literal 0).
NF_INLINE nf_li nf_lane_wrap(nf_li c, int period) {
  if (period <= 0) return c;
  nf_li m = c % period;
  return NF_LANE_SELECT(m, m + period, m < 0);
}

#endif  // NF_COMMON_LANES_H
