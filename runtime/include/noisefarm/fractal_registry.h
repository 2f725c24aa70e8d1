// SPDX-License-Identifier: Apache-2.0
// The registry of fractals: each sums octaves of a basis noise (any pointwise noise) with one
// accumulator of kernels/fractal/fractal.cl; job validation, program generation, docs and tests
// read this table.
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

struct FractalInfo {
  std::string name;         // stable name used in jobs, e.g. "fbm"
  std::string summary;      // one line for --help and docs
  std::string accumulator;  // its function in kernels/fractal/fractal.cl, e.g. "fbm_octave"
  // Its own parameters beyond the keys every fractal has (fractalKeys), at most two, passed to
  // the accumulator in order.
  std::vector<KeySpec> params;
  // The range of the sum from the basis noise's range, the octaves' amplitudes and the
  // parameters (its own, filled in).
  std::function<Range(Range basis, Span<const double> amplitudes,
                      const std::map<std::string, Value>& params)>
      range;
  // What shading maps onto black..white, from the basis noise's display range; empty: range.
  std::function<Range(Range basis_display, Span<const double> amplitudes,
                      const std::map<std::string, Value>& params)>
      display_range;
};

Span<const FractalInfo> fractalRegistry();

// The entry named `name`, or nullptr.
const FractalInfo* findFractal(std::string_view name);

// The keys every fractal takes (octaves, lacunarity, gain, hurst, normalize), then its own; its
// seed (which seeds the octaves' offsets) is a key of every node.
std::vector<KeySpec> fractalKeys(const FractalInfo& fractal);

}  // namespace noisefarm
