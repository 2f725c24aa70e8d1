// Warp nodes: a source node at a point moved by a displacement node, iterated.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::FixedScale;
using detail::fixedScale;
using detail::floatLiteral;
using detail::SourceWriter;

// p_(k+1) = p + strength t(scale p_k), each axis of t the displacement at its own offset; the
// Jacobian J of p_depth is carried as rows, so the gradient is J^T grad source.
std::string writeWarp(const PatternNode& node, SourceWriter& writer) {
  const WarpSpec& spec = node.warp;
  const std::string source = writer.node(node.children[0]);
  const std::string displacement = writer.scaledChild(node.children[1], spec.scale);
  std::string name = writer.newFunctionName();
  writer.include("common/point.h");
  const FixedScale scale = fixedScale(spec.scale);
  const int dims = node.dimensions();
  std::string body;
  body += "  int4 c = cell;\n  float4 f = frac;\n";
  body +=
      "  float4 r0 = (float4)(1.0f, 0.0f, 0.0f, 0.0f), r1 = (float4)(0.0f, 1.0f, 0.0f, 0.0f),"
      " r2 = (float4)(0.0f, 0.0f, 1.0f, 0.0f), r3 = (float4)(0.0f, 0.0f, 0.0f, 1.0f);\n";
  const std::array<double, 4>& beta = spec.strength;
  for (int k = 0; k < spec.depth; ++k) {
    body += "  {\n";
    body += fmt::format(
        "    int4 sc;\n"
        "    float4 sf = nf_scale_point(c, f, (uint4)({}), (uint4)({}), (float4)({}), (int4)(0), "
        "(float4)(0.0f), &sc);\n"
        "    float4 t = (float4)(0.0f), g0 = (float4)(0.0f), g1 = (float4)(0.0f), "
        "g2 = (float4)(0.0f), g3 = (float4)(0.0f);\n",
        scale.whole, scale.low, scale.scale);
    for (int axis = 0; axis < dims; ++axis) {
      body += fmt::format("    t.s{0} = {1}(sc + (int4)({2}), sf, &g{0}, ctx);\n", axis,
                          displacement, 1000 * (axis + 1));
    }
    // Row a of J_(k+1) = e_a + strength_a scale (grad t_a . J_k).
    body += fmt::format(
        "    float4 n0 = (float4)(1.0f, 0.0f, 0.0f, 0.0f) + {0} * {4} * (g0.x * r0 + g0.y * r1 "
        "+ g0.z * r2 + g0.w * r3);\n"
        "    float4 n1 = (float4)(0.0f, 1.0f, 0.0f, 0.0f) + {1} * {4} * (g1.x * r0 + g1.y * r1 "
        "+ g1.z * r2 + g1.w * r3);\n"
        "    float4 n2 = (float4)(0.0f, 0.0f, 1.0f, 0.0f) + {2} * {4} * (g2.x * r0 + g2.y * r1 "
        "+ g2.z * r2 + g2.w * r3);\n"
        "    float4 n3 = (float4)(0.0f, 0.0f, 0.0f, 1.0f) + {3} * {4} * (g3.x * r0 + g3.y * r1 "
        "+ g3.z * r2 + g3.w * r3);\n"
        "    r0 = n0; r1 = n1; r2 = n2; r3 = n3;\n"
        "    f = nf_displace_point(cell, frac, (float4)({0}, {1}, {2}, {3}) * t, &c);\n"
        "  }}\n",
        floatLiteral(beta[0]), floatLiteral(beta[1]), floatLiteral(beta[2]), floatLiteral(beta[3]),
        floatLiteral(spec.scale));
  }
  writer.define(fmt::format(
      "// {}: {} warped by {}, depth {}\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "{}"
      "  float4 gs;\n"
      "  float v = {}(c, f, &gs, ctx);\n"
      "  *gradient = gs.x * r0 + gs.y * r1 + gs.z * r2 + gs.w * r3;\n"
      "  return v;\n"
      "}}\n",
      node.path, source, displacement, spec.depth, name, body, source));
  return name;
}

std::vector<KeySpec> warpKeys() {
  return {
      {.name = "strength",
       .type = ValueType::kNumberList,
       .default_value = std::vector<double>{0.5, 0.5, 0.5, 0.5},
       .summary = "beta: how far the displacement moves the point, per axis (missing axes: 0)",
       .min = -100.0,
       .max = 100.0,
       .max_length = 4},
      {.name = "scale",
       .type = ValueType::kNumber,
       .default_value = 1.0,
       .summary = "gamma: the displacement is t(scale p)",
       .min = 1.0 / 16,
       .max = 16.0},
      {.name = "depth",
       .type = ValueType::kInteger,
       .default_value = std::int64_t{1},
       .summary = "times the warp is applied: 2 is f(p + t(p + t(p)))",
       .min = 1,
       .max = 4},
  };
}

class WarpNodes final : public NodeType {
 public:
  std::vector<std::string> names() const override { return {"warp"}; }
  const std::string& name(const PatternNode&) const override {
    static const std::string kName = "warp";
    return kName;
  }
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
  Range range(const PatternNode& node, double footprint) const override {
    return node.children.front().range(footprint);
  }
  Range displayRange(const PatternNode& node, double footprint) const override {
    return node.children.front().displayRange(footprint);
  }
  std::vector<PatternKeys> schema() const override {
    return {{"[pattern] keys of type = \"warp\"" + childTablesText(childSlots("warp", "")),
             warpKeys()}};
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
