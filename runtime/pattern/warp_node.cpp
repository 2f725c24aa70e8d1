// SPDX-License-Identifier: Apache-2.0
// Warp nodes: a source node at a point moved by a displacement node, iterated.
#include <fmt/format.h>

#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::FixedScale;
using detail::fixedScale;
using detail::floatLiteral;
using detail::SourceWriter;

// The source at p_depth, p_(k+1) = p + strength t(scale p_k) (kernels/pattern/warp.h).
std::string writeWarp(const PatternNode& node, SourceWriter& writer) {
  const WarpSpec& spec = node.warp;
  const std::string source = writer.node(node.children[0]);
  const std::string displacement = writer.scaledChild(node.children[1], spec.scale);
  std::string name = writer.newFunctionName();
  writer.include("pattern/warp.h");
  const FixedScale scale = fixedScale(spec.scale);
  const std::array<double, 4>& beta = spec.strength;
  writer.define(fmt::format("// {}: {} warped by {}, depth {}\n", node.path, source, displacement,
                            spec.depth));
  writer.define(fmt::format("NF_WARP_NODE({}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {})\n", name,
                            source, displacement, spec.depth, node.dimensions(), scale.whole,
                            scale.low, scale.scale, floatLiteral(beta[0]), floatLiteral(beta[1]),
                            floatLiteral(beta[2]), floatLiteral(beta[3])));
  return name;
}

std::vector<KeySpec> warpKeys() {
  return {
      keys::numbers("strength", {0.5, 0.5, 0.5, 0.5}, -100.0, 100.0, 4,
                    "beta: how far the displacement moves the point, per axis (missing axes: 0)"),
      keys::number("scale", 1.0, 1.0 / 16, 16.0, "gamma: the displacement is t(scale p)"),
      keys::integer("depth", 1, 1, 4, "times the warp is applied: 2 is f(p + t(p + t(p)))"),
  };
}

class WarpNodes final : public OneTypeNodeType {
 public:
  WarpNodes() : OneTypeNodeType("warp") {}
  std::vector<KeySpec> keys(const std::string&) const override { return warpKeys(); }
  std::vector<ChildSlot> childSlots(const std::string&, const std::string&) const override {
    return {{"source", "sine"}, {"displacement", "turbulence"}};
  }
  void read(PatternNode& node, const std::string&, std::map<std::string, Value>& values,
            const NodeReading&) const override {
    node.warp.strength = axesOf(values.at("strength"), 0.0);
    node.warp.scale = std::get<double>(values.at("scale"));
    node.warp.depth = static_cast<int>(std::get<std::int64_t>(values.at("depth")));
  }
  double childEvaluations(const PatternNode& node, std::size_t child) const override {
    return child == 0 ? 1.0
                      : double(node.warp.depth) * node.dimensions();  // kernels/pattern/warp.h
  }
  Range range(const PatternNode& node, double footprint) const override {
    return node.children.front().range(footprint);
  }
  Range displayRange(const PatternNode& node, double footprint) const override {
    return node.children.front().displayRange(footprint);
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeWarp(node, writer);
  }
};

}  // namespace

const NodeType& warpNodeType() {
  static const WarpNodes kType;
  return kType;
}

}  // namespace noisefarm
