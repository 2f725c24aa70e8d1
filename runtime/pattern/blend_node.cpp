// SPDX-License-Identifier: Apache-2.0
// Blend nodes: two child nodes mixed by a constant weight, (1 - w) a + w b (a pattern of one
// noise fading into another, or a material over a noise).
#include <fmt/format.h>

#include <algorithm>

#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::floatLiteral;
using detail::SourceWriter;

std::vector<KeySpec> blendKeys() {
  return {
      keys::number("weight", 0.5, 0.0, 1.0, "w: how much of [.b] the blend is, (1 - w) a + w b")};
}

// (1 - w) of one range plus w of another: where a convex combination of the two lies.
Range blended(Range a, Range b, double weight) {
  auto mix = [&](float x, float y) { return static_cast<float>((1 - weight) * x + weight * y); };
  return {mix(a.min, b.min), mix(a.max, b.max)};
}

class BlendNodes final : public OneTypeNodeType {
 public:
  BlendNodes() : OneTypeNodeType("blend") {}
  std::vector<KeySpec> keys(const std::string&) const override { return blendKeys(); }
  std::vector<ChildSlot> childSlots(const std::string&, const std::string&) const override {
    return {{"a", "fbm"}, {"b", "turbulence"}};
  }
  void read(PatternNode& node, const std::string&, std::map<std::string, Value>& values,
            const NodeReading&) const override {
    node.params["weight"] = values.at("weight");
  }
  Range range(const PatternNode& node, double footprint) const override {
    return blended(node.children[0].range(footprint), node.children[1].range(footprint),
                   weight(node));
  }
  Range displayRange(const PatternNode& node, double footprint) const override {
    return blended(node.children[0].displayRange(footprint),
                   node.children[1].displayRange(footprint), weight(node));
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    const std::string a = writer.node(node.children[0]);
    const std::string b = writer.node(node.children[1]);
    std::string name = writer.newFunctionName();
    writer.include("pattern/blend.h");
    writer.define(fmt::format("// {}: {} blended into {} by {}\n", node.path, a, b, weight(node)));
    writer.define(
        fmt::format("NF_BLEND_NODE({}, {}, {}, {})\n", name, a, b, floatLiteral(weight(node))));
    return name;
  }

 private:
  static double weight(const PatternNode& node) {
    return std::get<double>(node.params.at("weight"));
  }
};

}  // namespace

const NodeType& blendNodeType() {
  static const BlendNodes kType;
  return kType;
}

}  // namespace noisefarm
