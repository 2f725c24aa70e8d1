// SPDX-License-Identifier: Apache-2.0
// The registry of noise types: each noise is an OpenCL function registered once, and this table
// is what the CLI, job validation, program generation, tests, benchmarks and docs read.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/range.h"
#include "noisefarm/schema.h"
#include "noisefarm/span.h"

namespace noisefarm {

struct NoiseInfo {
  std::string name;             // stable name used in jobs and `sample`, e.g. "perlin-improved"
  std::string summary;          // one line for --help and docs
  std::string source;           // kernel file under kernels/, e.g. "noise/perlin_improved.cl"
  std::string function;         // OpenCL function prefix; the N-dimensional one is <function><N>
  std::vector<int> dimensions;  // supported dimensions, ascending
  // The range for a dimension and parameters (every parameter present, defaults filled in).
  std::function<Range(int dimensions, const std::map<std::string, Value>& params)> range;
  // Where almost all values lie, when that is far inside `range` (noises that are sums of a
  // random number of terms): what shading maps onto black..white. Empty: `range`.
  std::function<Range(int dimensions, const std::map<std::string, Value>& params)> display_range;
  // The function takes `__constant uchar* perm`: the seeded permutation, twice, then its values
  // mod 12 (permutationTable in pattern.h).
  bool uses_permutation = false;
  // The function takes `__constant floatN* gradients`: 256 seeded unit vectors (N = dimensions).
  bool uses_gradients = false;
  // The function takes `intN period` and repeats with it: f(x + period) = f(x).
  bool tileable = true;
  // The noise is smooth inside each cell of the integer lattice, so finite differences within a
  // cell check its gradient; simplex noise (cells are simplices) and lattice convolution (its
  // filter's pieces meet on spheres) check theirs in their own tests.
  bool lattice_cells = true;
  // Dimensions N whose kernel also has <function><N>_lanes, written over lanes
  // (kernels/common/lanes.h): the cell and fraction axis by axis, the seed, the permutation
  // when it uses one, the period's axes when tileable, the parameters, then the gradient's axes
  // (nf_lf*). Patterns made of lane forms render several pixels a work-item on CPUs
  // (patternLanes in pattern.h).
  std::vector<int> lane_dimensions;
  // Lane vectors a work-item evaluates where the pattern is this noise alone (1 or 2): a second
  // vector shares the item's work on the axes lanes share (perlin's line tables) and costs
  // registers (value and worley ran 5-12% slower with 2; docs/performance.md).
  int lane_vectors = 1;
  std::vector<KeySpec> params;  // noise-specific parameters, appended to the call in order
  // Checks what the keys' own ranges cannot (a kernel's shape): throws `place`'s JobError of
  // the key. Empty: nothing more to check.
  std::function<void(const std::map<std::string, Value>& params, const KeyPlace& place)> check;
  // Whole-image noises only (white noise filtered, integrated or transformed as a whole frame,
  // on the frame's pixel lattice): the name of the stage that computes a frame's passes
  // (render/stages/stage_list.cpp). Such a noise has no point-by-point form, so `function`,
  // `sample` and `period` do not apply to it.
  std::string stage;
  // Whole-image noises only: whether as a child, a field laid over noise space, it repeats
  // across its edges without seams (those made by FFTs, whose frames tile, and convolution's,
  // whose white noise then repeats with the field); the others' fields are mirrored there.
  bool field_tiles = false;

  bool wholeImage() const { return !stage.empty(); }

  bool supports(int dims) const;
  std::string dimensionsText() const;  // "1, 2, 3, 4"
};

Span<const NoiseInfo> noiseRegistry();

// The entry named `name`, or nullptr.
const NoiseInfo* findNoise(std::string_view name);

// "white | perlin-improved": the names, for error messages and help.
std::string noiseNamesText();

}  // namespace noisefarm
