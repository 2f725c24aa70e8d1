// SPDX-License-Identifier: Apache-2.0
// The pattern tree read from [pattern] and its child tables: each node's keys, children and
// settings decided by its type's kind (pattern/node_type.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "job/toml_values.h"
#include "noisefarm/pattern.h"

namespace noisefarm::detail {

// One table of the pattern tree as resolved, for the canonical text.
struct NodeTable {
  std::string path;
  std::vector<KeySpec> keys;
  Resolved values;
};

// Builds the pattern tree from [pattern] and its child tables, depth first, each node's keys
// decided by its type.
class PatternReader {
 public:
  PatternReader(std::string source_name, std::filesystem::path folder, std::int64_t max_pixels,
                std::vector<NodeTable>& tables)
      : source_(std::move(source_name)),
        folder_(std::move(folder)),
        max_pixels_(max_pixels),
        tables_(tables) {}

  // The node at `path` from `table` (null: absent, every key its default): its type
  // `default_type` and its seed `parent_seed` unless the table says, the root's keys beside its
  // type's those of `root_keys`. Adds each table read to the reader's tables.
  PatternNode read(const TomlValue* table, const std::string& path, const TableSpec& root_keys,
                   std::int64_t parent_seed, int dimensions,
                   const std::string& default_type = kDefaultBasis,
                   const std::string& default_basis = "");

  // The first noise in the tree, depth first, defaults included: what the default dimensions
  // follow. Null when the tree has none (explicit functions only).
  static const NoiseInfo* leafNoise(const TomlValue* table, const std::string& default_type,
                                    const std::string& default_basis = "");

 private:
  std::string source_;
  std::filesystem::path folder_;  // what input images' paths are relative to
  std::int64_t max_pixels_;       // of an input image
  std::vector<NodeTable>& tables_;
};

// Gives images without a size the frame's width (`frame_width` noise-space units) and their own
// aspect, and whole-image noises below the root their fields over the frame's extent: width x
// height texels (the frame's pixels) unless their field_width says.
// Throws JobError (naming `source`) for a field of more than `max_pixels` texels.
void placeImages(PatternNode& node, double frame_width, int width, int height,
                 std::int64_t max_pixels, const std::string& source);

}  // namespace noisefarm::detail
