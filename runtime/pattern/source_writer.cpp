// SPDX-License-Identifier: Apache-2.0
// The pattern's source as its nodes write it, and the OpenCL literals they write it with.
#include "pattern/source_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pattern/node_type.h"

namespace noisefarm::detail {

const char* swizzle(int dimensions) {
  static constexpr const char* kSwizzles[] = {"", ".x", ".xy", ".xyz", ""};
  return kSwizzles[dimensions];
}

std::string vectorType(const char* scalar, int dimensions) {
  return dimensions == 1 ? scalar : fmt::format("{}{}", scalar, dimensions);
}

std::string floatLiteral(double value) {
  std::string text = fmt::format("{:.9g}", value);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text + "f";
}

std::string float4Literal(const std::array<double, 4>& v) {
  return fmt::format("(float4)({}, {}, {}, {})", floatLiteral(v[0]), floatLiteral(v[1]),
                     floatLiteral(v[2]), floatLiteral(v[3]));
}

std::string clLiteral(const KeySpec& spec, const Value& value) {
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return fmt::format("{}", *integer);
  if (const auto* number = std::get_if<double>(&value)) return floatLiteral(*number);
  if (const auto* flag = std::get_if<bool>(&value)) return *flag ? "1" : "0";
  if (const auto* text = std::get_if<std::string>(&value)) {
    auto it = std::find(spec.choices.begin(), spec.choices.end(), *text);
    return fmt::format("{}", it - spec.choices.begin());
  }
  const auto& list = std::get<std::vector<double>>(value);
  std::string text = fmt::format("(float{})(", list.size());
  for (std::size_t i = 0; i < list.size(); ++i) text += (i ? ", " : "") + floatLiteral(list[i]);
  return text + ")";
}

Affine normalization(bool normalize, Range range) {
  if (!normalize) return {};
  return {-0.5 * (double{range.max} + range.min), 2.0 / (double{range.max} - range.min)};
}

Range normalizedDisplay(Range display, Range own) {
  const Affine normal = normalization(true, own);
  auto map = [&](float v) { return static_cast<float>((v + normal.shift) * normal.scale); };
  return {map(display.min), map(display.max)};
}

FixedScale fixedScale(double scale) {
  const double whole = std::floor(scale);
  const auto low = static_cast<std::uint64_t>(
      std::min(std::round((scale - whole) * 4294967296.0), 4294967295.0));
  return {fmt::format("{}u", static_cast<std::uint64_t>(whole)), fmt::format("{}u", low),
          floatLiteral(scale)};
}

std::string SourceWriter::node(const PatternNode& node) { return node.kind->write(node, *this); }

std::string SourceWriter::scaledChild(const PatternNode& child, double scale) {
  const double parent = footprint_;
  footprint_ *= scale;
  std::string name = node(child);
  footprint_ = parent;
  return name;
}

void SourceWriter::include(const std::string& file) {
  if (std::find(includes_.begin(), includes_.end(), file) == includes_.end()) {
    includes_.push_back(file);
  }
}

ImagePlacement SourceWriter::placement(const ImageSpec& spec) {
  const InputImage& data = *spec.data;
  include("function/image.cl");
  std::size_t offset = 0;
  auto packed = images_.begin();
  for (; packed != images_.end() && *packed != &data; ++packed) {
    offset += static_cast<std::size_t>((*packed)->width) * (*packed)->height;
  }
  if (packed == images_.end()) images_.push_back(&data);
  std::array<std::int64_t, 2> corner_cell;
  std::array<double, 2> corner_frac;
  const double corner[2] = {spec.center[0] - 0.5 * spec.size[0],
                            spec.center[1] + 0.5 * spec.size[1]};
  for (int axis = 0; axis < 2; ++axis) {
    const double whole = std::floor(corner[axis]);
    corner_cell[axis] = static_cast<std::int64_t>(whole);
    corner_frac[axis] = corner[axis] - whole;
  }
  return {fmt::format("  float2 p = convert_float2(cell.xy - (int2)({}, {})) + (frac.xy - "
                      "(float2)({}, {}));\n",
                      corner_cell[0], corner_cell[1], floatLiteral(corner_frac[0]),
                      floatLiteral(corner_frac[1])),
          fmt::format("ctx.images + {}, {}, {}, {}", offset, data.width, data.height,
                      static_cast<int>(spec.edge)),
          floatLiteral(data.width / spec.size[0]), floatLiteral(-data.height / spec.size[1])};
}

std::string SourceWriter::source() const {
  std::string text;
  for (const std::string& file : includes_) text += fmt::format("#include \"{}\"\n", file);
  return text + body_;
}

}  // namespace noisefarm::detail
