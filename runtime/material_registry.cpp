// THE table of materials. Adding one: its function in kernels/material/materials.cl, one entry
// here, a check in tests/pattern/composition_test.cpp, a section in docs/patterns.md.
#include "noisefarm/material_registry.h"

namespace noisefarm {

std::span<const MaterialInfo> materialRegistry() {
  static const std::vector<MaterialInfo> kRegistry = {
      {.name = "marble",
       .summary = "sin(2 pi bands y + strength t): the lecture's sin(y) source plus turbulence",
       .function = "nf_material_marble",
       .child = "turbulence",
       .child_default = "turbulence",
       .params = {{.name = "bands",
                   .type = ValueType::kNumber,
                   .default_value = 0.5,
                   .summary = "bands per unit of y",
                   .min = 0.0,
                   .max = 1000.0},
                  {.name = "strength",
                   .type = ValueType::kNumber,
                   .default_value = 5.0,
                   .summary = "how far the turbulence bends the bands (2: light, 10: strong)",
                   .min = 0.0,
                   .max = 1000.0}},
       .range = {-1.0f, 1.0f},
       .ramp = "marble"},
      {.name = "wood",
       .summary = "sin(2 pi rings r + grain t), r the distance from the trunk (the y axis)",
       .function = "nf_material_wood",
       .child = "fractal",
       .child_default = "fbm",
       .params = {{.name = "rings",
                   .type = ValueType::kNumber,
                   .default_value = 3.0,
                   .summary = "rings per unit of radius",
                   .min = 0.0,
                   .max = 1000.0},
                  {.name = "grain",
                   .type = ValueType::kNumber,
                   .default_value = 1.5,
                   .summary = "how far the Brownian grain displaces the rings",
                   .min = 0.0,
                   .max = 1000.0}},
       .range = {-1.0f, 1.0f},
       .ramp = "wood"},
      {.name = "clouds",
       .summary = "clamp((t - (1 - 2 coverage)) density, 0, 1): a fractal thresholded to sky",
       .function = "nf_material_clouds",
       .child = "fractal",
       .child_default = "fbm",
       .params = {{.name = "coverage",
                   .type = ValueType::kNumber,
                   .default_value = 0.5,
                   .summary = "how much of the sky is cloud: 0 clear, 1 overcast",
                   .min = 0.0,
                   .max = 1.0},
                  {.name = "density",
                   .type = ValueType::kNumber,
                   .default_value = 2.0,
                   .summary = "how sharply clouds rise from the sky",
                   .min = 0.01,
                   .max = 1000.0}},
       .range = {0.0f, 1.0f},
       .ramp = "clouds"},
  };
  return kRegistry;
}

const MaterialInfo* findMaterial(std::string_view name) {
  for (const MaterialInfo& material : materialRegistry()) {
    if (material.name == name) return &material;
  }
  return nullptr;
}

}  // namespace noisefarm
