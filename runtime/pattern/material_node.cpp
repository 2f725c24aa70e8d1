// SPDX-License-Identifier: Apache-2.0
// Material nodes (marble, wood, clouds, fire): a registry material's shaping of its child,
// fire's flow (the child's drift, blended into a loop) and its mask.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "noisefarm/error.h"
#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::clLiteral;
using detail::FixedScale;
using detail::fixedScale;
using detail::floatLiteral;
using detail::ImagePlacement;
using detail::SourceWriter;

// Fire's mask: read when its base is "mask", spanning its width with its bottom edge centred
// on its origin.
ImageSpec readMask(const std::map<std::string, Value>& values, const NodeReading& reading) {
  const auto& mask = std::get<std::string>(values.at("mask"));
  const bool wanted = std::get<std::string>(values.at("base")) == "mask";
  if (wanted == mask.empty()) {
    throw reading.place.error(
        "mask", wanted ? "base = \"mask\" burns a mask image: give its file, e.g. mask = "
                         "\"logo.png\""
                       : "a mask is read only with base = \"mask\"");
  }
  ImageSpec spec;
  if (!wanted) return spec;
  spec.data = std::make_shared<const InputImage>(readInputImage(
      reading.folder / mask, ImageChannel::kLuminance, reading.max_pixels, reading.place, "mask"));
  const double width = std::get<double>(values.at("width"));
  const std::array<double, 4> origin = axesOf(values.at("origin"), 0.0);
  spec.size = {width, width * spec.data->height / spec.data->width};
  spec.center = {origin[0], origin[1] + 0.5 * spec.size[1]};
  return spec;
}

}  // namespace

std::string writeFlow(const std::string& field, const MaterialFlow& flow, const std::string& path,
                      SourceWriter& writer) {
  std::string name = writer.newFunctionName();
  writer.include("pattern/flow.h");
  std::array<std::string, 4> wholes, lows, scales, drifts;
  for (int axis = 0; axis < 4; ++axis) {
    const FixedScale scale = fixedScale(flow.scale[axis]);
    wholes[axis] = scale.whole;
    lows[axis] = scale.low;
    scales[axis] = scale.scale;
    drifts[axis] = floatLiteral(flow.scale[axis] * flow.drift[axis]);
  }
  writer.define(
      fmt::format("// {}: {} moving at {} a second{}\n", path, field, fmt::join(drifts, ", "),
                  flow.loop > 0 ? fmt::format(", looping every {} frames", flow.loop) : ""));
  const std::string arguments =
      fmt::format("{}, {}, (uint4)({}), (uint4)({}), (float4)({}), (float4)({})", name, field,
                  fmt::join(wholes, ", "), fmt::join(lows, ", "), fmt::join(scales, ", "),
                  fmt::join(drifts, ", "));
  writer.define(flow.loop > 0 ? fmt::format("NF_FLOW_NODE({}, {}.0f)\n", arguments, flow.loop)
                              : fmt::format("NF_DRIFT_NODE({})\n", arguments));
  return name;
}

namespace {

// Fire rising from the mask's profile (kernels/material/materials.cl).
std::string writeFireMask(const PatternNode& node, const std::string& child, SourceWriter& writer) {
  const InputImage& data = *node.image.data;
  const ImagePlacement at = writer.placement(node.image);
  std::string name = writer.newFunctionName();
  constexpr int kTaps = 32;
  const double step = std::get<double>(node.params.at("height")) / kTaps;
  writer.define(fmt::format(
      // The path escaped: a newline in a file name would end the comment.
      "// {}: fire from the mask '{}' ({} x {})\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "  float4 gt;\n"
      "  float t = {}(cell, frac, &gt, ctx);\n"
      "{}"
      "  float4 ds;\n"
      "  float s = nf_fire_mask_profile({}, p, {}, {}, {}, {}, &ds);\n"
      "  return nf_material_fire_mask(s, ds, t, gt, {}, gradient);\n"
      "}}\n",
      node.path, printable(data.path), data.width, data.height, name, child, at.point, at.texels,
      at.su, at.sv, kTaps, floatLiteral(step),
      floatLiteral(std::get<double>(node.params.at("strength")))));
  return name;
}

std::string writeMaterial(const PatternNode& node, SourceWriter& writer) {
  const MaterialInfo& info = *node.material;
  std::string child;
  if (info.flow) {
    const MaterialFlow flow = info.flow(node.params);
    child = writeFlow(writer.scaledChild(node.children[0], std::max(flow.scale[0], flow.scale[1])),
                      flow, node.path, writer);
  } else {
    child = writer.node(node.children[0]);
  }
  writer.include("common/point.h");
  writer.include("material/materials.cl");
  if (node.image.data != nullptr) return writeFireMask(node, child, writer);
  std::string name = writer.newFunctionName();
  std::string params;
  for (std::size_t i = 0; i < info.shape_params; ++i) {
    const KeySpec& key = info.params[i];
    Value value = node.params.at(key.name);
    // Vectors as long as the kernel's parameter: missing axes 0.
    if (auto* list = std::get_if<std::vector<double>>(&value)) list->resize(key.max_length);
    params += ", " + clLiteral(key, value);
  }
  writer.define(fmt::format(
      "// {}: {} of {}\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "  float4 gt;\n"
      "  float t = {}(cell, frac, &gt, ctx);\n"
      "  return {}(nf_point_float(cell, frac), t, gt{}, gradient);\n"
      "}}\n",
      node.path, info.name, child, name, child, info.function, params));
  return name;
}

class MaterialNodes final : public NodeType {
 public:
  std::vector<std::string> names() const override {
    std::vector<std::string> names;
    for (const MaterialInfo& material : materialRegistry()) names.push_back(material.name);
    return names;
  }
  const std::string& name(const PatternNode& node) const override { return node.material->name; }
  std::vector<KeySpec> keys(const std::string& type) const override {
    return findMaterial(type)->params;
  }
  std::vector<ChildSlot> childSlots(const std::string& type, const std::string&) const override {
    const MaterialInfo& material = *findMaterial(type);
    return {{material.child, material.child_default, material.child_basis}};
  }
  void read(PatternNode& node, const std::string& type, std::map<std::string, Value>& values,
            const NodeReading& reading) const override {
    node.material = findMaterial(type);
    for (const KeySpec& key : node.material->params) node.params[key.name] = values.at(key.name);
    if (values.contains("mask")) node.image = readMask(values, reading);
  }
  // A looping flow blends three copies of its field (kernels/pattern/flow.h).
  double childEvaluations(const PatternNode& node, std::size_t /*child*/) const override {
    const MaterialInfo& material = *node.material;
    return material.flow && material.flow(node.params).loop > 0 ? 3 : 1;
  }
  Range range(const PatternNode& node, double) const override { return node.material->range; }
  std::vector<PatternKeys> schema() const override {
    std::vector<PatternKeys> sections;
    for (const MaterialInfo& material : materialRegistry()) {
      sections.push_back({typeKeysTitle(*this, material.name), material.params});
    }
    return sections;
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeMaterial(node, writer);
  }
};

}  // namespace

const NodeType& materialNodeType() {
  static const MaterialNodes kType;
  return kType;
}

}  // namespace noisefarm
