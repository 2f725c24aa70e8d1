// SPDX-License-Identifier: Apache-2.0
// Modulate nodes: the modulating form f(alpha p + beta t(gamma p)) of an explicit function f
// and a turbulence node t.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::FixedScale;
using detail::fixedScale;
using detail::float4Literal;
using detail::SourceWriter;

// f(alpha p + beta t(gamma p)) (kernels/pattern/modulate.h).
std::string writeModulate(const PatternNode& node, SourceWriter& writer) {
  const ModulateSpec& spec = node.modulate;
  // A pixel spans gamma times more of the turbulence, along the frame's finer axis.
  const std::string turbulence =
      writer.scaledChild(node.children[0], std::max(spec.gamma[0], spec.gamma[1]));
  std::string name = writer.newFunctionName();
  writer.include("pattern/modulate.h");
  writer.include("function/functions.cl");
  std::array<std::string, 4> wholes, lows;
  for (std::size_t axis = 0; axis < 4; ++axis) {
    const FixedScale scale = fixedScale(spec.gamma[axis]);
    wholes[axis] = scale.whole;
    lows[axis] = scale.low;
  }
  writer.define(fmt::format("// {}: {} of alpha p + beta {}(gamma p)\n", node.path,
                            spec.function->name, turbulence));
  writer.define(fmt::format("NF_MODULATE_NODE({}, {}, {}, (uint4)({}), (uint4)({}), {}, {}, {})\n",
                            name, spec.function->function, turbulence, fmt::join(wholes, ", "),
                            fmt::join(lows, ", "), float4Literal(spec.gamma),
                            float4Literal(spec.alpha), float4Literal(spec.beta)));
  return name;
}

std::vector<KeySpec> modulateKeys() {
  std::vector<std::string> functions;
  for (const FunctionInfo& function : functionRegistry()) functions.push_back(function.name);
  return {
      keys::choice("function", "sin-x", functions, "f, of the modulated point"),
      keys::numbers("alpha", {1, 1, 1, 1}, -1e6, 1e6, 4,
                    "alpha: the point's scale per axis (missing axes: 0)"),
      keys::numbers("beta", {1, 0, 0, 0}, -1e6, 1e6, 4,
                    "beta: the turbulence's weight per axis (missing axes: 0)"),
      keys::numbers("gamma", {1, 1, 1, 1}, 1.0 / 16, 16.0, 4,
                    "gamma: the turbulence is t(gamma p), per axis (missing axes: 1)"),
  };
}

class ModulateNodes final : public OneTypeNodeType {
 public:
  ModulateNodes() : OneTypeNodeType("modulate") {}
  std::vector<KeySpec> keys(const std::string&) const override { return modulateKeys(); }
  std::vector<ChildSlot> childSlots(const std::string&, const std::string&) const override {
    return {{"turbulence", "turbulence"}};
  }
  void read(PatternNode& node, const std::string&, std::map<std::string, Value>& values,
            const NodeReading&) const override {
    node.modulate.function = findFunction(std::get<std::string>(values.at("function")));
    node.modulate.alpha = axesOf(values.at("alpha"), 0.0);
    node.modulate.beta = axesOf(values.at("beta"), 0.0);
    node.modulate.gamma = axesOf(values.at("gamma"), 1.0);
  }
  Range range(const PatternNode& node, double) const override {
    return node.modulate.function->range;
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeModulate(node, writer);
  }
};

}  // namespace

const NodeType& modulateNodeType() {
  static const ModulateNodes kType;
  return kType;
}

}  // namespace noisefarm
