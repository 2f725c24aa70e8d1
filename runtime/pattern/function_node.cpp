// SPDX-License-Identifier: Apache-2.0
// Function nodes: an explicit function of position (kernels/function/functions.cl).
#include <fmt/format.h>

#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::SourceWriter;

std::string writeFunction(const FunctionInfo& info, SourceWriter& writer) {
  std::string name = writer.newFunctionName();
  writer.include("common/point.h");
  writer.include("function/functions.cl");
  writer.define(fmt::format(
      "// the function {}\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "  return {}(nf_point_float(cell, frac), gradient);\n"
      "}}\n",
      info.name, name, info.function));
  return name;
}

class FunctionNodes final : public NodeType {
 public:
  std::vector<std::string> names() const override {
    std::vector<std::string> names;
    for (const FunctionInfo& function : functionRegistry()) names.push_back(function.name);
    return names;
  }
  const std::string& name(const PatternNode& node) const override { return node.function->name; }
  std::vector<KeySpec> keys(const std::string&) const override { return {}; }
  void read(PatternNode& node, const std::string& type, std::map<std::string, Value>&,
            const NodeReading&) const override {
    node.function = findFunction(type);
  }
  Range range(const PatternNode& node, double) const override { return node.function->range; }
  std::vector<PatternKeys> schema() const override { return {}; }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeFunction(*node.function, writer);
  }
};

}  // namespace

const NodeType& functionNodeType() {
  static const FunctionNodes kType;
  return kType;
}

}  // namespace noisefarm
