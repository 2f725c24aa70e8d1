// The registry of named materials (kernels/material/materials.cl): a formula of position and of
// one child field, with parameters and defaults that make it look right.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/noise_registry.h"
#include "noisefarm/schema.h"

namespace noisefarm {

struct MaterialInfo {
  std::string name;             // stable name used in jobs, e.g. "marble"
  std::string summary;          // one line for docs
  std::string function;         // its OpenCL function, e.g. "nf_material_marble"
  std::string child;            // its child table's name, e.g. "turbulence"
  std::string child_default;    // the type that child defaults to
  std::vector<KeySpec> params;  // at most three numbers, passed to the function in order
  Range range;
  std::string ramp;  // the built-in ramp a job whose pattern is the material defaults to
};

std::span<const MaterialInfo> materialRegistry();

// The entry named `name`, or nullptr.
const MaterialInfo* findMaterial(std::string_view name);

}  // namespace noisefarm
