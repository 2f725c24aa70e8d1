// SPDX-License-Identifier: Apache-2.0
// The registry of named materials (kernels/material/materials.cl): a formula of position and of
// one child field, with parameters and defaults that make it look right.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/range.h"
#include "noisefarm/schema.h"
#include "noisefarm/span.h"

namespace noisefarm {

// How an animated material moves its child field: the child is evaluated at
// scale * (p - drift t), p the material's point and t seconds, and with `loop` > 0 it repeats
// every `loop` frames (three phases of the drift blended, each restarting where its weight is
// zero: kernels/pattern/flow.h).
struct MaterialFlow {
  std::array<double, 4> scale{1, 1, 1, 1};
  std::array<double, 4> drift{};  // noise-space units a second, per axis
  int loop = 0;                   // frames; 0: no loop
};

struct MaterialInfo {
  std::string name;           // stable name used in jobs, e.g. "marble"
  std::string summary;        // one line for docs
  std::string function;       // its OpenCL function, e.g. "nf_material_marble"
  std::string child;          // its child table's name, e.g. "turbulence"
  std::string child_default;  // the type that child defaults to
  std::string child_basis;    // a fractal child's basis noise, when not the usual default
  // Its parameters: the first `shape_params` are the function's arguments, in order; the
  // others are read by `flow`.
  std::vector<KeySpec> params;
  std::size_t shape_params = 0;
  // Animated materials: how the child moves, from the parameters. Static ones: empty.
  std::function<MaterialFlow(const std::map<std::string, Value>&)> flow;
  Range range;
  std::string ramp;   // the built-in ramp a job whose pattern is the material defaults to
  Matrix background;  // and the background
};

Span<const MaterialInfo> materialRegistry();

// The entry named `name`, or nullptr.
const MaterialInfo* findMaterial(std::string_view name);

}  // namespace noisefarm
