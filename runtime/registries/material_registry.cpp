// SPDX-License-Identifier: Apache-2.0
// THE table of materials. Adding one: its function in kernels/material/materials.cl, one entry
// here, a check in tests/pattern/composition_test.cpp, a section in docs/patterns.md.
#include "noisefarm/material_registry.h"

namespace noisefarm {
namespace {

KeySpec loopKey() {
  return {.name = "loop",
          .type = ValueType::kInteger,
          .default_value = std::int64_t{0},
          .summary =
              "frames after which the animation repeats exactly (frame loop is frame 0); "
              "0: it never repeats",
          .min = 0,
          .max = 1e6};
}

KeySpec evolutionKey(double default_value) {
  return {.name = "evolution",
          .type = ValueType::kNumber,
          .default_value = default_value,
          .summary = "how fast the field changes shape: noise-space units a second along z",
          .min = 0.0,
          .max = 100.0};
}

double number(const std::map<std::string, Value>& params, const std::string& key) {
  return std::get<double>(params.at(key));
}

std::vector<double> list(const std::map<std::string, Value>& params, const std::string& key) {
  return std::get<std::vector<double>>(params.at(key));
}

int loopOf(const std::map<std::string, Value>& params) {
  return static_cast<int>(std::get<std::int64_t>(params.at("loop")));
}

}  // namespace

Span<const MaterialInfo> materialRegistry() {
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
       .shape_params = 2,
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
       .shape_params = 2,
       .range = {-1.0f, 1.0f},
       .ramp = "wood"},
      {.name = "clouds",
       .summary = "clamp((t - (1 - 2 coverage)) / softness, 0, 1): a fractal thresholded to "
                  "sky, drifting with the wind",
       .function = "nf_material_clouds",
       .child = "fractal",
       .child_default = "fbm",
       .params = {{.name = "coverage",
                   .type = ValueType::kNumber,
                   .default_value = 0.5,
                   .summary = "how much of the sky is cloud: 0 clear, 1 overcast",
                   .min = 0.0,
                   .max = 1.0},
                  {.name = "softness",
                   .type = ValueType::kNumber,
                   .default_value = 0.5,
                   .summary = "how gradually clouds rise from the sky: the span of the fractal "
                              "from clear to opaque",
                   .min = 0.001,
                   .max = 100.0},
                  {.name = "wind",
                   .type = ValueType::kNumberList,
                   .default_value = std::vector<double>{0, 0},
                   .summary = "how the clouds drift: noise-space units a second along x and y",
                   .min = -100.0,
                   .max = 100.0,
                   .max_length = 2},
                  evolutionKey(0.0),
                  loopKey()},
       .shape_params = 2,
       .flow =
           [](const std::map<std::string, Value>& params) {
             std::vector<double> wind = list(params, "wind");
             wind.resize(2);
             return MaterialFlow{.drift = {wind[0], wind[1], number(params, "evolution"), 0},
                                 .loop = loopOf(params)};
           },
       .range = {0.0f, 1.0f},
       .ramp = "clouds",
       .background = {{0.05, 0.18, 0.55}, {0.45, 0.62, 0.85}}},
      {.name = "fire",
       .summary = "flames over (x, y, time): rising, evolving turbulence carving a flame "
                  "profile that narrows and fades with height",
       .function = "nf_material_fire",
       .child = "turbulence",
       .child_default = "turbulence",
       .child_basis = "simplex",
       .params = {{.name = "base",
                   .type = ValueType::kString,
                   .default_value = std::string("line"),
                   .summary = "what burns: a row of flames along x, a single flame, or the "
                              "light of a mask image",
                   .choices = {"line", "point", "mask"}},
                  {.name = "origin",
                   .type = ValueType::kNumberList,
                   .default_value = std::vector<double>{0, -1},
                   .summary = "the noise-space point of the base's centre",
                   .min = -1e6,
                   .max = 1e6,
                   .max_length = 2},
                  {.name = "width",
                   .type = ValueType::kNumber,
                   .default_value = 3.0,
                   .summary = "the base's width in noise-space units",
                   .min = 0.01,
                   .max = 1e6},
                  {.name = "height",
                   .type = ValueType::kNumber,
                   .default_value = 1.6,
                   .summary = "how high the flames reach above the base, noise-space units",
                   .min = 0.01,
                   .max = 1e6},
                  {.name = "strength",
                   .type = ValueType::kNumber,
                   .default_value = 1.2,
                   .summary = "how deeply the turbulence carves the flame into tongues",
                   .min = 0.0,
                   .max = 100.0},
                  {.name = "mask",
                   .type = ValueType::kString,
                   .default_value = std::string(),
                   .summary = "base = \"mask\": the PNG or OpenEXR whose light (luminance) "
                              "burns, relative to the job file's folder; it spans `width`, its "
                              "bottom edge centred on `origin`"},
                  {.name = "scale",
                   .type = ValueType::kNumberList,
                   .default_value = std::vector<double>{2.5, 1.5},
                   .summary = "the turbulence's scale along x and y (y below x stretches it "
                              "upward)",
                   .min = 1.0 / 64,
                   .max = 64.0,
                   .max_length = 2},
                  {.name = "speed",
                   .type = ValueType::kNumber,
                   .default_value = 1.2,
                   .summary = "how fast the turbulence rises: noise-space units a second",
                   .min = -100.0,
                   .max = 100.0},
                  evolutionKey(0.8),
                  loopKey()},
       .shape_params = 5,
       .flow =
           [](const std::map<std::string, Value>& params) {
             std::vector<double> scale = list(params, "scale");
             scale.resize(2, scale.empty() ? 1.0 : scale.back());
             return MaterialFlow{
                 .scale = {scale[0], scale[1], 1, 1},
                 .drift = {0, number(params, "speed"), number(params, "evolution"), 0},
                 .loop = loopOf(params)};
           },
       .range = {0.0f, 1.0f},
       .ramp = "fire"},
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
