// SPDX-License-Identifier: Apache-2.0
// Reading the pattern tree: a node's table against its type's keys, then its children, then
// the node from its kind.
#include "job/pattern_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "noisefarm/error.h"
#include "pattern/node_type.h"

namespace noisefarm::detail {

PatternNode PatternReader::read(const TomlValue* table, const std::string& path,
                                const TableSpec& root_keys, std::int64_t parent_seed,
                                int dimensions, const std::string& default_type,
                                const std::string& default_basis) {
  const bool root = path == "pattern";
  const KeySpec& type_key = *root_keys.find("type");
  auto where = [&](const std::string& key) {
    return table != nullptr && table->contains(key) ? whereOf(table->at(key)) : source_;
  };
  std::string type = default_type;
  if (table != nullptr && table->contains("type")) {
    type = std::get<std::string>(convert(type_key, table->at("type"), path + ".type"));
  } else if (root) {
    throw JobError(source_, "pattern.type",
                   fmt::format("missing; must be {}", type_key.allowedText()));
  }

  // The table's keys: type and seed (defaulting to the parent's), the root's own, the type's.
  TableSpec spec{path, "", {type_key, *root_keys.find("seed")}};
  spec.keys[0].required = root;
  spec.keys[0].default_value = type;
  spec.keys[1].default_value = parent_seed;
  const NodeType& kind = *findNodeType(type);
  const std::vector<KeySpec> own = kind.keys(type);
  if (root) {
    // A key of the type's own (a material's loop) stands for the root's of that name.
    for (const KeySpec& key : root_keys.keys) {
      const bool taken = std::any_of(own.begin(), own.end(),
                                     [&](const KeySpec& mine) { return mine.name == key.name; });
      if (key.name != "type" && key.name != "seed" && !taken) spec.keys.push_back(key);
    }
  }
  spec.keys.insert(spec.keys.end(), own.begin(), own.end());
  const std::vector<ChildSlot> slots = kind.childSlots(type, default_basis);
  std::vector<std::string> children;
  children.reserve(slots.size());
  for (const ChildSlot& slot : slots) children.push_back(slot.name);
  Resolved values = resolveTable(spec, table, source_, children);
  if (root) dimensions = static_cast<int>(std::get<std::int64_t>(values.at("dimensions")));
  const auto seed = std::get<std::int64_t>(values.at("seed"));

  PatternNode node;
  node.path = path;
  node.kind = &kind;
  node.dims = dimensions;
  const std::size_t table_index = tables_.size();
  tables_.push_back({path, spec.keys, {}});
  for (const ChildSlot& slot : slots) {
    const std::string child_path = path + "." + slot.name;
    const TomlValue* child =
        table != nullptr && table->contains(slot.name) ? &table->at(slot.name) : nullptr;
    node.children.push_back(read(child, child_path, root_keys, seed, dimensions, slot.default_type,
                                 slot.default_basis));
  }
  kind.read(node, type, values,
            {.path = path,
             .place = {.prefix = path + ".", .where = where},
             .type_where = where(root ? "dimensions" : "type"),
             .dimensions = dimensions,
             .seed = static_cast<std::uint32_t>(seed),
             .folder = folder_,
             .max_pixels = max_pixels_});
  tables_[table_index].values = std::move(values);
  return node;
}

const NoiseInfo* PatternReader::leafNoise(const TomlValue* table, const std::string& default_type,
                                          const std::string& default_basis) {
  std::string type = default_type;
  if (table != nullptr && table->contains("type") && table->at("type").is_string()) {
    type = table->at("type").as_string().str;
  }
  if (const NoiseInfo* noise = findNoise(type)) return noise;
  // A type no kind has is reported when the tree is read.
  for (const ChildSlot& slot : childSlots(type, default_basis)) {
    const TomlValue* child =
        table != nullptr && table->contains(slot.name) && table->at(slot.name).is_table()
            ? &table->at(slot.name)
            : nullptr;
    if (const NoiseInfo* noise = leafNoise(child, slot.default_type, slot.default_basis)) {
      return noise;
    }
  }
  return nullptr;
}

void placeImages(PatternNode& node, double frame_width, int width, int height,
                 std::int64_t max_pixels, const std::string& source) {
  for (PatternNode& child : node.children) {
    placeImages(child, frame_width, width, height, max_pixels, source);
  }
  if (node.wholeImage() && node.path != "pattern") {
    // A child whole-image noise: its field, the frame's pixel lattice laid over the frame's
    // noise-space extent, centred on the origin. Its texels are computed on the device.
    auto field = std::make_shared<InputImage>();
    field->path = node.noise.noise->name + " noise's field";
    field->width = node.noise.field_width > 0 ? node.noise.field_width : width;
    field->height = node.noise.field_width > 0
                        ? std::max(1, static_cast<int>(std::lround(
                                          static_cast<double>(field->width) * height / width)))
                        : height;
    if (std::int64_t{field->width} * field->height > max_pixels) {
      throw JobError(source, node.path + ".field_width",
                     fmt::format("a field of {} x {} texels, more than the {} a frame may have "
                                 "(--max-pixels)",
                                 field->width, field->height, max_pixels));
    }
    node.image.data = std::move(field);
    node.image.edge =
        node.noise.noise->field_tiles ? ImageSpec::Edge::kRepeat : ImageSpec::Edge::kMirror;
    node.image.size = {frame_width, frame_width * height / width};
    return;
  }
  if (node.image.data == nullptr) return;
  std::array<double, 2>& size = node.image.size;
  if (size[0] == 0) size[0] = frame_width;
  if (size[1] == 0) size[1] = size[0] * node.image.data->height / node.image.data->width;
}

}  // namespace noisefarm::detail
