// SPDX-License-Identifier: Apache-2.0
// One kind of pattern node (noise, fractal, function, warp, modulate, material, image): all the
// library knows of it beyond PatternNode's data, so that nothing else switches on a node's kind.
// A new kind is one file here with its NodeType, its kernel file, one line of node_types.cpp's
// list, a test and a section of docs/patterns.md (docs/architecture.md, "Adding a node kind").
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/pattern.h"

namespace noisefarm {

namespace detail {
class SourceWriter;
struct Affine;
}  // namespace detail

// What reading a node from its table needs beyond the table's values.
struct NodeReading {
  std::string path;        // the node's table, "pattern.noise", which errors name
  KeyPlace place;          // its keys' paths and where each was written
  std::string type_where;  // file:line of its type (the root's: of its dimensions)
  int dimensions = 3;      // the pattern's
  std::uint32_t seed = 0;
  std::filesystem::path folder;  // what input images' paths are relative to
  std::int64_t max_pixels = 0;   // of an input image
};

class NodeType {
 public:
  virtual ~NodeType() = default;

  // The `type` names the kind takes in a job ("warp"; a registry's names).
  virtual std::vector<std::string> names() const = 0;
  // The node's own `type`.
  virtual const std::string& name(const PatternNode& node) const = 0;
  // The keys of a node of `type` beside `type`, `seed` and the root's.
  virtual std::vector<KeySpec> keys(const std::string& type) const = 0;
  // Its child tables, in order, with the type each defaults to; a fractal default's basis is
  // `default_basis` when given (its parent's choice, as fire's simplex).
  virtual std::vector<ChildSlot> childSlots(const std::string& /*type*/,
                                            const std::string& /*default_basis*/) const {
    return {};
  }
  // Fills `node` of `type`, whose children are read, from its table's validated `values`
  // (defaults filled in; what it normalises it writes back, for the job's canonical text).
  // Throws JobError naming reading.path + "." + the key.
  virtual void read(PatternNode& node, const std::string& type,
                    std::map<std::string, Value>& values, const NodeReading& reading) const = 0;

  // The documented range of the node's values and the part shading maps onto black..white, for
  // a frame whose pixels span `footprint` noise-space units (which auto octaves follow).
  virtual Range range(const PatternNode& node, double footprint) const = 0;
  virtual Range displayRange(const PatternNode& node, double footprint) const {
    return range(node, footprint);
  }
  // Whether the node can be written over lanes (SourceWriter::lanes() > 1).
  virtual bool hasLaneForm(const PatternNode& /*node*/) const { return false; }
  // The lane vectors a work-item evaluates where the pattern is this node alone (1 or 2).
  virtual int laneVectors(const PatternNode& /*node*/) const { return 1; }
  // How many times the node evaluates its child `child` for one sample (a fractal each octave,
  // a warp its displacement once per axis and step): what the pattern's cost multiplies by.
  virtual double childEvaluations(const PatternNode& /*node*/, std::size_t /*child*/) const {
    return 1;
  }
  // What `noisefarm schema` (and docs/jobs.md) lists of the kind: its keys under titles.
  virtual std::vector<PatternKeys> schema() const = 0;
  // Writes the node's OpenCL function, its children's first, and returns its name.
  virtual std::string write(const PatternNode& node, detail::SourceWriter& writer) const = 0;
};

// A kind of one type name (warp, modulate, blend, image): its names, its nodes' name and its
// schema section (typeKeysTitle's, with its keys) follow from that name.
class OneTypeNodeType : public NodeType {
 public:
  explicit OneTypeNodeType(std::string type) : type_(std::move(type)) {}
  std::vector<std::string> names() const override { return {type_}; }
  const std::string& name(const PatternNode& /*node*/) const override { return type_; }
  std::vector<PatternKeys> schema() const override;

 private:
  std::string type_;
};

// ": child tables [pattern.source] (default sine) and [pattern.displacement] (default
// turbulence)": what a schema title says of `slots`.
std::string childTablesText(const std::vector<ChildSlot>& slots);

// "[pattern] keys of type = \"warp\"" and what it says of the child tables of `kind`'s `type`.
std::string typeKeysTitle(const NodeType& kind, const std::string& type);

// The function that samples `node.image` (an input image, or a whole-image noise's field)
// bilinearly at its point, mapping its values v to (v + shift) scale; `what` names it in the
// comment above (printable: a newline would end the comment).
std::string writeImageSampler(const PatternNode& node, const std::string& what,
                              const detail::Affine& normal, detail::SourceWriter& writer);

// The function of `field` (a written node's function) moving by `flow`, q = scale (p - drift t),
// looping when asked (kernels/pattern/flow.h): an animated material's child, or a looping
// pattern's root. `path` names it in the comment above.
std::string writeFlow(const std::string& field, const MaterialFlow& flow, const std::string& path,
                      detail::SourceWriter& writer);

// A list value of up to four numbers as a vector, missing axes `fill`.
std::array<double, 4> axesOf(const Value& value, double fill);

// Every kind, in the order `type`'s allowed values list them.
std::span<const NodeType* const> nodeTypes();
// The kind whose names() hold `type`, or nullptr.
const NodeType* findNodeType(std::string_view type);

}  // namespace noisefarm
