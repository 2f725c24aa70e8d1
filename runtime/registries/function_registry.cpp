// SPDX-License-Identifier: Apache-2.0
// THE table of explicit functions. Adding one: its function in kernels/function/functions.cl,
// one entry here, a check in tests/pattern/composition_test.cpp, a line in docs/patterns.md.
#include "noisefarm/function_registry.h"

#include <vector>

namespace noisefarm {

Span<const FunctionInfo> functionRegistry() {
  static const std::vector<FunctionInfo> kRegistry = {
      {"identity",
       "x: a linear ramp along x (shading shows [-2, 2])",
       "nf_function_identity",
       {-2.0f, 2.0f}},
      {"x",
       "x, as the modulating form names it: the same as identity",
       "nf_function_identity",
       {-2.0f, 2.0f}},
      {"ramp",
       "x - floor(x): a sawtooth from 0 to 1 in every unit",
       "nf_function_ramp",
       {0.0f, 1.0f}},
      {"sine", "sin(2 pi x): a wave a unit", "nf_function_sine", {-1.0f, 1.0f}},
      {"rings",
       "sin(2 pi sqrt(x^2 + y^2)): rings about the origin",
       "nf_function_rings",
       {-1.0f, 1.0f}},
      {"radial-xz",
       "sqrt(x^2 + z^2): the distance from the y axis (wood) (shading shows [0, 4])",
       "nf_function_radial_xz",
       {0.0f, 4.0f}},
      {"sin-x", "sin(x) (wood grain, marble bands)", "nf_function_sin_x", {-1.0f, 1.0f}},
      {"abs-sin-x", "|sin(x)| (marble veins)", "nf_function_abs_sin_x", {0.0f, 1.0f}},
  };
  return kRegistry;
}

const FunctionInfo* findFunction(std::string_view name) {
  for (const FunctionInfo& function : functionRegistry()) {
    if (function.name == name) return &function;
  }
  return nullptr;
}

}  // namespace noisefarm
