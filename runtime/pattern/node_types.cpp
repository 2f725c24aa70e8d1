// SPDX-License-Identifier: Apache-2.0
// THE list of node kinds: a job's `type` finds its kind here, and what lists every kind (the
// schema, `type`'s allowed values, the docs) lists them in this order.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "pattern/node_type.h"

namespace noisefarm {

// Each defined in its own file, <kind>_node.cpp.
const NodeType& noiseNodeType();
const NodeType& fractalNodeType();
const NodeType& functionNodeType();
const NodeType& materialNodeType();
const NodeType& warpNodeType();
const NodeType& modulateNodeType();
const NodeType& blendNodeType();
const NodeType& imageNodeType();

std::span<const NodeType* const> nodeTypes() {
  static const NodeType* const kTypes[] = {
      &noiseNodeType(), &fractalNodeType(),  &functionNodeType(), &materialNodeType(),
      &warpNodeType(),  &modulateNodeType(), &blendNodeType(),    &imageNodeType(),
  };
  return kTypes;
}

const NodeType* findNodeType(std::string_view type) {
  for (const NodeType* kind : nodeTypes()) {
    const std::vector<std::string> names = kind->names();
    if (std::find(names.begin(), names.end(), type) != names.end()) return kind;
  }
  return nullptr;
}

std::string childTablesText(const std::vector<ChildSlot>& slots) {
  std::vector<std::string> tables;
  tables.reserve(slots.size());
  for (const ChildSlot& slot : slots) {
    tables.push_back(fmt::format("[pattern.{}] (default {})", slot.name, slot.default_type));
  }
  if (tables.empty()) return "";
  return fmt::format(": child table{} {}", tables.size() > 1 ? "s" : "",
                     fmt::join(tables, " and "));
}

std::string typeKeysTitle(const NodeType& kind, const std::string& type) {
  return fmt::format("[pattern] keys of type = \"{}\"{}", type,
                     childTablesText(kind.childSlots(type, "")));
}

std::vector<PatternKeys> OneTypeNodeType::schema() const {
  return {{typeKeysTitle(*this, type_), keys(type_)}};
}

std::array<double, 4> axesOf(const Value& value, double fill) {
  std::array<double, 4> result;
  result.fill(fill);
  const auto& list = std::get<std::vector<double>>(value);
  std::copy(list.begin(), list.end(), result.begin());
  return result;
}

}  // namespace noisefarm
