// SPDX-License-Identifier: Apache-2.0
// The registry of explicit functions of position (kernels/function/functions.cl): pattern nodes
// of their own, the sources of warps, and the f of the modulating form.
#pragma once

#include <string>
#include <string_view>

#include "noisefarm/range.h"
#include "noisefarm/span.h"

namespace noisefarm {

struct FunctionInfo {
  std::string name;      // stable name used in jobs, e.g. "radial-xz"
  std::string summary;   // one line for docs
  std::string function;  // its OpenCL function, e.g. "nf_function_radial_xz"
  Range range;           // of its values, or (unbounded ones) what shading shows
};

Span<const FunctionInfo> functionRegistry();

// The entry named `name`, or nullptr.
const FunctionInfo* findFunction(std::string_view name);

}  // namespace noisefarm
